@tool
@icon("res://addons/ultraversal/icons/gait.svg")
class_name UltraDampingCurve
extends Resource
## A curve whose value is followed with frame-rate independent damping instead of set outright.
##
## [method sample_damped] returns [code]lerp(current, curve(offset), 1 − 2^(−Δt·λ))[/code]
## (λ = [member smoothness], halvings per second, as UltraDamping); with
## [code]dampen = false[/code], or a smoothness of 0, it returns the curve's value itself.

const UltraDamping := preload("res://addons/ultraversal/drivers/interpolation/ultra_damping.gd")

## The value over the gait (sampled at the step progress or the cycle, per channel).
@export var curve: Curve:
	set(value):
		if curve != null and curve.changed.is_connected(emit_changed):
			curve.changed.disconnect(emit_changed)
		curve = value
		if curve != null and not curve.changed.is_connected(emit_changed):
			curve.changed.connect(emit_changed)
		emit_changed()
## λ: how many times a second the distance to the curve's value halves (0: no damping). Used
## when a state follows the curve ([method sample_damped], [method UltraGaitHelper.animate_torso]
## with a delta); Moving sets the value instead, because its layer damps the channel.
@export_range(0.0, 60.0, 0.1, "or_greater", "suffix:1/s") var smoothness := 20.0:
	set(value):
		smoothness = maxf(value, 0.0)
		emit_changed()


## The lengths the body fit scales ([UltraBodyFit]), each by the measure it follows.
static func body_fit_table() -> Dictionary:
	return {
		&"curve": UltraBodyFit.Rule.INHERIT,
	}


## The curve's value at [param offset] (0 without a curve).
func sample(offset: float) -> float:
	return 0.0 if curve == null else curve.sample(offset)


## Follows the curve's value at [param offset] from [param current] over [param delta] seconds.
func sample_damped(offset: float, current: float, delta: float, dampen: bool = true) -> float:
	var target := sample(offset)
	if not dampen or smoothness <= 0.0:
		return target
	return UltraDamping.damp(current, target, smoothness, delta)
