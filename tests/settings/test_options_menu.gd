extends PlayerStatesTest
## The options menu of the ready player, driven as a player does: every setting survives a
## restart, a damaged file gives the scene's values with a warning, a rebound jump key jumps and
## the old one does not, the menu works with ui_* actions alone, and it pauses the game.

## The settings file the suite's players use (deleted after each test).
const PATH := "user://test_options_menu_suite.cfg"
## A value away from the default for every setting.
const CHANGED := {
	"mouse_sensitivity": 0.0065,
	"invert_y": true,
	"stick_speed": 4.5,
	"stick_deadzone": 0.35,
	"field_of_view": 97.0,
	"camera_motion": 0.25,
	"head_bob": 0.4,
	"toggle_crouch": true,
	"toggle_run": true,
}


func before_each() -> void:
	super()
	_forget_file()
	level.add_floor()


func after_each() -> void:
	get_tree().paused = false
	for action: StringName in UltraInputActions.BINDINGS:
		if InputMap.has_action(action):
			UltraBindings.set_events(action, UltraBindings.default_events(action))
	_forget_file()
	super()


func test_every_setting_survives_a_restart() -> void:
	ProjectSettings.set_setting(UltraSettings.FILE_SETTING, PATH)
	await spawn(Vector3.ZERO)
	var menu := player.options_menu
	menu.open()
	for property: String in CHANGED:
		menu.set_setting(property, CHANGED[property])
	menu.rebind(UltraInputActions.JUMP, UltraBindings.from_text("key:K"))
	menu.close()
	assert_true(FileAccess.file_exists(PATH), "closing wrote the file")
	# The game restarts: the player goes, the input map is the project's again, a new player
	# is loaded and reads the file.
	_free_player()
	UltraBindings.set_events(
		UltraInputActions.JUMP, UltraBindings.default_events(UltraInputActions.JUMP)
	)
	assert_false(UltraBindings.texts_of(UltraInputActions.JUMP).has("key:K"), "K unbound")
	await spawn(Vector3.ZERO)
	var read := player.settings_from_scene()
	for property: String in CHANGED:
		var expected: Variant = CHANGED[property]
		if expected is bool:
			assert_eq(read.get(property), expected, property)
		else:
			assert_almost_eq(read.get(property), expected, 1e-6, property)
	var look := _ability(ParkourLook) as ParkourLook
	var input := _ability(ParkourReceiveInput) as ParkourReceiveInput
	assert_almost_eq(look.mouse_sensitivity, 0.0065, 1e-6, "the look's sensitivity")
	assert_true(look.invert_y, "the look's inverted Y")
	assert_almost_eq(look.stick_deadzone, 0.35, 1e-6, "the look's dead zone")
	assert_true(input.toggle_crouch and input.toggle_run, "toggle crouch and run")
	assert_almost_eq(player.view_fov, 97.0, 1e-6, "the player's view_fov")
	assert_almost_eq(player.camera_motion, 0.25, 1e-6, "the player's camera_motion")
	assert_almost_eq(player.head_bob, 0.4, 1e-6, "the player's head_bob")
	assert_eq(
		UltraBindings.texts_of(UltraInputActions.JUMP),
		PackedStringArray(["joy_button:0", "key:K"]),
		"jump is K (and A) again"
	)
	assert_eq(player.options_menu.settings.warning, "", "no warning")


func test_a_damaged_file_gives_the_scene_values_and_a_warning() -> void:
	ProjectSettings.set_setting(UltraSettings.FILE_SETTING, PATH)
	_write("[look]\ninvert_y = true\nmouse_sensitivity = 0.0\u0001\u0002((\n")
	await spawn(Vector3.ZERO)
	var menu := player.options_menu
	assert_string_contains(menu.settings.warning, "the defaults are used")
	assert_true(menu.settings.equals(menu.defaults), "the scene's own values")
	assert_false((_ability(ParkourLook) as ParkourLook).invert_y, "not inverted")
	assert_eq(logged_warnings().size(), 1, "a warning: %s" % [logged_warnings()])
	assert_no_engine_errors("a damaged file is no error")
	# Control: the same setting in a whole file is applied.
	_free_player()
	_write("[look]\ninvert_y = true\n")
	await spawn(Vector3.ZERO)
	assert_true((_ability(ParkourLook) as ParkourLook).invert_y, "a whole file is applied")


func test_a_rebound_jump_key_jumps_and_the_old_one_does_not() -> void:
	await spawn(Vector3.ZERO)
	var menu := player.options_menu
	menu.open()
	var button := menu.control_for("%s/%d" % [UltraInputActions.JUMP, UltraBindings.KIND_KEYBOARD])
	button.grab_focus()
	await _ui(&"ui_accept")
	assert_eq(menu.capturing_action(), UltraInputActions.JUMP, "waiting for the new key")
	await _key(KEY_K)
	assert_eq(menu.capturing_action(), &"", "the key was taken")
	assert_eq((button as Button).text, "K", "the button shows it")
	menu.close()
	await step_physics(5)
	states.clear()
	await _key(KEY_SPACE)
	await step_physics(20)
	assert_false(states.has("Jumping"), "Space no longer jumps: %s" % [states])
	await _key(KEY_K)
	assert_true(await until_state("Jumping", 10), "K jumps: %s" % [states])


func test_esc_cancels_a_rebinding_and_leaves_the_menu_open() -> void:
	await spawn(Vector3.ZERO)
	var menu := player.options_menu
	menu.open()
	var button := menu.control_for("%s/%d" % [UltraInputActions.RUN, UltraBindings.KIND_GAMEPAD])
	button.grab_focus()
	await _ui(&"ui_accept")
	assert_eq(menu.capturing_action(), UltraInputActions.RUN, "waiting for the new input")
	await _key(KEY_K)
	assert_eq(menu.capturing_action(), UltraInputActions.RUN, "a key is no gamepad input")
	await _key(KEY_ESCAPE)
	assert_eq(menu.capturing_action(), &"", "Esc cancelled it")
	assert_true(menu.is_open(), "the same Esc did not close the menu")
	assert_eq(UltraBindings.describe(UltraInputActions.RUN, UltraBindings.KIND_GAMEPAD), "L3")
	assert_string_contains(menu.status_text(), "Cancelled")
	# Control: the next Esc closes it.
	await _key(KEY_ESCAPE)
	assert_false(menu.is_open(), "the next Esc closes the menu")


func test_an_invalid_setting_or_binding_is_reported_and_changes_nothing() -> void:
	await spawn(Vector3.ZERO)
	var menu := player.options_menu
	var before := menu.settings.copy()
	menu.set_setting("no_such_setting", 1.0)
	assert_error_reported("no setting 'no_such_setting'")
	menu.set_setting("field_of_view", "wide")
	assert_error_reported("field_of_view")
	menu.set_setting("camera_motion", NAN)
	assert_error_reported("not a finite number")
	menu.rebind(&"no_such_action", UltraBindings.from_text("key:K"))
	assert_error_reported("no_such_action")
	menu.rebind(UltraInputActions.JUMP, InputEventMouseMotion.new())
	assert_error_reported("not an input")
	assert_true(menu.settings.equals(before), "nothing changed")
	assert_eq(UltraBindings.describe(UltraInputActions.JUMP, UltraBindings.KIND_KEYBOARD), "Space")
	# Control: a valid value is taken, clamped to its range.
	menu.set_setting("camera_motion", 3.0)
	assert_eq(menu.settings.camera_motion, 1.0, "clamped")
	menu.set_setting("field_of_view", 90)
	assert_eq(player.view_fov, 90.0, "a whole number of degrees")


func test_a_conflict_is_shown_and_resolved_by_a_swap() -> void:
	await spawn(Vector3.ZERO)
	var menu := player.options_menu
	var swapped := menu.rebind(UltraInputActions.JUMP, UltraBindings.from_text("key:Shift"))
	assert_eq(swapped, UltraInputActions.RUN, "Shift was run's")
	assert_string_contains(menu.status_text(), "Shift was Run's")
	assert_eq(UltraBindings.describe(UltraInputActions.RUN, UltraBindings.KIND_KEYBOARD), "Space")
	assert_eq(menu.settings.bindings.size(), 2, "both actions remembered")
	menu.reset_to_defaults()
	assert_eq(UltraBindings.describe(UltraInputActions.JUMP, UltraBindings.KIND_KEYBOARD), "Space")
	assert_eq(menu.settings.bindings.size(), 0, "the reset forgets them")


func test_the_menu_works_with_ui_actions_only() -> void:
	await spawn(Vector3.ZERO)
	var menu := player.options_menu
	var look := _ability(ParkourLook) as ParkourLook
	await _ui(UltraInputActions.PAUSE)
	assert_true(menu.is_open(), "pause opened the menu")
	assert_true(get_tree().paused, "the game is paused")
	var slider := menu.control_for("mouse_sensitivity") as HSlider
	assert_true(slider.has_focus(), "the first slider has the focus")
	var sensitivity := look.mouse_sensitivity
	await _ui(&"ui_right")
	assert_almost_eq(look.mouse_sensitivity, sensitivity + slider.step, 1e-7, "ui_right moved it")
	await _ui(&"ui_down")
	var switch := menu.control_for("invert_y") as CheckButton
	assert_true(switch.has_focus(), "ui_down moved the focus to Invert Y")
	assert_false(look.invert_y, "not inverted yet")
	await _ui(&"ui_accept")
	assert_true(look.invert_y, "ui_accept flipped it")
	await _ui(&"ui_cancel")
	assert_false(menu.is_open(), "ui_cancel closed it")
	assert_false(get_tree().paused, "the game runs again")


func test_pause_stops_physics_and_closing_resumes_it() -> void:
	await spawn(Vector3.ZERO)
	hold(UltraInputActions.MOVE_FORWARD)
	await step_physics(20)
	var start := player.global_position
	await step_physics(20)
	assert_gt(start.distance_to(player.global_position), 0.3, "control: it walks")
	await tap(UltraInputActions.PAUSE)
	await step_physics(1)
	assert_true(player.options_menu.is_open(), "the menu is open")
	var paused_at := player.global_position
	await step_physics(30)
	assert_vector3_near(player.global_position, paused_at, 1e-6, "paused: it does not move")
	await tap(UltraInputActions.PAUSE)
	await step_physics(1)
	assert_false(player.options_menu.is_open(), "the menu is closed")
	await step_physics(20)
	assert_gt(paused_at.distance_to(player.global_position), 0.3, "resumed: it walks on")


func _ability(script: Script) -> Node:
	for node in player.find_children("*", "", true, false):
		if is_instance_of(node, script):
			return node
	return null


func _free_player() -> void:
	level.remove_child(player)
	player.free()
	player = null


## Presses and releases the action [param action] as an input event (what a gamepad or the
## keyboard sends through the input map), a frame each.
func _ui(action: StringName) -> void:
	for pressed: bool in [true, false]:
		var event := InputEventAction.new()
		event.action = action
		event.pressed = pressed
		Input.parse_input_event(event)
		await step_physics(1)


## Presses and releases the physical key [param key], a frame each.
func _key(key: Key) -> void:
	for pressed: bool in [true, false]:
		var event := InputEventKey.new()
		event.physical_keycode = key
		event.keycode = key
		event.pressed = pressed
		Input.parse_input_event(event)
		await step_physics(1)


func _write(text: String) -> void:
	DirAccess.make_dir_recursive_absolute(PATH.get_base_dir())
	var file := FileAccess.open(PATH, FileAccess.WRITE)
	file.store_string(text)
	file.close()


func _forget_file() -> void:
	if FileAccess.file_exists(PATH):
		DirAccess.remove_absolute(PATH)
