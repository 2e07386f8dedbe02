@tool
class_name ParkourWallJumping
extends ParkourAirState
## WallJumping [3.3] ("pushes off a wall"; design: docs/DESIGN.md, "Ledges and walls"): like
## Jumping, but pushed away from the wall the WallJump ability found, and turned with the push.
##
## On enter the velocity is [method push_velocity]: the wall's normal ×
## [member push_speed] plus up × [member jump_strength], plus [member input_share] of the
## input's sideways part; the body's yaw (and the look, when [member turn_look]) turns to the
## push's direction. The no-catch window of the wall left behind starts
## ([method ParkourLedgeData.release]); CatchLedge works again on any other wall at once, so a
## shaft of two walls is climbed by jumping from one to the other. Then gravity and air control
## as in Jumping; at the top (vertical velocity below zero) → Falling.

@export_group("Wall jump")
## The resource the WallJump ability filled (its wall normal and collider).
@export var ledge_data: ParkourLedgeData:
	set(value):
		ledge_data = value
		update_configuration_warnings()
## Speed away from the wall, m/s.
@export_range(0.0, 20.0, 0.05, "or_greater", "suffix:m/s") var push_speed := 3.5
## The vertical velocity at the push, m/s.
@export_range(0.0, 20.0, 0.05, "or_greater", "suffix:m/s") var jump_strength := 6.0
## The share of the input's sideways part (along the wall) added to the push, m/s per unit.
@export_range(0.0, 5.0, 0.01, "or_greater", "suffix:m/s") var input_share := 1.0
## Whether the look turns with the body (the camera follows the push).
@export var turn_look := true


## The lengths the body fit scales ([UltraBodyFit]), each by the measure it follows.
static func body_fit_table() -> Dictionary:
	return {
		&"ledge_data": UltraBodyFit.Rule.OWN,
	}


func _enter() -> void:
	var body := player
	var normal := Vector3.BACK if ledge_data == null else ledge_data.wall_normal
	var wished := UltraPlayer.to_vector3(body.movement_to_velocity())
	var velocity := push_velocity(normal, push_speed, jump_strength, wished, input_share)
	body.velocity = velocity
	base_velocity_h = Vector2(velocity.x, velocity.z)
	var yaw := ParkourLedgeData.yaw_along(Vector3(velocity.x, 0.0, velocity.z))
	body.body_y_rotation = yaw
	if turn_look:
		body.look_angle.x = yaw
	if ledge_data != null:
		ledge_data.release()


func _component_physics_process(delta: float) -> void:
	apply_air_control(delta)
	var body := player
	body.velocity_v += gravity * delta
	if body.velocity_v < 0.0 or body.is_on_ceiling():
		queue_state_switch(ParkourFalling)


## The wall jump's velocity off a wall facing [param normal]: [code]n_h · push + up · jump +
## share · (input − n_h (input · n_h))[/code] — the input's part along the wall only.
static func push_velocity(
	normal: Vector3, push: float, jump: float, input: Vector3, share: float
) -> Vector3:
	var flat := Vector3(normal.x, 0.0, normal.z)
	flat = Vector3.BACK if flat.length_squared() < 1e-8 else flat.normalized()
	var along := input - flat * input.dot(flat)
	along.y = 0.0
	return flat * push + Vector3.UP * jump + along * share


func _required_helpers() -> Array[Script]:
	return [UltraAnimatorHelper, UltraPhysicsHelper]


func _get_configuration_warnings() -> PackedStringArray:
	var warnings := super()
	if ledge_data == null:
		warnings.append("Set Ledge Data: the same resource as the WallJump ability's.")
	return warnings
