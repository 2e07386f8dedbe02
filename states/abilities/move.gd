@tool
@icon("res://addons/ultraversal/icons/ability.svg")
class_name ParkourMove
extends UltraAbility
## Starts moving: movement input while standing (Default) → Moving. Disabled, the player stays
## where it stands.

const AbilityWarnings := preload("ability_warnings.gd")

## Input below this length counts as none.
@export_range(0.0, 1.0, 0.01) var dead_zone := 0.1


## Acts while standing.
func _acts_in(state: UltraState) -> bool:
	return state is ParkourDefault


func _component_physics_process(_delta: float) -> void:
	var player := entity as UltraPlayer
	if player.movement.length() > dead_zone:
		queue_state_switch(ParkourMoving)


func _get_configuration_warnings() -> PackedStringArray:
	return super() + AbilityWarnings.of(self, false, [ParkourMoving])
