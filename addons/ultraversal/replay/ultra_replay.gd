extends RefCounted
## A recording: frames at a fixed rate, optionally bounded to the last [member capacity] frames.
##
## With a capacity (the debug replay's ring buffer: 1800 frames, 30 s at 60 Hz) pushing a frame
## past it drops the oldest, so memory stays bounded however long the game runs. Frames are kept
## as they were recorded (exact); UltraReplayFile writes and reads them. A loaded replay keeps
## its frames encoded and decodes one when it is asked for ([method get_frame]), so a 30-minute
## file loads in a fraction of a second and any frame is a seek away.

const UltraReplay := preload("res://addons/ultraversal/replay/ultra_replay.gd")
const UltraReplayFrame := preload("res://addons/ultraversal/replay/ultra_replay_frame.gd")
const UltraRerunTrack := preload("res://addons/ultraversal/replay/ultra_rerun_track.gd")

## Why a replay without [member rerun] cannot be re-run.
const NO_RERUN := "it holds no re-run data (recorded without one)"

## Frames per second the replay was recorded at.
var frame_rate := 60.0
## The recorded skeleton's bone names, by bone index (what the bone poses refer to).
var bone_names: PackedStringArray = PackedStringArray()
## Free-form plain data about the recording (scene, date, game version, …).
var metadata: Dictionary = {}
## The most frames kept (0: unbounded). Set before recording.
var capacity := 0:
	set(value):
		capacity = maxi(value, 0)
		_trim()
## Frames dropped from the front by the capacity so far.
var dropped_frames := 0
## What a re-run needs (the scene, the start, every frame's input and fingerprint from the
## scene's start), or [code]null[/code] when it cannot be re-run ([member rerun_unavailable]).
var rerun: UltraRerunTrack
## Why the replay cannot be re-run ("" when [member rerun] is set).
var rerun_unavailable := NO_RERUN
## The last decoding problem of [method get_frame] ("" when none).
var last_error := ""

## Frames oldest-first in ring order: UltraReplayFrames, or encoded records (PackedByteArray)
## decoded on demand.
var _frames: Array = []
## Ring storage start (index of the oldest frame in [member _frames]) when bounded and full.
var _start := 0
## The last frame decoded from a record, and that record: showing a frame asks for it several
## times (playback, overlay, drawing while paused), and it is decoded once.
var _decoded_record := PackedByteArray()
var _decoded_frame: UltraReplayFrame


## The number of frames held.
func frame_count() -> int:
	return _frames.size()


## The replay's length in seconds.
func duration() -> float:
	return frame_count() / frame_rate if frame_rate > 0.0 else 0.0


## Appends [param frame]; with a capacity, drops the oldest frame when full.
func push_frame(frame: UltraReplayFrame) -> void:
	_push(frame)


## Appends an encoded frame record (decoded when read); used by UltraReplayFile.
func push_record(record: PackedByteArray) -> void:
	_push(record)


func _push(frame: Variant) -> void:
	if capacity > 0 and _frames.size() >= capacity:
		_frames[_start] = frame
		_start = (_start + 1) % capacity
		dropped_frames += 1
		return
	_frames.append(frame)


## The frame at [param index] (0: the oldest held), or [code]null[/code] out of range or when an
## encoded frame does not decode (then [member last_error] says why). Asking for the same encoded
## frame again returns the same decoded frame (read it, do not change it).
func get_frame(index: int) -> UltraReplayFrame:
	if index < 0 or index >= _frames.size():
		return null
	var slot := (_start + index) % _frames.size()
	var entry: Variant = _frames[slot]
	if entry is UltraReplayFrame:
		return entry as UltraReplayFrame
	var record := entry as PackedByteArray
	if _decoded_frame != null and record == _decoded_record:
		return _decoded_frame
	var error: Array[String] = []
	var frame := UltraReplayFrame.decode(record, error)
	if frame == null:
		last_error = "frame %d: %s" % [index, error[0] if not error.is_empty() else "invalid"]
	else:
		_decoded_record = record
		_decoded_frame = frame
	return frame


## Every frame, oldest first, decoded (a new array; the frames are shared). Frames that do not
## decode are left out.
func frames() -> Array[UltraReplayFrame]:
	var ordered: Array[UltraReplayFrame] = []
	for i in _frames.size():
		var frame := get_frame(i)
		if frame != null:
			ordered.append(frame)
	return ordered


## The encoded record of the frame at [param index] (what a file holds).
func get_record(index: int) -> PackedByteArray:
	if index < 0 or index >= _frames.size():
		return PackedByteArray()
	var entry: Variant = _frames[(_start + index) % _frames.size()]
	if entry is PackedByteArray:
		return entry as PackedByteArray
	return (entry as UltraReplayFrame).encode()


## Forgets every frame (keeps the rate, bone names and capacity).
func clear() -> void:
	_frames.clear()
	_start = 0
	dropped_frames = 0


## An unbounded copy holding the same frames, oldest first (what saving the ring buffer writes).
func snapshot() -> UltraReplay:
	var copy := UltraReplay.new()
	copy.frame_rate = frame_rate
	copy.bone_names = bone_names.duplicate()
	copy.metadata = metadata.duplicate(true)
	copy.rerun = rerun.duplicate_track() if rerun != null else null
	copy.rerun_unavailable = rerun_unavailable
	copy._frames = _ordered_entries()
	return copy


func _trim() -> void:
	if capacity == 0 or _frames.size() <= capacity:
		if _start != 0:
			_frames = _ordered_entries()
			_start = 0
		return
	var ordered := _ordered_entries()
	dropped_frames += ordered.size() - capacity
	_frames = ordered.slice(ordered.size() - capacity)
	_start = 0


func _ordered_entries() -> Array:
	var ordered: Array = []
	ordered.resize(_frames.size())
	for i in _frames.size():
		ordered[i] = _frames[(_start + i) % _frames.size()]
	return ordered
