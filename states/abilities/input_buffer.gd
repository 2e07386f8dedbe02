@tool
@icon("res://addons/ultraversal/icons/ability.svg")
class_name ParkourInputBuffer
extends UltraAbility
## Remembers the player's presses with their age, so a move that reads a press takes one made up
## to [member window] seconds before the move became possible (input buffering): a jump pressed
## just before landing jumps on landing, a vault or a wall jump pressed just before the box or
## the wall is in reach happens when it is, a climb or wall jump pressed while the hands are still
## catching the ledge happens once they hang.
##
## Put it right after ReceiveInput, before every ability that reads a press: a press is
## remembered the frame it is made (age 0) and a move takes it with [method take] (then it is
## gone, so one press makes one move). The moves call [method take_press], which falls back to
## this frame's press when the player has no buffer.
## [br][br]While a jump press waits, one ray is cast straight down from the feet as far as the
## body falls in the time left ([code]input_buffer/jump[/code]): green when it reaches the ground
## (the jump comes on landing), red when not (the press will be forgotten). The debug drawing (F4)
## and the replay show it; a press taken after waiting adds a replay event saying how long.

const AbilityWarnings := preload("ability_warnings.gd")

## The shortest ray drawn for a waiting press, metres (standing still the fall is zero).
const MIN_DRAWN_REACH := 0.05

@export_group("Buffer")
## How long a press waits for a move that takes it, seconds (0: only the frame it is made).
@export_range(0.0, 0.5, 0.01, "or_greater", "suffix:s") var window := 0.12
## Whether a waiting jump press casts its recorded ray (the window drawn by F4 and the replay).
@export var record_window := true

## The physics frame of each remembered press, by action.
var _pressed_at: Dictionary[StringName, int] = {}


## The InputBuffer ability of [param component]'s entity, or [code]null[/code].
static func of(component: UltraComponent) -> ParkourInputBuffer:
	return component.get_ability(ParkourInputBuffer) as ParkourInputBuffer


## Whether a press of [param action] waits for [param component]'s entity: in its buffer when it
## has one (see [method is_buffered]), else this frame's press from ReceiveInput (jump only).
static func has_press(component: UltraComponent, action: StringName) -> bool:
	var buffer := of(component)
	if buffer != null and buffer.is_acting():
		return buffer.is_buffered(action)
	var input := ParkourReceiveInput.of(component)
	return input != null and action == UltraInputActions.JUMP and input.jump_pressed


## Takes a waiting press of [param action] for [param component]'s move (see [method has_press]);
## returns whether there was one. Taken from the buffer, it is gone.
static func take_press(component: UltraComponent, action: StringName) -> bool:
	var buffer := of(component)
	if buffer != null and buffer.is_acting():
		return buffer.take(action, String(component.name))
	return has_press(component, action)


## Remembers a press of [param action] now (ReceiveInput's jump is remembered by itself).
func press(action: StringName) -> void:
	_pressed_at[action] = Engine.get_physics_frames()


## How many physics frames ago [param action] was pressed and not taken; −1 when it was not.
func age_frames(action: StringName) -> int:
	if not _pressed_at.has(action):
		return -1
	return Engine.get_physics_frames() - _pressed_at[action]


## How long ago [param action] was pressed and not taken, seconds; [constant @GDScript.INF] when
## it was not.
func age(action: StringName) -> float:
	var frames := age_frames(action)
	return INF if frames < 0 else frames / float(Engine.physics_ticks_per_second)


## Whether a press of [param action] waits: made at most [member window] seconds ago, not taken.
func is_buffered(action: StringName) -> bool:
	return within_window(age_frames(action), window, Engine.physics_ticks_per_second)


## Whether a press [param frames] old (−1: none) is inside a window of [param seconds] at
## [param ticks] frames a second: [code]0 ≤ frames ≤ seconds · ticks[/code].
static func within_window(frames: int, seconds: float, ticks: int) -> bool:
	return frames >= 0 and frames <= seconds * ticks + 1e-4


## Takes the waiting press of [param action] for the move [param move] (a name for the replay
## event); returns whether there was one. One press makes one move: taken, it is forgotten.
func take(action: StringName, move: String = "") -> bool:
	var frames := age_frames(action)
	if not within_window(frames, window, Engine.physics_ticks_per_second):
		return false
	var seconds := age(action)
	_pressed_at.erase(action)
	if frames > 0:
		UltraReplayRecorder.add_event_for(
			entity,
			(
				"%s buffered %d frames (%.3f s)"
				% [move if not move.is_empty() else String(action), frames, seconds]
			)
		)
	return true


## Forgets every waiting press.
func clear() -> void:
	_pressed_at.clear()


func _component_physics_process(_delta: float) -> void:
	var input := ParkourReceiveInput.of(self)
	if input != null and input.jump_pressed:
		press(UltraInputActions.JUMP)
	if not _pressed_at.has(UltraInputActions.JUMP):
		return
	var frames := age_frames(UltraInputActions.JUMP)
	if not within_window(frames, window, Engine.physics_ticks_per_second):
		_pressed_at.erase(UltraInputActions.JUMP)
	elif record_window:
		_cast_window(frames)


## The recorded ray of a waiting jump press: from the feet down by the fall in the time left.
func _cast_window(frames: int) -> void:
	var player := entity as UltraPlayer
	if player == null:
		return
	var left := maxf(window - frames / float(Engine.physics_ticks_per_second), 0.0)
	var reach := maxf(-player.velocity.y * left, MIN_DRAWN_REACH)
	var from := player.global_position + Vector3.UP * 0.02
	player.ray_cast(from, from + Vector3.DOWN * reach, false, true, "input_buffer/jump")


func _disabled() -> void:
	_pressed_at.clear()


func _get_configuration_warnings() -> PackedStringArray:
	var warnings := super() + AbilityWarnings.of(self, true)
	var entity_node := UltraEntity.find_above(self)
	if entity_node == null:
		return warnings
	var seen_input := false
	for node in entity_node.find_children("*", "Node", true, false):
		if node is ParkourReceiveInput:
			seen_input = true
		elif node == self:
			if not seen_input:
				warnings.append("Put InputBuffer after ReceiveInput: it remembers what it read.")
			break
	return warnings
