extends PlayerStatesTest
## Odd replay files, built by a seeded fuzzer from a real recording: each is refused by
## UltraReplayFile with a message, or read to the end by every reader — the timeline model, the
## editor's dock and 3D preview, the frame drawer, the overlay, playback on the real model, and
## replay-check's summary, the re-run (refused with the reason: the run is in a scene built in
## code) — without one engine or script error and without a NaN on a bone.
## [br][br]The mutants work on the plain (decompressed) stream: type swaps at every depth of the
## debug data, infinities and NaN in vectors and floats, truncations, flipped bits, huge declared
## lengths, deep nesting, empty and missing keys. The same seed gives the same mutants.

const UltraFrameDrawer := preload("res://addons/ultraversal/debug_draw/ultra_frame_drawer.gd")
const UltraReplay := preload("res://addons/ultraversal/replay/ultra_replay.gd")
const UltraReplayData := preload("res://addons/ultraversal/replay/ultra_replay_data.gd")
const UltraReplayFile := preload("res://addons/ultraversal/replay/ultra_replay_file.gd")
const UltraReplayFrame := preload("res://addons/ultraversal/replay/ultra_replay_frame.gd")
const UltraRerun := preload("res://addons/ultraversal/replay/ultra_rerun.gd")
const UltraTimelineModel := preload("res://addons/ultraversal/replay/ultra_timeline_model.gd")
const ReplayPreview := preload("res://addons/ultraversal/editor/replay_preview.gd")
const TimelineDock := preload("res://addons/ultraversal/editor/timeline_dock.gd")
const MANNEQUIN := preload("res://scenes/mannequin/mannequin.tscn")
const DIR := "user://test_replay_fuzz"
const SEED := 20261217
## Frames kept of the recorded run (its last ones: walking, jumping, landing).
const FRAMES := 8
## What a swapped value becomes, by kind (the harshest first): JSON text, or a marker for a
## built one.
const SWAPS: Array[Array] = [
	["-7", "1.5", "0"],
	["true", "null", "false"],
	['"[color=red][img]res://icon.svg[/img]"', '"text"', '""'],
	['["a", 2, null, true]', "[1, 2, 3]", "[]"],
	['{"a": true, "b": 1.0, "c": "x"}', '{"x": [1, 2, 3], "y": {"z": 1e400}}', "{}"],
	["[1e400, 0, -1e400]", "1e400", "-1e400", "[1e300, 1e300, 1e300]"],
	["@deep_dict", "@deep_array", "@long_text"],
]
## Where a model float sits in a frame record: position, model rotation and origin, camera
## rotation, FOV, the first bone's rotation and origin (after the flags byte).
const MODEL_FLOATS: Array[int] = [1, 9, 13, 25, 29, 41, 69, 75, 87, 91]

var _source := ""
var _base: PackedByteArray
var _refused := 0
var _read := 0
var _preview: ReplayPreview
var _dock: TimelineDock
var _preview_bones := 0
var _bad_preview_bones := 0


func before_each() -> void:
	super()
	DirAccess.make_dir_recursive_absolute(DIR)
	_source = DIR.path_join("source.uvreplay")


func after_each() -> void:
	for file in DirAccess.get_files_at(DIR):
		DirAccess.remove_absolute(DIR.path_join(file))
	UltraDebugDraw.clear()
	var debug_replay := (
		player.get_node_or_null("DebugReplay") as UltraDebugReplay if player != null else null
	)
	if debug_replay != null:
		debug_replay.stop_playback()
	get_tree().paused = false
	super()


#region The recorded run
## Records a short real run of the player (walk, jump, land) and keeps its plain stream.
func _record() -> void:
	level.add_floor()
	level.add_box(Vector3(2, 0.6, 0.6), Vector3(0, 0.3, -4))
	await spawn(Vector3.ZERO, 10)
	var recorder := player.get_node("ReplayRecorder") as UltraReplayRecorder
	recorder.capacity = FRAMES
	await hold_for(&"move_forward", 14)
	await hold_for([&"move_forward", &"jump"], 4)
	await hold_for(&"move_forward", 4)
	assert_eq(recorder.save_replay(_source), _source)
	_base = _steady(_plain(_source))
	var file := FileAccess.open_compressed(_source, FileAccess.WRITE, FileAccess.COMPRESSION_ZSTD)
	file.store_buffer(_base)
	file.close()


## [param payload] with what differs between two runs of the same input (the clock, the frame
## rate, the engine's frame counter, the date) set to fixed values, so a seed gives the same
## mutants every run.
static func _steady(payload: PackedByteArray) -> PackedByteArray:
	var plain := Plain.parse(payload)
	var header: Dictionary = JSON.parse_string(plain.header.get_string_from_utf8())
	header["metadata"] = {"scene": "fuzz", "saved": "2026-12-17T00:00:00"}
	plain.header = JSON.stringify(header).to_utf8_buffer()
	for i in plain.records.size():
		var debug: Variant = Plain.debug_of(plain.records[i])
		_fix_clocks(debug, i)
		plain.records[i] = Plain.with_debug(plain.records[i], JSON.stringify(debug))
	return plain.bytes()


static func _fix_clocks(value: Variant, frame: int) -> void:
	if value is Dictionary:
		var dict := value as Dictionary
		for key: Variant in dict:
			match key:
				"physics_frame":
					dict[key] = frame
				"ticks_usec":
					dict[key] = frame * 16667
				"fps":
					dict[key] = 60.0
				_:
					_fix_clocks(dict[key], frame)
	elif value is Array:
		for item: Variant in value as Array:
			_fix_clocks(item, frame)


## The decompressed stream of the replay at [param path].
static func _plain(path: String) -> PackedByteArray:
	var file := FileAccess.open_compressed(path, FileAccess.READ, FileAccess.COMPRESSION_ZSTD)
	return file.get_buffer(file.get_length())


#endregion


#region The plain stream
## The parts of a plain stream: header JSON bytes and every frame record.
class Plain:
	extends RefCounted
	var header := PackedByteArray()
	var records: Array[PackedByteArray] = []

	static func parse(payload: PackedByteArray) -> Plain:
		var plain := Plain.new()
		var at := UltraReplayFile.MAGIC.length() + 4
		var header_size := payload.decode_u32(at)
		plain.header = payload.slice(at + 4, at + 4 + header_size)
		at += 4 + header_size
		var count := payload.decode_u32(at)
		at += 4
		for i in count:
			var size := payload.decode_u32(at)
			plain.records.append(payload.slice(at + 4, at + 4 + size))
			at += 4 + size
		return plain

	func bytes() -> PackedByteArray:
		var out := UltraReplayFile.MAGIC.to_ascii_buffer()
		out.append_array(Plain.u32(UltraReplayFile.FORMAT_VERSION))
		out.append_array(Plain.u32(header.size()))
		out.append_array(header)
		out.append_array(Plain.u32(records.size()))
		for record in records:
			out.append_array(Plain.u32(record.size()))
			out.append_array(record)
		out.append_array(UltraReplayFile.END_MAGIC.to_ascii_buffer())
		return out

	static func u32(value: int) -> PackedByteArray:
		var out := PackedByteArray()
		out.resize(4)
		out.encode_u32(0, value)
		return out

	## Where a record's debug length sits, or −1 when it has no debug data.
	static func debug_at(record: PackedByteArray) -> int:
		var flags := record.decode_u8(0)
		var at := 1
		if flags & UltraReplayFrame.HAS_MODEL:
			var bones := record.decode_u16(UltraReplayFrame.BONE_COUNT_OFFSET + 1)
			at += UltraReplayFrame.BONE_COUNT_OFFSET + 2 + bones * UltraReplayFrame.BONE_BYTES
		return at if flags & UltraReplayFrame.HAS_DEBUG else -1

	## A record's debug data parsed ([code]null[/code] when it has none).
	static func debug_of(record: PackedByteArray) -> Variant:
		var at := debug_at(record)
		if at < 0:
			return null
		var json := record.slice(at + 4, at + 4 + record.decode_u32(at)).get_string_from_utf8()
		return JSON.parse_string(json)

	## [param record] with its debug data replaced by [param json] (any text).
	static func with_debug(record: PackedByteArray, json: String) -> PackedByteArray:
		var at := debug_at(record)
		var out := record.slice(0, at if at >= 0 else record.size())
		out[0] = out[0] | UltraReplayFrame.HAS_DEBUG
		var text := json.to_utf8_buffer()
		out.append_array(Plain.u32(text.size()))
		out.append_array(text)
		return out


#endregion


#region Mutants
## One mutant: a name and the plain stream it writes (or raw file bytes when [member raw]).
class Mutant:
	extends RefCounted
	var name := ""
	var bytes := PackedByteArray()
	var raw := false

	func _init(p_name: String, p_bytes: PackedByteArray, p_raw: bool = false) -> void:
		name = p_name
		bytes = p_bytes
		raw = p_raw


## Every mutant of [param base] (a plain stream) for [param seed_value]; [param file] is the
## compressed file's bytes (for cuts of the container).
func mutants(base: PackedByteArray, file: PackedByteArray, seed_value: int) -> Array[Mutant]:
	var rng := RandomNumberGenerator.new()
	rng.seed = seed_value
	var out: Array[Mutant] = []
	var plain := Plain.parse(base)
	_type_swaps(plain, rng, out)
	_missing_keys(plain, rng, out)
	_non_finite_model(plain, out)
	_deep_and_odd_roots(plain, out)
	_header_swaps(plain, out)
	_huge_lengths(plain, base, out)
	for n in 5:
		var cut := rng.randi_range(0, base.size() - 1)
		out.append(
			Mutant.new("plain stream cut at %d of %d" % [cut, base.size()], base.slice(0, cut))
		)
	for n in 3:
		var cut := rng.randi_range(0, file.size() - 1)
		out.append(
			Mutant.new("file cut at %d of %d" % [cut, file.size()], file.slice(0, cut), true)
		)
	for n in 10:
		var flipped := base.duplicate()
		var flips := rng.randi_range(1, 6)
		var where: PackedStringArray = []
		for k in flips:
			var at := rng.randi_range(0, flipped.size() - 1)
			var bit := rng.randi_range(0, 7)
			flipped[at] = flipped[at] ^ (1 << bit)
			where.append("%d:%d" % [at, bit])
		out.append(Mutant.new("bits flipped at %s" % ",".join(where), flipped))
	return out


## Swaps values at every depth of the debug data: all values at a depth at once, into a swap of
## each kind (so every key of "player" and "game" becomes a number, a flag, a text, a list, a
## dictionary, an infinity and a deep or long value in turn); then single values.
func _type_swaps(plain: Plain, rng: RandomNumberGenerator, out: Array[Mutant]) -> void:
	var deepest := 0
	var every_path: Array[Array] = []
	for record in plain.records:
		var paths: Array[Array] = []
		_paths(Plain.debug_of(record), [], paths)
		for path in paths:
			deepest = maxi(deepest, path.size())
		every_path.append_array(paths)
	for depth in range(1, deepest + 1):
		for kind: Array in SWAPS:
			# The keys of "player" and "game" get the harshest of each kind too.
			var picks: Array = [kind[rng.randi_range(1, kind.size() - 1)]]
			if depth == 2:
				picks.push_front(kind[0])
			for swap: String in picks:
				out.append(
					Mutant.new(
						"every value at depth %d becomes %s" % [depth, swap.left(40)],
						_swapped(plain, depth, [], swap)
					)
				)
	for n in 4:
		var path := every_path[rng.randi_range(0, every_path.size() - 1)]
		var kind: Array = SWAPS[rng.randi_range(0, SWAPS.size() - 1)]
		var swap: String = kind[rng.randi_range(0, kind.size() - 1)]
		out.append(
			Mutant.new("%s becomes %s" % [str(path), swap.left(40)], _swapped(plain, 0, path, swap))
		)


## [param plain] with values of the first, middle and last frames' debug data (what the loader
## decodes first, and one it decodes only when read) set to [param swap]: every value at
## [param depth], or (depth 0) the one at [param path].
func _swapped(plain: Plain, depth: int, path: Array, swap: String) -> PackedByteArray:
	var copy := _copy(plain)
	var last := plain.records.size() - 1
	for i: int in [0, last / 2, last]:
		var debug: Variant = Plain.debug_of(plain.records[i])
		var targets: Array[Array] = [path]
		if depth > 0:
			var paths: Array[Array] = []
			_paths(debug, [], paths)
			targets = paths.filter(func(p: Array) -> bool: return p.size() == depth)
		var changed := false
		for target in targets:
			changed = _set_at(debug, target, "@swap") or changed
		if changed:
			var json := JSON.stringify(debug).replace('"@swap"', _swap_text(swap))
			copy.records[i] = Plain.with_debug(plain.records[i], json)
	return copy.bytes()


## Every path (keys and indices) in [param value] below [param prefix].
static func _paths(value: Variant, prefix: Array, into: Array[Array]) -> void:
	if value is Dictionary:
		var dict := value as Dictionary
		for key: Variant in dict:
			var path := prefix + [key]
			into.append(path)
			_paths(dict[key], path, into)
	elif value is Array:
		var items := value as Array
		for i in items.size():
			var path := prefix + [i]
			into.append(path)
			_paths(items[i], path, into)


## Sets the value at [param path] in [param root] to [param value]; whether the path exists.
static func _set_at(root: Variant, path: Array, value: Variant) -> bool:
	var node: Variant = root
	for i in path.size():
		var step: Variant = path[i]
		var last := i == path.size() - 1
		if node is Dictionary and step is String and (node as Dictionary).has(step):
			if last:
				(node as Dictionary)[step] = value
				return true
			node = (node as Dictionary)[step]
		elif node is Array and step is int and (step as int) < (node as Array).size():
			if last:
				(node as Array)[step as int] = value
				return true
			node = (node as Array)[step as int]
		else:
			return false
	return false


## The JSON text a swap stands for.
static func _swap_text(swap: String) -> String:
	match swap:
		"@deep_array":
			return "[".repeat(150) + "1" + "]".repeat(150)
		"@deep_dict":
			return '{"x": '.repeat(120) + "true" + "}".repeat(120)
		"@long_text":
			return '"%s"' % "é∆[".repeat(2000)
	return swap


## Keys of "player" and "game" (a seeded third) removed from every frame, and the parts emptied.
func _missing_keys(plain: Plain, rng: RandomNumberGenerator, out: Array[Mutant]) -> void:
	var debug: Variant = Plain.debug_of(plain.records[plain.records.size() / 2])
	for part: String in ["player", "game"]:
		for key: Variant in UltraReplayData.dictionary(UltraReplayData.dictionary(debug).get(part)):
			if rng.randf() < 0.35:
				out.append(
					Mutant.new("%s.%s missing" % [part, key], _edited(plain, part, key as String))
				)
	for text: String in ["{}", '{"player": {}}', '{"game": {}, "player": []}', '{"player": null}']:
		var copy := _copy(plain)
		for i in copy.records.size():
			copy.records[i] = Plain.with_debug(copy.records[i], text)
		out.append(Mutant.new("debug data %s in every frame" % text, copy.bytes()))


func _edited(plain: Plain, part: String, key: String) -> PackedByteArray:
	var copy := _copy(plain)
	for i in copy.records.size():
		var debug: Variant = Plain.debug_of(copy.records[i])
		var dict := UltraReplayData.dictionary(UltraReplayData.dictionary(debug).get(part))
		if dict.erase(key):
			copy.records[i] = Plain.with_debug(copy.records[i], JSON.stringify(debug))
	return copy.bytes()


## NaN and infinity in the model data: in a middle frame, and in the first one.
func _non_finite_model(plain: Plain, out: Array[Mutant]) -> void:
	var values: Array[float] = [NAN, INF, -INF, 1e30]
	for n in MODEL_FLOATS.size():
		var at := MODEL_FLOATS[n]
		var value := values[n % values.size()]
		var frame := plain.records.size() / 2 if n % 3 != 0 else 0
		var copy := _copy(plain)
		var record := copy.records[frame].duplicate()
		record.encode_float(at, value)
		copy.records[frame] = record
		out.append(
			Mutant.new(
				"model float at byte %d of frame %d is %s" % [at, frame, value], copy.bytes()
			)
		)


## Nesting past every limit, and debug roots that are not dictionaries.
func _deep_and_odd_roots(plain: Plain, out: Array[Mutant]) -> void:
	for text: String in [
		'{"player": %s}' % ("[".repeat(99) + "]".repeat(99)),
		'{"player": {"state": %s}}' % ("[".repeat(600) + "]".repeat(600)),
		'{"game": %s}' % ('{"a": '.repeat(2000) + "1" + "}".repeat(2000)),
		"[1, 2, 3]",
		'"player"',
		"1e400",
		'{"player": NaN}',
		"",
	]:
		var copy := _copy(plain)
		var middle := copy.records.size() / 2
		copy.records[middle] = Plain.with_debug(copy.records[middle], text)
		out.append(Mutant.new("middle frame's debug data is %s" % text.left(40), copy.bytes()))


## Headers with values of other types.
func _header_swaps(plain: Plain, out: Array[Mutant]) -> void:
	var header: Dictionary = JSON.parse_string(plain.header.get_string_from_utf8())
	for swap: Array in [
		["frame_rate", '"60"'],
		["frame_rate", "1e400"],
		["bone_names", "{}"],
		["bone_names", "[1, 2]"],
		["metadata", "[]"],
		["metadata", '{"scene": ' + "[".repeat(300) + "]".repeat(300) + "}"],
	]:
		var edited := header.duplicate()
		edited[swap[0]] = "@swap"
		var copy := _copy(plain)
		var text := JSON.stringify(edited).replace('"@swap"', swap[1] as String)
		copy.header = text.to_utf8_buffer()
		out.append(
			Mutant.new("header %s is %s" % [swap[0], (swap[1] as String).left(40)], copy.bytes())
		)


## Declared lengths and counts far larger (or smaller) than what follows.
func _huge_lengths(plain: Plain, base: PackedByteArray, out: Array[Mutant]) -> void:
	var header_at := UltraReplayFile.MAGIC.length() + 4
	var count_at := header_at + 4 + plain.header.size()
	var first_record_at := count_at + 4
	for edit: Array in [
		["header length", header_at, 0xffffffff],
		["frame count", count_at, 0xffffffff],
		["frame count", count_at, UltraReplayFile.MAX_FRAMES],
		["frame count", count_at, plain.records.size() - 1],
		["first record length", first_record_at, 0xffffffff],
		["first record length", first_record_at, UltraReplayFrame.MAX_RECORD_BYTES],
	]:
		var bytes := base.duplicate()
		bytes.encode_u32(edit[1] as int, edit[2] as int)
		out.append(Mutant.new("%s declared %d" % [edit[0], edit[2]], bytes))
	var middle := plain.records.size() / 2
	for value: int in [0xffffffff, UltraReplayFrame.MAX_DEBUG_BYTES]:
		var copy := _copy(plain)
		var record := copy.records[middle].duplicate()
		record.encode_u32(Plain.debug_at(record), value)
		copy.records[middle] = record
		out.append(Mutant.new("middle frame's debug length declared %d" % value, copy.bytes()))
	var bones := _copy(plain)
	var record := bones.records[middle].duplicate()
	record.encode_u16(UltraReplayFrame.BONE_COUNT_OFFSET + 1, 0xffff)
	bones.records[middle] = record
	out.append(Mutant.new("middle frame declares 65535 bones", bones.bytes()))


static func _copy(plain: Plain) -> Plain:
	var copy := Plain.new()
	copy.header = plain.header
	copy.records = plain.records.duplicate()
	return copy


#endregion


#region Reading a mutant everywhere
## Writes [param mutant], loads it and, when accepted, has every reader read it to the end.
## Returns what went wrong ("" when nothing).
func _try(mutant: Mutant, path: String) -> String:
	if mutant.raw:
		var raw := FileAccess.open(path, FileAccess.WRITE)
		raw.store_buffer(mutant.bytes)
		raw.close()
	else:
		var file := FileAccess.open_compressed(path, FileAccess.WRITE, FileAccess.COMPRESSION_ZSTD)
		file.store_buffer(mutant.bytes)
		file.close()
	var capture := ErrorCapture.new()
	OS.add_logger(capture)
	var problem := await _read_everywhere(path)
	OS.remove_logger(capture)
	var errors := capture.messages()
	if not errors.is_empty():
		problem += " %d engine errors, the first: %s" % [errors.size(), errors[0]]
	for line in capture.printed:
		if line.contains("Unicode parsing error"):
			problem += " printed: " + line
	return problem


func _read_everywhere(path: String) -> String:
	var result := UltraReplayFile.load_file(path)
	var summary := UltraReplayFile.summary(path)
	if result.replay == null:
		_refused += 1
		if result.error.is_empty():
			return "refused without a message"
		return "" if summary.begins_with("error: ") else "summary of a refused file: " + summary
	_read += 1
	var replay := result.replay
	if summary.begins_with("error: "):
		return "summary refuses an accepted file: " + summary
	var rerun_problem: String = await _rerun_refusal(replay)
	var model := UltraTimelineModel.from_replay(replay)
	if model.frame_count != replay.frame_count():
		return "the timeline model has %d frames of %d" % [model.frame_count, replay.frame_count()]
	if _dock == null:
		_dock = add_node(TimelineDock.new()) as TimelineDock
	_dock.show_replay(replay)
	for i in replay.frame_count():
		_dock.select_frame(i)
	_dock._next_error()
	_show_in_preview(replay)
	var problem := rerun_problem + _play_back(replay)
	var drawer := UltraDebugDraw.drawer()
	if drawer != null:
		drawer.redraw()
	# One frame: the dock's timeline and texts are drawn, the preview's pose goes on.
	await get_tree().process_frame
	UltraDebugDraw.clear()
	if _bad_preview_bones > 0:
		problem += " %d non-finite bones in the preview" % _bad_preview_bones
	return problem


## What is wrong with the re-run's answer to [param replay] (no track here: refused with its
## reason), or "".
func _rerun_refusal(replay: UltraReplay) -> String:
	var rerun: UltraRerun.Result = await UltraRerun.run(get_tree(), replay)
	if rerun.error.is_empty() and replay.rerun == null:
		return "re-ran a replay without re-run data"
	if not rerun.error.contains(replay.rerun_unavailable):
		return "the re-run's refusal '%s' does not give the replay's reason" % rerun.error
	return ""


## Plays [param replay] with the player's own debug replay (real model, camera, bar, overlay with
## drawing on), seeking through every frame; returns what went wrong. Playback starts with the
## first replay read and goes on with each next one.
func _play_back(replay: UltraReplay) -> String:
	var debug_replay := player.get_node("DebugReplay") as UltraDebugReplay
	if not debug_replay.is_playing_back():
		if not debug_replay.start_playback(replay):
			return "playback did not start"
		debug_replay.ui.debug_option_toggled.emit(UltraReplayUI.DebugOption.OVERLAY, true)
		debug_replay.ui.debug_option_toggled.emit(UltraReplayUI.DebugOption.DEBUG_DRAW, true)
	var playback := debug_replay.playback
	playback.replay = replay
	var skeleton := playback.player.skeleton
	var camera := debug_replay.replay_camera
	for i in replay.frame_count():
		playback.seek(i)
		var frame := playback.get_current_frame()
		UltraFrameDrawer.draw(frame)
		debug_replay.overlay.set_hovered_cast(
			UltraFrameDrawer.cast_near(frame, camera, Vector2(640, 360))
		)
		if frame != null:
			for cast: Variant in UltraReplayData.array(frame.player.get("casts")):
				UltraDebugOverlay.describe_cast(UltraReplayData.dictionary(cast))
		for bone in skeleton.get_bone_count():
			if not skeleton.get_bone_pose(bone).is_finite():
				return "frame %d: bone %d of the playback model is not finite" % [i, bone]
		if not playback.player.global_transform.is_finite():
			return "frame %d: the playback model's placement is not finite" % i
	debug_replay.ui.copy_errors()
	if playback.current_frame != replay.frame_count() - 1:
		return "playback stopped at %d of %d" % [playback.current_frame, replay.frame_count()]
	return ""


func _show_in_preview(replay: UltraReplay) -> void:
	if _preview == null:
		_preview = add_node(ReplayPreview.new()) as ReplayPreview
		_preview.model_scene = MANNEQUIN
		# As in the editor, the preview updates while the game's tree is paused (playback).
		_preview.process_mode = Node.PROCESS_MODE_ALWAYS
	for i in replay.frame_count():
		var frame := replay.get_frame(i)
		if frame != null:
			_preview.show_frame(frame)
	var skeletons := _preview.find_children("*", "Skeleton3D", true, false)
	if not skeletons.is_empty():
		var skeleton := skeletons[0] as Skeleton3D
		if not skeleton.skeleton_updated.is_connected(_check_preview_bones):
			skeleton.skeleton_updated.connect(_check_preview_bones.bind(skeleton))


func _check_preview_bones(skeleton: Skeleton3D) -> void:
	for bone in skeleton.get_bone_count():
		_preview_bones += 1
		if not skeleton.get_bone_global_pose(bone).is_finite():
			_bad_preview_bones += 1


#endregion


func test_every_mutant_is_refused_with_a_message_or_read_to_the_end_by_every_reader() -> void:
	await _record()
	var list := mutants(_base, FileAccess.get_file_as_bytes(_source), SEED)
	assert_gt(list.size(), 50, "at least 50 mutants")
	var failures: PackedStringArray = []
	for i in list.size():
		var problem := await _try(list[i], DIR.path_join("m%d.uvreplay" % i))
		if not problem.is_empty():
			failures.append("%s: %s" % [list[i].name, problem])
	print(
		(
			(
				"replay fuzz (seed %d, source %08x): %d mutants, %d refused with a message,"
				+ " %d read to the end by every reader; %d failures, %d preview bone poses checked"
			)
			% [SEED, hash(_base), list.size(), _refused, _read, failures.size(), _preview_bones]
		)
	)
	assert_eq(failures.size(), 0, "\n".join(failures))
	assert_gt(_refused, 10, "some mutants are refused")
	assert_gt(_read, 10, "some mutants are read")
	assert_gt(_preview_bones, 0, "the preview's pose was checked")


func test_the_same_seed_gives_the_same_mutants() -> void:
	await _record()
	var file := FileAccess.get_file_as_bytes(_source)
	var first := mutants(_base, file, SEED)
	var again := mutants(_base, file, SEED)
	var other := mutants(_base, file, SEED + 1)
	assert_eq(again.size(), first.size())
	var same := 0
	var differ := 0
	for i in mini(first.size(), again.size()):
		same += 1 if first[i].bytes == again[i].bytes and first[i].name == again[i].name else 0
	for i in mini(first.size(), other.size()):
		differ += 1 if first[i].bytes != other[i].bytes else 0
	assert_eq(same, first.size(), "every mutant is the same")
	assert_gt(differ, 0, "another seed gives other mutants")
