@tool
@icon("res://addons/ultraversal/icons/ability.svg")
class_name ParkourJump
extends UltraAbility
## Jumps: a jump press while on the ground (Default, Moving, Stepping, Grinding) → Jumping.

const AbilityWarnings := preload("ability_warnings.gd")


## Acts on the ground: standing, moving, stepping, grinding.
func _acts_in(state: UltraState) -> bool:
	return (
		state is ParkourDefault
		or state is ParkourMoving
		or state is ParkourStepping
		or state is ParkourGrinding
	)


func _component_physics_process(_delta: float) -> void:
	var input := ParkourReceiveInput.of(self)
	if input != null and input.jump_pressed:
		queue_state_switch(ParkourJumping, QueuePolicy.OVERWRITE)


func _get_configuration_warnings() -> PackedStringArray:
	return super() + AbilityWarnings.of(self, true, [ParkourJumping])
