@tool
@icon("res://addons/ultraversal/icons/ability.svg")
class_name ParkourJump
extends UltraAbility
## Jumps: a jump press while on the ground (Default, Moving, Stepping, Grinding) → Jumping.


func _component_physics_process(_delta: float) -> void:
	var input := ParkourReceiveInput.of(self)
	if input == null or not input.jump_pressed:
		return
	var state := current_state
	if (
		state is ParkourDefault
		or state is ParkourMoving
		or state is ParkourStepping
		or state is ParkourGrinding
	):
		queue_state_switch(ParkourJumping, QueuePolicy.OVERWRITE)


func _get_configuration_warnings() -> PackedStringArray:
	return super() + ParkourAbilityWarnings.of(self, true, [ParkourJumping])
