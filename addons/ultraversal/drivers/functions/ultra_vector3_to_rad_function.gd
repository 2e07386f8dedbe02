@tool
@icon("res://addons/ultraversal/icons/driver_function.svg")
class_name UltraVector3ToRadFunction
extends UltraVector3DriverFunction
## Converts each component of the target from degrees to radians.


## [param target] in radians.
func execute(
	target: Vector3, _current: Vector3, _delta: float, _context: UltraDriverContext = null
) -> Vector3:
	return Vector3(deg_to_rad(target.x), deg_to_rad(target.y), deg_to_rad(target.z))
