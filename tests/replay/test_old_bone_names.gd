extends AnimTest
## A replay recorded before the mannequin's bones took Godot's humanoid names (the fixture was
## recorded on the player before the renaming) still plays: its names are renamed on reading,
## and playback writes each pose to the bone of its name — on the mannequin, on a model with more
## bones, and in the editor's dock.

const UltraReplayBoneNames := preload("res://addons/ultraversal/replay/ultra_replay_bone_names.gd")
const UltraReplayFile := preload("res://addons/ultraversal/replay/ultra_replay_file.gd")
const UltraReplayFrame := preload("res://addons/ultraversal/replay/ultra_replay_frame.gd")
const ReplayPreview := preload("res://addons/ultraversal/editor/replay_preview.gd")
const TimelineDock := preload("res://addons/ultraversal/editor/timeline_dock.gd")
const FIXTURE := "res://tests/replay/fixtures/old_bone_names.uvreplay"
## The bones the fixture's header names (the mannequin's, before the renaming).
const OLD_NAMES: Array[String] = [
	"Core",
	"LowerSpine",
	"MiddleSpine",
	"UpperSpine",
	"Neck",
	"Head",
	"UpperArm.L",
	"Forearm.L",
	"Hand.L",
	"Thigh.L",
	"Shin.L",
	"Foot.L",
	"UpperArm.R",
	"Forearm.R",
	"Hand.R",
	"Thigh.R",
	"Shin.R",
	"Foot.R",
]
## A frame of the fixture where the body walks (its arms and legs away from rest).
const SHOWN := 20


func _mannequin_names() -> PackedStringArray:
	var model := (load(MANNEQUIN_PATH) as PackedScene).instantiate() as UltraPlayerModel
	var names := PackedStringArray()
	for bone in model.skeleton.get_bone_count():
		names.append(model.skeleton.get_bone_name(bone))
	model.free()
	return names


func _load() -> UltraReplayFile.LoadResult:
	var result := UltraReplayFile.load_file(FIXTURE)
	assert_eq(result.error, "", "the old file loads")
	return result


func _playback_model(extra_bone: String = "") -> UltraReplayPlayer:
	var player := UltraReplayPlayer.new()
	var model := (load(MANNEQUIN_PATH) as PackedScene).instantiate() as UltraPlayerModel
	if not extra_bone.is_empty():
		var bone := model.skeleton.add_bone(extra_bone)
		model.skeleton.set_bone_parent(bone, model.skeleton.find_bone("UpperChest"))
	player.add_child(model)
	player.skeleton = model.skeleton
	add_node(player)
	return player


## Asserts every recorded pose of [param frame] is on [param skeleton]'s bone of its new name.
func _assert_frame_shown(skeleton: Skeleton3D, frame: UltraReplayFrame, text: String) -> void:
	var moved := 0
	for i in OLD_NAMES.size():
		var new_name: String = UltraReplayBoneNames.RENAMED.get(OLD_NAMES[i], OLD_NAMES[i])
		var bone := skeleton.find_bone(new_name)
		assert_transform_near(skeleton.get_bone_pose(bone), frame.bone_poses[i], 1e-5, 1e-4, text)
		if not frame.bone_poses[i].is_equal_approx(skeleton.get_bone_rest(bone)):
			moved += 1
	assert_gt(moved, 6, "the frame shown is not the rest pose")


func test_an_old_file_reads_with_the_new_bone_names() -> void:
	var replay := _load().replay
	assert_eq(replay.frame_count(), 29)
	assert_eq(replay.bone_names, _mannequin_names(), "every old name is renamed, in bone order")
	assert_eq(UltraReplayBoneNames.upgraded(PackedStringArray(OLD_NAMES)), replay.bone_names)


func test_other_rigs_names_are_left_as_they_are() -> void:
	# A rig with its own "Head" and "Hand.L" that is not the old mannequin (no "Core").
	var names := PackedStringArray(["Hips", "Head", "Hand.L", "Foot.L"])
	assert_eq(UltraReplayBoneNames.upgraded(names), names)
	var with_core := PackedStringArray(["Core", "Head", "Hand.L"])
	assert_eq(
		UltraReplayBoneNames.upgraded(with_core),
		PackedStringArray(["Hips", "Head", "LeftHand"]),
		"control: the old mannequin's are renamed"
	)


func test_an_old_file_plays_on_the_mannequin() -> void:
	var replay := _load().replay
	var player := _playback_model()
	var playback := UltraReplayPlayback.new()
	playback.player = player
	playback.replay = replay
	add_node(playback)
	playback.seek(SHOWN)
	assert_eq(player.frame, replay.get_frame(SHOWN), "the frame is shown")
	_assert_frame_shown(player.skeleton, replay.get_frame(SHOWN), "mannequin")
	# Control: the names as recorded are none of today's bones.
	var old_bones := UltraReplayBoneNames.skeleton_bones(
		PackedStringArray(OLD_NAMES), player.skeleton
	)
	assert_eq(
		Array(old_bones).count(-1),
		UltraReplayBoneNames.RENAMED.size(),
		"only Neck and Head kept their names"
	)


func test_an_old_file_plays_on_a_model_with_more_bones() -> void:
	var replay := _load().replay
	var player := _playback_model("LeftShoulder")
	player.bone_names = replay.bone_names
	assert_true(player.show_frame(replay.get_frame(SHOWN)), "shown by bone name")
	_assert_frame_shown(player.skeleton, replay.get_frame(SHOWN), "with a shoulder bone")
	# Control: by index, the counts differ and nothing is shown.
	player.bone_names = PackedStringArray()
	assert_false(player.show_frame(replay.get_frame(SHOWN + 1)))


func test_an_old_file_shows_in_the_dock_on_the_mannequin() -> void:
	var dock := add_node(TimelineDock.new()) as TimelineDock
	assert_eq(dock.open_file(ProjectSettings.globalize_path(FIXTURE)), "")
	assert_eq(dock.replay.bone_names, _mannequin_names())
	var preview := ReplayPreview.new()
	preview.model_scene = load(MANNEQUIN_PATH) as PackedScene
	preview.bone_names = dock.replay.bone_names
	add_node(preview)
	var frame := dock.replay.get_frame(SHOWN)
	preview.show_frame(frame)
	var skeleton := preview.find_children("*", "Skeleton3D", true, false)[0] as Skeleton3D
	watch_skeleton(skeleton)
	await advance_skeleton(skeleton)
	for i in OLD_NAMES.size():
		var new_name: String = UltraReplayBoneNames.RENAMED.get(OLD_NAMES[i], OLD_NAMES[i])
		var bone := skeleton.find_bone(new_name)
		var parent := skeleton.get_bone_parent(bone)
		var local := bone_pose(skeleton, new_name)
		if parent >= 0:
			local = bone_pose(skeleton, skeleton.get_bone_name(parent)).affine_inverse() * local
		assert_transform_near(local, frame.bone_poses[i], 1e-4, 1e-3, new_name)
