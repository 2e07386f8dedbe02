extends UltraTest
## The project itself: every script compiles, the settings the other issues rely on are there.

const SCRIPT_ROOTS: Array[String] = [
	"res://addons/ultraversal",
	"res://scenes",
	"res://states",
	"res://drivers",
	"res://tests",
	"res://tutorials",
	"res://tools",
]


func test_every_project_script_compiles() -> void:
	var scripts: Array[String] = []
	for root in SCRIPT_ROOTS:
		_collect(root, scripts)
	assert_gt(scripts.size(), 20, "found the project's scripts")
	var broken: Array[String] = []
	for path in scripts:
		var script := load(path) as GDScript
		if script == null or not script.can_instantiate():
			broken.append(path)
	assert_eq(broken, [] as Array[String], "scripts that do not compile")


func test_physics_runs_at_60_ticks_with_named_layers() -> void:
	var ticks := ProjectSettings.get_setting("physics/common/physics_ticks_per_second") as int
	assert_eq(ticks, 60)
	var layers: Array[String] = []
	for i in range(1, 4):
		layers.append(str(ProjectSettings.get_setting("layer_names/3d_physics/layer_%d" % i)))
	assert_eq(layers, ["world", "player", "interactable"] as Array[String])


func test_state_machine_autoload_is_registered() -> void:
	assert_true(ProjectSettings.has_setting("autoload/StateMachine"))
	assert_not_null(get_tree().root.get_node_or_null(^"StateMachine"))


func test_project_input_map_has_every_default_action() -> void:
	for action: StringName in UltraInputActions.BINDINGS:
		assert_true(ProjectSettings.has_setting("input/" + action), "project.godot has " + action)
		assert_true(InputMap.has_action(action), "InputMap has " + action)


func test_ensure_registered_adds_missing_actions_and_keeps_user_bindings() -> void:
	var custom := InputEventKey.new()
	custom.physical_keycode = KEY_K
	var jump_events := InputMap.action_get_events(UltraInputActions.JUMP)
	InputMap.action_erase_events(UltraInputActions.JUMP)
	InputMap.action_add_event(UltraInputActions.JUMP, custom)
	InputMap.erase_action(UltraInputActions.ROLL)
	var added := UltraInputActions.ensure_registered()
	assert_eq(added, 1, "only the missing action is added")
	assert_true(InputMap.has_action(UltraInputActions.ROLL))
	assert_eq(InputMap.action_get_events(UltraInputActions.JUMP).size(), 1, "user binding kept")
	InputMap.action_erase_events(UltraInputActions.JUMP)
	for event in jump_events:
		InputMap.action_add_event(UltraInputActions.JUMP, event)


func test_ensure_key_actions_adds_a_scenes_missing_keys_only() -> void:
	var own := &"test_own_action"
	var taken := &"test_taken_action"
	InputMap.add_action(taken)
	var custom := InputEventKey.new()
	custom.physical_keycode = KEY_K
	InputMap.action_add_event(taken, custom)
	var added := UltraInputActions.ensure_key_actions({own: KEY_9, taken: KEY_8})
	assert_eq(added, 1, "only the missing action")
	var events := InputMap.action_get_events(own)
	assert_eq(events.size(), 1)
	assert_eq((events[0] as InputEventKey).physical_keycode, KEY_9)
	var kept := InputMap.action_get_events(taken)
	assert_eq((kept[0] as InputEventKey).physical_keycode, KEY_K, "a user's binding wins")
	assert_eq(UltraInputActions.ensure_key_actions({own: KEY_9}), 0, "twice: nothing to add")
	InputMap.erase_action(own)
	InputMap.erase_action(taken)


func test_default_bindings_cover_keyboard_and_gamepad_for_movement() -> void:
	var events := UltraInputActions.events_for(UltraInputActions.MOVE_FORWARD)
	assert_true(events.any(func(e: InputEvent) -> bool: return e is InputEventKey))
	assert_true(events.any(func(e: InputEvent) -> bool: return e is InputEventJoypadMotion))
	assert_true(events.all(func(e: InputEvent) -> bool: return e.device == -1), "any device")
	assert_eq(UltraInputActions.events_for(&"no_such_action").size(), 0)


# Folders holding a .gdignore are not part of the project for Godot (the runner adapters whose
# runner is not installed, the runner stand-in once one is chosen).
func _collect(dir_path: String, into: Array[String]) -> void:
	var dir := DirAccess.open(dir_path)
	if dir == null or FileAccess.file_exists(dir_path.path_join(".gdignore")):
		return
	for file in dir.get_files():
		if file.ends_with(".gd"):
			into.append(dir_path.path_join(file))
	for sub in dir.get_directories():
		_collect(dir_path.path_join(sub), into)
