extends ProjectTest
## The project itself: every script compiles, the settings the other issues rely on are there,
## and the text cites only what a user has (the thesis' sections, docs/DESIGN.md's anchors).

const SCRIPT_ROOTS: Array[String] = [
	"res://addons/ultraversal",
	"res://scenes",
	"res://states",
	"res://drivers",
	"res://tests",
	"res://tutorials",
	"res://tools",
]
## The design document the code cites by anchor.
const DESIGN_PATH := "res://docs/DESIGN.md"
## Folders never searched when git cannot list the tracked files (generated or third-party).
const UNTRACKED_DIRS: Array[String] = [
	"res://.godot",
	"res://.git",
	"res://.venv",
	"res://.cache",
	"res://.gd-tools",
	"res://out",
	"res://addons/gd-tools-test",
	"res://addons/gd-tools-coverage",
	"res://addons/gd-tools-editor",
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


func test_no_text_cites_files_a_user_does_not_have() -> void:
	# Built from pieces, so this file does not cite them itself.
	var forbidden: Array[String] = ["SPEC" + " §", ".." + "/shared"]
	var texts := _tracked_texts()
	assert_gt(texts.size(), 50, "found the project's text files")
	var found: Array[String] = []
	for path: String in texts:
		for word in forbidden:
			if (texts[path] as String).contains(word):
				found.append("%s: %s" % [path, word])
	assert_eq(found, [] as Array[String], "cites of files that are not in the project")


func test_every_cited_design_anchor_exists() -> void:
	var design := FileAccess.get_file_as_string(DESIGN_PATH)
	assert_false(design.is_empty(), DESIGN_PATH + " exists")
	var anchors := design_anchors(design)
	assert_has(anchors, "departures-from-the-thesis")
	assert_has(anchors, "ledges-and-walls")
	var cite := RegEx.create_from_string("DESIGN\\.md#([A-Za-z0-9_-]+)")
	var local := RegEx.create_from_string("\\]\\(#([A-Za-z0-9_-]+)\\)")
	var texts := _tracked_texts()
	var cited := 0
	var missing: Array[String] = []
	for path: String in texts:
		var matches := cite.search_all(texts[path] as String)
		if path == DESIGN_PATH:
			matches.append_array(local.search_all(design))
		for found in matches:
			cited += 1
			if not anchors.has(found.get_string(1)):
				missing.append("%s: #%s" % [path, found.get_string(1)])
	assert_gt(cited, 2, "the code and the docs cite the design by anchor")
	assert_eq(missing, [] as Array[String], "anchors cited but not in " + DESIGN_PATH)


func test_design_anchors_follow_the_heading_slugs() -> void:
	var anchors := design_anchors(
		"# Top\n## A physics frame\n### [1.1] [2.3.1] States, abilities\n"
	)
	assert_eq(anchors, ["top", "a-physics-frame", "11-231-states-abilities"] as Array[String])


## The anchors of a Markdown document's headings, as GitHub makes them (lower case, punctuation
## dropped, spaces to hyphens).
static func design_anchors(markdown: String) -> Array[String]:
	var anchors: Array[String] = []
	var drop := RegEx.create_from_string("[^a-z0-9 _-]")
	for line in markdown.split("\n"):
		if not line.begins_with("#"):
			continue
		var title := line.lstrip("#").strip_edges().to_lower()
		anchors.append(drop.sub(title, "", true).replace(" ", "-"))
	return anchors


# Path → text of every tracked text file (git's list; without git, a walk of the project).
func _tracked_texts() -> Dictionary:
	var root := ProjectSettings.globalize_path("res://")
	var paths: Array[String] = []
	var output: Array = []
	if (
		(
			OS.execute(
				"git",
				["-C", root, "ls-files", "--cached", "--others", "--exclude-standard"],
				output
			)
			== 0
		)
		and not output.is_empty()
	):
		for line in str(output[0]).split("\n", false):
			paths.append("res://" + line.strip_edges())
	else:
		_collect_all("res://", paths)
	var texts := {}
	for path in paths:
		var bytes := FileAccess.get_file_as_bytes(path)
		if bytes.is_empty() or bytes.slice(0, 8000).has(0):
			continue
		texts[path] = bytes.get_string_from_utf8()
	return texts


func _collect_all(dir_path: String, into: Array[String]) -> void:
	var dir := DirAccess.open(dir_path)
	if dir == null:
		return
	dir.include_hidden = true
	for file in dir.get_files():
		into.append(dir_path.path_join(file))
	for sub in dir.get_directories():
		var path := dir_path.path_join(sub)
		if not UNTRACKED_DIRS.has(path):
			_collect_all(path, into)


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
