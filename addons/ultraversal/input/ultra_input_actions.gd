@tool
class_name UltraInputActions
extends RefCounted
## The input actions Ultraversal's states, abilities and tools use, with their default bindings.
##
## [code]project.godot[/code] holds the same map; scenes that may run in a project without it
## (the tutorials, a game that installed only the addon) call [method ensure_registered] first,
## which adds any missing action and leaves the user's own bindings alone.
## [codeblock]
## func _ready() -> void:
##     UltraInputActions.ensure_registered()
## [/codeblock]

#region Action names
## Move forward (W, ↑, left stick up).
const MOVE_FORWARD := &"move_forward"
## Move back (S, ↓, left stick down).
const MOVE_BACK := &"move_back"
## Move left (A, ←, left stick left).
const MOVE_LEFT := &"move_left"
## Move right (D, →, left stick right).
const MOVE_RIGHT := &"move_right"
## Look left (right stick; the mouse is read directly).
const LOOK_LEFT := &"look_left"
## Look right (right stick).
const LOOK_RIGHT := &"look_right"
## Look up (right stick).
const LOOK_UP := &"look_up"
## Look down (right stick).
const LOOK_DOWN := &"look_down"
## Jump (Space, A).
const JUMP := &"jump"
## Crouch while held (Ctrl, C, B).
const CROUCH := &"crouch"
## Run while held (Shift, L3).
const RUN := &"run"
## Slide when running (X, X button).
const SLIDE := &"slide"
## Roll: land into a roll (Q, Y).
const ROLL := &"roll"
## First ↔ third person (V, Back).
const TOGGLE_VIEW := &"toggle_view"
## Pause the game and open the options menu / close it (Esc, Start).
const PAUSE := &"pause"
## Play the debug replay back / return (F5).
const DEBUG_REPLAY := &"debug_replay"
## Save the debug replay (F6).
const DEBUG_REPLAY_SAVE := &"debug_replay_save"
## Show or hide the debug overlay (F3).
const DEBUG_OVERLAY := &"debug_overlay"
## Draw the frame's casts (F4).
const DEBUG_DRAW := &"debug_draw"
#endregion

## Dead zone given to every action this class registers.
const DEADZONE := 0.2

## Keyboard, mouse-button and gamepad bindings for every action.
## [br]Each entry: action → array of [code]["key", Key][/code], [code]["button", JoyButton][/code]
## or [code]["axis", JoyAxis, direction][/code].
const BINDINGS := {
	MOVE_FORWARD: [["key", KEY_W], ["key", KEY_UP], ["axis", JOY_AXIS_LEFT_Y, -1.0]],
	MOVE_BACK: [["key", KEY_S], ["key", KEY_DOWN], ["axis", JOY_AXIS_LEFT_Y, 1.0]],
	MOVE_LEFT: [["key", KEY_A], ["key", KEY_LEFT], ["axis", JOY_AXIS_LEFT_X, -1.0]],
	MOVE_RIGHT: [["key", KEY_D], ["key", KEY_RIGHT], ["axis", JOY_AXIS_LEFT_X, 1.0]],
	LOOK_LEFT: [["axis", JOY_AXIS_RIGHT_X, -1.0]],
	LOOK_RIGHT: [["axis", JOY_AXIS_RIGHT_X, 1.0]],
	LOOK_UP: [["axis", JOY_AXIS_RIGHT_Y, -1.0]],
	LOOK_DOWN: [["axis", JOY_AXIS_RIGHT_Y, 1.0]],
	JUMP: [["key", KEY_SPACE], ["button", JOY_BUTTON_A]],
	CROUCH: [["key", KEY_CTRL], ["key", KEY_C], ["button", JOY_BUTTON_B]],
	RUN: [["key", KEY_SHIFT], ["button", JOY_BUTTON_LEFT_STICK]],
	SLIDE: [["key", KEY_X], ["button", JOY_BUTTON_X]],
	ROLL: [["key", KEY_Q], ["button", JOY_BUTTON_Y]],
	TOGGLE_VIEW: [["key", KEY_V], ["button", JOY_BUTTON_BACK]],
	PAUSE: [["key", KEY_ESCAPE], ["button", JOY_BUTTON_START]],
	DEBUG_REPLAY: [["key", KEY_F5]],
	DEBUG_REPLAY_SAVE: [["key", KEY_F6]],
	DEBUG_OVERLAY: [["key", KEY_F3]],
	DEBUG_DRAW: [["key", KEY_F4]],
}


## Adds every action of [constant BINDINGS] that the [InputMap] lacks; returns how many it added.
## [br]Existing actions keep their bindings, so a user's remapping wins.
static func ensure_registered() -> int:
	var added := 0
	for action: StringName in BINDINGS:
		if InputMap.has_action(action):
			continue
		InputMap.add_action(action, DEADZONE)
		for event: InputEvent in events_for(action):
			InputMap.action_add_event(action, event)
		added += 1
	return added


## Adds every action of [param keys] ([code]action → Key[/code], a physical key) that the
## [InputMap] lacks, bound to that key; returns how many it added. For a scene's own actions
## (a tutorial's station keys): existing actions keep their bindings.
## [codeblock]
## UltraInputActions.ensure_key_actions({&"restart_run": KEY_R})
## [/codeblock]
static func ensure_key_actions(keys: Dictionary) -> int:
	var added := 0
	for action: StringName in keys:
		if InputMap.has_action(action):
			continue
		InputMap.add_action(action, DEADZONE)
		var key := InputEventKey.new()
		key.physical_keycode = keys[action]
		key.device = -1
		InputMap.action_add_event(action, key)
		added += 1
	return added


## Builds the default [InputEvent]s bound to [param action] (empty for an unknown action).
static func events_for(action: StringName) -> Array[InputEvent]:
	var events: Array[InputEvent] = []
	for binding: Array in BINDINGS.get(action, []):
		match binding[0]:
			"key":
				var key := InputEventKey.new()
				key.physical_keycode = binding[1]
				events.append(key)
			"button":
				var button := InputEventJoypadButton.new()
				button.button_index = binding[1]
				events.append(button)
			"axis":
				var motion := InputEventJoypadMotion.new()
				motion.axis = binding[1]
				motion.axis_value = binding[2]
				events.append(motion)
	for event in events:
		event.device = -1
	return events


## The project-setting value ([code]input/<action>[/code]) for [param action] with its defaults.
static func project_setting_for(action: StringName) -> Dictionary:
	return {"deadzone": DEADZONE, "events": events_for(action)}
