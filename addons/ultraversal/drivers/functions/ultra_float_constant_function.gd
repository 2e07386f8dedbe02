@tool
@icon("res://addons/ultraversal/icons/driver_function.svg")
class_name UltraFloatConstantFunction
extends UltraFloatDriverFunction
## Returns [member value], whatever the target: sets a channel's goal (then damp towards it).

## The value returned.
@export var value := 0.0:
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
	_target: float, _current: float, _delta: float, _context: UltraDriverContext = null
) -> float:
	return value
