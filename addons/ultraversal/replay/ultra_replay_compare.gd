extends RefCounted
## Two replays side by side, computed without any UI: frames aligned by index, how far apart the
## bodies are on each frame, the first frame where the runs part, and what differs on a frame.
##
## The editor's Replay dock draws it (a second state band, the deviation strip, the first
## divergence) and lists [method differences] of the selected frame; the tests check it
## directly. Run [i]A[/i] is the first replay (the one opened), run [i]B[/i] the second (a file
## opened with "Compare with…", or a re-run).
## [codeblock]
## var comparison := UltraReplayCompare.compare(recorded, rerun)
## if comparison.first_divergence >= 0:
##     print("the runs part at frame %d" % comparison.first_divergence)
## for difference in comparison.differences(comparison.first_divergence):
##     print(difference.text())   # "cast vault_height: passed → failed"
## [/codeblock]
## Frame [i]i[/i] of one run is compared with frame [i]i[/i] of the other: a re-run starts on the
## recording's first frame and steps the same 60 Hz frames. Two runs [i]diverge[/i] on the first
## frame whose body positions are more than [member tolerance] apart or whose states differ;
## frames past the shorter run's end count as diverged. A frame's position is its model data's
## ([member UltraReplayFrame.position]) when it has some, else its debug data's
## [code]player["position"][/code]; a value a frame lacks or holds as something odd (a file can
## hold anything) reads as missing, never as an error (UltraReplayData).

const UltraReplay := preload("res://addons/ultraversal/replay/ultra_replay.gd")
const UltraReplayCompare := preload("res://addons/ultraversal/replay/ultra_replay_compare.gd")
const UltraReplayData := preload("res://addons/ultraversal/replay/ultra_replay_data.gd")
const UltraReplayFrame := preload("res://addons/ultraversal/replay/ultra_replay_frame.gd")

## The default distance, metres, two positions may differ by and still count as the same.
const DEFAULT_TOLERANCE := 1e-4
## The least speed difference, m/s, listed as a velocity difference.
const VELOCITY_TOLERANCE := 1e-3
## The debug key of a frame's state (as the recorder writes it).
const STATE_KEY := "state"


## One value that differs between the runs on a frame.
class Difference:
	extends RefCounted
	## What differs: [code]"state"[/code], [code]"cast"[/code], [code]"velocity"[/code],
	## [code]"position"[/code] or [code]"frame"[/code] (one run has no such frame).
	var kind := ""
	## Which value (the cast's id; empty for the others).
	var label := ""
	## Run A's value, as text.
	var a := ""
	## Run B's value, as text.
	var b := ""

	func _init(p_kind: String, p_label: String, p_a: String, p_b: String) -> void:
		kind = p_kind
		label = p_label
		a = p_a
		b = p_b

	## One line for the dock, e.g. [code]"cast vault_height: passed → failed"[/code].
	func text() -> String:
		var what := kind if label.is_empty() else "%s %s" % [kind, label]
		return "%s: %s → %s" % [what, a, b]


## Run A (the first replay).
var replay_a: UltraReplay
## Run B (the second replay).
var replay_b: UltraReplay
## Frames on the timeline: the longer run's.
var frame_count := 0
## Frames both runs have (the deviation is known for these).
var common_frames := 0
## Metres positions may differ by and still count as the same.
var tolerance := DEFAULT_TOLERANCE
## Distance between the bodies on each common frame, metres (−1 where a frame has no position).
var deviation := PackedFloat32Array()
## The largest [member deviation], metres.
var max_deviation := 0.0
## The first frame where the runs part (see the class doc), or −1 when they never do.
var first_divergence := -1
## Each frame's state in run A and in run B (empty where the frame has none).
var states_a := PackedStringArray()
## See [member states_a].
var states_b := PackedStringArray()


## Compares [param a] with [param b], frame by frame; positions closer than
## [param position_tolerance] metres count as the same.
static func compare(
	a: UltraReplay, b: UltraReplay, position_tolerance: float = DEFAULT_TOLERANCE
) -> UltraReplayCompare:
	var result := UltraReplayCompare.new()
	result.replay_a = a
	result.replay_b = b
	result.tolerance = maxf(position_tolerance, 0.0) if is_finite(position_tolerance) else 0.0
	var count_a := 0 if a == null else a.frame_count()
	var count_b := 0 if b == null else b.frame_count()
	result.frame_count = maxi(count_a, count_b)
	result.common_frames = mini(count_a, count_b)
	result.deviation.resize(result.common_frames)
	result.states_a.resize(count_a)
	result.states_b.resize(count_b)
	for i in result.frame_count:
		var frame_a := a.get_frame(i) if i < count_a else null
		var frame_b := b.get_frame(i) if i < count_b else null
		if i < count_a:
			result.states_a[i] = state_of(frame_a)
		if i < count_b:
			result.states_b[i] = state_of(frame_b)
		if i >= result.common_frames:
			if result.first_divergence < 0:
				result.first_divergence = i
			continue
		var distance := -1.0
		var at_a: Variant = position_of(frame_a)
		var at_b: Variant = position_of(frame_b)
		if at_a != null and at_b != null:
			distance = (at_a as Vector3).distance_to(at_b as Vector3)
			result.max_deviation = maxf(result.max_deviation, distance)
		result.deviation[i] = distance
		if result.first_divergence < 0:
			var apart := distance > result.tolerance or (at_a == null) != (at_b == null)
			if apart or result.states_a[i] != result.states_b[i]:
				result.first_divergence = i
	return result


## Whether the runs never part (same length, every frame within [member tolerance], same states).
func identical() -> bool:
	return first_divergence < 0


## The deviation of [param frame], metres (−1 outside the common frames or without positions).
func deviation_at(frame: int) -> float:
	return deviation[frame] if frame >= 0 and frame < deviation.size() else -1.0


## What differs on [param frame]: the state, every cast (by id) that passed in one run and
## failed in the other or was made in one run only, the velocity (when the speeds differ by more
## than [constant VELOCITY_TOLERANCE] m/s), and the position (beyond [member tolerance]).
## A frame only one run has is one [code]"frame"[/code] difference.
func differences(frame: int) -> Array[Difference]:
	var found: Array[Difference] = []
	if frame < 0 or frame >= frame_count:
		return found
	var frame_a := replay_a.get_frame(frame) if frame < replay_a.frame_count() else null
	var frame_b := replay_b.get_frame(frame) if frame < replay_b.frame_count() else null
	if frame_a == null or frame_b == null:
		found.append(
			Difference.new(
				"frame",
				"",
				"present" if frame_a != null else "none",
				"present" if frame_b != null else "none"
			)
		)
		return found
	var state_a := state_of(frame_a)
	var state_b := state_of(frame_b)
	if state_a != state_b:
		found.append(Difference.new("state", "", state_a, state_b))
	found.append_array(cast_differences(frame_a, frame_b))
	var velocity_a: Variant = vector_entry(frame_a, "velocity")
	var velocity_b: Variant = vector_entry(frame_b, "velocity")
	if velocity_a != null and velocity_b != null:
		if (velocity_a as Vector3).distance_to(velocity_b as Vector3) > VELOCITY_TOLERANCE:
			found.append(
				Difference.new("velocity", "", _vector_text(velocity_a), _vector_text(velocity_b))
			)
	var at_a: Variant = position_of(frame_a)
	var at_b: Variant = position_of(frame_b)
	if at_a != null and at_b != null:
		if (at_a as Vector3).distance_to(at_b as Vector3) > tolerance:
			found.append(Difference.new("position", "", _vector_text(at_a), _vector_text(at_b)))
	return found


## The casts of [param frame_a] and [param frame_b] (matched by their [code]id[/code]) that
## passed in one and failed in the other (first, in the order of their ids), then those made in
## one only ("passed", "failed", "not made"). A cast's result is its [code]success[/code] flag.
static func cast_differences(
	frame_a: UltraReplayFrame, frame_b: UltraReplayFrame
) -> Array[Difference]:
	var found: Array[Difference] = []
	var casts_a := cast_results(frame_a)
	var casts_b := cast_results(frame_b)
	var ids: Array[String] = []
	for id: String in casts_a:
		ids.append(id)
	for id: String in casts_b:
		if not casts_a.has(id):
			ids.append(id)
	ids.sort()
	var made_in_one: Array[Difference] = []
	for id in ids:
		var result_a := _result_text(casts_a.get(id))
		var result_b := _result_text(casts_b.get(id))
		if result_a == result_b:
			continue
		var difference := Difference.new("cast", id, result_a, result_b)
		if casts_a.has(id) and casts_b.has(id):
			found.append(difference)
		else:
			made_in_one.append(difference)
	found.append_array(made_in_one)
	return found


## Each cast of [param frame] by id → whether it succeeded (a cast without an id is skipped; of
## casts sharing an id, one that succeeded wins).
static func cast_results(frame: UltraReplayFrame) -> Dictionary[String, bool]:
	var results: Dictionary[String, bool] = {}
	if frame == null:
		return results
	for cast: Variant in UltraReplayData.array(frame.player.get("casts")):
		var data := UltraReplayData.dictionary(cast)
		var id := UltraReplayData.text(data.get("id"))
		if id.is_empty():
			continue
		results[id] = results.get(id, false) or UltraReplayData.flag(data.get("success"))
	return results


## [param frame]'s state ("" when it has none).
static func state_of(frame: UltraReplayFrame) -> String:
	if frame == null:
		return ""
	return UltraReplayData.text(frame.player_value(STATE_KEY))


## [param frame]'s body position (see the class doc), or [code]null[/code] when it has none.
static func position_of(frame: UltraReplayFrame) -> Variant:
	if frame == null:
		return null
	if frame.has_model:
		return frame.position
	return vector_entry(frame, "position")


## The vector [param frame]'s player data holds at [param key], or [code]null[/code].
static func vector_entry(frame: UltraReplayFrame, key: String) -> Variant:
	var value: Variant = frame.player_value(key)
	var missing := Vector3(INF, INF, INF)
	var v := UltraReplayData.vector3(value, missing)
	return null if v == missing else v


static func _result_text(passed: Variant) -> String:
	if passed == null:
		return "not made"
	return "passed" if (passed as bool) else "failed"


static func _vector_text(v: Variant) -> String:
	var vector := v as Vector3
	return "(%.3f, %.3f, %.3f)" % [vector.x, vector.y, vector.z]
