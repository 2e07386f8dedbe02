@tool
extends UltraState
## Going up: starts at the jump speed and decelerates under gravity; at the top → Falling.

const Falling := preload("falling.gd")
const Capsule := preload("../capsule.gd")

@onready var _capsule := entity as Capsule


func _enter() -> void:
	_capsule.velocity.y = _capsule.jump_speed


func _component_physics_process(delta: float) -> void:
	_capsule.velocity.y += _capsule.gravity * delta
	_capsule.move_and_slide()
	_capsule.face_velocity(delta)
	if _capsule.velocity.y <= 0.0:
		switch_state(Falling)
