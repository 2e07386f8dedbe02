@tool
@icon("res://addons/ultraversal/icons/driver_function.svg")
class_name UltraFloatTimeCurveFunction
extends UltraFloatDriverFunction
## Returns [member value_over_time] sampled at the owning state's progress (0 → 1).
##
## The [UltraAnimatorHelper] gives it the progress of its state every frame (a state with a
## [code]progress[/code] property, such as a fixed-duration one); code can set it with
## [method set_progress]. Curves are read every frame: edit one while the game runs and the
## next frame follows it. Without a curve the target passes through unchanged.

## The value over the state's progress (x from 0 to 1).
@export var value_over_time: Curve:
	set(value):
		value_over_time = value
		emit_changed()


## The lengths the body fit scales ([UltraBodyFit]), each by the measure it follows.
static func body_fit_table() -> Dictionary:
	return {
		&"value_over_time": UltraBodyFit.Rule.INHERIT,
	}


## Sets the progress (0 → 1) this user samples the curve at.
func set_progress(progress: float, context: UltraDriverContext = null) -> void:
	resolve_context(context).data_for(self)[&"progress"] = progress


## The progress of this user; 0 until set.
func get_progress(context: UltraDriverContext = null) -> float:
	var progress: float = resolve_context(context).data_for(self).get(&"progress", 0.0)
	return progress


## The curve's value at this user's progress.
func execute(
	target: float, _current: float, _delta: float, context: UltraDriverContext = null
) -> float:
	if value_over_time == null:
		return target
	return value_over_time.sample(get_progress(context))
