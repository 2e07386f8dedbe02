@tool
extends UltraAbility
## Reads the player's input into the capsule each physics frame, for the other components.
## [br]Disable it and the capsule ignores the keyboard and gamepad entirely.

const Capsule := preload("../capsule.gd")

@onready var _capsule := entity as Capsule


func _component_physics_process(_delta: float) -> void:
	_capsule.movement = Input.get_vector(
		UltraInputActions.MOVE_LEFT,
		UltraInputActions.MOVE_RIGHT,
		UltraInputActions.MOVE_FORWARD,
		UltraInputActions.MOVE_BACK
	)
	_capsule.jump_pressed = Input.is_action_just_pressed(UltraInputActions.JUMP)


func _disabled() -> void:
	_capsule.movement = Vector2.ZERO
	_capsule.jump_pressed = false
