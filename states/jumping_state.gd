@tool
class_name ParkourJumping
extends ParkourAirState
## Jumping [3.2.5]: up at [member jump_strength], slowing under gravity; at the top
## (vertical velocity below zero), or when the head meets a ceiling ([method hit_ceiling]: the
## rise stops there) → Falling.
##
## On enter, a jump in the direction the player already runs gets [member forward_boost]
## (when the input agrees with the velocity by at least [member forward_boost_threshold]).
## [br][br][b]Variable height[/b]: letting go of jump during the rise cuts it, so a tap peaks at
## about [member tap_height_share] of a held jump ([method cut_velocity]); a held jump is the full
## [code]v₀² / 2|g|[/code]. The vault and the wall jump are other states and keep their arcs.

@export_group("Jump")
## The vertical velocity at take-off, m/s.
@export_range(0.0, 20.0, 0.05, "or_greater", "suffix:m/s") var jump_strength := 4.5
## Extra horizontal speed of a jump forward, m/s.
@export_range(0.0, 10.0, 0.05, "or_greater", "suffix:m/s") var forward_boost := 0.6
## How well the input must agree with the velocity for the boost (dot of the directions).
@export_range(-1.0, 1.0, 0.01) var forward_boost_threshold := 0.7
## The share of a held jump's height a released jump peaks at (1: letting go changes nothing).
@export_range(0.0, 1.0, 0.01) var tap_height_share := 0.6

## The feet's height at take-off (global y, metres).
var take_off_y := 0.0
## Whether this jump was cut by letting go of jump.
var was_cut := false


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
	take_off_y = body.global_position.y
	was_cut = false


## The rising speed left after jump is let go of, m/s: the speed that peaks at [param share] of
## the full height [code]H = v₀² / 2|g|[/code] above the take-off, having risen [param risen]
## metres at speed [param velocity]; never faster than [param velocity]:
## [code]v = min(v, sqrt(max(0, share · v₀² − 2|g| · risen)))[/code].
static func cut_velocity(velocity: float, v0: float, g: float, share: float, risen: float) -> float:
	var left := share * v0 * v0 - 2.0 * absf(g) * risen
	return minf(velocity, sqrt(maxf(left, 0.0)))


func _component_physics_process(delta: float) -> void:
	apply_air_control(delta)
	var body := player
	if not was_cut and tap_height_share < 1.0 and body.velocity_v > 0.0:
		var input := ParkourReceiveInput.of(self)
		if input != null and not input.jump_held:
			was_cut = true
			var risen := body.global_position.y - take_off_y
			body.velocity_v = cut_velocity(
				body.velocity_v, jump_strength, gravity, tap_height_share, risen
			)
	body.velocity_v += gravity * delta
	var blocked := hit_ceiling(body)
	if blocked:
		# The head stopped the rise: the fall starts now, not when gravity has used up v₀.
		body.velocity_v = minf(body.velocity_v, 0.0)
	if body.velocity_v < 0.0 or blocked:
		queue_state_switch(ParkourFalling)


## Whether the last slide of [param body] met a ceiling: a collision whose normal points down
## more than [member CharacterBody3D.floor_max_angle] allows a floor to lean. The player moves
## in floating mode, where [method CharacterBody3D.is_on_ceiling] is never set.
static func hit_ceiling(body: CharacterBody3D) -> bool:
	var limit := cos(body.floor_max_angle)
	for i in body.get_slide_collision_count():
		if body.get_slide_collision(i).get_normal().dot(body.up_direction) <= -limit:
			return true
	return false
