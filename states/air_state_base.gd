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


## Steps the horizontal velocity: base damps, input steers.
func apply_air_control(delta: float) -> void:
	var body := player
	base_velocity_h = damp_vector2(
		base_velocity_h, Vector2.ZERO, horizontal_velocity_damping, delta
	)
	body.velocity_h = base_velocity_h + body.movement_to_velocity() * movement_manipulation_factor


func _required_helpers() -> Array[Script]:
	return [UltraAnimatorHelper, UltraPhysicsHelper, UltraNaturalBodyRotationHelper]
