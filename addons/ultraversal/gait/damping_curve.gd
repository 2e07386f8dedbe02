@tool
@icon("res://addons/ultraversal/icons/gait.svg")
class_name UltraDampingCurve
extends Resource
## A curve whose value is followed with frame-rate independent damping instead of set outright.
##
## [method sample_damped] returns [code]lerp(current, curve(offset), 1 − 2^(−Δt/λ))[/code]
## (λ = [member smoothness]); with [code]dampen = false[/code], or a smoothness of 0, it returns
## the curve's value itself.

## The value over the gait (sampled at the step progress or the cycle, per channel).
@export var curve: Curve:
	set(value):
		curve = value
		emit_changed()
## Half-life of the damping in seconds: the distance to the curve halves every λ seconds.
@export_range(0.0, 1.0, 0.001, "or_greater", "suffix:s") var smoothness := 0.05:
	set(value):
		smoothness = maxf(value, 0.0)
		emit_changed()


## The curve's value at [param offset] (0 without a curve).
func sample(offset: float) -> float:
	return 0.0 if curve == null else curve.sample(offset)


## Follows the curve's value at [param offset] from [param current] over [param delta] seconds.
func sample_damped(offset: float, current: float, delta: float, dampen: bool = true) -> float:
	var target := sample(offset)
	if not dampen or smoothness <= 0.0:
		return target
	return damp(current, target, delta, smoothness)


## Frame-rate independent damping (Freya Holmér): [code]lerp(a, b, 1 − 2^(−Δt/λ))[/code].
static func damp(current: float, target: float, delta: float, half_life: float) -> float:
	if half_life <= 0.0:
		return target
	return lerpf(current, target, 1.0 - pow(2.0, -delta / half_life))
