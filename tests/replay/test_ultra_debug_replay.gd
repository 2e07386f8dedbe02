extends ProjectTest
## The F5 debug replay on tutorial 01: playback freezes the game, plays the ring buffer, and hands
## the game back with an empty buffer that records again.

const SCENE := "res://tutorials/01_state_machine/state_machine_tutorial.tscn"
const MANNEQUIN := preload("res://scenes/mannequin/mannequin.tscn")

var level: Node3D
var recorder: UltraReplayRecorder
var debug_replay: UltraDebugReplay


func before_each() -> void:
	super()
	level = add_scene(SCENE) as Node3D
	recorder = UltraReplayRecorder.new()
	recorder.entity = level.get_node("%Capsule") as Node3D
	level.add_child(recorder)
	debug_replay = UltraDebugReplay.new()
	debug_replay.recorder = recorder
	debug_replay.model_scene = MANNEQUIN
	level.add_child(debug_replay)


func after_each() -> void:
	debug_replay.stop_playback()
	get_tree().paused = false
	super()


func test_playback_freezes_the_game_and_plays_the_recorded_frames() -> void:
	hold(&"move_forward")
	await step_physics(30)
	release(&"move_forward")
	var recorded := recorder.replay.frame_count()
	assert_true(debug_replay.start_playback())
	assert_true(get_tree().paused, "the live scene is frozen")
	assert_eq(recorder.replay.frame_count(), 0, "the buffer is handed to playback and cleared")
	assert_eq(debug_replay.playback.frame_count(), recorded)
	var capsule := recorder.entity
	var frozen_at := capsule.global_position
	await step_physics(10)
	assert_eq(capsule.global_position, frozen_at, "the capsule does not move meanwhile")
	assert_gt(debug_replay.playback.current_frame, 5, "playback advances while paused")
	assert_eq(recorder.replay.frame_count(), 0, "nothing recorded during playback")


func test_leaving_playback_resumes_the_game_and_recording() -> void:
	await step_physics(10)
	debug_replay.start_playback()
	debug_replay.stop_playback()
	assert_false(get_tree().paused)
	assert_false(debug_replay.is_playing_back())
	await step_physics(3)
	assert_eq(recorder.replay.frame_count(), 3, "recording again from nothing")


func test_leaving_playback_by_its_key_mid_frame_logs_no_error() -> void:
	await step_physics(10)
	debug_replay.start_playback()
	await step_physics(3)
	# F5 arrives as an input event, before the playback's own physics step of that frame.
	var key := InputEventAction.new()
	key.action = UltraInputActions.DEBUG_REPLAY
	key.pressed = true
	Input.parse_input_event(key)
	key = key.duplicate() as InputEventAction
	key.pressed = false
	Input.parse_input_event(key)
	await step_physics(3)
	assert_false(debug_replay.is_playing_back(), "F5 left the replay")
	assert_eq(Array(logged_errors()), [], "no handler ran on the freed playback's parts")


func test_the_playback_bar_toggles_the_overlay() -> void:
	await step_physics(5)
	debug_replay.start_playback()
	assert_false(debug_replay.overlay.visible)
	debug_replay.ui.debug_option_toggled.emit(UltraReplayUI.DebugOption.OVERLAY, true)
	assert_true(debug_replay.overlay.visible)
	assert_not_null(debug_replay.overlay.frame)


func test_nothing_recorded_means_no_playback() -> void:
	recorder.recording = false
	recorder.replay.clear()
	assert_false(debug_replay.start_playback())
	assert_false(get_tree().paused)
