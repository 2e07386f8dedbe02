@tool
@icon("res://addons/ultraversal/icons/driver_function.svg")
class_name UltraFloatToRadFunction
extends UltraFloatDriverFunction
## Converts the target from degrees to radians (after a curve authored in degrees).


## [param target] in radians.
func execute(
	target: float, _current: float, _delta: float, _context: UltraDriverContext = null
) -> float:
	return deg_to_rad(target)
