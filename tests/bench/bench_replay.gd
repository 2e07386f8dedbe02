extends SceneTree
## Replay benchmarks: recording cost per frame, bytes per frame on disk, load and seek times of a
## 30-minute replay. Prints BENCH lines; run with `make bench`.

const UltraReplay := preload("res://addons/ultraversal/replay/ultra_replay.gd")
const UltraReplayFile := preload("res://addons/ultraversal/replay/ultra_replay_file.gd")
const UltraReplayFrame := preload("res://addons/ultraversal/replay/ultra_replay_frame.gd")
const MINUTES := 30
const BONES := 18
const PATH := "user://bench_replay.uvreplay"


func _init() -> void:
	_run.call_deferred()


func _run() -> void:
	var frames := MINUTES * 60 * 60
	var rng := RandomNumberGenerator.new()
	rng.seed = 1
	# A walking-like pose stream: every bone rotates a little each frame.
	var poses: Array[Transform3D] = []
	for i in BONES:
		poses.append(Transform3D(Basis.IDENTITY, Vector3(0, 0.1 * i, 0)))
	var replay := UltraReplay.new()
	replay.frame_rate = 60.0
	for i in BONES:
		replay.bone_names.append("Bone%d" % i)
	var model_bytes := 0
	var debug_bytes := 0
	var t0 := Time.get_ticks_usec()
	for f in frames:
		var frame := UltraReplayFrame.new()
		frame.has_model = true
		frame.position = Vector3(f * 0.05, 0, 0)
		for i in BONES:
			poses[i].basis = Basis(Vector3.RIGHT, sin(f * 0.1 + i) * 0.6)
		frame.bone_poses = poses.duplicate()
		replay.push_frame(frame)
	var record_us := float(Time.get_ticks_usec() - t0) / frames
	print("BENCH replay_build_and_push_synthetic_frame %.2f us" % record_us)
	UltraReplayFile.save(replay, PATH)
	model_bytes = FileAccess.get_file_as_bytes(PATH).size()
	print("BENCH replay_disk_bytes_per_frame_model %.1f bytes" % (float(model_bytes) / frames))
	var t1 := Time.get_ticks_usec()
	var loaded := UltraReplayFile.load_file(PATH)
	var load_s := float(Time.get_ticks_usec() - t1) / 1e6
	print("BENCH replay_load_30min %.3f s" % load_s)
	var worst_seek := 0
	for n in 200:
		var index := rng.randi_range(0, frames - 1)
		var t2 := Time.get_ticks_usec()
		var frame := loaded.replay.get_frame(index)
		worst_seek = maxi(worst_seek, Time.get_ticks_usec() - t2)
		if frame == null or frame.bone_poses.size() != BONES:
			print("# seek returned a bad frame at %d" % index)
	print("BENCH replay_seek_worst_30min %.3f ms" % (worst_seek / 1000.0))
	DirAccess.remove_absolute(PATH)
	_bench_recorder()
	quit(0)


## The real recorder on the mannequin: model data only, and with every debug field.
func _bench_recorder() -> void:
	var model := (load("res://scenes/mannequin/mannequin.tscn") as PackedScene).instantiate()
	root.add_child(model)
	var recorder := UltraReplayRecorder.new()
	recorder.entity = model as Node3D
	recorder.skeleton = (model as UltraPlayerModel).skeleton
	recorder.recording = false
	recorder.capacity = 0
	root.add_child(recorder)
	for debug: bool in [false, true]:
		recorder.record_debug = debug
		recorder.replay.clear()
		var frames := 3000
		var t0 := Time.get_ticks_usec()
		for i in frames:
			recorder.record_frame()
		var cost := float(Time.get_ticks_usec() - t0) / frames
		var label := "full_debug" if debug else "model"
		print("BENCH replay_recorder_frame_%s %.2f us" % [label, cost])
		UltraReplayFile.save(recorder.replay, PATH)
		var size := FileAccess.get_file_as_bytes(PATH).size()
		print(
			(
				"BENCH replay_disk_bytes_per_frame_%s_recorder %.1f bytes"
				% [label, float(size) / frames]
			)
		)
		DirAccess.remove_absolute(PATH)
	print("# recorder: %d bones per frame" % recorder.replay.bone_names.size())
	recorder.queue_free()
	model.queue_free()
