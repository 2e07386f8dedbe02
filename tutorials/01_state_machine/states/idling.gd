@tool
extends UltraState
## Standing still: slows to a stop; input switches to Moving, no floor to Falling.

const Moving := preload("moving.gd")
const Falling := preload("falling.gd")
const Capsule := preload("../capsule.gd")

@onready var _capsule := entity as Capsule


func _component_physics_process(delta: float) -> void:
	_capsule.steer_towards(Vector3.ZERO, delta)
	_capsule.velocity.y += _capsule.gravity * delta
	_capsule.move_and_slide()
	if not _capsule.is_on_floor():
		switch_state(Falling)
	elif _capsule.movement != Vector2.ZERO:
		switch_state(Moving)
