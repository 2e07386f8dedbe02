@tool
extends RefCounted
## Frame-rate independent damping (Freya Holmér's), as pure static functions.
##
## The thesis writes it [code]a' = lerp(a, b, 1 − 2^(−Δt/λ))[/code] with [code]λ[/code] the
## smoothness. Its presets (default 20, {damp 10}, {damp 30}, {damp 2}) only give the motion it
## shows when the smoothness is a [i]rate[/i] — read as a half-life, 20 s would freeze a
## channel — so Ultraversal uses the same damping with λ in halvings per second:
## [codeblock]
## a' = lerp(a, b, 1 − 2^(−Δt·λ))      # the distance to the target halves λ times a second
## [/codeblock]
## It is frame-rate independent (one step of 2Δt equals two steps of Δt); the half-life is
## [code]1/λ[/code] seconds. A smoothness of 0 (or less) turns the damping off: it snaps.


## The lerp weight [code]1 − 2^(−Δt·λ)[/code] for one step of [param delta] seconds.
static func weight(delta: float, smoothness: float) -> float:
	if smoothness <= 0.0:
		return 1.0
	return 1.0 - pow(2.0, -delta * smoothness)


## [param current] damped towards [param target] over [param delta] seconds.
static func damp(current: float, target: float, smoothness: float, delta: float) -> float:
	return lerpf(current, target, weight(delta, smoothness))


## [param current] damped towards [param target] over [param delta] seconds, per component.
static func damp_vector3(
	current: Vector3, target: Vector3, smoothness: float, delta: float
) -> Vector3:
	return current.lerp(target, weight(delta, smoothness))


## The angle [param current] damped towards [param target] the short way round (radians).
static func damp_angle(current: float, target: float, smoothness: float, delta: float) -> float:
	return lerp_angle(current, target, weight(delta, smoothness))


## Three angles damped towards [param target] the short way round, each on its own.
static func damp_angles(
	current: Vector3, target: Vector3, smoothness: float, delta: float
) -> Vector3:
	var w := weight(delta, smoothness)
	return Vector3(
		lerp_angle(current.x, target.x, w),
		lerp_angle(current.y, target.y, w),
		lerp_angle(current.z, target.z, w)
	)
