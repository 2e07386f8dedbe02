extends RefCounted
## One recorded physics frame: the model's pose (enough to play it back) and optional debug data.
##
## The three parts of a frame [2.6.1]: [i]model data[/i] (body position, the model's placement
## (its skeleton's global transform: where it stands and which way it faces), every bone's local
## pose, camera transform and FOV), [i]player data[/i] and [i]game data[/i] (debug: state, input,
## casts, errors, …). Debug data is plain data only — numbers, strings, booleans, arrays and
## dictionaries of them (use [method plain] for vectors) — so a file never holds objects.
## [br][br]On disk ([method encode]) a bone is its rotation as a quaternion and its position, in
## 32-bit floats as Godot keeps them: positions come back exactly, rotations within float
## rounding of the basis ↔ quaternion conversion ([constant ROTATION_TOLERANCE_DEGREES]).

const UltraReplayData := preload("res://addons/ultraversal/replay/ultra_replay_data.gd")
const UltraReplayFrame := preload("res://addons/ultraversal/replay/ultra_replay_frame.gd")

## Part flag of the encoded frame: model data follows.
const HAS_MODEL := 1
## Part flag of the encoded frame: debug data follows.
const HAS_DEBUG := 2
## Largest bone count a frame may declare.
const MAX_BONES := 1024
## Largest debug block a frame may declare, in bytes.
const MAX_DEBUG_BYTES := 1 << 20
## How far a decoded bone rotation may be from the recorded one, in degrees.
const ROTATION_TOLERANCE_DEGREES := 0.0005
## Bytes per encoded bone: 4 × float32 rotation + 3 × float32 position.
const BONE_BYTES := 28
## Model data before the bones: position, model transform, camera transform, FOV, bone count.
const _MODEL_FIXED_BYTES := 4 * 3 + 4 * 7 + 4 * 7 + 4 + 2
## Where the bone count sits in the model data (after the flags byte).
const BONE_COUNT_OFFSET := 4 * 3 + 4 * 7 + 4 * 7 + 4
## Largest frame record a file may declare, in bytes.
const MAX_RECORD_BYTES := 1 + _MODEL_FIXED_BYTES + MAX_BONES * BONE_BYTES + 4 + MAX_DEBUG_BYTES
## Floats per packed cast (see [method defer_casts]).
const _CAST_FLOATS := 27

## Whether the frame carries model data.
var has_model := false
## The body's global position.
var position := Vector3.ZERO
## The model's global transform (its skeleton's): the bone poses are relative to it.
var model_transform := Transform3D.IDENTITY
## Every bone's local pose, by bone index (scale is not recorded: bones are unscaled).
var bone_poses: Array[Transform3D] = []
## The camera's global transform.
var camera_transform := Transform3D.IDENTITY
## The camera's vertical field of view, in degrees.
var camera_fov := 75.0
## Player debug data (state, input, look, velocity, casts, …): plain data only. Casts handed over
## with [method defer_casts] become its [code]"casts"[/code] entry when it is first read.
var player: Dictionary:
	get:
		if has_deferred_casts():
			_settle_casts()
		return _player
	set(value):
		_player = value
		_forget_deferred_casts()
## Game debug data (frame rate, physics frame, tick, actions, errors): plain data only.
var game: Dictionary = {}

var _player: Dictionary = {}
# The recorded casts (objects with to_plain()) not yet turned into plain data; null: none.
var _deferred_casts: Variant = null
# Recorded UltraCastRecords not yet plain data, packed: an object costs ~1.7 KB, a packed cast
# ~0.2 KB, and the ring buffer holds 30 s of them; how much memory it takes then hardly depends
# on how many casts its frames made. Per cast: _CAST_FLOATS floats (point, normal, from, to,
# motion, transform basis and origin), three ints (kind, flags, physics frame), two fractions
# (safe, unsafe), the id and the shape.
var _packed_count := -1
var _cast_floats := PackedFloat32Array()
var _cast_ints := PackedInt32Array()
var _cast_fractions := PackedFloat64Array()
var _cast_ids := PackedStringArray()
var _cast_shapes: Array[Shape3D] = []


## Hands the frame its casts as the recorded objects (each with a [code]to_plain()[/code] method,
## like [UltraCastRecord]), set after [member player]: they become plain data in
## [code]player["casts"][/code] only when [member player] is first read — by the timeline, the
## overlay, the file — so recording a frame does not pay for casts nobody looks at. The records
## must not change afterwards (a recorded cast is read, never modified).
## [br]Records that are all [UltraCastRecord]s are packed into a few packed arrays at once (what
## [method UltraCastRecord.to_plain] reads of them; the records themselves are not kept).
func defer_casts(records: Array) -> void:
	_forget_deferred_casts()
	for record: Variant in records:
		if not record is UltraCastRecord:
			_deferred_casts = records
			return
	_pack_casts(records)


## Whether casts handed over with [method defer_casts] still wait to become plain data.
func has_deferred_casts() -> bool:
	return _deferred_casts != null or _packed_count >= 0


## One entry of [member player] read without turning deferred casts into plain data (unless
## [param key] is [code]"casts"[/code]): for readers that never look at the casts, like the
## editor's live timeline.
func player_value(key: String, default: Variant = null) -> Variant:
	if key == "casts" and has_deferred_casts():
		_settle_casts()
	return _player.get(key, default)


## A recorded cast as plain data: its [code]to_plain()[/code], else its
## [code]to_dictionary()[/code] made plain, else [method plain] of it.
static func plain_cast(cast: Variant) -> Variant:
	var object := cast as Object
	if object != null:
		if object.has_method("to_plain"):
			return object.call("to_plain")
		if object.has_method("to_dictionary"):
			return plain(object.call("to_dictionary"))
	return plain(cast)


func _settle_casts() -> void:
	var records: Array = _unpack_casts() if _packed_count >= 0 else _deferred_casts
	_forget_deferred_casts()
	var casts: Array = []
	for record: Variant in records:
		casts.append(plain_cast(record))
	_player["casts"] = casts


func _forget_deferred_casts() -> void:
	_deferred_casts = null
	if _packed_count >= 0:
		_packed_count = -1
		_cast_floats = PackedFloat32Array()
		_cast_ints = PackedInt32Array()
		_cast_fractions = PackedFloat64Array()
		_cast_ids = PackedStringArray()
		_cast_shapes = []


func _pack_casts(records: Array) -> void:
	var count := records.size()
	_packed_count = count
	_cast_floats.resize(count * _CAST_FLOATS)
	_cast_ints.resize(count * 3)
	_cast_fractions.resize(count * 2)
	_cast_ids.resize(count)
	_cast_shapes.resize(count)
	var f := 0
	for i in count:
		var record := records[i] as UltraCastRecord
		var b := record.transform.basis
		for v: Vector3 in [
			record.point,
			record.normal,
			record.from,
			record.to,
			record.motion,
			b.x,
			b.y,
			b.z,
			record.transform.origin
		]:
			_cast_floats[f] = v.x
			_cast_floats[f + 1] = v.y
			_cast_floats[f + 2] = v.z
			f += 3
		_cast_ints[i * 3] = record.kind
		_cast_ints[i * 3 + 1] = (
			(1 if record.hit else 0)
			| (2 if record.hit_intended else 0)
			| (4 if record.inside else 0)
		)
		_cast_ints[i * 3 + 2] = record.physics_frame
		_cast_fractions[i * 2] = record.safe_fraction
		_cast_fractions[i * 2 + 1] = record.unsafe_fraction
		_cast_ids[i] = record.id
		_cast_shapes[i] = record.shape


## The packed casts as records again (what their to_plain() reads is exactly what was packed).
func _unpack_casts() -> Array:
	var records: Array = []
	for i in _packed_count:
		var v: Array[Vector3] = []
		var f := i * _CAST_FLOATS
		for k in _CAST_FLOATS / 3:
			v.append(
				Vector3(
					_cast_floats[f + 3 * k],
					_cast_floats[f + 3 * k + 1],
					_cast_floats[f + 3 * k + 2]
				)
			)
		var record := UltraCastRecord.new()
		record.point = v[0]
		record.normal = v[1]
		record.from = v[2]
		record.to = v[3]
		record.motion = v[4]
		record.transform = Transform3D(Basis(v[5], v[6], v[7]), v[8])
		record.kind = _cast_ints[i * 3] as UltraCastRecord.Kind
		var flags := _cast_ints[i * 3 + 1]
		record.hit = flags & 1 != 0
		record.hit_intended = flags & 2 != 0
		record.inside = flags & 4 != 0
		record.physics_frame = _cast_ints[i * 3 + 2]
		record.safe_fraction = _cast_fractions[i * 2]
		record.unsafe_fraction = _cast_fractions[i * 2 + 1]
		record.id = _cast_ids[i]
		record.shape = _cast_shapes[i]
		records.append(record)
	return records


## The frame as bytes (the file format's frame record).
func encode() -> PackedByteArray:
	var debug := PackedByteArray()
	if not player.is_empty() or not game.is_empty():
		debug = JSON.stringify({"player": player, "game": game}).to_utf8_buffer()
	var size := 1
	if has_model:
		size += _MODEL_FIXED_BYTES + bone_poses.size() * BONE_BYTES
	if not debug.is_empty():
		size += 4 + debug.size()
	var bytes := PackedByteArray()
	bytes.resize(size)
	var flags := (HAS_MODEL if has_model else 0) | (HAS_DEBUG if not debug.is_empty() else 0)
	bytes.encode_u8(0, flags)
	var at := 1
	if has_model:
		at = _encode_vector(bytes, at, position)
		at = _encode_rigid(bytes, at, model_transform)
		at = _encode_rigid(bytes, at, camera_transform)
		bytes.encode_float(at, camera_fov)
		bytes.encode_u16(at + 4, bone_poses.size())
		at += 6
		for pose in bone_poses:
			var q := pose.basis.get_rotation_quaternion()
			bytes.encode_float(at, q.x)
			bytes.encode_float(at + 4, q.y)
			bytes.encode_float(at + 8, q.z)
			bytes.encode_float(at + 12, q.w)
			at = _encode_vector(bytes, at + 16, pose.origin)
	if not debug.is_empty():
		bytes.resize(at + 4)
		bytes.encode_u32(at, debug.size())
		bytes.append_array(debug)
	return bytes


## Decodes a frame record; returns [code]null[/code] and sets [param error][0] to why when the
## bytes are not a valid frame. Never reads out of bounds, never decodes objects.
static func decode(bytes: PackedByteArray, error: Array[String] = []) -> UltraReplayFrame:
	if bytes.is_empty():
		return _fail(error, "empty frame record")
	var flags := bytes.decode_u8(0)
	if flags & ~(HAS_MODEL | HAS_DEBUG) != 0:
		return _fail(error, "unknown frame flags %d" % flags)
	var frame := UltraReplayFrame.new()
	var at := 1
	if flags & HAS_MODEL:
		if bytes.size() < at + _MODEL_FIXED_BYTES:
			return _fail(error, "frame truncated in its model data")
		frame.has_model = true
		frame.position = _decode_vector(bytes, at)
		frame.model_transform = _decode_rigid(bytes, at + 12)
		frame.camera_transform = _decode_rigid(bytes, at + 40)
		frame.camera_fov = bytes.decode_float(at + 68)
		var count := bytes.decode_u16(at + BONE_COUNT_OFFSET)
		at += _MODEL_FIXED_BYTES
		if count > MAX_BONES:
			return _fail(error, "frame declares %d bones (at most %d)" % [count, MAX_BONES])
		if bytes.size() < at + count * BONE_BYTES:
			return _fail(error, "frame truncated in its bones")
		frame.bone_poses.resize(count)
		for i in count:
			var q := Quaternion(
				bytes.decode_float(at),
				bytes.decode_float(at + 4),
				bytes.decode_float(at + 8),
				bytes.decode_float(at + 12)
			)
			var length := q.length()
			if not is_finite(length) or length < 0.5:
				return _fail(error, "bone %d has no valid rotation" % i)
			frame.bone_poses[i] = Transform3D(Basis(q / length), _decode_vector(bytes, at + 16))
			at += BONE_BYTES
		if not _finite(frame):
			return _fail(error, "frame holds non-finite numbers")
	if flags & HAS_DEBUG:
		if bytes.size() < at + 4:
			return _fail(error, "frame truncated before its debug data")
		var length := bytes.decode_u32(at)
		if length > MAX_DEBUG_BYTES or bytes.size() < at + 4 + length:
			return _fail(error, "frame debug data length %d is out of range" % length)
		var json: Variant = UltraReplayData.utf8_text(bytes.slice(at + 4, at + 4 + length))
		if json == null:
			return _fail(error, "frame debug data is not UTF-8 text")
		var parser := JSON.new()
		if parser.parse(json as String) != OK:
			return _fail(error, "frame debug data is not valid JSON")
		var parsed: Variant = parser.data
		# Nesting is cut before the engine's own printing and comparing of values would fail.
		if not UltraReplayData.json_within(json as String):
			parsed = UltraReplayData.bounded(parsed)
		if not parsed is Dictionary:
			return _fail(error, "frame debug data is not a dictionary")
		var debug := parsed as Dictionary
		frame.player = debug.get("player", {}) if debug.get("player") is Dictionary else {}
		frame.game = debug.get("game", {}) if debug.get("game") is Dictionary else {}
		at += 4 + length
	if at != bytes.size():
		return _fail(error, "frame has %d trailing bytes" % (bytes.size() - at))
	return frame


## Checks a frame record's structure without decoding it — flags, declared bone count and debug
## length against the record's size — cheap enough for every frame of a long file. Returns ""
## when sound, else why not. [method decode] checks the values too.
static func check_structure(bytes: PackedByteArray, expected_bones: int = -1) -> String:
	if bytes.is_empty():
		return "empty frame record"
	var flags := bytes.decode_u8(0)
	if flags & ~(HAS_MODEL | HAS_DEBUG) != 0:
		return "unknown frame flags %d" % flags
	var at := 1
	if flags & HAS_MODEL:
		if bytes.size() < at + _MODEL_FIXED_BYTES:
			return "frame truncated in its model data"
		var count := bytes.decode_u16(at + BONE_COUNT_OFFSET)
		if count > MAX_BONES:
			return "frame declares %d bones (at most %d)" % [count, MAX_BONES]
		if expected_bones >= 0 and count != expected_bones:
			return "frame has %d bones, the header names %d" % [count, expected_bones]
		at += _MODEL_FIXED_BYTES + count * BONE_BYTES
		if bytes.size() < at:
			return "frame truncated in its bones"
	if flags & HAS_DEBUG:
		if bytes.size() < at + 4:
			return "frame truncated before its debug data"
		var length := bytes.decode_u32(at)
		if length > MAX_DEBUG_BYTES or bytes.size() < at + 4 + length:
			return "frame debug data length %d is out of range" % length
		at += 4 + length
	if at != bytes.size():
		return "frame has %d trailing bytes" % (bytes.size() - at)
	return ""


## [param t] as plain data: its basis columns x, y, z, then its origin (12 numbers).
static func plain_transform(t: Transform3D) -> Array:
	var b := t.basis
	var o := t.origin
	return [b.x.x, b.x.y, b.x.z, b.y.x, b.y.y, b.y.z, b.z.x, b.z.y, b.z.z, o.x, o.y, o.z]


## [param value] as plain data: vectors and transforms become arrays of numbers, string names
## strings; arrays and dictionaries are converted item by item; anything else becomes its text.
static func plain(value: Variant) -> Variant:
	match typeof(value):
		TYPE_NIL, TYPE_BOOL, TYPE_INT, TYPE_FLOAT, TYPE_STRING:
			return value
		TYPE_STRING_NAME, TYPE_NODE_PATH:
			return str(value)
		TYPE_VECTOR2:
			var v2 := value as Vector2
			return [v2.x, v2.y]
		TYPE_VECTOR3:
			var v3 := value as Vector3
			return [v3.x, v3.y, v3.z]
		TYPE_QUATERNION:
			var q := value as Quaternion
			return [q.x, q.y, q.z, q.w]
		TYPE_TRANSFORM3D:
			return plain_transform(value as Transform3D)
		TYPE_ARRAY:
			var items: Array = []
			for item: Variant in value as Array:
				items.append(plain(item))
			return items
		TYPE_DICTIONARY:
			var dict := {}
			var source := value as Dictionary
			for key: Variant in source:
				dict[str(key)] = plain(source[key])
			return dict
	match typeof(value):
		TYPE_PACKED_FLOAT32_ARRAY:
			return Array(value as PackedFloat32Array)
		TYPE_PACKED_FLOAT64_ARRAY:
			return Array(value as PackedFloat64Array)
		TYPE_PACKED_INT32_ARRAY:
			return Array(value as PackedInt32Array)
	return str(value)


static func _fail(error: Array[String], message: String) -> UltraReplayFrame:
	error.clear()
	error.append(message)
	return null


static func _encode_vector(bytes: PackedByteArray, at: int, v: Vector3) -> int:
	bytes.encode_float(at, v.x)
	bytes.encode_float(at + 4, v.y)
	bytes.encode_float(at + 8, v.z)
	return at + 12


## A rotation-and-position transform as a quaternion and an origin (28 bytes; scale dropped).
static func _encode_rigid(bytes: PackedByteArray, at: int, t: Transform3D) -> int:
	var q := t.basis.get_rotation_quaternion()
	bytes.encode_float(at, q.x)
	bytes.encode_float(at + 4, q.y)
	bytes.encode_float(at + 8, q.z)
	bytes.encode_float(at + 12, q.w)
	return _encode_vector(bytes, at + 16, t.origin)


static func _decode_vector(bytes: PackedByteArray, at: int) -> Vector3:
	return Vector3(bytes.decode_float(at), bytes.decode_float(at + 4), bytes.decode_float(at + 8))


static func _decode_rigid(bytes: PackedByteArray, at: int) -> Transform3D:
	var q := Quaternion(
		bytes.decode_float(at),
		bytes.decode_float(at + 4),
		bytes.decode_float(at + 8),
		bytes.decode_float(at + 12)
	)
	var length := q.length()
	var basis := Basis(q / length) if is_finite(length) and length > 0.5 else Basis()
	return Transform3D(basis, _decode_vector(bytes, at + 16))


static func _finite(frame: UltraReplayFrame) -> bool:
	if not frame.position.is_finite() or not frame.camera_transform.is_finite():
		return false
	if not frame.model_transform.is_finite():
		return false
	if not is_finite(frame.camera_fov):
		return false
	for pose in frame.bone_poses:
		if not pose.origin.is_finite():
			return false
	return true
