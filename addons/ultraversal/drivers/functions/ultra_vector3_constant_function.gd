@tool
@icon("res://addons/ultraversal/icons/driver_function.svg")
class_name UltraVector3ConstantFunction
extends UltraVector3DriverFunction
## Returns [member value], whatever the target: sets a channel's goal (then damp towards it).

## The value returned.
@export var value := Vector3.ZERO:
	set(new_value):
		value = new_value
		emit_changed()


## The lengths the body fit scales ([UltraBodyFit]), each by the measure it follows.
static func body_fit_table() -> Dictionary:
	return {
		&"value": UltraBodyFit.Rule.INHERIT,
	}


## Returns [member value].
func execute(
	_target: Vector3, _current: Vector3, _delta: float, _context: UltraDriverContext = null
) -> Vector3:
	return value
