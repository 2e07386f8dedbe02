@tool
@icon("res://addons/ultraversal/icons/driver_vector3.svg")
class_name UltraVector3FixedTimeInterpolationDriver
extends UltraVector3Driver
## Blends from the channel's value into an inner driver's over a fixed [member duration].
##
## [codeblock]
## result = lerp(current, inner.drive(current, Δt), 1 − time_left / duration)
## [/codeblock]
## [code]time_left[/code] starts at [member duration] (on reset, that is on state enter) and counts
## down by Δt after each call; once it ran out the inner driver's value is returned as is. Targets
## set from code go to the inner driver.

const UltraFixedTimeInterpolation := preload(
	"res://addons/ultraversal/drivers/interpolation/ultra_fixed_time_interpolation.gd"
)

## The driver blended into.
@export var inner: UltraVector3Driver:
	set(value):
		inner = value
		emit_changed()
## Seconds until the inner driver's value is returned unblended.
@export_range(0.0, 5.0, 0.01, "or_greater", "suffix:s") var duration := 0.25:
	set(value):
		duration = value
		emit_changed()


## The lengths the body fit scales ([UltraBodyFit]), each by the measure it follows.
static func body_fit_table() -> Dictionary:
	return {
		&"inner": UltraBodyFit.Rule.INHERIT,
	}


## The seconds left until the blend is complete, for this user.
func get_time_left(context: UltraDriverContext = null) -> float:
	var time_left: float = resolve_context(context).data_for(self).get(&"time_left", duration)
	return time_left


## The blend weight of the next call for this user: [code]1 − time_left / duration[/code].
func get_weight(context: UltraDriverContext = null) -> float:
	return UltraFixedTimeInterpolation.weight(get_time_left(context), duration)


## The inner driver.
func get_nested() -> Array[UltraDriverResource]:
	var nested: Array[UltraDriverResource] = []
	append_if_set(nested, inner)
	return nested


func _drive(current: Vector3, delta: float, context: UltraDriverContext) -> Vector3:
	if inner == null:
		return current
	var data := context.data_for(self)
	var time_left: float = data.get(&"time_left", duration)
	var result := current.lerp(
		inner.drive(current, delta, context),
		UltraFixedTimeInterpolation.weight(time_left, duration)
	)
	data[&"time_left"] = UltraFixedTimeInterpolation.count_down(time_left, delta)
	return result


func _target_driver() -> UltraVector3Driver:
	return self if inner == null else inner._target_driver()


func _validate_property(property: Dictionary) -> void:
	if property.name == "default_target":
		property.usage = PROPERTY_USAGE_NO_EDITOR
