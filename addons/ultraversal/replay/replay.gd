class_name UltraReplay
extends RefCounted
## A recording: frames at a fixed rate, optionally bounded to the last [member capacity] frames.
##
## With a capacity (the debug replay's ring buffer: 1800 frames, 30 s at 60 Hz) pushing a frame
## past it drops the oldest, so memory stays bounded however long the game runs. Frames are kept
## as they were recorded (exact); [UltraReplayFile] writes and reads them.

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

var _frames: Array[UltraReplayFrame] = []
## Ring storage start (index of the oldest frame in [member _frames]) when bounded and full.
var _start := 0


## The number of frames held.
func frame_count() -> int:
	return _frames.size()


## The replay's length in seconds.
func duration() -> float:
	return frame_count() / frame_rate if frame_rate > 0.0 else 0.0


## Appends [param frame]; with a capacity, drops the oldest frame when full.
func push_frame(frame: UltraReplayFrame) -> void:
	if capacity > 0 and _frames.size() >= capacity:
		_frames[_start] = frame
		_start = (_start + 1) % capacity
		dropped_frames += 1
		return
	_frames.append(frame)


## The frame at [param index] (0: the oldest held), or [code]null[/code] out of range.
func get_frame(index: int) -> UltraReplayFrame:
	if index < 0 or index >= _frames.size():
		return null
	return _frames[(_start + index) % _frames.size()]


## Every frame, oldest first (a new array; the frames are shared).
func frames() -> Array[UltraReplayFrame]:
	var ordered: Array[UltraReplayFrame] = []
	ordered.resize(_frames.size())
	for i in _frames.size():
		ordered[i] = get_frame(i)
	return ordered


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
	copy._frames = frames()
	return copy


func _trim() -> void:
	if capacity == 0 or _frames.size() <= capacity:
		if capacity > 0 and _start != 0:
			_frames = frames()
			_start = 0
		return
	var ordered := frames()
	dropped_frames += ordered.size() - capacity
	_frames = ordered.slice(ordered.size() - capacity)
	_start = 0
