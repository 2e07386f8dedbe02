extends CharacterBody3D
## The entity of tutorial 01: a capsule that its states move and its abilities feed.
##
## It only holds what states and abilities share — the input of the frame, the camera yaw,
## the tuning values — and does no logic of its own. The body is in the group
## [code]ultra_entity[/code] (Node dock → Groups), which makes it an entity: the StateMachine
## finds the states and abilities below it.

## Horizontal speed while moving, in m/s.
@export_range(0.5, 12.0, 0.1, "or_greater", "suffix:m/s") var move_speed := 4.5
## How fast the horizontal velocity reaches its target (higher is snappier), in 1/s.
@export_range(1.0, 40.0, 0.5, "suffix:1/s") var acceleration := 12.0
## Upward speed a jump starts with, in m/s.
@export_range(1.0, 15.0, 0.1, "suffix:m/s") var jump_speed := 5.5
## Gravity while jumping and falling, in m/s² (negative: down).
@export_range(-40.0, 0.0, 0.1, "suffix:m/s²") var gravity := -14.0

## This frame's movement input: x = right, y = back (as [method Input.get_vector] gives it).
var movement := Vector2.ZERO
## Whether jump was pressed this frame.
var jump_pressed := false
## The camera's yaw in radians: movement input is relative to where the camera looks.
var camera_yaw := 0.0

@onready var _visual: Node3D = $Visual


## The horizontal velocity the input asks for, relative to the camera, in m/s.
func wished_velocity() -> Vector3:
	var direction := Vector3(movement.x, 0.0, movement.y).rotated(Vector3.UP, camera_yaw)
	return direction.limit_length(1.0) * move_speed


## Moves the horizontal velocity towards [param target] (frame-rate independent smoothing).
func steer_towards(target: Vector3, delta: float) -> void:
	var weight := 1.0 - exp(-acceleration * delta)
	velocity.x = lerpf(velocity.x, target.x, weight)
	velocity.z = lerpf(velocity.z, target.z, weight)


## Turns the visible body to face the horizontal velocity (the nose points where it goes).
func face_velocity(delta: float) -> void:
	var flat := Vector2(velocity.x, velocity.z)
	if flat.length() < 0.2:
		return
	var target_yaw := atan2(-velocity.x, -velocity.z)
	_visual.rotation.y = lerp_angle(_visual.rotation.y, target_yaw, 1.0 - exp(-10.0 * delta))
