@tool
@icon("res://addons/ultraversal/icons/driver_function.svg")
class_name UltraVector3AngleConstantFunction
extends UltraVector3DriverFunction
## Returns three constant angles, shown in degrees in the inspector and returned in radians.

## The angles returned (degrees in the inspector, radians in code).
@export_custom(PROPERTY_HINT_NONE, "suffix:°") var angles_degrees := Vector3.ZERO:
	set(value):
		angles_degrees = value
		emit_changed()


## Returns [member angles_degrees] in radians.
func execute(
	_target: Vector3, _current: Vector3, _delta: float, _context: UltraDriverContext = null
) -> Vector3:
	return angles_degrees * (PI / 180.0)
