@tool
extends UltraState
## Coming down under gravity until the floor is touched → Idling.

const Idling := preload("idling.gd")
const Capsule := preload("../capsule.gd")

@onready var _capsule := entity as Capsule


func _component_physics_process(delta: float) -> void:
	_capsule.velocity.y += _capsule.gravity * delta
	_capsule.move_and_slide()
	_capsule.face_velocity(delta)
	if _capsule.is_on_floor():
		switch_state(Idling)
