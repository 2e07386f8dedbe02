@tool
extends UltraAbility
## Turns a jump press on the floor (while idling or moving) into the Jumping state.

const Idling := preload("../states/idling.gd")
const Moving := preload("../states/moving.gd")
const Jumping := preload("../states/jumping.gd")
const Capsule := preload("../capsule.gd")

@onready var _capsule := entity as Capsule


func _component_physics_process(_delta: float) -> void:
	var state := current_state
	if _capsule.jump_pressed and (state is Idling or state is Moving) and _capsule.is_on_floor():
		switch_state(Jumping)
