extends ProjectTest
## UltraReplayRecorder on tutorial 01's capsule: what a frame holds, the ring bound, saving.

const UltraErrorLog := preload("res://addons/ultraversal/replay/ultra_error_log.gd")
const UltraReplayFile := preload("res://addons/ultraversal/replay/ultra_replay_file.gd")
const UltraReplayFrame := preload("res://addons/ultraversal/replay/ultra_replay_frame.gd")
const UltraTimelineModel := preload("res://addons/ultraversal/replay/ultra_timeline_model.gd")
const SCENE := "res://tutorials/01_state_machine/state_machine_tutorial.tscn"

var level: Node3D
var recorder: UltraReplayRecorder


func before_each() -> void:
	super()
	level = add_scene(SCENE) as Node3D
	recorder = UltraReplayRecorder.new()
	recorder.entity = level.get_node("%Capsule") as Node3D
	recorder.replay_directory = "user://test_recorder"
	level.add_child(recorder)


func after_each() -> void:
	var files := (
		DirAccess.get_files_at("user://test_recorder")
		if DirAccess.dir_exists_absolute("user://test_recorder")
		else PackedStringArray()
	)
	for file in files:
		DirAccess.remove_absolute("user://test_recorder".path_join(file))
	super()


func test_every_physics_frame_is_recorded_after_the_frames_logic() -> void:
	var before := recorder.replay.frame_count()
	await step_physics(10)
	assert_eq(recorder.replay.frame_count() - before, 10)
	hold(&"move_forward")
	await step_physics(3)
	var last := recorder.replay.get_frame(recorder.replay.frame_count() - 1)
	assert_eq(last.player["state"], "Moving", "the switch of that frame is already in it")
	assert_has(last.game["actions"], "move_forward")
	assert_has(last.player["abilities"], "Jump")
	assert_eq(last.player["switch_initiator"], "Idling")
	var position: Array = last.player["position"]
	var capsule := recorder.entity
	assert_almost_eq(position[2] as float, capsule.global_position.z, 1e-5)
	assert_eq(last.position, capsule.global_position)


func test_held_actions_are_read_each_frame_for_every_recorder() -> void:
	var second := UltraReplayRecorder.new()
	second.entity = recorder.entity
	level.add_child(second)
	hold(&"jump")
	await step_physics(1)
	var one := recorder.replay.get_frame(recorder.replay.frame_count() - 1)
	var two := second.replay.get_frame(second.replay.frame_count() - 1)
	assert_has(one.game["actions"], "jump")
	assert_eq(two.game["actions"], one.game["actions"], "both recorders see the same input")
	release(&"jump")
	await step_physics(1)
	one = recorder.replay.get_frame(recorder.replay.frame_count() - 1)
	assert_false((one.game["actions"] as Array).has("jump"), "released: gone the next frame")


func test_the_ring_buffer_keeps_only_the_last_frames() -> void:
	recorder.capacity = 12
	await step_physics(40)
	assert_eq(recorder.replay.frame_count(), 12)
	var first := recorder.replay.get_frame(0).game["physics_frame"] as int
	var last := recorder.replay.get_frame(11).game["physics_frame"] as int
	assert_eq(last - first, 11, "consecutive, newest kept")


func test_pausing_recording_stops_frames() -> void:
	await step_physics(5)
	recorder.recording = false
	var paused_at := recorder.replay.frame_count()
	await step_physics(5)
	assert_eq(recorder.replay.frame_count(), paused_at)
	recorder.recording = true
	await step_physics(2)
	assert_eq(recorder.replay.frame_count(), paused_at + 2)


func test_errors_logged_during_a_frame_land_in_that_frame() -> void:
	await step_physics(2)
	UltraErrorLog.install()._log_error(
		"f", "res://x.gd", 3, "", "vault refused", false, Logger.ERROR_TYPE_ERROR, []
	)
	await step_physics(1)
	var last := recorder.replay.get_frame(recorder.replay.frame_count() - 1)
	var errors: Array = last.game["errors"]
	assert_eq(errors.size(), 1)
	assert_true(str(errors[0]).begins_with("vault refused"))
	await step_physics(1)
	last = recorder.replay.get_frame(recorder.replay.frame_count() - 1)
	assert_eq((last.game["errors"] as Array).size(), 0, "only in the frame it happened")


func test_saving_writes_a_file_that_loads_back() -> void:
	await step_physics(1)  # one frame standing still first: the recording starts Idling
	hold(&"move_forward")
	await step_physics(20)
	var recorded := recorder.replay.frame_count()
	var path := recorder.save_replay()
	assert_true(path.ends_with(".uvreplay"), path)
	var result := UltraReplayFile.load_file(path)
	assert_eq(result.error, "")
	assert_eq(result.replay.frame_count(), recorded)
	assert_eq(result.replay.metadata["entity"], "Capsule")
	var model := UltraTimelineModel.from_replay(result.replay)
	assert_eq(model.state_spans[0].label, "Idling")
	assert_eq(model.state_spans[1].label, "Moving")


func test_a_cast_record_plain_data_is_its_dictionary_made_plain() -> void:
	var ray := UltraCastRecord.ray(
		"ray", Vector3(1, 2, 3), Vector3(1, -2, 3), true, Vector3(1, 0, 3), Vector3.UP, true
	)
	assert_eq(ray.to_plain(), UltraReplayFrame.plain(ray.to_dictionary()))
	var motion := UltraCastRecord.new()
	motion.kind = UltraCastRecord.Kind.MOTION
	motion.id = "motion"
	var box := BoxShape3D.new()
	box.size = Vector3(0.5, 1.0, 0.25)
	motion.shape = box
	motion.transform = Transform3D(Basis(Vector3.UP, 0.4), Vector3(0, 1, 0))
	motion.motion = Vector3(0, 0, -2)
	motion.safe_fraction = 0.25
	motion.unsafe_fraction = 0.5
	assert_eq(motion.to_plain(), UltraReplayFrame.plain(motion.to_dictionary()))


func test_recorded_colliders_follow_an_edited_shape() -> void:
	var body := CharacterBody3D.new()
	var sphere := SphereShape3D.new()
	sphere.radius = 0.25
	var owner_id := body.create_shape_owner(body)
	body.shape_owner_add_shape(owner_id, sphere)
	level.add_child(body)
	var first: Array = recorder._colliders(body)
	assert_eq((first[0] as Dictionary)["shape"]["radius"], 0.25)
	sphere.radius = 0.5
	var second: Array = recorder._colliders(body)
	assert_eq((second[0] as Dictionary)["shape"]["radius"], 0.5, "the description is redone")
	assert_eq((first[0] as Dictionary)["shape"]["radius"], 0.25, "earlier frames keep theirs")
