@tool
@icon("res://addons/ultraversal/icons/driver_function.svg")
class_name UltraVector3TimeCurveFunction
extends UltraVector3DriverFunction
## Returns three curves sampled at the owning state's progress (0 → 1), one per component.
##
## The [UltraAnimatorHelper] gives it the progress of its state every frame; code can set it with
## [method set_progress]. A missing curve keeps that component of the target. Curves are read
## every frame, so live edits show on the next one.

## The X component over the state's progress.
@export var x_over_time: Curve:
	set(value):
		x_over_time = value
		emit_changed()
## The Y component over the state's progress.
@export var y_over_time: Curve:
	set(value):
		y_over_time = value
		emit_changed()
## The Z component over the state's progress.
@export var z_over_time: Curve:
	set(value):
		z_over_time = value
		emit_changed()


## The lengths the body fit scales ([UltraBodyFit]), each by the measure it follows.
static func body_fit_table() -> Dictionary:
	return {
		&"x_over_time": UltraBodyFit.Rule.INHERIT,
		&"y_over_time": UltraBodyFit.Rule.INHERIT,
		&"z_over_time": UltraBodyFit.Rule.INHERIT,
	}


## Sets the progress (0 → 1) this user samples the curves at.
func set_progress(progress: float, context: UltraDriverContext = null) -> void:
	resolve_context(context).data_for(self)[&"progress"] = progress


## The progress of this user; 0 until set.
func get_progress(context: UltraDriverContext = null) -> float:
	var progress: float = resolve_context(context).data_for(self).get(&"progress", 0.0)
	return progress


## The curves' values at this user's progress.
func execute(
	target: Vector3, _current: Vector3, _delta: float, context: UltraDriverContext = null
) -> Vector3:
	var progress := get_progress(context)
	return Vector3(
		target.x if x_over_time == null else x_over_time.sample(progress),
		target.y if y_over_time == null else y_over_time.sample(progress),
		target.z if z_over_time == null else z_over_time.sample(progress)
	)
