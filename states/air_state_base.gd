@tool
class_name ParkourAirState
extends ParkourState
## Base of Jumping and Falling [3.2.5], [3.2.6]: gravity, and air control on top of a
## horizontal velocity that damps away.
##
## On enter the horizontal velocity becomes [member base_velocity_h]. Every frame it damps
## towards zero ([member horizontal_velocity_damping]) and the body moves with
## [code]base + input × movement_manipulation_factor[/code] (input relative to the look).

@export_group("Air")
## Vertical acceleration, m/s² (negative: down).
@export_range(-60.0, 0.0, 0.1, "or_less", "suffix:m/s²") var gravity := -9.8
## How much the input steers in the air: the input direction times this, m/s.
@export_range(0.0, 10.0, 0.05, "or_greater", "suffix:m/s") var movement_manipulation_factor := 1.5
## λ of the horizontal velocity's damping towards zero: halvings per second.
@export_range(0.0, 20.0, 0.01, "or_greater", "suffix:1/s") var horizontal_velocity_damping := 0.3

## The horizontal velocity the air control adds to.
var base_velocity_h := Vector2.ZERO


func _enter() -> void:
	base_velocity_h = player.velocity_h


## Steps the horizontal velocity: base damps, input steers; when this frame's horizontal motion
## would hit a wall (one [method PhysicsBody3D.test_move]), the part into it is taken off
## ([method clip_into_wall]).
func apply_air_control(delta: float) -> void:
	var body := player
	base_velocity_h = damp_vector2(
		base_velocity_h, Vector2.ZERO, horizontal_velocity_damping, delta
	)
	var velocity_h := base_velocity_h + body.movement_to_velocity() * movement_manipulation_factor
	var ahead := KinematicCollision3D.new()
	var motion := UltraPlayer.to_vector3(velocity_h) * delta
	if (
		not motion.is_zero_approx()
		and body.test_move(body.global_transform, motion, ahead, body.safe_margin, true)
	):
		base_velocity_h = clip_into_wall(base_velocity_h, ahead.get_normal())
		velocity_h = clip_into_wall(velocity_h, ahead.get_normal())
	body.velocity_h = velocity_h


## [param velocity_h] without its part into a wall facing [param normal]:
## [code]v − n_h · min(v · n_h, 0)[/code] ([code]n_h[/code] the normal made horizontal; a floor
## or a ceiling changes nothing). Pushing into a wall must not be kept: the floating
## [method CharacterBody3D.move_and_slide] turns the blocked motion's length into motion along
## the wall, upwards too, and a jump at a wall with forward held would climb it.
static func clip_into_wall(velocity_h: Vector2, normal: Vector3) -> Vector2:
	var flat := Vector2(normal.x, normal.z)
	if flat.length_squared() < 1e-4:
		return velocity_h
	flat = flat.normalized()
	return velocity_h - flat * minf(velocity_h.dot(flat), 0.0)


func _required_helpers() -> Array[Script]:
	return [UltraAnimatorHelper, UltraPhysicsHelper, UltraNaturalBodyRotationHelper]
