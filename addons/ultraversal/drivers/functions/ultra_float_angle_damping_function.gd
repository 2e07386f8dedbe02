@tool
@icon("res://addons/ultraversal/icons/driver_function.svg")
class_name UltraFloatAngleDampingFunction
extends UltraFloatDriverFunction
## Damping for angles (radians): like [UltraFloatDampingFunction], the short way round.
##
## [code]a' = lerp_angle(a, b, 1 − 2^(−Δt·λ))[/code]: from 170° to −170° it turns 20°, not 340°.

## λ: how many times a second the angle to the target halves (0 snaps to the target).
@export_range(0.0, 30.0, 0.001, "or_greater", "suffix:1/s") var smoothness := 20.0:
	set(value):
		smoothness = value
		emit_changed()


## The angle [param current] damped towards [param target] the short way.
func execute(
	target: float, current: float, delta: float, _context: UltraDriverContext = null
) -> float:
	# UltraDamping.damp_angle, inlined: lerp_angle(current, target, 1 − 2^(−Δt·λ)).
	var w := 1.0 if smoothness <= 0.0 else 1.0 - pow(2.0, -delta * smoothness)
	return lerp_angle(current, target, w)
