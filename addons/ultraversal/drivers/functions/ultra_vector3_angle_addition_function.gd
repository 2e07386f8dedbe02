@tool
@icon("res://addons/ultraversal/icons/driver_function.svg")
class_name UltraVector3AngleAdditionFunction
extends UltraVector3DriverFunction
## Adds three constant angles to the target (degrees in the inspector, radians added).

## The angles added (degrees in the inspector; added in radians).
@export_custom(PROPERTY_HINT_NONE, "suffix:°") var angles_degrees := Vector3.ZERO:
	set(value):
		angles_degrees = value
		emit_changed()


## [param target] + [member angles_degrees] in radians.
func execute(
	target: Vector3, _current: Vector3, _delta: float, _context: UltraDriverContext = null
) -> Vector3:
	return target + angles_degrees * (PI / 180.0)
