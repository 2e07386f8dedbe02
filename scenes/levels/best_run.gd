extends RefCounted
## The course's best run: its time, its time at each checkpoint, and its model-only frames (what
## the ghost shows), kept in a replay file between sessions.
##
## The file is an ordinary replay (UltraReplayFile) whose frames hold model data only and whose
## metadata says what it is:
## [codeblock]
## metadata = {"kind": "ultraversal_best_run", "run_time": 55.38, "start_time": 0.0167,
##             "splits": [6.7, 17.7, 36.6, 42.9, 47.3], "scene": "res://scenes/levels/course.tscn"}
## [/codeblock]
## [code]start_time[/code] is the run timer's time at the first frame; frame [i]i[/i] was
## recorded at [code]start_time + i / frame_rate[/code]. [method read] refuses anything else —
## another replay, a missing or damaged file, a frame that does not decode — with the reason,
## and never raises a script error.

const UltraReplay := preload("res://addons/ultraversal/replay/ultra_replay.gd")
const UltraReplayData := preload("res://addons/ultraversal/replay/ultra_replay_data.gd")
const UltraReplayFile := preload("res://addons/ultraversal/replay/ultra_replay_file.gd")
const UltraReplayFrame := preload("res://addons/ultraversal/replay/ultra_replay_frame.gd")
const BestRun := preload("res://scenes/levels/best_run.gd")

## The metadata's [code]kind[/code] of a best-run file.
const KIND := "ultraversal_best_run"
## The longest run kept, seconds (longer files are refused as damaged).
const MAX_SECONDS := 3600.0

## The model-only frames of the run, oldest first.
var replay := UltraReplay.new()
## The run's time, seconds.
var time := INF
## The run timer's time at each checkpoint (NAN where it was not passed), seconds.
var splits := PackedFloat64Array()
## The run timer's time at the first frame, seconds.
var start_time := 0.0


## Reads the best run at [param path]; [code]null[/code] when there is none or it is damaged,
## and then [param problem][0] says why.
static func read(path: String, problem: Array[String]) -> BestRun:
	problem.clear()
	if not FileAccess.file_exists(path):
		problem.append("no best run at %s yet" % path)
		return null
	var loaded := UltraReplayFile.load_file(path)
	if loaded.replay == null:
		problem.append("the best run is damaged: %s" % loaded.error)
		return null
	var data := UltraReplayData.dictionary(loaded.replay.metadata)
	var time := UltraReplayData.number(data.get("run_time"), -1.0)
	var start := UltraReplayData.number(data.get("start_time"), -1.0)
	var why := ""
	if UltraReplayData.text(data.get("kind")) != KIND:
		why = "not a best-run replay"
	elif time <= 0.0 or time > MAX_SECONDS or start < 0.0 or start > time:
		why = "no usable run time"
	elif loaded.replay.frame_count() == 0:
		why = "no frames"
	if not why.is_empty():
		problem.append("the best run at %s is damaged: %s" % [path, why])
		return null
	var best := BestRun.new()
	best.time = time
	best.start_time = start
	for value: Variant in UltraReplayData.array(data.get("splits")):
		best.splits.append(UltraReplayData.number(value, NAN))
	best.replay.frame_rate = loaded.replay.frame_rate
	best.replay.bone_names = loaded.replay.bone_names
	# Decoded once here (every frame checked), so the ghost's frames cost no decoding.
	for i in loaded.replay.frame_count():
		var frame := loaded.replay.get_frame(i)
		if frame == null or not frame.has_model:
			var reason := loaded.replay.last_error if frame == null else "frame %d has no pose" % i
			problem.append("the best run at %s is damaged: %s" % [path, reason])
			return null
		best.replay.push_frame(frame)
	return best


## Writes the run to [param path]; returns the engine error code.
func save(path: String) -> Error:
	replay.metadata = {
		"kind": KIND,
		"run_time": time,
		"start_time": start_time,
		"splits": Array(splits).map(func(t: float) -> Variant: return null if is_nan(t) else t),
		"scene": "res://scenes/levels/course.tscn",
	}
	return UltraReplayFile.save(replay, path)


## Whether a run of [param seconds] beats this one.
func beaten_by(seconds: float) -> bool:
	return is_finite(seconds) and seconds > 0.0 and seconds < time


## The split at checkpoint [param index] of a run that passed it at [param seconds]: how much
## sooner (negative) or later than this run, seconds; NAN when this run has no time there.
func split_at(index: int, seconds: float) -> float:
	if index < 0 or index >= splits.size() or is_nan(splits[index]):
		return NAN
	return seconds - splits[index]


## A copy of [param frame]'s model data only (the pose is shared: a recorded frame is read,
## never changed).
static func model_frame(frame: UltraReplayFrame) -> UltraReplayFrame:
	var copy := UltraReplayFrame.new()
	copy.has_model = frame.has_model
	copy.position = frame.position
	copy.model_transform = frame.model_transform
	copy.bone_poses = frame.bone_poses
	copy.camera_transform = frame.camera_transform
	copy.camera_fov = frame.camera_fov
	return copy


## A split as the HUD shows it: [code]"−0.42 s ahead"[/code], [code]"+0.31 s behind"[/code],
## [code]"even"[/code] (within 5 ms), [code]""[/code] for NAN.
static func split_text(delta: float) -> String:
	if is_nan(delta):
		return ""
	if absf(delta) < 0.005:
		return "even"
	if delta < 0.0:
		return "−%.2f s ahead" % -delta
	return "+%.2f s behind" % delta
