@tool
@icon("res://addons/ultraversal/icons/ability.svg")
class_name ParkourLandSoftly
extends UltraAbility
## Lands softly [3.2.9]: crouch held at touch-down (LandingContact) of a landing that is not
## excessive → LandingSoftly.

const AbilityWarnings := preload("ability_warnings.gd")


## Acts in the landing contact.
func _acts_in(state: UltraState) -> bool:
	return state is ParkourLandingContact


func _component_physics_process(_delta: float) -> void:
	var input := ParkourReceiveInput.of(self)
	var contact := current_state as ParkourLandingContact
	if (
		contact != null
		and input != null
		and input.crouch_held
		and not contact.is_y_velocity_excessive
	):
		queue_state_switch(ParkourLandingSoftly, QueuePolicy.OVERWRITE)


func _get_configuration_warnings() -> PackedStringArray:
	return super() + AbilityWarnings.of(self, true, [ParkourLandingSoftly])
