@tool
@icon("res://addons/ultraversal/icons/driver_function.svg")
class_name UltraFloatAngleConstantFunction
extends UltraFloatDriverFunction
## Returns a constant angle, shown in degrees in the inspector and returned in radians.

## The angle returned (degrees in the inspector, radians in code).
@export_range(-360.0, 360.0, 0.1, "or_less", "or_greater", "radians_as_degrees") var angle := 0.0:
	set(value):
		angle = value
		emit_changed()


## Returns [member angle] (radians).
func execute(
	_target: float, _current: float, _delta: float, _context: UltraDriverContext = null
) -> float:
	return angle
