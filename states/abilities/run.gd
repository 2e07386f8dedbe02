@tool
@icon("res://addons/ultraversal/icons/ability.svg")
class_name ParkourRun
extends UltraAbility
## Lets the player run while run is held: sets [member ParkourMoving.allow_running].
## Disabled, the player only walks.

const AbilityWarnings := preload("ability_warnings.gd")

var _moving: ParkourMoving


## Acts while moving (the only state that runs).
func _acts_in(state: UltraState) -> bool:
	return state is ParkourMoving


func _component_physics_process(_delta: float) -> void:
	var moving := _find_moving()
	var input := ParkourReceiveInput.of(self)
	if moving != null:
		moving.allow_running = input != null and input.run_held


func _disabled() -> void:
	var moving := _find_moving()
	if moving != null:
		moving.allow_running = false


func _find_moving() -> ParkourMoving:
	if _moving == null:
		_moving = get_state(ParkourMoving) as ParkourMoving
	return _moving


func _get_configuration_warnings() -> PackedStringArray:
	return super() + AbilityWarnings.of(self, true, [ParkourMoving])
