@tool
@icon("res://addons/ultraversal/icons/ability.svg")
class_name ParkourCrouch
extends UltraAbility
## Crouches: crouch held while standing (Default) → Crouching; while crouched it keeps the
## Crouching helper from standing up ([method UltraCrouchingHelper.hold_crouch]).

const AbilityWarnings := preload("ability_warnings.gd")


## Acts while standing and in every state that crouches (it holds the crouch there).
func _acts_in(state: UltraState) -> bool:
	return state is ParkourDefault or UltraCrouchingHelper.find_on(state) != null


func _component_physics_process(_delta: float) -> void:
	var input := ParkourReceiveInput.of(self)
	if input == null or not input.crouch_held:
		return
	var state := current_state
	if state is ParkourDefault:
		queue_state_switch(ParkourCrouching)
		return
	var crouching := UltraCrouchingHelper.find_on(state)
	if crouching != null:
		crouching.hold_crouch()


func _get_configuration_warnings() -> PackedStringArray:
	return super() + AbilityWarnings.of(self, true, [ParkourCrouching])
