@tool
@icon("res://addons/ultraversal/icons/ability.svg")
class_name ParkourReceiveInput
extends UltraAbility
## Reads the player's input every physics frame, for the other components: the movement into
## [member UltraPlayer.movement], the buttons into this ability's fields.
##
## Put it first among the abilities, so everything after it sees this frame's input. Disabled,
## the player ignores the keyboard and the gamepad (movement zero, no buttons).

const AbilityWarnings := preload("ability_warnings.gd")

@export_group("Buttons")
## Whether a press of crouch switches crouching on and off; off: crouch while it is held.
## The options menu sets it.
@export var toggle_crouch := false
## Whether a press of run switches running on and off (it also goes off when the movement
## stops); off: run while it is held. The options menu sets it.
@export var toggle_run := false

## Jump was pressed this frame.
var jump_pressed := false
## Jump is held (a jump let go of during the rise is cut short).
var jump_held := false
## Crouch is held (or, with [member toggle_crouch], switched on).
var crouch_held := false
## Crouch was pressed this frame (with [member toggle_crouch]: the press that switched it).
var crouch_pressed := false
## Run is held (or, with [member toggle_run], switched on).
var run_held := false


## The ReceiveInput ability of [param component]'s entity, or [code]null[/code].
static func of(component: UltraComponent) -> ParkourReceiveInput:
	return component.get_ability(ParkourReceiveInput) as ParkourReceiveInput


func _component_physics_process(_delta: float) -> void:
	var player := entity as UltraPlayer
	if player == null:
		return
	player.movement = Input.get_vector(
		UltraInputActions.MOVE_LEFT,
		UltraInputActions.MOVE_RIGHT,
		UltraInputActions.MOVE_BACK,
		UltraInputActions.MOVE_FORWARD
	)
	jump_pressed = Input.is_action_just_pressed(UltraInputActions.JUMP)
	jump_held = Input.is_action_pressed(UltraInputActions.JUMP)
	crouch_pressed = Input.is_action_just_pressed(UltraInputActions.CROUCH)
	crouch_held = button_state(
		crouch_held,
		Input.is_action_pressed(UltraInputActions.CROUCH),
		crouch_pressed,
		toggle_crouch
	)
	run_held = button_state(
		run_held,
		Input.is_action_pressed(UltraInputActions.RUN),
		Input.is_action_just_pressed(UltraInputActions.RUN),
		toggle_run
	)
	if toggle_run and player.movement == Vector2.ZERO:
		run_held = false


## Whether crouch asks for something this frame: held, or with [member toggle_crouch] a new
## press (a crouch switched on earlier asks nothing of a state entered since).
func crouch_requested() -> bool:
	return crouch_pressed if toggle_crouch else crouch_held


## Takes this frame's crouch press for another use than crouching (letting go of a ledge): with
## [member toggle_crouch] the switch goes back to where it was before the press.
func take_crouch_press() -> void:
	if toggle_crouch and crouch_pressed:
		crouch_held = not crouch_held
	crouch_pressed = false


## A hold-or-toggle button's state this frame: held ([param toggle] off) follows
## [param pressed]; toggled flips [param was_on] on every new press ([param just_pressed]).
static func button_state(was_on: bool, pressed: bool, just_pressed: bool, toggle: bool) -> bool:
	if not toggle:
		return pressed
	return not was_on if just_pressed else was_on


func _disabled() -> void:
	jump_pressed = false
	jump_held = false
	crouch_held = false
	crouch_pressed = false
	run_held = false
	var player := entity as UltraPlayer
	if player != null:
		player.movement = Vector2.ZERO


func _get_configuration_warnings() -> PackedStringArray:
	var warnings := super() + AbilityWarnings.of(self, false)
	var entity_node := UltraEntity.find_above(self)
	if entity_node == null:
		return warnings
	var earlier := PackedStringArray()
	for node in entity_node.find_children("*", "Node", true, false):
		if node == self:
			break
		if node is UltraAbility:
			earlier.append(String(node.name))
	if not earlier.is_empty():
		warnings.append(
			(
				(
					"Put ReceiveInput first among the abilities: %s run before it and see the last "
					+ "frame's input."
				)
				% ", ".join(earlier)
			)
		)
	return warnings
