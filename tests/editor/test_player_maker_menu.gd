extends ProjectTest
## The editor's player maker (editor/player_maker_menu.gd behind Project → Tools → "Ultraversal:
## Make a player from this scene", and the model inspector's button) run without the editor, on
## real scene files: which scene it takes, the player it writes (and that it plays), the dialog's
## text, the overwrite question, and each refusal (no scene, an unsaved scene, no Skeleton3D,
## missing bones, a missing file) with nothing written.

const PlayerMakerMenu := preload("res://addons/ultraversal/editor/player_maker_menu.gd")
const PlayerMakerInspector := preload("res://addons/ultraversal/editor/player_maker_inspector.gd")
const MadePlayer := preload("res://tests/framework/made_player.gd")
const SECOND_CHARACTER := "res://scenes/second_character/second_character.tscn"
const SECOND_PLAYER := "res://scenes/second_character/second_character_player.tscn"
const PLAYER := "res://scenes/player/player.tscn"
const MANNEQUIN := "res://scenes/mannequin/mannequin.tscn"
## A saved scene with no Skeleton3D in it.
const NO_SKELETON := "res://tests/editor/play_check/live_probe.tscn"
const FOLDER := "user://test_player_maker_menu"

var menu: PlayerMakerMenu
var level: LevelBuilder


func before_each() -> void:
	super()
	DirAccess.make_dir_recursive_absolute(FOLDER)
	menu = add_node(PlayerMakerMenu.new()) as PlayerMakerMenu
	level = add_node(LevelBuilder.new()) as LevelBuilder


func after_each() -> void:
	ProjectSettings.set_setting(PlayerMakerMenu.TEMPLATE_SETTING, null)
	for file in DirAccess.get_files_at(FOLDER):
		DirAccess.remove_absolute(FOLDER.path_join(file))
	super()


func _lines() -> Array:
	return Array(menu.last_report.split("\n"))


func _dialog_text() -> String:
	var labels := menu.report_dialog().find_children("*", "RichTextLabel", true, false)
	return (labels[0] as RichTextLabel).get_parsed_text() if not labels.is_empty() else ""


func _write_text(path: String, text: String) -> void:
	var file := FileAccess.open(path, FileAccess.WRITE)
	file.store_string(text)
	file.close()


func test_the_second_character_makes_a_player_that_walks() -> void:
	var character := (load(SECOND_CHARACTER) as PackedScene).instantiate()
	var source := PlayerMakerMenu.source_of_edited_scene(character)
	character.free()
	assert_eq(source.error, "")
	assert_eq(source.path, SECOND_CHARACTER, "the edited scene's file")
	assert_eq(PlayerMakerMenu.output_path_for(source.path), SECOND_PLAYER, "beside it")
	var output := FOLDER.path_join("second_character_player.tscn")
	menu.make_from_path(source.path, output)
	assert_false(menu.is_asking_to_overwrite(), "a new file is written without a question")
	assert_eq(menu.last_result.path, output)
	assert_true(FileAccess.file_exists(output))
	assert_true(menu.report_dialog().visible, "the report is shown")
	assert_true(menu.offers_to_open(), "with a button to open the written scene")
	assert_eq(menu.report_dialog().title, "Ultraversal: Player Made")
	var lines := _lines()
	assert_eq(lines[0], "Written: %s" % output)
	assert_eq(lines[1], "  made from %s on a copy of %s" % [SECOND_CHARACTER, PLAYER])
	assert_has(lines, "Guessed (Godot humanoid names; no bone map needed):")
	var profile := (
		"  named as Godot's humanoid profile: "
		+ ", ".join(UltraBoneGuesser.REQUIRED + UltraBoneGuesser.OPTIONAL)
	)
	assert_has(lines, profile, "every bone of the profile, named as the profile names it")
	var could_not := lines.find("Could not map:")
	assert_gt(could_not, 0)
	assert_eq(lines[could_not + 1], "  nothing: every bone was found")
	var measured := lines.find("Measured from the rest pose (the player is sized by these):")
	assert_gt(measured, could_not, "the rig's measures last")
	# The second character: about 1.8 m, centimetres under a node scaled 0.01, facing +Z.
	var height := (lines[measured + 1] as String).strip_edges().get_slice(" ", 0).to_float()
	assert_almost_eq(height, 1.8, 0.05, "%s" % lines[measured + 1])
	assert_string_contains(str(lines[measured + 2]), "faces +Z; a skeleton in centimetres")
	assert_string_contains(_dialog_text(), "Written: %s" % output, "the dialog shows the report")
	var player := (load(output) as PackedScene).instantiate() as ParkourPlayer
	assert_not_null(player, "the written scene is a player")
	level.add_floor()
	level.add_child(player)
	var moved := await MadePlayer.walk_forward(self, player)
	assert_gt(moved, 1.0, "forward held for 2 s moves it")
	assert_no_engine_errors()


func test_a_scene_without_a_skeleton_is_refused_with_nothing_written() -> void:
	var probe := (load(NO_SKELETON) as PackedScene).instantiate()
	var source := PlayerMakerMenu.source_of_edited_scene(probe)
	probe.free()
	assert_eq(source.path, "")
	assert_eq(
		source.error,
		"%s holds no Skeleton3D. Open a character's scene, or choose a file." % NO_SKELETON
	)
	var output := FOLDER.path_join("live_probe_player.tscn")
	menu.make_from_path(NO_SKELETON, output)
	assert_false(FileAccess.file_exists(output), "nothing written")
	assert_eq(menu.report_dialog().title, "Ultraversal: No Player")
	assert_eq(_lines(), ["Nothing was written:", "  %s holds no Skeleton3D." % NO_SKELETON])
	assert_false(menu.offers_to_open(), "nothing to open")
	assert_string_contains(_dialog_text(), "holds no Skeleton3D")
	# Control: in the same set-up, a character's scene is written.
	var control := FOLDER.path_join("control_player.tscn")
	menu.make_from_path(SECOND_CHARACTER, control)
	assert_true(FileAccess.file_exists(control))
	assert_true(menu.offers_to_open())
	assert_no_engine_errors()


func test_a_missing_file_is_refused_and_an_existing_player_left_alone() -> void:
	var missing := "res://tests/editor/no_such_character.tscn"
	var output := FOLDER.path_join("no_such_character_player.tscn")
	_write_text(output, "keep")
	menu.make_from_path(missing, output)
	assert_false(menu.is_asking_to_overwrite(), "no question when nothing can be made")
	assert_eq(_lines(), ["Nothing was written:", "  %s is not a scene." % missing])
	assert_eq(FileAccess.get_file_as_string(output), "keep")
	assert_no_engine_errors()


func test_no_scene_and_an_unsaved_scene_are_refused() -> void:
	var none := PlayerMakerMenu.source_of_edited_scene(null)
	assert_string_contains(none.error, "No scene is open.")
	var unsaved := Node3D.new()
	unsaved.add_child(Skeleton3D.new())
	assert_eq(
		PlayerMakerMenu.source_of_edited_scene(unsaved).error,
		(
			"The edited scene is not saved. Save it (Scene → Save Scene; a new inherited scene"
			+ " of an imported model too), or choose a file."
		)
	)
	# Control: the same scene, saved, is taken.
	unsaved.scene_file_path = SECOND_CHARACTER
	assert_eq(PlayerMakerMenu.source_of_edited_scene(unsaved).path, SECOND_CHARACTER)
	unsaved.free()
	menu.start(none)
	assert_true(menu.report_dialog().visible)
	assert_eq(_lines()[0], "Nothing was written:")
	assert_string_contains(str(_lines()[1]), "No scene is open.")
	assert_eq(menu.last_result.path, "")
	assert_false(menu.offers_to_open())


func test_missing_bones_are_listed_and_nothing_written() -> void:
	var handless := FOLDER.path_join("handless.tscn")
	var dropped: Array[String] = ["mixamorig_LeftHand", "mixamorig_RightHand"]
	assert_eq(MadePlayer.save_mixamo_character(handless, dropped), OK)
	var output := FOLDER.path_join("handless_player.tscn")
	menu.make_from_path(handless, output)
	assert_false(FileAccess.file_exists(output), "nothing written")
	var lines := _lines()
	assert_eq(lines[0], "Nothing was written:")
	assert_string_contains(str(lines[1]), "missing: LeftHand, RightHand.")
	assert_has(lines, "Guessed (Mixamo names; the model maps them with a BoneMap):")
	assert_has(lines, "  LeftLowerArm ← mixamorig_LeftForeArm")
	assert_has(lines, "  required, missing: LeftHand, RightHand")
	assert_false(lines.has("Measured from the rest pose (the player is sized by these):"))
	# Control: the same character with its hands is made, and its optional bones are listed.
	var whole := FOLDER.path_join("whole.tscn")
	assert_eq(MadePlayer.save_mixamo_character(whole), OK)
	menu.make_from_path(whole)
	assert_eq(menu.last_result.path, FOLDER.path_join("whole_player.tscn"), "beside the source")
	assert_true(FileAccess.file_exists(FOLDER.path_join("whole_player.tscn")))
	assert_has(_lines(), "  optional, left out: LeftShoulder, RightShoulder, LeftToes, RightToes")
	assert_has(_lines(), "  LeftHand ← mixamorig_LeftHand")
	assert_no_engine_errors()


func test_an_existing_player_is_overwritten_only_when_confirmed() -> void:
	var output := FOLDER.path_join("second_character_player.tscn")
	_write_text(output, "keep")
	menu.make_from_path(SECOND_CHARACTER, output)
	assert_true(menu.is_asking_to_overwrite(), "the file exists: asked first")
	assert_false(menu.report_dialog().visible, "nothing made yet")
	menu.answer_overwrite(false)
	assert_false(menu.is_asking_to_overwrite())
	assert_eq(FileAccess.get_file_as_string(output), "keep", "cancelled: the file stays")
	menu.make_from_path(SECOND_CHARACTER, output)
	assert_true(menu.is_asking_to_overwrite())
	menu.answer_overwrite(true)
	assert_ne(FileAccess.get_file_as_string(output), "keep", "confirmed: overwritten")
	assert_eq(menu.last_result.path, output)
	assert_not_null(load(output) as PackedScene, "with a player scene")
	assert_true(menu.report_dialog().visible)
	assert_no_engine_errors()


func test_the_model_source_is_the_scene_its_skeleton_comes_from() -> void:
	var second := (load(SECOND_PLAYER) as PackedScene).instantiate()
	var second_model := (
		second.find_children("*", "UltraPlayerModel", true, false)[0] as UltraPlayerModel
	)
	assert_eq(PlayerMakerMenu.source_of_model(second_model).path, SECOND_CHARACTER, "instanced")
	second.free()
	var player := (load(PLAYER) as PackedScene).instantiate()
	var model := player.find_children("*", "UltraPlayerModel", true, false)[0] as UltraPlayerModel
	assert_eq(PlayerMakerMenu.source_of_model(model).path, MANNEQUIN, "the model's own scene")
	# The mannequin already has its animators: refused, nothing written beside it.
	menu.make_from_model(model)
	player.free()
	assert_string_contains(menu.last_result.error, "already has animators")
	assert_eq(_lines()[0], "Nothing was written:")
	assert_false(FileAccess.file_exists(PlayerMakerMenu.output_path_for(MANNEQUIN)))
	var bare := UltraPlayerModel.new()
	bare.name = "Bare"
	assert_eq(
		PlayerMakerMenu.source_of_model(bare).error,
		"Bare has no Skeleton3D: set its skeleton, or put a character's scene under it."
	)
	bare.add_child(Skeleton3D.new())
	assert_string_contains(PlayerMakerMenu.source_of_model(bare).error, "is not saved")
	bare.scene_file_path = SECOND_CHARACTER
	assert_eq(PlayerMakerMenu.source_of_model(bare).path, SECOND_CHARACTER, "control: saved")
	bare.free()


func test_the_inspector_button_makes_from_its_model() -> void:
	var model := UltraPlayerModel.new()
	var other := Node3D.new()
	assert_true(PlayerMakerInspector.handles(model))
	assert_false(PlayerMakerInspector.handles(other), "control: not on other nodes")
	var pressed_with: Array[Node] = []
	var button := PlayerMakerInspector.make_button(
		model, func(pressed: UltraPlayerModel) -> void: pressed_with.append(pressed)
	)
	assert_eq(button.text, "Make a player from this model")
	assert_eq(pressed_with, [] as Array[Node], "not before it is pressed")
	button.pressed.emit()
	assert_eq(pressed_with, [model] as Array[Node])
	button.free()
	model.free()
	other.free()


func test_the_template_setting_chooses_the_player_copied() -> void:
	assert_eq(PlayerMakerMenu.template_path(), PLAYER, "the project's player by default")
	ProjectSettings.set_setting(PlayerMakerMenu.TEMPLATE_SETTING, "res://tests/no_template.tscn")
	var output := FOLDER.path_join("second_character_player.tscn")
	menu.make_from_path(SECOND_CHARACTER, output)
	assert_eq(
		_lines(),
		["Nothing was written:", "  The template res://tests/no_template.tscn is not a scene."]
	)
	assert_false(FileAccess.file_exists(output))
	# A valid template of the user's: the player written is a copy of it, not of the project's.
	var template := (load(PLAYER) as PackedScene).instantiate()
	template.set_meta(&"from_users_template", true)
	var packed := PackedScene.new()
	packed.pack(template)
	template.free()
	var template_path := FOLDER.path_join("users_player.tscn")
	assert_eq(ResourceSaver.save(packed, template_path), OK)
	ProjectSettings.set_setting(PlayerMakerMenu.TEMPLATE_SETTING, template_path)
	menu.make_from_path(SECOND_CHARACTER, output)
	assert_eq(menu.last_result.error, "", "made from the user's template")
	var written := (
		(load(output) as PackedScene).instantiate() if FileAccess.file_exists(output) else null
	)
	assert_not_null(written, "written")
	if written != null:
		assert_true(written.has_meta(&"from_users_template"), "a copy of the user's template")
		written.free()
	assert_no_engine_errors()
