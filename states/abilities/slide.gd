@tool
@icon("res://addons/ultraversal/icons/ability.svg")
class_name ParkourSlide
extends UltraAbility
## Slides [3.3.3]: slide pressed while Moving at [member min_speed] or faster → Sliding.
##
## Reads the [code]slide[/code] action itself (ReceiveInput has no slide field), and only while
## the ReceiveInput ability is enabled, so disabling input stops it too.

const AbilityWarnings := preload("ability_warnings.gd")

## The least horizontal speed to start a slide, m/s (a run, not a walk).
@export_range(0.0, 20.0, 0.05, "or_greater", "suffix:m/s") var min_speed := 3.0


## Acts while moving.
func _acts_in(state: UltraState) -> bool:
	return state is ParkourMoving


func _component_physics_process(_delta: float) -> void:
	var player := entity as UltraPlayer
	if player == null:
		return
	var input := ParkourReceiveInput.of(self)
	if input == null or not input.is_enabled():
		return
	if not Input.is_action_just_pressed(UltraInputActions.SLIDE):
		return
	if player.velocity_h.length() >= min_speed:
		queue_state_switch(ParkourSliding, QueuePolicy.OVERWRITE)


func _get_configuration_warnings() -> PackedStringArray:
	return super() + AbilityWarnings.of(self, true, [ParkourSliding])
