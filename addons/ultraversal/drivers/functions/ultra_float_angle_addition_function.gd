@tool
@icon("res://addons/ultraversal/icons/driver_function.svg")
class_name UltraFloatAngleAdditionFunction
extends UltraFloatDriverFunction
## Adds a constant angle to the target (degrees in the inspector, radians in code).

## The angle added (degrees in the inspector, radians in code).
@export_range(-360.0, 360.0, 0.1, "or_less", "or_greater", "radians_as_degrees") var angle := 0.0:
	set(value):
		angle = value
		emit_changed()


## [param target] + [member angle].
func execute(
	target: float, _current: float, _delta: float, _context: UltraDriverContext = null
) -> float:
	return target + angle
