@tool
extends UltraState
## Walking on the floor: the Move ability sets the velocity; no input → Idling, no floor → Falling.

const Idling := preload("idling.gd")
const Falling := preload("falling.gd")
const Capsule := preload("../capsule.gd")

@onready var _capsule := entity as Capsule


func _component_physics_process(delta: float) -> void:
	_capsule.velocity.y += _capsule.gravity * delta
	_capsule.move_and_slide()
	_capsule.face_velocity(delta)
	if not _capsule.is_on_floor():
		switch_state(Falling)
	elif _capsule.movement == Vector2.ZERO:
		switch_state(Idling)
