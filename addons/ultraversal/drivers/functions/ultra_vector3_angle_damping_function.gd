@tool
@icon("res://addons/ultraversal/icons/driver_function.svg")
class_name UltraVector3AngleDampingFunction
extends UltraVector3DriverFunction
## Damping for three angles (radians, e.g. Euler angles), each the short way round.
##
## [code]a' = lerp_angle(a, b, 1 − 2^(−Δt·λ))[/code] per component.

const UltraDamping := preload("res://addons/ultraversal/drivers/interpolation/ultra_damping.gd")

## λ: how many times a second each angle's distance to its target halves (0 snaps).
@export_range(0.0, 30.0, 0.001, "or_greater", "suffix:1/s") var smoothness := 20.0:
	set(value):
		smoothness = value
		emit_changed()


## The angles of [param current] damped towards [param target] the short way.
func execute(
	target: Vector3, current: Vector3, delta: float, _context: UltraDriverContext = null
) -> Vector3:
	return UltraDamping.damp_angles(current, target, smoothness, delta)
