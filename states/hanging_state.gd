@tool
class_name ParkourHanging
extends ParkourLedgeState
## Hanging [3.3] ("hangs"; design: docs/DESIGN.md, "Ledges and walls"): the hands fixed on the
## edge, the body hanging free below them, the legs loose.
##
## Every frame the body is placed at the hang ([method ParkourLedgeData.hang_position]; Shimmy
## moves the hands along the edge, the body follows), the hands are aimed at the edge's points
## and the feet hang under the hips with a slight sway ([method sway_offset]). The abilities
## Shimmy, ClimbUp (a muscle-up), Drop act here. A wall found under the feet
## ([method ParkourLedgeState.find_wall_under_feet]) → Clinging.

@export_group("Legs")
## Where the feet hang, in the body's space (x: the left foot's side; the right is mirrored).
@export var foot_offset := Vector3(-0.1, 0.03, 0.02)
## How far the feet sway forward and back, metres.
@export_range(0.0, 0.3, 0.005, "suffix:m") var sway_amplitude := 0.04
## Sways per second.
@export_range(0.0, 3.0, 0.01, "suffix:Hz") var sway_frequency := 0.5

## Seconds since the state entered (drives the sway).
var hang_time := 0.0


## The lengths the body fit scales ([UltraBodyFit]), each by the measure it follows.
static func body_fit_table() -> Dictionary:
	return {
		&"foot_offset": UltraBodyFit.Rule.HEIGHT,
		&"sway_amplitude": UltraBodyFit.Rule.HEIGHT,
	}


func _enter() -> void:
	player.velocity = Vector3.ZERO
	hang_time = 0.0
	place_on_ledge()
	plant_hands()


func _component_physics_process(delta: float) -> void:
	hang_time += delta
	place_on_ledge()
	plant_hands()
	_hang_feet()
	if find_wall_under_feet(false):
		if ledge_data != null:
			ledge_data.can_brace = true
		queue_state_switch(ParkourClinging)


## The feet's sway at [param t] seconds: forward and back, the two feet in opposite phase,
## [code](0, 0, ±A · sin(2π·f·t))[/code] (+ for the left foot).
static func sway_offset(amplitude: float, frequency: float, t: float, left: bool) -> Vector3:
	var z := amplitude * sin(TAU * frequency * t)
	return Vector3(0.0, 0.0, z if left else -z)


func _hang_feet() -> void:
	if animator == null:
		return
	var body := player.body_transform
	var right := Vector3(-foot_offset.x, foot_offset.y, foot_offset.z)
	animator.set_target(
		UltraAnimationChannels.Channel.LEFT_FOOT_POSITION,
		body * (foot_offset + sway_offset(sway_amplitude, sway_frequency, hang_time, true))
	)
	animator.set_target(
		UltraAnimationChannels.Channel.RIGHT_FOOT_POSITION,
		body * (right + sway_offset(sway_amplitude, sway_frequency, hang_time, false))
	)
