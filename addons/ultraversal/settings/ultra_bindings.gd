class_name UltraBindings
extends RefCounted
## The input bindings the options menu rebinds: an action's events of one kind (keyboard and
## mouse, or gamepad) written as short text for the settings file, named for the player, and
## replaced in the [InputMap] with the conflict resolved by a swap.
##
## A binding's text: [code]key:<key name>[/code] (a physical key, [method OS.get_keycode_string]),
## [code]mouse_button:<index>[/code], [code]joy_button:<index>[/code] or
## [code]joy_axis:<axis>:<+1 or -1>[/code].
## [codeblock]
## var space := UltraBindings.from_text("key:Space")
## var lost := UltraBindings.rebind(&"jump", UltraBindings.KIND_KEYBOARD, space, [&"jump", &"run"])
## [/codeblock]

## Keyboard keys and mouse buttons.
const KIND_KEYBOARD := 0
## Gamepad buttons and stick or trigger directions.
const KIND_GAMEPAD := 1
## Not a bindable input (mouse motion, touch, an action event).
const KIND_NONE := -1
## How far a stick or trigger must move to be taken as a new binding.
const AXIS_THRESHOLD := 0.5

## Short names of the gamepad buttons (Xbox layout), by [enum JoyButton].
const BUTTON_NAMES := {
	JOY_BUTTON_A: "A",
	JOY_BUTTON_B: "B",
	JOY_BUTTON_X: "X",
	JOY_BUTTON_Y: "Y",
	JOY_BUTTON_BACK: "Back",
	JOY_BUTTON_GUIDE: "Guide",
	JOY_BUTTON_START: "Start",
	JOY_BUTTON_LEFT_STICK: "L3",
	JOY_BUTTON_RIGHT_STICK: "R3",
	JOY_BUTTON_LEFT_SHOULDER: "LB",
	JOY_BUTTON_RIGHT_SHOULDER: "RB",
	JOY_BUTTON_DPAD_UP: "D-pad ↑",
	JOY_BUTTON_DPAD_DOWN: "D-pad ↓",
	JOY_BUTTON_DPAD_LEFT: "D-pad ←",
	JOY_BUTTON_DPAD_RIGHT: "D-pad →",
}
## Short names of the gamepad axes, by [enum JoyAxis]: [negative direction, positive direction].
const AXIS_NAMES := {
	JOY_AXIS_LEFT_X: ["Left stick ←", "Left stick →"],
	JOY_AXIS_LEFT_Y: ["Left stick ↑", "Left stick ↓"],
	JOY_AXIS_RIGHT_X: ["Right stick ←", "Right stick →"],
	JOY_AXIS_RIGHT_Y: ["Right stick ↑", "Right stick ↓"],
	JOY_AXIS_TRIGGER_LEFT: ["LT", "LT"],
	JOY_AXIS_TRIGGER_RIGHT: ["RT", "RT"],
}
## Names of the first mouse buttons, by [enum MouseButton].
const MOUSE_NAMES := {
	MOUSE_BUTTON_LEFT: "Left click",
	MOUSE_BUTTON_RIGHT: "Right click",
	MOUSE_BUTTON_MIDDLE: "Middle click",
	MOUSE_BUTTON_WHEEL_UP: "Wheel up",
	MOUSE_BUTTON_WHEEL_DOWN: "Wheel down",
}


## Which kind of binding [param event] is: [constant KIND_KEYBOARD], [constant KIND_GAMEPAD]
## or [constant KIND_NONE].
static func kind_of(event: InputEvent) -> int:
	if event is InputEventKey or event is InputEventMouseButton:
		return KIND_KEYBOARD
	if event is InputEventJoypadButton or event is InputEventJoypadMotion:
		return KIND_GAMEPAD
	return KIND_NONE


## The binding [param event] stands for, as a new event on every device; [code]null[/code] when
## it is no binding (a release, an echo, a stick barely moved, mouse motion).
static func binding_of(event: InputEvent) -> InputEvent:
	var result: InputEvent = null
	var key := event as InputEventKey
	var mouse := event as InputEventMouseButton
	var button := event as InputEventJoypadButton
	var motion := event as InputEventJoypadMotion
	if key != null and key.pressed and not key.echo:
		var code := key.physical_keycode if key.physical_keycode != KEY_NONE else key.keycode
		if code != KEY_NONE:
			var bound := InputEventKey.new()
			bound.physical_keycode = code
			result = bound
	elif mouse != null and mouse.pressed:
		var bound := InputEventMouseButton.new()
		bound.button_index = mouse.button_index
		result = bound
	elif button != null and button.pressed:
		var bound := InputEventJoypadButton.new()
		bound.button_index = button.button_index
		result = bound
	elif motion != null and absf(motion.axis_value) >= AXIS_THRESHOLD:
		var bound := InputEventJoypadMotion.new()
		bound.axis = motion.axis
		bound.axis_value = signf(motion.axis_value)
		result = bound
	if result != null:
		result.device = -1
	return result


## [param event] as a binding's text (empty when it is no binding).
static func to_text(event: InputEvent) -> String:
	var key := event as InputEventKey
	if key != null:
		var code := key.physical_keycode if key.physical_keycode != KEY_NONE else key.keycode
		return "key:" + OS.get_keycode_string(code)
	var mouse := event as InputEventMouseButton
	if mouse != null:
		return "mouse_button:%d" % mouse.button_index
	var button := event as InputEventJoypadButton
	if button != null:
		return "joy_button:%d" % button.button_index
	var motion := event as InputEventJoypadMotion
	if motion != null:
		return "joy_axis:%d:%d" % [motion.axis, 1 if motion.axis_value >= 0.0 else -1]
	return ""


## The binding a text of [method to_text] names, or [code]null[/code] when the text is not one.
static func from_text(text: String) -> InputEvent:
	var parts := text.split(":")
	var result: InputEvent = null
	match parts[0]:
		"key" when parts.size() == 2:
			var code := OS.find_keycode_from_string(parts[1])
			if code != KEY_NONE:
				var key := InputEventKey.new()
				key.physical_keycode = code
				result = key
		"mouse_button" when parts.size() == 2 and _is_index(parts[1], 1, 9):
			var mouse := InputEventMouseButton.new()
			mouse.button_index = int(parts[1]) as MouseButton
			result = mouse
		"joy_button" when parts.size() == 2 and _is_index(parts[1], 0, JOY_BUTTON_SDL_MAX - 1):
			var button := InputEventJoypadButton.new()
			button.button_index = int(parts[1]) as JoyButton
			result = button
		"joy_axis" when (
			parts.size() == 3
			and _is_index(parts[1], 0, JOY_AXIS_SDL_MAX - 1)
			and parts[2] in ["1", "-1"]
		):
			var motion := InputEventJoypadMotion.new()
			motion.axis = int(parts[1]) as JoyAxis
			motion.axis_value = float(parts[2])
			result = motion
	if result != null:
		result.device = -1
	return result


## What the player reads for [param event]: "Space", "Left click", "A", "Left stick ↑".
static func display_name(event: InputEvent) -> String:
	var key := event as InputEventKey
	if key != null:
		var code := key.physical_keycode if key.physical_keycode != KEY_NONE else key.keycode
		return OS.get_keycode_string(code)
	var mouse := event as InputEventMouseButton
	if mouse != null:
		return MOUSE_NAMES.get(mouse.button_index, "Mouse %d" % mouse.button_index)
	var button := event as InputEventJoypadButton
	if button != null:
		return BUTTON_NAMES.get(button.button_index, "Button %d" % button.button_index)
	var motion := event as InputEventJoypadMotion
	if motion != null:
		var names: Array = AXIS_NAMES.get(
			motion.axis, ["Axis %d −" % motion.axis, "Axis %d +" % motion.axis]
		)
		return names[1] if motion.axis_value >= 0.0 else names[0]
	return "—"


## Whether [param a] and [param b] are the same binding (same key, button, or axis direction).
static func same_binding(a: InputEvent, b: InputEvent) -> bool:
	return a != null and b != null and to_text(a) == to_text(b) and not to_text(a).is_empty()


## [param action]'s events in the [InputMap] of one [param kind].
static func events_of(action: StringName, kind: int) -> Array[InputEvent]:
	var events: Array[InputEvent] = []
	if InputMap.has_action(action):
		for event: InputEvent in InputMap.action_get_events(action):
			if kind_of(event) == kind:
				events.append(event)
	return events


## The names of [param action]'s bindings of one [param kind], joined ("W, Up"; "—" for none).
static func describe(action: StringName, kind: int) -> String:
	var names := PackedStringArray()
	for event in events_of(action, kind):
		names.append(display_name(event))
	return "—" if names.is_empty() else ", ".join(names)


## The action's default events: the project's input map ([code]input/<action>[/code] in
## project.godot) when it has the action, else [constant UltraInputActions.BINDINGS].
static func default_events(action: StringName) -> Array[InputEvent]:
	var setting: Variant = ProjectSettings.get_setting("input/" + action)
	var events: Array[InputEvent] = []
	if setting is Dictionary and (setting as Dictionary).get("events") is Array:
		for event: Variant in (setting as Dictionary)["events"]:
			if event is InputEvent:
				events.append((event as InputEvent).duplicate())
		return events
	return UltraInputActions.events_for(action)


## Every event text of [param action] in the [InputMap], in order.
static func texts_of(action: StringName) -> PackedStringArray:
	var texts := PackedStringArray()
	if InputMap.has_action(action):
		for event: InputEvent in InputMap.action_get_events(action):
			var text := to_text(event)
			if not text.is_empty():
				texts.append(text)
	return texts


## The texts of [param action]'s default events (see [method default_events]).
static func default_texts(action: StringName) -> PackedStringArray:
	var texts := PackedStringArray()
	for event in default_events(action):
		var text := to_text(event)
		if not text.is_empty():
			texts.append(text)
	return texts


## Replaces every event of [param action] in the [InputMap] by [param events].
static func set_events(action: StringName, events: Array[InputEvent]) -> void:
	if not InputMap.has_action(action):
		return
	InputMap.action_erase_events(action)
	for event in events:
		InputMap.action_add_event(action, event)


## The action among [param actions] other than [param except] that has [param binding], or
## [code]&""[/code].
static func action_using(
	binding: InputEvent, actions: Array[StringName], except: StringName
) -> StringName:
	for action in actions:
		if action == except:
			continue
		for event in events_of(action, kind_of(binding)):
			if same_binding(event, binding):
				return action
	return &""


## Makes [param binding] the only one of its kind on [param action] in the [InputMap]; returns
## the action among [param actions] that had it ([code]&""[/code] for none), which takes
## [param action]'s previous bindings of that kind in exchange (a swap: no action is left
## without a binding and none shares one).
static func rebind(
	action: StringName, binding: InputEvent, actions: Array[StringName]
) -> StringName:
	var kind := kind_of(binding)
	if not InputMap.has_action(action) or kind == KIND_NONE:
		return &""
	var previous := events_of(action, kind)
	var other := action_using(binding, actions, action)
	if other != &"":
		var kept: Array[InputEvent] = []
		for event: InputEvent in InputMap.action_get_events(other):
			if kind_of(event) != kind:
				kept.append(event)
		set_events(other, kept + previous)
	var events: Array[InputEvent] = []
	for event: InputEvent in InputMap.action_get_events(action):
		if kind_of(event) != kind:
			events.append(event)
	events.append(binding)
	set_events(action, events)
	return other


static func _is_index(text: String, low: int, high: int) -> bool:
	return text.is_valid_int() and int(text) >= low and int(text) <= high
