@tool
class_name ParkourJumping
extends ParkourAirState
## Jumping [3.2.5]: up at [member jump_strength], slowing under gravity; at the top
## (vertical velocity below zero) → Falling.
##
## On enter, a jump in the direction the player already runs gets [member forward_boost]
## (when the input agrees with the velocity by at least [member forward_boost_threshold]).

@export_group("Jump")
## The vertical velocity at take-off, m/s.
@export_range(0.0, 20.0, 0.05, "or_greater", "suffix:m/s") var jump_strength := 4.5
## Extra horizontal speed of a jump forward, m/s.
@export_range(0.0, 10.0, 0.05, "or_greater", "suffix:m/s") var forward_boost := 0.6
## How well the input must agree with the velocity for the boost (dot of the directions).
@export_range(-1.0, 1.0, 0.01) var forward_boost_threshold := 0.7


func _enter() -> void:
	super()
	var body := player
	var wished := body.movement_to_velocity()
	if (
		not wished.is_zero_approx()
		and body.movement_to_velocity_scalar() >= forward_boost_threshold
	):
		base_velocity_h += wished.normalized() * forward_boost
	body.velocity_v = jump_strength


func _component_physics_process(delta: float) -> void:
	apply_air_control(delta)
	var body := player
	body.velocity_v += gravity * delta
	if body.velocity_v < 0.0 or body.is_on_ceiling():
		queue_state_switch(ParkourFalling)
