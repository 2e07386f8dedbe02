extends ProjectTest
## The make-a-player command's work (UltraPlayerMaker, what tools/make_player.gd runs) on a saved
## scene of the mannequin's own skeleton under Mixamo's bone names: the scene it writes plays
## headless; a skeleton it cannot animate gets a clear refusal and no file.

const UltraReplayBoneNames := preload("res://addons/ultraversal/replay/ultra_replay_bone_names.gd")
const MadePlayer := preload("res://tests/framework/made_player.gd")
const MANNEQUIN := "res://scenes/mannequin/mannequin.tscn"
const TEMPLATE := "res://scenes/player/player.tscn"
const FOLDER := "user://test_make_player"

var level: LevelBuilder


func before_each() -> void:
	super()
	DirAccess.make_dir_recursive_absolute(FOLDER)
	level = add_node(LevelBuilder.new()) as LevelBuilder


func after_each() -> void:
	for file in DirAccess.get_files_at(FOLDER):
		DirAccess.remove_absolute(FOLDER.path_join(file))
	super()


## Saves the mannequin as an imported character under Mixamo's names
## ([method MadePlayer.save_mixamo_character]) in the test's folder.
func _save_character(file: String, dropped: Array[String] = []) -> String:
	var path := FOLDER.path_join(file)
	assert_eq(MadePlayer.save_mixamo_character(path, dropped), OK)
	return path


func test_the_written_player_walks_forward_headless() -> void:
	var source := _save_character("runner.tscn")
	var made := UltraPlayerMaker.make(source, TEMPLATE)
	assert_eq(made.error, "")
	assert_eq(made.path, FOLDER.path_join("runner_player.tscn"), "beside the source")
	assert_true(FileAccess.file_exists(made.path))
	var lines := Array(made.describe())
	assert_has(lines, "guessed: LeftLowerArm ← mixamorig_LeftForeArm")
	assert_has(lines, "missing (optional): LeftShoulder, RightShoulder, LeftToes, RightToes")
	assert_almost_eq(made.proportions.height, UltraBodyFit.REFERENCE_HEIGHT, 1e-4, "measured")
	assert_has(lines, "body fit: identity (the mannequin's measures: nothing changes)")
	var player := (load(made.path) as PackedScene).instantiate() as ParkourPlayer
	assert_not_null(player, "the written scene is a player")
	level.add_floor()
	level.add_child(player)
	var model := player.player_model
	assert_eq(model.skeleton.get_bone_name(0), "mixamorig_Hips", "the character's own skeleton")
	assert_eq(model.animators().size(), 6)
	for animator in model.animators():
		assert_eq(Array(animator._get_configuration_warnings()), [], "%s" % animator.name)
	var recorder := player.get_node("ReplayRecorder") as UltraReplayRecorder
	assert_eq(recorder.skeleton, model.skeleton, "the replay records the new skeleton")
	assert_true(player.body_fit.is_identity(), "its bones measured through the bone map")
	var moved := await MadePlayer.walk_forward(self, player)
	assert_gt(moved, 1.0, "forward held for 2 s moves it")
	var foot := model.get_slot_global_transform(UltraModelAnimator.Slot.FOOT_L).origin
	assert_lt(foot.y, 0.3, "the left foot is posed near the floor: %s" % foot)
	assert_no_engine_errors()


func test_a_skeleton_without_hands_is_refused_with_the_missing_bones() -> void:
	var source := _save_character(
		"handless.tscn", ["mixamorig_LeftHand", "mixamorig_RightHand"] as Array[String]
	)
	var made := UltraPlayerMaker.make(source, TEMPLATE)
	assert_string_contains(made.error, "missing: LeftHand, RightHand")
	assert_eq(made.path, "")
	assert_false(FileAccess.file_exists(FOLDER.path_join("handless_player.tscn")), "no file")
	assert_has(Array(made.describe()), "missing (required): LeftHand, RightHand")
	# Control: the same character with its hands is made.
	var whole := UltraPlayerMaker.make(_save_character("whole.tscn"), TEMPLATE)
	assert_eq(whole.error, "")


func test_a_scene_without_a_skeleton_is_refused() -> void:
	var empty := Node3D.new()
	var packed := PackedScene.new()
	packed.pack(empty)
	empty.free()
	var path := FOLDER.path_join("empty.tscn")
	ResourceSaver.save(packed, path)
	var made := UltraPlayerMaker.make(path, TEMPLATE)
	assert_string_contains(made.error, "holds no Skeleton3D")
	assert_null(made.guess)
	assert_string_contains(
		UltraPlayerMaker.make(FOLDER.path_join("none.tscn"), TEMPLATE).error, "is not a scene"
	)


func test_a_scene_whose_root_is_not_3d_is_refused_and_freed() -> void:
	var root := Node.new()
	var skeleton := Skeleton3D.new()
	root.add_child(skeleton)
	skeleton.owner = root
	var packed := PackedScene.new()
	packed.pack(root)
	root.free()
	var path := FOLDER.path_join("flat_root.tscn")
	ResourceSaver.save(packed, path)
	var orphans := Performance.get_monitor(Performance.OBJECT_ORPHAN_NODE_COUNT)
	var made := UltraPlayerMaker.make(path, TEMPLATE)
	assert_string_contains(made.error, "its root is not a Node3D")
	assert_eq(made.path, "", "nothing written")
	assert_eq(
		Performance.get_monitor(Performance.OBJECT_ORPHAN_NODE_COUNT),
		orphans,
		"the instance made to look is freed"
	)


func test_a_scene_that_already_has_animators_is_refused() -> void:
	var made := UltraPlayerMaker.make(MANNEQUIN, TEMPLATE, FOLDER.path_join("twice.tscn"))
	assert_string_contains(made.error, "already has animators")
	assert_false(FileAccess.file_exists(FOLDER.path_join("twice.tscn")))
