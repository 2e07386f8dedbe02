@tool
extends RefCounted
## The arithmetic of the fixed-time interpolation drivers, as pure static functions.


## The blend weight [code]1 − time_left / duration[/code], clamped to [0, 1]
## (1 for a zero duration).
static func weight(time_left: float, duration: float) -> float:
	if duration <= 0.0:
		return 1.0
	return clampf(1.0 - time_left / duration, 0.0, 1.0)


## [param time_left] after one step of [param delta] seconds (never below 0).
static func count_down(time_left: float, delta: float) -> float:
	return maxf(time_left - delta, 0.0)
