@tool
class_name ParkourHangingRecovering
extends ParkourLedgeState
## HangingRecovering [3.3] ("hangs, recovering"; design: docs/DESIGN.md, "Ledges and walls"):
## after a hard catch the body swings under the hands and settles before control returns.
##
## The hands stay on the edge and the body at the hang; the catch's momentum becomes a damped
## swing of the core ([method swing]): the core's offset back and forth and its tilt oscillate
## with an amplitude from the catch speed ([method swing_amplitude]) and die away. Only Drop
## works meanwhile. When the TimeDuration helper's duration is over → Clinging (the feet find
## the wall) or Hanging.

@export_group("Swing")
## Core offset per m/s of catch speed, metres.
@export_range(0.0, 0.1, 0.001, "or_greater", "suffix:m/(m/s)") var offset_per_speed := 0.012
## The largest core offset of the swing, metres.
@export_range(0.0, 0.5, 0.01, "or_greater", "suffix:m") var max_offset := 0.12
## Core tilt per metre of core offset, radians per metre.
@export_range(0.0, 5.0, 0.01, "or_greater") var tilt_per_offset := 1.5
## Swings per second.
@export_range(0.1, 5.0, 0.01, "or_greater", "suffix:Hz") var frequency := 1.6
## How fast the swing dies away (its amplitude is multiplied by e^(−decay·t)), 1/s.
@export_range(0.0, 20.0, 0.1, "or_greater", "suffix:1/s") var decay := 5.0

## The swing's amplitude this time (core offset, metres).
var amplitude := 0.0


## The lengths the body fit scales ([UltraBodyFit]), each by the measure it follows.
static func body_fit_table() -> Dictionary:
	return {
		&"max_offset": UltraBodyFit.Rule.HEIGHT,
	}


func _enter() -> void:
	player.velocity = Vector3.ZERO
	var speed := 0.0 if ledge_data == null else ledge_data.catch_velocity.length()
	amplitude = swing_amplitude(speed, offset_per_speed, max_offset)
	place_on_ledge()
	plant_hands()


func _component_physics_process(_delta: float) -> void:
	place_on_ledge()
	plant_hands()
	var elapsed := 0.0 if time == null else time.time_elapsed
	var offset := swing(amplitude, frequency, decay, elapsed)
	if animator != null:
		animator.set_target(UltraAnimationChannels.Channel.CORE_Z_OFFSET, offset)
		animator.set_target(UltraAnimationChannels.Channel.CORE_TILT, offset * tilt_per_offset)
	if time == null or time.is_elapsed:
		if ledge_data != null:
			ledge_data.can_brace = find_wall_under_feet()
		queue_state_switch(settled_state())


## The swing's amplitude for a catch at [param speed] m/s: [code]min(speed · per_speed, max)
## [/code].
static func swing_amplitude(speed: float, per_speed: float, max_amplitude: float) -> float:
	if not is_finite(speed):
		return 0.0
	return clampf(absf(speed) * per_speed, 0.0, max_amplitude)


## The damped swing at [param t] seconds: [code]A · e^(−decay·t) · sin(2π·f·t)[/code] (0 at
## the catch, dying away).
static func swing(amplitude_m: float, f: float, damping: float, t: float) -> float:
	return amplitude_m * exp(-damping * t) * sin(TAU * f * t)


func get_debug_text() -> Array[String]:
	var lines := super()
	lines.append("swing amplitude %.3f m" % amplitude)
	return lines


func _required_helpers() -> Array[Script]:
	return [UltraAnimatorHelper, UltraTimeDurationHelper]
