@tool
extends UltraAbility
## Steers the capsule towards the input direction while it moves, jumps or falls (air control).
## [br]Disabled, the capsule still falls and stops, but cannot be steered.

const Moving := preload("../states/moving.gd")
const Jumping := preload("../states/jumping.gd")
const Falling := preload("../states/falling.gd")
const Capsule := preload("../capsule.gd")

## How much of the ground steering remains in the air (0 = none, 1 = full).
@export_range(0.0, 1.0, 0.05) var air_control := 0.4

@onready var _capsule := entity as Capsule


func _component_physics_process(delta: float) -> void:
	var state := current_state
	if state is Moving:
		_capsule.steer_towards(_capsule.wished_velocity(), delta)
	elif (state is Jumping or state is Falling) and _capsule.movement != Vector2.ZERO:
		_capsule.steer_towards(_capsule.wished_velocity(), delta * air_control)
