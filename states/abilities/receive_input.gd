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

## Jump was pressed this frame.
var jump_pressed := false
## Jump is held (a jump let go of during the rise is cut short).
var jump_held := false
## Crouch is held.
var crouch_held := false
## Run is held.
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
	crouch_held = Input.is_action_pressed(UltraInputActions.CROUCH)
	run_held = Input.is_action_pressed(UltraInputActions.RUN)


func _disabled() -> void:
	jump_pressed = false
	jump_held = false
	crouch_held = false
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
