extends RefCounted
## What a re-run needs of a recording: where it starts and every frame's input, with a compact
## fingerprint of the body to compare a re-run against.
##
## A re-run loads [member scene] again, applies [member changes], gives the global random
## numbers [member random_seed] and feeds the input to the real player frame by frame
## (UltraRerun). Only a recording that begins at the scene's start can be re-run: its start is
## the scene's, so every component (drivers, gait phase, timers, cooldowns, queued switches, the
## casts' memory) starts as it did. The recorder begins the track at the first physics frame of
## its scene and keeps it from there (beyond its 30-s ring buffer, up to
## [member UltraReplayRecorder.rerun_capacity] frames); [member start] is checked by the re-run
## against the fresh scene, so a recording that begins mid-run is refused.
## [br][br]Per frame ([constant BYTES_PER_FRAME] bytes): the held actions as a bit mask over
## [member actions], the look turned between the frames (the mouse), and the fingerprint at the
## end of the frame: position, velocity and state (an index into [member states]).

const UltraReplayData := preload("res://addons/ultraversal/replay/ultra_replay_data.gd")
const UltraReplayFrame := preload("res://addons/ultraversal/replay/ultra_replay_frame.gd")
const UltraRerunTrack := preload("res://addons/ultraversal/replay/ultra_rerun_track.gd")

## Most actions a track tells apart (one bit each of a 64-bit mask, the sign bit unused).
const MAX_ACTIONS := 63
## Most state names a track holds.
const MAX_STATES := 1024
## Bytes a frame takes in a file: mask 8, look turn 2 × 4, position 3 × 4, velocity 3 × 4, state 4.
const BYTES_PER_FRAME := 44
## How far two runs' positions may be apart in a frame and still be the same run, metres.
const POSITION_TOLERANCE := 1e-4
## How far two runs' velocities may be apart in a frame and still be the same run, m/s.
const VELOCITY_TOLERANCE := 1e-3

## The scene that was run ([code]res://…[/code]).
var scene := ""
## The recorded body, relative to the scene's root.
var entity := NodePath()
## The changes the scene was run with ([code]res://<file>.tres:<property>=<value>[/code] or
## [code]res://<file>.tscn:<Node/Path>:<property>=<value>[/code]); a re-run applies them first.
var changes := PackedStringArray()
## The global random numbers' seed the run began with.
var random_seed := 0
## The body at the scene's start, plain data: [code]transform[/code] (12 numbers),
## [code]velocity[/code], [code]look_angle[/code], [code]body_y_rotation[/code], [code]state[/code].
var start: Dictionary = {}
## The actions the masks refer to, by bit.
var actions := PackedStringArray()
## The state names the fingerprints refer to, by index.
var states := PackedStringArray()
## The track frame of the replay's first frame (its ring buffer may have dropped earlier ones).
var replay_offset := 0

var _held := PackedInt64Array()
var _look := PackedFloat32Array()
var _position := PackedFloat32Array()
var _velocity := PackedFloat32Array()
var _state := PackedInt32Array()
var _state_index: Dictionary = {}
var _action_bit: Dictionary = {}


## A comparison of two runs' fingerprints ([method compare]).
class Comparison:
	extends RefCounted
	## Frames compared (the shorter run's).
	var frames := 0
	## The largest distance between the two positions of a frame, metres.
	var max_deviation := 0.0
	## The first frame where position, velocity or state differ beyond the tolerances; −1: none.
	var first_divergence := -1
	## Every frame's distance between the two positions, metres.
	var deviations := PackedFloat32Array()


## Sets the actions the masks tell apart (the first [constant MAX_ACTIONS]; the rest are not
## recorded, see [method untracked]). Call before the first [method push].
func set_actions(names: PackedStringArray) -> void:
	actions = names.slice(0, MAX_ACTIONS)
	_action_bit.clear()
	for i in actions.size():
		_action_bit[actions[i]] = i


## The mask of [param held] (action names; unknown ones are left out).
func mask_of(held: Array) -> int:
	var mask := 0
	for action: Variant in held:
		var bit: Variant = _action_bit.get(str(action))
		if bit != null:
			mask |= 1 << (bit as int)
	return mask


## The first of [param held] (action names) the masks do not tell apart, or [code]""[/code] when
## they tell every one apart.
func untracked(held: Array) -> String:
	for action: Variant in held:
		if not _action_bit.has(str(action)):
			return str(action)
	return ""


## The number of frames.
func frame_count() -> int:
	return _held.size()


## Appends a frame: the held [param mask], the [param look_turn] before it, and the body's
## [param position], [param velocity] and [param state] at its end.
func push(
	mask: int, look_turn: Vector2, position: Vector3, velocity: Vector3, state: String
) -> void:
	# One value at a time: no temporary arrays (this runs every physics frame).
	_held.push_back(mask)
	_look.push_back(look_turn.x)
	_look.push_back(look_turn.y)
	_position.push_back(position.x)
	_position.push_back(position.y)
	_position.push_back(position.z)
	_velocity.push_back(velocity.x)
	_velocity.push_back(velocity.y)
	_velocity.push_back(velocity.z)
	_state.push_back(_index_of(state))


## The actions held in frame [param index].
func held_actions(index: int) -> Array[StringName]:
	var held: Array[StringName] = []
	var mask := _held[index]
	for i in actions.size():
		if mask & (1 << i):
			held.append(StringName(actions[i]))
	return held


## The held mask of frame [param index].
func held_mask(index: int) -> int:
	return _held[index]


## The look turned (yaw, pitch; radians) by input between the frame before and frame
## [param index].
func look_turn(index: int) -> Vector2:
	return Vector2(_look[index * 2], _look[index * 2 + 1])


## The body's position at the end of frame [param index].
func position(index: int) -> Vector3:
	return Vector3(_position[index * 3], _position[index * 3 + 1], _position[index * 3 + 2])


## The body's velocity at the end of frame [param index].
func velocity(index: int) -> Vector3:
	return Vector3(_velocity[index * 3], _velocity[index * 3 + 1], _velocity[index * 3 + 2])


## The state at the end of frame [param index] ("" when none).
func state(index: int) -> String:
	var at := _state[index]
	return states[at] if at >= 0 and at < states.size() else ""


## A copy (the frames are shared until either changes).
func duplicate_track() -> UltraRerunTrack:
	var copy := UltraRerunTrack.new()
	copy.scene = scene
	copy.entity = entity
	copy.changes = changes.duplicate()
	copy.random_seed = random_seed
	copy.start = start.duplicate(true)
	copy.set_actions(actions)
	copy.states = states.duplicate()
	copy._state_index = _state_index.duplicate()
	copy.replay_offset = replay_offset
	copy._held = _held.duplicate()
	copy._look = _look.duplicate()
	copy._position = _position.duplicate()
	copy._velocity = _velocity.duplicate()
	copy._state = _state.duplicate()
	return copy


## Compares [param other]'s fingerprints with this track's, frame by frame.
func compare(other: UltraRerunTrack) -> Comparison:
	var result := Comparison.new()
	result.frames = mini(frame_count(), other.frame_count())
	result.deviations.resize(result.frames)
	for i in result.frames:
		var deviation := position(i).distance_to(other.position(i))
		result.deviations[i] = deviation
		result.max_deviation = maxf(result.max_deviation, deviation)
		if (
			result.first_divergence < 0
			and (
				deviation > POSITION_TOLERANCE
				or velocity(i).distance_to(other.velocity(i)) > VELOCITY_TOLERANCE
				or state(i) != other.state(i)
			)
		):
			result.first_divergence = i
	if result.first_divergence < 0 and frame_count() != other.frame_count():
		result.first_divergence = result.frames
	return result


## The plain data of the file's header (everything but the frames).
func to_header() -> Dictionary:
	return {
		"scene": scene,
		"entity": String(entity),
		"changes": Array(changes),
		"random_seed": random_seed,
		"start": UltraReplayFrame.plain(start),
		"actions": Array(actions),
		"states": Array(states),
		"frames": frame_count(),
		"replay_offset": replay_offset,
	}


## The frames as the file holds them ([constant BYTES_PER_FRAME] each, array after array).
func frames_to_bytes() -> PackedByteArray:
	var bytes := _held.to_byte_array()
	bytes.append_array(_look.to_byte_array())
	bytes.append_array(_position.to_byte_array())
	bytes.append_array(_velocity.to_byte_array())
	bytes.append_array(_state.to_byte_array())
	return bytes


## Reads a track from a file's [param header] entry and frame [param bytes]; sets
## [param error][0] and returns [code]null[/code] when they are not a sound track. Never a script
## error, whatever the values.
static func from_file(
	header: Variant, bytes: PackedByteArray, error: Array[String] = []
) -> UltraRerunTrack:
	if not header is Dictionary:
		return _fail(error, "its re-run data is corrupt (not a dictionary)")
	var data := header as Dictionary
	var track := UltraRerunTrack.new()
	track.scene = UltraReplayData.text(data.get("scene"), "", 1000)
	if not track.scene.begins_with("res://"):
		return _fail(error, "its re-run data names no scene")
	track.entity = NodePath(UltraReplayData.text(data.get("entity"), "", 1000))
	var change_list := UltraReplayData.array(data.get("changes"))
	for change: Variant in change_list:
		if not change is String:
			return _fail(error, "its re-run data is corrupt (a change is not text)")
		track.changes.append(change as String)
	var seed_value := UltraReplayData.number(data.get("random_seed"), NAN)
	if is_nan(seed_value) or seed_value != floorf(seed_value):
		return _fail(error, "its re-run data is corrupt (random seed)")
	track.random_seed = int(seed_value)
	track.start = UltraReplayData.dictionary(data.get("start"))
	var unknown := Transform3D(Basis(), Vector3.INF)
	if not UltraReplayData.transform(track.start.get("transform"), unknown).is_finite():
		return _fail(error, "its re-run data is corrupt (start transform)")
	var names := UltraReplayData.array(data.get("actions"))
	var state_names := UltraReplayData.array(data.get("states"))
	if names.size() > MAX_ACTIONS or state_names.size() > MAX_STATES:
		return _fail(error, "its re-run data is corrupt (too many actions or states)")
	var action_names := PackedStringArray()
	for item: Variant in names:
		if not item is String:
			return _fail(error, "its re-run data is corrupt (an action is not text)")
		action_names.append(item as String)
	track.set_actions(action_names)
	for item: Variant in state_names:
		if not item is String:
			return _fail(error, "its re-run data is corrupt (a state is not text)")
		track.states.append(item as String)
		track._state_index[item as String] = track.states.size() - 1
	var count_value := UltraReplayData.number(data.get("frames"), -1.0)
	var count := int(count_value)
	if count < 0 or count_value != float(count) or bytes.size() != count * BYTES_PER_FRAME:
		return _fail(
			error,
			(
				"its re-run data is corrupt (%s frames declared, %d bytes of frames)"
				% [str(data.get("frames")), bytes.size()]
			)
		)
	track.replay_offset = int(UltraReplayData.number(data.get("replay_offset"), 0.0))
	var at := 0
	track._held = bytes.slice(at, at + count * 8).to_int64_array()
	at += count * 8
	track._look = bytes.slice(at, at + count * 8).to_float32_array()
	at += count * 8
	track._position = bytes.slice(at, at + count * 12).to_float32_array()
	at += count * 12
	track._velocity = bytes.slice(at, at + count * 12).to_float32_array()
	at += count * 12
	track._state = bytes.slice(at, at + count * 4).to_int32_array()
	for i in count:
		if track._state[i] < -1 or track._state[i] >= track.states.size():
			return _fail(error, "its re-run data is corrupt (frame %d's state)" % i)
		if track._held[i] < 0:
			return _fail(error, "its re-run data is corrupt (frame %d's input)" % i)
		if not (
			track.look_turn(i).is_finite()
			and track.position(i).is_finite()
			and track.velocity(i).is_finite()
		):
			return _fail(error, "its re-run data is corrupt (frame %d is not finite)" % i)
	return track


func _index_of(state_name: String) -> int:
	if state_name.is_empty():
		return -1
	var known: Variant = _state_index.get(state_name)
	if known != null:
		return known as int
	if states.size() >= MAX_STATES:
		return -1
	states.append(state_name)
	_state_index[state_name] = states.size() - 1
	return states.size() - 1


static func _fail(error: Array[String], message: String) -> UltraRerunTrack:
	error.clear()
	error.append(message)
	return null
