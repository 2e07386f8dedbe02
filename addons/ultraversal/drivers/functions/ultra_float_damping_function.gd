@tool
@icon("res://addons/ultraversal/icons/driver_function.svg")
class_name UltraFloatDampingFunction
extends UltraFloatDriverFunction
## Moves the channel from its current value towards the target, frame-rate independently.
##
## Freya Holmér's damping, [code]a' = lerp(a, b, 1 − 2^(−Δt·λ))[/code] with [code]a[/code] the
## current value, [code]b[/code] the target and [code]λ[/code] = [member smoothness]: the distance
## to the target halves λ times a second (see UltraDamping for the thesis' form).

## λ: how many times a second the distance to the target halves (0 snaps to the target).
@export_range(0.0, 30.0, 0.001, "or_greater", "suffix:1/s") var smoothness := 20.0:
	set(value):
		smoothness = value
		emit_changed()


## [param current] damped towards [param target].
func execute(
	target: float, current: float, delta: float, _context: UltraDriverContext = null
) -> float:
	# UltraDamping.damp, inlined: lerp(current, target, 1 − 2^(−Δt·λ)).
	var w := 1.0 if smoothness <= 0.0 else 1.0 - pow(2.0, -delta * smoothness)
	return lerpf(current, target, w)
