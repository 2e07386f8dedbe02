@tool
@icon("res://addons/ultraversal/icons/ability.svg")
class_name ParkourCrawl
extends UltraAbility
## Crawls [3.3.4]: movement input while Crouching → Crawling at once; from Default or
## Moving, movement input with crouch held → Crawling.
##
## Put it after Crouch and Move among the abilities: it overrides their queued switches.

const AbilityWarnings := preload("ability_warnings.gd")

## Input below this length counts as none.
@export_range(0.0, 1.0, 0.01) var dead_zone := 0.1


## Acts while standing, moving or crouching.
func _acts_in(state: UltraState) -> bool:
	return state is ParkourDefault or state is ParkourMoving or state is ParkourCrouching


func _component_physics_process(_delta: float) -> void:
	var player := entity as UltraPlayer
	if player == null or player.movement.length() <= dead_zone:
		return
	var state := current_state
	if state is ParkourCrouching:
		queue_state_switch(ParkourCrawling, QueuePolicy.OVERWRITE)
		return
	var input := ParkourReceiveInput.of(self)
	if input != null and input.crouch_held and (state is ParkourDefault or state is ParkourMoving):
		queue_state_switch(ParkourCrawling, QueuePolicy.OVERWRITE)


func _get_configuration_warnings() -> PackedStringArray:
	return super() + AbilityWarnings.of(self, true, [ParkourCrawling])
