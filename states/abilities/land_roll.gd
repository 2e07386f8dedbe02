@tool
@icon("res://addons/ultraversal/icons/ability.svg")
class_name ParkourLandRoll
extends UltraAbility
## Rolls out of a hard landing [3.3.2]: roll pressed while Falling or in LandingContact
## starts a grace timer of [member max_duration_after_input]; while it runs, a LandingContact
## faster than its critical vertical speed (the one that would end in LandingHarshly) →
## Rolling instead.
##
## The grace forgives a press a little before the touch-down; it ends when the player leaves
## the fall and its landing. The roll button is the
## [code]roll[/code] action ([constant UltraInputActions.ROLL]); it is ignored while the
## ReceiveInput ability is disabled.

const AbilityWarnings := preload("ability_warnings.gd")

@export_group("Input")
## How long after the roll press a hard landing still turns into a roll, seconds.
@export_range(0.0, 2.0, 0.01, "or_greater", "suffix:s") var max_duration_after_input := 0.3

## Seconds left of the grace after the last press (negative: none running).
var time_left := -1.0


## Acts while falling and in the landing contact.
func _acts_in(state: UltraState) -> bool:
	return state is ParkourFalling or state is ParkourLandingContact


## Leaving the fall and its landing ends the grace.
func _acting_changed(now_acting: bool) -> void:
	if not now_acting:
		time_left = -1.0


func _component_physics_process(delta: float) -> void:
	var state := current_state
	if _roll_pressed():
		time_left = max_duration_after_input
	if time_left < 0.0:
		return
	var contact := state as ParkourLandingContact
	if contact != null and contact.landing_speed > contact.critical_y_velocity_threshold:
		time_left = -1.0
		queue_state_switch(ParkourRolling, QueuePolicy.OVERWRITE)
		return
	time_left -= delta


func _roll_pressed() -> bool:
	var input := ParkourReceiveInput.of(self)
	if input == null or not input.is_enabled():
		return false
	return Input.is_action_just_pressed(UltraInputActions.ROLL)


func _disabled() -> void:
	time_left = -1.0


func _get_configuration_warnings() -> PackedStringArray:
	return super() + AbilityWarnings.of(self, true, [ParkourRolling])
