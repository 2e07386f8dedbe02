@icon("res://addons/ultraversal/icons/ultraversal.svg")
class_name UltraOptionsMenu
extends CanvasLayer
## The options menu: [code]pause[/code] (Esc, Start) pauses the game, frees the mouse and opens
## it; [code]pause[/code] again, [code]ui_cancel[/code] or Close resumes and captures the mouse.
##
## It edits an [UltraSettings] (look, view, hold or toggle buttons) and rebinds every action for
## keyboard and mouse and for the gamepad: choose a binding, press the new input (Esc cancels);
## an input another action had is swapped with this one's, and the message says so. Every
## change is applied at once ([signal settings_applied]); the file
## ([method UltraSettings.file_path]) is written on closing. Everything is reachable with the
## mouse, the keyboard or a gamepad alone (focus moves with [code]ui_up[/code] /
## [code]ui_down[/code], sliders move with [code]ui_left[/code] / [code]ui_right[/code],
## [code]ui_accept[/code] presses).
## [br]Its owner calls [method start] with the scene's own values as the defaults (the ready
## player does, [method ParkourPlayer.apply_settings]); alone it starts with
## [UltraSettings]' defaults.
## [codeblock]
## menu.settings_applied.connect(func(settings: UltraSettings) -> void: print(settings.invert_y))
## menu.start(UltraSettings.new())
## [/codeblock]

## Emitted when the menu opened (the game is paused).
signal opened
## Emitted when the menu closed (the game runs again).
signal closed
## Emitted at start and after every change: [param settings] are the ones to use now.
signal settings_applied(settings: UltraSettings)
## Emitted when [param action] got a new binding; [param swapped_with] is the action that had
## it and took the old one ([code]&""[/code] for none).
signal binding_changed(action: StringName, swapped_with: StringName)

## The sliders: property → [code][label, lowest, highest, step, format, scale][/code] (the
## value is shown multiplied by the scale).
const SLIDERS := {
	"mouse_sensitivity": ["Mouse sensitivity", 0.0005, 0.012, 0.0001, "%.1f", 1000.0],
	"stick_speed": ["Gamepad look speed", 0.5, 10.0, 0.1, "%.1f rad/s", 1.0],
	"stick_deadzone": ["Gamepad dead zone", 0.0, 0.9, 0.01, "%.2f", 1.0],
	"field_of_view": ["Field of view", 50.0, 120.0, 1.0, "%d°", 1.0],
	"camera_motion": ["Camera motion", 0.0, 1.0, 0.05, "%d %%", 100.0],
	"head_bob": ["Head bob", 0.0, 1.0, 0.05, "%d %%", 100.0],
}
## The switches: property → [code][label, text when on, text when off][/code].
const SWITCHES := {
	"invert_y": ["Invert Y", "On", "Off"],
	"toggle_crouch": ["Crouch", "Toggle", "Hold"],
	"toggle_run": ["Run", "Toggle", "Hold"],
}
## The rows in order, by section: property names of [constant SLIDERS] and [constant SWITCHES].
const SECTIONS := {
	"Look": ["mouse_sensitivity", "invert_y", "stick_speed", "stick_deadzone"],
	"View": ["field_of_view", "camera_motion", "head_bob"],
	"Buttons": ["toggle_crouch", "toggle_run"],
}
## The panel's smallest size, pixels (it fits a 1152×648 window; the halves scroll when the
## window is smaller).
const PANEL_SIZE := Vector2(1100.0, 600.0)
## Seconds a rebinding waits for the new input before it gives up.
const CAPTURE_SECONDS := 6.0

@export_group("Menu")
## The input action that opens the menu and closes it.
@export var open_action: StringName = UltraInputActions.PAUSE
## Whether opening pauses the scene tree ([member SceneTree.paused]).
@export var pause_game := true
## Whether closing captures the mouse again (a first-person game wants it).
@export var capture_mouse_on_close := true
## The look of the menu (the addon's options_theme.tres by default).
@export var theme: Theme
@export_group("Settings")
## The settings file; empty: [method UltraSettings.file_path] (the Project Setting
## [code]ultraversal/settings/file[/code], else [code]user://ultraversal_settings.cfg[/code]).
@export var settings_file := ""
## The actions that can be rebound; empty: every action of [constant UltraInputActions.BINDINGS]
## that the input map has.
@export var actions: Array[StringName] = []

## The settings in use (set by [method start]).
var settings: UltraSettings
## The settings a reset returns to (the scene's own values given to [method start]).
var defaults: UltraSettings

var _root: Control
var _status: Label
var _status_message := ""
var _first_focus: Control
## Property → its slider or switch.
var _controls: Dictionary = {}
## Property → the label showing a slider's value.
var _value_labels: Dictionary = {}
## "action/kind" → the button showing (and rebinding) that binding.
var _binding_buttons: Dictionary = {}
var _started := false
var _dirty := false
var _was_paused := false
var _capture_action := &""
var _capture_kind := UltraBindings.KIND_NONE
var _capture_left := 0.0
## The process frame a capture ended in: its key must not also close the menu.
var _capture_ended_frame := -1


func _ready() -> void:
	process_mode = Node.PROCESS_MODE_ALWAYS
	# The binding rows need the actions: a project without Ultraversal's input map has them only
	# once registered (the player registers them too, after its children are ready).
	UltraInputActions.ensure_registered()
	if theme == null:
		theme = load("res://addons/ultraversal/settings/options_theme.tres") as Theme
	# The controls are built when the menu first opens: a player that never opens it (every
	# crowd member, every test) does not pay for them.
	_start_alone.call_deferred()


func _exit_tree() -> void:
	if is_open():
		close()
	elif _dirty:
		save()


#region Settings
## Reads the settings file over [param scene_defaults] (the values a reset returns to), puts
## its bindings into the [InputMap] and emits [signal settings_applied]. A missing or damaged
## file gives [param scene_defaults] and a warning ([member UltraSettings.warning]).
func start(scene_defaults: UltraSettings) -> void:
	_started = true
	defaults = scene_defaults.copy()
	settings = UltraSettings.load_file(file_path(), defaults)
	settings.apply_bindings()
	_refresh()
	settings_applied.emit(settings)


## The file this menu reads and writes (see [member settings_file]).
func file_path() -> String:
	return settings_file if not settings_file.is_empty() else UltraSettings.file_path()


## Writes the settings to [method file_path]; returns the error.
func save() -> Error:
	_dirty = false
	return settings.save_file(file_path()) if settings != null else OK


## Sets the setting [param property] (a value of [constant UltraSettings.VALUES]) to
## [param value] (a number is clamped to its range) and applies it. An unknown setting or a
## value of the wrong type is reported ([signal StateMachine.error_reported]) and changes
## nothing.
func set_setting(property: String, value: Variant) -> void:
	if settings == null:
		return
	for spec: Array in UltraSettings.VALUES:
		if spec[1] != property:
			continue
		var current: Variant = settings.get(property)
		if current is bool and value is bool:
			settings.set(property, value)
		elif current is float and (value is float or value is int):
			var low: float = spec[2]
			var high: float = spec[3]
			var number: float = value
			if not is_finite(number):
				_report("set_setting(%s): %s is not a finite number" % [property, value])
				return
			settings.set(property, clampf(number, low, high))
		else:
			_report(
				"set_setting(%s): %s is not a %s" % [property, value, type_string(typeof(current))]
			)
			return
		_changed()
		return
	_report("set_setting: there is no setting '%s'" % property)


## Returns every setting to [member defaults] and every rebindable action to its default
## bindings.
func reset_to_defaults() -> void:
	if settings == null:
		return
	settings = defaults.copy()
	for action in rebindable_actions():
		UltraBindings.set_events(action, UltraBindings.default_events(action))
	_status_text("Everything is back to its default.")
	_changed()


## The actions this menu rebinds (see [member actions]).
func rebindable_actions() -> Array[StringName]:
	var result: Array[StringName] = []
	var names: Array = actions if not actions.is_empty() else UltraInputActions.BINDINGS.keys()
	for action: StringName in names:
		if InputMap.has_action(action):
			result.append(action)
	return result


## Makes [param binding] the only binding of its kind of [param action] (another action that
## had it takes [param action]'s old one); returns that other action or [code]&""[/code].
func rebind(action: StringName, binding: InputEvent) -> StringName:
	var actions_now := rebindable_actions()
	if settings == null:
		return &""
	if not actions_now.has(action) or UltraBindings.kind_of(binding) == UltraBindings.KIND_NONE:
		_report("rebind(%s, %s): not an action of the menu or not an input" % [action, binding])
		return &""
	var other := UltraBindings.rebind(action, binding, actions_now)
	settings.remember_binding(action)
	var message := "%s: %s." % [_action_label(action), UltraBindings.display_name(binding)]
	if other != &"":
		settings.remember_binding(other)
		message = (
			"%s was %s's: %s now has it, %s takes %s."
			% [
				UltraBindings.display_name(binding),
				_action_label(other),
				_action_label(action),
				_action_label(other),
				UltraBindings.describe(other, UltraBindings.kind_of(binding)),
			]
		)
	_status_text(message)
	_changed()
	binding_changed.emit(action, other)
	return other


func _changed() -> void:
	_dirty = true
	_refresh()
	settings_applied.emit(settings)


func _start_alone() -> void:
	if not _started:
		start(UltraSettings.new())


#endregion


#region Opening and closing
## Whether the menu is shown.
func is_open() -> bool:
	return _root != null and _root.visible


## Shows the menu, pauses the game ([member pause_game]) and frees the mouse.
func open() -> void:
	if is_open() or not is_inside_tree():
		return
	_ensure_built()
	_was_paused = get_tree().paused
	if pause_game:
		get_tree().paused = true
	Input.mouse_mode = Input.MOUSE_MODE_VISIBLE
	_refresh()
	_status_text("")
	_root.visible = true
	_first_focus.grab_focus()
	opened.emit()


## Hides the menu, saves changed settings, resumes the game and captures the mouse
## ([member capture_mouse_on_close]).
func close() -> void:
	if not is_open():
		return
	_end_capture()
	_root.visible = false
	if _dirty:
		save()
	if pause_game and is_inside_tree():
		get_tree().paused = _was_paused
	if capture_mouse_on_close:
		Input.mouse_mode = Input.MOUSE_MODE_CAPTURED
	closed.emit()


## The rebinding waiting for its input ([code]&""[/code] when none is).
func capturing_action() -> StringName:
	return _capture_action


func _process(delta: float) -> void:
	if _capture_action != &"":
		_capture_left -= delta
		if _capture_left <= 0.0:
			_end_capture()
			_status_text("No input came: the binding is unchanged.")
		return
	if Engine.get_process_frames() == _capture_ended_frame:
		return
	var toggled := InputMap.has_action(open_action) and Input.is_action_just_pressed(open_action)
	if is_open() and (toggled or Input.is_action_just_pressed(&"ui_cancel")):
		close()
	elif toggled and not is_open():
		open()


func _input(event: InputEvent) -> void:
	if _capture_action == &"":
		return
	var key := event as InputEventKey
	if key != null and key.pressed and key.physical_keycode == KEY_ESCAPE:
		get_viewport().set_input_as_handled()
		_end_capture()
		_status_text("Cancelled: the binding is unchanged.")
		return
	var binding := UltraBindings.binding_of(event)
	if UltraBindings.kind_of(event) != UltraBindings.KIND_NONE:
		get_viewport().set_input_as_handled()
	if binding != null and UltraBindings.kind_of(binding) == _capture_kind:
		var action := _capture_action
		_end_capture()
		rebind(action, binding)


func _begin_capture(action: StringName, kind: int) -> void:
	_capture_action = action
	_capture_kind = kind
	_capture_left = CAPTURE_SECONDS
	var what := (
		"a key or mouse button"
		if kind == UltraBindings.KIND_KEYBOARD
		else "a gamepad button or stick"
	)
	_status_text("Press %s for %s (Esc cancels)." % [what, _action_label(action)])
	var button := _binding_buttons.get("%s/%d" % [action, kind]) as Button
	if button != null:
		button.text = "…"


func _end_capture() -> void:
	if _capture_action == &"":
		return
	_capture_action = &""
	_capture_kind = UltraBindings.KIND_NONE
	_capture_ended_frame = Engine.get_process_frames()
	_refresh()


#endregion


#region Controls
## The control of the setting [param property] (a [Slider] or a [CheckButton]), or the binding
## button of [param property] = [code]"<action>/<kind>"[/code]; [code]null[/code] for none.
func control_for(property: String) -> Control:
	_ensure_built()
	if _controls.has(property):
		return _controls[property]
	return _binding_buttons.get(property) as Control


func _ensure_built() -> void:
	if _root == null:
		_build()
		_refresh()


func _build() -> void:
	_root = Control.new()
	_root.name = "Menu"
	_root.theme = theme
	_root.visible = false
	_root.set_anchors_and_offsets_preset(Control.PRESET_FULL_RECT)
	add_child(_root)
	var dim := ColorRect.new()
	dim.color = Color(0.0, 0.0, 0.0, 0.55)
	dim.set_anchors_and_offsets_preset(Control.PRESET_FULL_RECT)
	_root.add_child(dim)
	var center := CenterContainer.new()
	center.set_anchors_and_offsets_preset(Control.PRESET_FULL_RECT)
	_root.add_child(center)
	var panel := PanelContainer.new()
	panel.custom_minimum_size = PANEL_SIZE
	center.add_child(panel)
	var column := VBoxContainer.new()
	panel.add_child(column)
	var title := Label.new()
	title.text = "Options"
	title.theme_type_variation = &"HeaderLarge"
	column.add_child(title)
	# Two scrolling halves side by side: the settings, the bindings.
	var halves := HBoxContainer.new()
	halves.size_flags_vertical = Control.SIZE_EXPAND_FILL
	halves.add_theme_constant_override(&"separation", 32)
	column.add_child(halves)
	var rows := _add_half(halves)
	for section: String in SECTIONS:
		_add_heading(rows, section)
		for property: String in SECTIONS[section]:
			if SLIDERS.has(property):
				_add_slider(rows, property)
			else:
				_add_switch(rows, property)
	var binding_rows := _add_half(halves)
	_add_heading(binding_rows, "Bindings")
	_add_bindings(binding_rows)
	_status = Label.new()
	_status.autowrap_mode = TextServer.AUTOWRAP_WORD_SMART
	_status.custom_minimum_size.y = 48.0
	_status.text = _status_message
	column.add_child(_status)
	var buttons := HBoxContainer.new()
	buttons.alignment = BoxContainer.ALIGNMENT_END
	column.add_child(buttons)
	var reset := Button.new()
	reset.text = "Reset to defaults"
	reset.pressed.connect(reset_to_defaults)
	buttons.add_child(reset)
	var done := Button.new()
	done.text = "Close"
	done.pressed.connect(close)
	buttons.add_child(done)
	_controls["reset"] = reset
	_controls["close"] = done
	_first_focus = _controls[SECTIONS.values()[0][0]]


## A scrolling column of rows in [param halves]; returns the box the rows go in.
func _add_half(halves: HBoxContainer) -> VBoxContainer:
	var scroll := ScrollContainer.new()
	scroll.size_flags_horizontal = Control.SIZE_EXPAND_FILL
	scroll.horizontal_scroll_mode = ScrollContainer.SCROLL_MODE_DISABLED
	scroll.follow_focus = true
	halves.add_child(scroll)
	var rows := VBoxContainer.new()
	rows.size_flags_horizontal = Control.SIZE_EXPAND_FILL
	scroll.add_child(rows)
	return rows


func _add_heading(rows: VBoxContainer, text: String) -> void:
	var heading := Label.new()
	heading.text = text
	heading.theme_type_variation = &"HeaderMedium"
	rows.add_child(heading)


func _add_row(rows: VBoxContainer, text: String) -> HBoxContainer:
	var row := HBoxContainer.new()
	rows.add_child(row)
	var label := Label.new()
	label.text = text
	label.custom_minimum_size.x = 190.0
	row.add_child(label)
	return row


## Lights [param row]'s label while [param control] has the focus (the row a gamepad is on).
func _light_row_on_focus(row: HBoxContainer, control: Control) -> void:
	var label := row.get_child(0) as Label
	var focus_color := _root.get_theme_color(&"font_focus_color", &"Button")
	control.focus_entered.connect(label.add_theme_color_override.bind(&"font_color", focus_color))
	control.focus_exited.connect(label.remove_theme_color_override.bind(&"font_color"))


func _add_slider(rows: VBoxContainer, property: String) -> void:
	var spec: Array = SLIDERS[property]
	var label_text: String = spec[0]
	var row := _add_row(rows, label_text)
	var slider := HSlider.new()
	slider.min_value = spec[1]
	slider.max_value = spec[2]
	slider.step = spec[3]
	slider.size_flags_horizontal = Control.SIZE_EXPAND_FILL
	slider.size_flags_vertical = Control.SIZE_SHRINK_CENTER
	slider.value_changed.connect(func(value: float) -> void: set_setting(property, value))
	row.add_child(slider)
	_light_row_on_focus(row, slider)
	var value_label := Label.new()
	value_label.custom_minimum_size.x = 96.0
	value_label.horizontal_alignment = HORIZONTAL_ALIGNMENT_RIGHT
	row.add_child(value_label)
	_controls[property] = slider
	_value_labels[property] = value_label


func _add_switch(rows: VBoxContainer, property: String) -> void:
	var spec: Array = SWITCHES[property]
	var label_text: String = spec[0]
	var row := _add_row(rows, label_text)
	var switch := CheckButton.new()
	switch.size_flags_horizontal = Control.SIZE_EXPAND_FILL
	switch.toggled.connect(func(on: bool) -> void: set_setting(property, on))
	row.add_child(switch)
	_light_row_on_focus(row, switch)
	_controls[property] = switch


func _add_bindings(rows: VBoxContainer) -> void:
	var grid := GridContainer.new()
	grid.columns = 3
	grid.size_flags_horizontal = Control.SIZE_EXPAND_FILL
	rows.add_child(grid)
	for text: String in ["", "Keyboard / mouse", "Gamepad"]:
		var header := Label.new()
		header.text = text
		header.size_flags_horizontal = Control.SIZE_EXPAND_FILL
		grid.add_child(header)
	for action in rebindable_actions():
		var label := Label.new()
		label.text = _action_label(action)
		grid.add_child(label)
		for kind: int in [UltraBindings.KIND_KEYBOARD, UltraBindings.KIND_GAMEPAD]:
			var button := Button.new()
			button.size_flags_horizontal = Control.SIZE_EXPAND_FILL
			button.clip_text = true
			button.pressed.connect(_begin_capture.bind(action, kind))
			grid.add_child(button)
			_binding_buttons["%s/%d" % [action, kind]] = button


## Shows the settings and bindings in use on the controls (without emitting their signals).
func _refresh() -> void:
	if settings == null or _root == null:
		return
	for property: String in SLIDERS:
		var slider := _controls[property] as HSlider
		var value: float = settings.get(property)
		slider.set_value_no_signal(value)
		var spec: Array = SLIDERS[property]
		var scale: float = spec[5]
		var format: String = spec[4]
		var shown := value * scale
		var label := _value_labels[property] as Label
		label.text = format % (roundi(shown) if format.contains("%d") else shown)
	for property: String in SWITCHES:
		var switch := _controls[property] as CheckButton
		var on: bool = settings.get(property)
		switch.set_pressed_no_signal(on)
		switch.text = SWITCHES[property][1] if on else SWITCHES[property][2]
	for key: String in _binding_buttons:
		var parts := key.split("/")
		var button := _binding_buttons[key] as Button
		button.text = UltraBindings.describe(StringName(parts[0]), int(parts[1]))


func _status_text(text: String) -> void:
	_status_message = text
	if _status != null:
		_status.text = text


## The status line's text (the last rebinding's message, a conflict's resolution).
func status_text() -> String:
	return _status_message


func _report(message: String) -> void:
	var server := get_node_or_null(^"/root/StateMachine") as UltraComponent.StateMachineScript
	if server != null:
		server.report_error(self, "Options: " + message)
	else:
		push_error("[ultraversal] Options: " + message)


static func _action_label(action: StringName) -> String:
	return String(action).capitalize()
#endregion
