@tool
@icon("res://addons/ultraversal/icons/ability.svg")
class_name ParkourRoll
extends UltraAbility
## Rolls from a crouch [3.3.2]: in a crouched state (one with a Crouching helper, such as
## Crouching), forward pressed a second time within [member max_double_tap_delay] → Rolling.
##
## A press is the forward input ([code]movement.y[/code]) rising past [member press_threshold];
## presses outside a crouched state do not count.

const AbilityWarnings := preload("ability_warnings.gd")

@export_group("Double tap")
## The longest time between the two forward presses, seconds.
@export_range(0.0, 1.0, 0.01, "or_greater", "suffix:s") var max_double_tap_delay := 0.3
## The forward input (movement y) above which forward counts as pressed.
@export_range(0.0, 1.0, 0.01) var press_threshold := 0.5

## Seconds since the last forward press while crouched (INF: none).
var time_since_press := INF

var _was_pressed := false


## Acts in every state that crouches.
func _acts_in(state: UltraState) -> bool:
	return UltraCrouchingHelper.find_on(state) != null


## A crouch starts with no tap counted; forward held from before it is not a tap.
func _acting_changed(now_acting: bool) -> void:
	time_since_press = INF
	var player := entity as UltraPlayer
	_was_pressed = now_acting and player != null and player.movement.y > press_threshold


func _component_physics_process(delta: float) -> void:
	var player := entity as UltraPlayer
	if player == null:
		return
	time_since_press += delta
	var pressed := player.movement.y > press_threshold
	var just_pressed := pressed and not _was_pressed
	_was_pressed = pressed
	if not just_pressed:
		return
	if time_since_press <= max_double_tap_delay:
		time_since_press = INF
		queue_state_switch(ParkourRolling, QueuePolicy.OVERWRITE)
	else:
		time_since_press = 0.0


func _disabled() -> void:
	time_since_press = INF
	_was_pressed = false


func _get_configuration_warnings() -> PackedStringArray:
	return super() + AbilityWarnings.of(self, false, [ParkourRolling])
