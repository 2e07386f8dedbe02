extends AnimTest
## Playback: a recorded mannequin's poses come back on a model-only copy — exactly from memory,
## within the file format's tolerance from disk — and the playback controls behave.

const UltraReplayFile := preload("res://addons/ultraversal/replay/ultra_replay_file.gd")
const UltraReplayFrame := preload("res://addons/ultraversal/replay/ultra_replay_frame.gd")
const MANNEQUIN := "res://scenes/mannequin/mannequin.tscn"

var live: UltraPlayerModel
var recorder: UltraReplayRecorder
## Every bone's final global pose at each recorded frame, captured from the live skeleton.
var live_poses: Array[Array] = []


func before_each() -> void:
	super()
	live_poses.clear()
	live = add_mannequin()
	recorder = UltraReplayRecorder.new()
	recorder.entity = live
	recorder.skeleton = live.skeleton
	recorder.recording = false
	add_node(recorder)


## Poses the live mannequin for [param frames] frames and records each final pose.
func _record(frames: int) -> void:
	for f in frames:
		live.torso.core_y_offset = -0.02 * f
		live.torso.core_tilt = 0.05 * f
		live.torso.spine_twist = 0.03 * f
		live.left_arm.target_position = Vector3(-0.35, 1.0 + 0.02 * f, -0.2)
		await advance(live)
		var poses: Array[Transform3D] = []
		for bone in live.skeleton.get_bone_count():
			poses.append(bone_pose(live.skeleton, live.skeleton.get_bone_name(bone)))
		live_poses.append(poses)
		recorder.record_frame()


func _playback_copy() -> UltraReplayPlayer:
	var player := UltraReplayPlayer.new()
	var model := (load(MANNEQUIN) as PackedScene).instantiate() as UltraPlayerModel
	player.add_child(model)
	player.skeleton = model.skeleton
	add_node(player)
	return player


func _assert_pose_reproduced(player: UltraReplayPlayer, frame: int, tolerance: float) -> void:
	var skeleton := player.skeleton
	var expected: Array = live_poses[frame]
	for bone in skeleton.get_bone_count():
		var shown := skeleton.get_bone_global_pose(bone)
		var recorded := expected[bone] as Transform3D
		assert_vector3_near(
			shown.origin, recorded.origin, tolerance, "frame %d bone %d" % [frame, bone]
		)
		assert_quaternion_near(
			shown.basis.get_rotation_quaternion(),
			recorded.basis.get_rotation_quaternion(),
			deg_to_rad(0.01),
			"frame %d bone %d" % [frame, bone]
		)


func test_a_recorded_frame_plays_back_the_same_pose_from_memory() -> void:
	await _record(5)
	var player := _playback_copy()
	await get_tree().process_frame
	for f in 5:
		assert_true(player.show_frame(recorder.replay.get_frame(f)))
		_assert_pose_reproduced(player, f, 1e-5)


func test_a_recorded_frame_plays_back_from_a_file_within_the_documented_tolerance() -> void:
	await _record(4)
	var path := "user://test_playback.uvreplay"
	assert_eq(UltraReplayFile.save(recorder.replay, path), OK)
	var loaded := UltraReplayFile.load_file(path).replay
	DirAccess.remove_absolute(path)
	assert_not_null(loaded)
	var player := _playback_copy()
	await get_tree().process_frame
	for f in 4:
		assert_true(player.show_frame(loaded.get_frame(f)))
		_assert_pose_reproduced(player, f, 1e-4)


func test_playback_advances_pauses_at_the_end_and_returns_to_the_start() -> void:
	await _record(3)
	var playback := UltraReplayPlayback.new()
	playback.player = _playback_copy()
	add_node(playback)
	playback.replay = recorder.replay
	watch_signals(playback)
	playback.play()
	await step_physics(2)
	assert_eq(playback.current_frame, 2)
	await step_physics(1)
	assert_false(playback.playing, "paused at the end")
	assert_eq(playback.current_frame, 0, "back to the start")
	assert_signal_emitted(playback, "finished")


func test_seek_and_step_clamp_to_the_replay() -> void:
	await _record(3)
	var playback := UltraReplayPlayback.new()
	add_node(playback)
	playback.replay = recorder.replay
	playback.seek(99)
	assert_eq(playback.current_frame, 2)
	playback.step(-5)
	assert_eq(playback.current_frame, 0)
	playback.seek_time(1.0 / 60.0)
	assert_eq(playback.current_frame, 1)
	playback.seek_time(NAN)
	assert_eq(playback.current_frame, 1, "a NaN time changes nothing")


func test_a_frame_for_another_skeleton_moves_nothing() -> void:
	await _record(1)
	var player := _playback_copy()
	var frame := recorder.replay.get_frame(0)
	frame.bone_poses.pop_back()
	var before := player.global_position
	assert_false(player.show_frame(frame))
	assert_eq(player.global_position, before)


func test_the_pov_camera_takes_the_recorded_view() -> void:
	var camera := UltraReplayCamera.new()
	add_node(camera)
	var frame := UltraReplayFrame.new()
	frame.camera_transform = Transform3D(Basis(Vector3.UP, 0.7), Vector3(1, 2, 3))
	frame.camera_fov = 55.0
	camera.mode = UltraReplayCamera.Mode.POV
	camera.follow_frame(frame)
	await get_tree().process_frame
	assert_transform_near(camera.global_transform, frame.camera_transform, 1e-5, 1e-5)
	assert_almost_eq(camera.fov, 55.0, 1e-4)
	camera.cycle_mode()
	assert_eq(camera.mode_name(), "Orbit")


func test_the_bar_shows_time_and_frame_and_copies_errors() -> void:
	await _record(3)
	recorder.replay.get_frame(1).game = {"errors": ["vault refused"]}
	var playback := UltraReplayPlayback.new()
	add_node(playback)
	playback.replay = recorder.replay
	var camera := UltraReplayCamera.new()
	add_node(camera)
	var bar := UltraReplayUI.new()
	add_node(bar)
	bar.setup(playback, camera)
	playback.seek(2)
	assert_eq(UltraReplayUI.format_time(75.5), "1:15.50")
	assert_true(bar.copy_errors().contains("[frame 1, 0:00.02] vault refused"))
