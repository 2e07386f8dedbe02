extends ProjectTest
## The settings file (UltraSettings): every value written and read back, a missing or damaged
## file read safely as the defaults with a warning, values checked one by one; the bindings'
## texts (UltraBindings) and the rebinding's swap; hold or toggle (ParkourReceiveInput).

## The file the suite writes (deleted after each test; never the player's own settings).
const PATH := "user://test_settings_suite.cfg"
## Two actions of the suite's own (removed after each test).
const ACTION_A := &"settings_suite_a"
const ACTION_B := &"settings_suite_b"


func before_each() -> void:
	super()
	_forget_file()
	for action: StringName in [ACTION_A, ACTION_B]:
		if InputMap.has_action(action):
			InputMap.erase_action(action)


func after_each() -> void:
	_forget_file()
	for action: StringName in [ACTION_A, ACTION_B]:
		if InputMap.has_action(action):
			InputMap.erase_action(action)
	super()


func test_every_setting_written_is_read_back() -> void:
	var written := _changed_settings()
	assert_eq(written.save_file(PATH), OK, "saved")
	var defaults := UltraSettings.new()
	assert_false(written.equals(defaults), "the written settings differ from the defaults")
	var read := UltraSettings.load_file(PATH, defaults)
	for value: Array in UltraSettings.VALUES:
		var property: StringName = value[1]
		assert_eq(read.get(property), written.get(property), "%s read back" % property)
	assert_eq(read.bindings, written.bindings, "the bindings read back")
	assert_true(read.equals(written), "everything read back")
	assert_eq(read.warning, "", "no warning for a whole file")
	assert_eq(logged_warnings().size(), 0, "nothing warned: %s" % [logged_warnings()])


func test_a_missing_file_gives_the_defaults_and_a_warning() -> void:
	var defaults := _changed_settings()
	var read := UltraSettings.load_file(PATH, defaults)
	assert_true(read.equals(defaults), "the defaults given")
	assert_string_contains(read.warning, "No settings file")
	assert_eq(logged_warnings().size(), 1, "one warning pushed")
	assert_no_engine_errors("a missing file is no error")


func test_a_damaged_file_gives_the_defaults_and_a_warning() -> void:
	var defaults := UltraSettings.new()
	var damaged: Array[PackedByteArray] = [
		"[look]\nmouse_sensitivity = 0.01\ninvert_y = tr(ue\n".to_ascii_buffer(),
		"[look\ninvert_y = true\n".to_ascii_buffer(),
		"[look]\ninvert_y = Object(Node)\n".to_ascii_buffer(),
		"[look]\ninvert_y = [1, \n".to_ascii_buffer(),
		PackedByteArray([0x5b, 0x00, 0xff, 0x13, 0x80, 0x0a, 0x3d]),
		"just some words\n".to_ascii_buffer(),
	]
	for bytes in damaged:
		_write(bytes)
		var read := UltraSettings.load_file(PATH, defaults)
		assert_true(read.equals(defaults), "the defaults for %s" % [bytes])
		assert_string_contains(read.warning, "the defaults are used")
	assert_eq(logged_warnings().size(), damaged.size(), "a warning for each damaged file")
	assert_no_engine_errors("a damaged file is no error")
	# Control: the same file whole is read.
	_write("[look]\ninvert_y = true\n".to_ascii_buffer())
	assert_true(UltraSettings.load_file(PATH, defaults).invert_y, "a whole file is read")


func test_a_wrong_value_falls_back_alone_with_a_warning() -> void:
	_write(
		(
			(
				'[look]\ninvert_y = true\nstick_speed = "fast"\n[view]\ncamera_motion = 5.0\n'
				+ 'field_of_view = 95\n[bindings]\njump = PackedStringArray("key:Nonsense")\n'
				+ 'run = PackedStringArray("key:K")\n'
			)
			. to_ascii_buffer()
		)
	)
	var defaults := UltraSettings.new()
	var read := UltraSettings.load_file(PATH, defaults)
	assert_true(read.invert_y, "a good value is taken")
	assert_eq(read.field_of_view, 95.0, "a whole number is taken as degrees")
	assert_eq(read.stick_speed, defaults.stick_speed, "a string for a number: the default")
	assert_eq(read.camera_motion, 1.0, "out of range: clamped")
	assert_false(read.bindings.has("jump"), "an unknown key name is no binding")
	assert_eq(read.bindings.get("run"), PackedStringArray(["key:K"]), "a good binding is taken")
	for fragment: String in ["stick_speed", "camera_motion", "jump"]:
		assert_string_contains(read.warning, fragment)
	assert_eq(logged_warnings().size(), 1, "one warning naming every problem")
	assert_no_engine_errors()


func test_an_empty_path_reads_and_writes_nothing() -> void:
	var defaults := _changed_settings()
	var read := UltraSettings.load_file("", defaults)
	assert_true(read.equals(defaults), "the defaults")
	assert_eq(read.warning, "", "no warning")
	assert_eq(read.save_file(""), OK, "nothing to write")
	assert_eq(logged_warnings().size(), 0, "nothing warned")


func test_binding_texts_round_trip() -> void:
	var key := InputEventKey.new()
	key.physical_keycode = KEY_SPACE
	var mouse := InputEventMouseButton.new()
	mouse.button_index = MOUSE_BUTTON_RIGHT
	var button := InputEventJoypadButton.new()
	button.button_index = JOY_BUTTON_Y
	var motion := InputEventJoypadMotion.new()
	motion.axis = JOY_AXIS_RIGHT_Y
	motion.axis_value = -1.0
	var expected := PackedStringArray(
		["key:Space", "mouse_button:2", "joy_button:3", "joy_axis:3:-1"]
	)
	var events: Array[InputEvent] = [key, mouse, button, motion]
	for i in events.size():
		assert_eq(UltraBindings.to_text(events[i]), expected[i], "text of %s" % events[i])
		var back := UltraBindings.from_text(expected[i])
		assert_true(UltraBindings.same_binding(back, events[i]), "%s read back" % expected[i])
	assert_eq(UltraBindings.display_name(button), "Y")
	assert_eq(UltraBindings.display_name(motion), "Right stick ↑")
	for bad: String in [
		"", "key:", "key:NoSuchKey", "joy_button:x", "joy_axis:3:2", "mouse_button:0", "x:1"
	]:
		assert_null(UltraBindings.from_text(bad), "'%s' is no binding" % bad)


func test_only_presses_are_taken_as_new_bindings() -> void:
	var release := InputEventKey.new()
	release.physical_keycode = KEY_K
	assert_null(UltraBindings.binding_of(release), "a key release")
	var small := InputEventJoypadMotion.new()
	small.axis = JOY_AXIS_LEFT_X
	small.axis_value = 0.3
	assert_null(UltraBindings.binding_of(small), "a stick barely moved")
	var press := release.duplicate() as InputEventKey
	press.pressed = true
	assert_eq(UltraBindings.to_text(UltraBindings.binding_of(press)), "key:K", "a key press")
	small.axis_value = -0.8
	assert_eq(UltraBindings.to_text(UltraBindings.binding_of(small)), "joy_axis:0:-1", "a push")


func test_rebinding_to_a_used_input_swaps_it() -> void:
	UltraInputActions.ensure_key_actions({ACTION_A: KEY_J, ACTION_B: KEY_K})
	var pad := InputEventJoypadButton.new()
	pad.button_index = JOY_BUTTON_X
	InputMap.action_add_event(ACTION_A, pad)
	var actions: Array[StringName] = [ACTION_A, ACTION_B]
	var k := UltraBindings.from_text("key:K")
	var swapped := UltraBindings.rebind(ACTION_A, k, actions)
	assert_eq(swapped, ACTION_B, "B had K")
	assert_eq(UltraBindings.texts_of(ACTION_A), PackedStringArray(["joy_button:2", "key:K"]))
	assert_eq(UltraBindings.texts_of(ACTION_B), PackedStringArray(["key:J"]), "B took A's J")
	# Control: an input nobody has is no conflict, and the other kind is untouched.
	var l := UltraBindings.from_text("key:L")
	assert_eq(UltraBindings.rebind(ACTION_B, l, actions), &"", "nobody had L")
	assert_eq(UltraBindings.texts_of(ACTION_B), PackedStringArray(["key:L"]))
	assert_eq(UltraBindings.texts_of(ACTION_A), PackedStringArray(["joy_button:2", "key:K"]))


func test_hold_follows_the_button_and_toggle_flips_on_each_press() -> void:
	assert_true(ParkourReceiveInput.button_state(false, true, true, false), "hold: pressed")
	assert_false(ParkourReceiveInput.button_state(true, false, false, false), "hold: released")
	assert_true(ParkourReceiveInput.button_state(false, true, true, true), "toggle: first press")
	assert_true(ParkourReceiveInput.button_state(true, false, false, true), "toggle: stays on")
	assert_false(ParkourReceiveInput.button_state(true, true, true, true), "toggle: next press")
	assert_false(ParkourReceiveInput.button_state(false, true, false, true), "toggle: held on")


## Settings with every value away from its default and one rebound action.
func _changed_settings() -> UltraSettings:
	var settings := UltraSettings.new()
	settings.mouse_sensitivity = 0.0065
	settings.invert_y = true
	settings.stick_speed = 4.5
	settings.stick_deadzone = 0.35
	settings.field_of_view = 97.0
	settings.camera_motion = 0.25
	settings.head_bob = 0.4
	settings.toggle_crouch = true
	settings.toggle_run = true
	settings.bindings = {"jump": PackedStringArray(["key:K", "joy_button:0"])}
	return settings


func _write(bytes: PackedByteArray) -> void:
	DirAccess.make_dir_recursive_absolute(PATH.get_base_dir())
	var file := FileAccess.open(PATH, FileAccess.WRITE)
	file.store_buffer(bytes)
	file.close()


func _forget_file() -> void:
	if FileAccess.file_exists(PATH):
		DirAccess.remove_absolute(PATH)
