extends RefCounted
## Saves and loads replays: a ZSTD-compressed file of plain data with a magic and a version.
##
## [codeblock]
## var error := UltraReplayFile.save(replay, "user://replays/run.uvreplay")
## var result := UltraReplayFile.load_file("user://replays/run.uvreplay")
## if result.replay == null:
##     push_warning(result.error)   # "not a replay file", "truncated", "version 3 is newer", …
## [/codeblock]
## Layout, inside [method FileAccess.open_compressed] (ZSTD):
## [codeblock]
## "ULTRAVRP"  magic, 8 bytes
## u32         format version (FORMAT_VERSION)
## u32 + JSON  header: frame rate, bone names, metadata (plain data), and "rerun": the re-run
##             track's header (scene, entity, changes, random seed, start, action and state
##             names, frame count, replay offset) or "rerun_unavailable": why there is none
## u32         frame count
## per frame:  u32 length + frame record (UltraReplayFrame.encode)
## "RRUN"      (when the header has "rerun") the re-run track's frames:
## u32 + bytes   n × 44 bytes (UltraRerunTrack: held-action masks, look turns, positions,
##               velocities, states, one array after the other)
## "ENDR"      end marker
## [/codeblock]
## Version 2 added the re-run track. A version-1 file reads as before and plays; it cannot be
## re-run ([member UltraReplay.rerun_unavailable] says so). A version-2 file whose re-run data is
## unsound reads and plays too, and says why it cannot be re-run.
## Reading never decodes objects and never trusts a length: every declared size is checked
## against what the file holds, so a truncated, corrupt, foreign or future file is refused with a
## message and nothing else changes. Loading checks every frame's structure and keeps the frames
## encoded; a frame's values are decoded (and checked) when it is read. Text must be UTF-8 and
## nesting is cut at UltraReplayData.MAX_DEPTH; what a structurally sound file holds
## in its debug data may still be of any type, so its readers use UltraReplayData's getters.

const UltraReplay := preload("res://addons/ultraversal/replay/ultra_replay.gd")
const UltraReplayBoneNames := preload("res://addons/ultraversal/replay/ultra_replay_bone_names.gd")
const UltraReplayData := preload("res://addons/ultraversal/replay/ultra_replay_data.gd")
const UltraReplayFrame := preload("res://addons/ultraversal/replay/ultra_replay_frame.gd")
const UltraRerunTrack := preload("res://addons/ultraversal/replay/ultra_rerun_track.gd")

## The first bytes of a replay (after decompression).
const MAGIC := "ULTRAVRP"
## The end marker.
const END_MAGIC := "ENDR"
## The marker of the re-run track's frames.
const RERUN_MAGIC := "RRUN"
## The format this code writes (2: with the re-run track); it reads versions 1 and 2.
const FORMAT_VERSION := 2
## The first version whose files can hold a re-run track.
const RERUN_VERSION := 2
## Why a file of an older version cannot be re-run.
const OLD_VERSION_NO_RERUN := (
	"it was written in format version %d, before replays kept what a re-run needs: it plays, "
	+ "but cannot be re-run"
)
## The file extension replays are saved with.
const EXTENSION := "uvreplay"
## The most frames a file may declare (30 minutes at 240 Hz).
const MAX_FRAMES := 30 * 60 * 240
## The largest header a file may declare, in bytes.
const MAX_HEADER_BYTES := 1 << 20
## Godot's compressed-file magic and the ZSTD mode number in its header.
const _GODOT_COMPRESSED_MAGIC := "GCPF"
const _ZSTD_MODE := 2


## What [method load_file] returns: the replay, or [code]null[/code] and why.
class LoadResult:
	extends RefCounted
	## The loaded replay ([code]null[/code] when refused).
	var replay: UltraReplay
	## Why the file was refused (empty on success).
	var error := ""


## Writes [param replay] to [param path] (folders are created); returns the engine error code.
static func save(replay: UltraReplay, path: String) -> Error:
	var folder := path.get_base_dir()
	if not folder.is_empty() and not DirAccess.dir_exists_absolute(folder):
		var made := DirAccess.make_dir_recursive_absolute(folder)
		if made != OK:
			return made
	var file := FileAccess.open_compressed(path, FileAccess.WRITE, FileAccess.COMPRESSION_ZSTD)
	if file == null:
		return FileAccess.get_open_error()
	file.store_buffer(MAGIC.to_ascii_buffer())
	file.store_32(FORMAT_VERSION)
	var fields := {
		"frame_rate": replay.frame_rate,
		"bone_names": Array(replay.bone_names),
		"metadata": UltraReplayFrame.plain(replay.metadata),
	}
	if replay.rerun != null:
		fields["rerun"] = replay.rerun.to_header()
	else:
		fields["rerun_unavailable"] = replay.rerun_unavailable
	var header := JSON.stringify(fields)
	var header_bytes := header.to_utf8_buffer()
	file.store_32(header_bytes.size())
	file.store_buffer(header_bytes)
	file.store_32(replay.frame_count())
	for i in replay.frame_count():
		var record := replay.get_record(i)
		file.store_32(record.size())
		file.store_buffer(record)
	if replay.rerun != null:
		var track := replay.rerun.frames_to_bytes()
		file.store_buffer(RERUN_MAGIC.to_ascii_buffer())
		file.store_32(track.size())
		file.store_buffer(track)
	file.store_buffer(END_MAGIC.to_ascii_buffer())
	var error := file.get_error()
	file.close()
	return error


## Reads the replay at [param path]; on any problem the result's replay is [code]null[/code] and
## its error says what is wrong. Nothing outside the result changes.
static func load_file(path: String) -> LoadResult:
	var result := LoadResult.new()
	var container_error := _check_container(path)
	if not container_error.is_empty():
		result.error = container_error
		return result
	var file := FileAccess.open_compressed(path, FileAccess.READ, FileAccess.COMPRESSION_ZSTD)
	if file == null:
		result.error = "%s: not a replay file (cannot open it as compressed data)" % path
		return result
	var replay := UltraReplay.new()
	result.error = _read(file, replay)
	file.close()
	if result.error.is_empty():
		result.replay = replay
	else:
		result.error = "%s: %s" % [path, result.error]
	return result


## One line about the replay at [param path]: frames, duration, rate, bones, whether it can be
## re-run — or the error.
static func summary(path: String) -> String:
	var result := load_file(path)
	if result.replay == null:
		return "error: " + result.error
	var replay := result.replay
	var with_model := 0
	var with_debug := 0
	for frame in replay.frames():
		with_model += 1 if frame.has_model else 0
		with_debug += 1 if not frame.player.is_empty() or not frame.game.is_empty() else 0
	var rerun := (
		"re-run: %d frames from the start of %s" % [replay.rerun.frame_count(), replay.rerun.scene]
		if replay.rerun != null
		else "cannot be re-run: " + replay.rerun_unavailable
	)
	return (
		"%s: %d frames, %.2f s at %.0f Hz, %d bones, %d frames with model data, %d with debug data, %s"
		% [
			path.get_file(),
			replay.frame_count(),
			replay.duration(),
			replay.frame_rate,
			replay.bone_names.size(),
			with_model,
			with_debug,
			rerun,
		]
	)


## Checks Godot's compressed container before decompressing: magic, ZSTD mode, and that the
## block sizes it declares add up to the file's length (a truncated file fails here).
static func _check_container(path: String) -> String:
	if not FileAccess.file_exists(path):
		return "%s: no such file" % path
	var raw := FileAccess.open(path, FileAccess.READ)
	if raw == null:
		return "%s: cannot be read (%s)" % [path, error_string(FileAccess.get_open_error())]
	var length := raw.get_length()
	if length < 16:
		return "%s: not a replay file (%d bytes)" % [path, length]
	if raw.get_buffer(4).get_string_from_ascii() != _GODOT_COMPRESSED_MAGIC:
		return "%s: not a replay file (no compressed-data header)" % path
	var mode := raw.get_32()
	var block_size := raw.get_32()
	var total := raw.get_32()
	if mode != _ZSTD_MODE:
		return "%s: not a replay file (compression mode %d, expected ZSTD)" % [path, mode]
	if block_size == 0 or block_size > 1 << 26:
		return "%s: corrupt (block size %d)" % [path, block_size]
	var blocks := total / block_size + 1
	if 16 + blocks * 4 + 4 > length:
		return "%s: truncated (its block table is cut)" % path
	# Header, block table, blocks, and the magic repeated at the very end.
	var expected := 16 + blocks * 4 + 4
	for i in blocks:
		expected += raw.get_32()
	if expected != length:
		return "%s: truncated or corrupt (%d bytes, its blocks need %d)" % [path, length, expected]
	raw.seek(length - 4)
	if raw.get_buffer(4).get_string_from_ascii() != _GODOT_COMPRESSED_MAGIC:
		return "%s: truncated or corrupt (no end marker)" % path
	return ""


static func _read(file: FileAccess, replay: UltraReplay) -> String:
	var size := file.get_length()
	if (
		size < MAGIC.length() + 4
		or file.get_buffer(MAGIC.length()).get_string_from_ascii() != MAGIC
	):
		return "not a replay file (wrong magic)"
	var version := file.get_32()
	if version > FORMAT_VERSION:
		return (
			"format version %d is newer than this Ultraversal reads (%d)"
			% [version, FORMAT_VERSION]
		)
	if version < 1:
		return "unknown format version %d" % version
	var header_size := _read_length(file, MAX_HEADER_BYTES)
	if header_size < 0:
		return "truncated or corrupt header length"
	var header_text: Variant = UltraReplayData.utf8_text(file.get_buffer(header_size))
	if header_text == null:
		return "corrupt header (not UTF-8 text)"
	var parser := JSON.new()
	if parser.parse(header_text as String) != OK:
		return "corrupt header (not JSON)"
	var header_error := _apply_header(parser.data, replay)
	if not header_error.is_empty():
		return header_error
	var rerun_header: Variant = null
	if version < RERUN_VERSION:
		replay.rerun_unavailable = OLD_VERSION_NO_RERUN % version
	else:
		var fields := parser.data as Dictionary
		rerun_header = fields.get("rerun")
		replay.rerun_unavailable = UltraReplayData.text(
			fields.get("rerun_unavailable"), UltraReplay.NO_RERUN
		)
	if file.get_length() - file.get_position() < 4:
		return "truncated before the frame count"
	var count := file.get_32()
	if count > MAX_FRAMES:
		return "declares %d frames (at most %d)" % [count, MAX_FRAMES]
	var bones := replay.bone_names.size()
	for i in count:
		var record_size := _read_length(file, UltraReplayFrame.MAX_RECORD_BYTES)
		if record_size < 0:
			return "truncated or corrupt at frame %d of %d" % [i, count]
		var record := file.get_buffer(record_size)
		var problem := UltraReplayFrame.check_structure(record, bones)
		if not problem.is_empty():
			return "frame %d: %s" % [i, problem]
		replay.push_record(record)
	# The structure of every frame is checked; the values of the first and last are decoded too,
	# so a file written by something else is caught here rather than on the first seek.
	for index: int in [0, count - 1]:
		if count > 0 and replay.get_frame(index) == null:
			return replay.last_error
	if version >= RERUN_VERSION and rerun_header != null:
		var track_error := _read_track(file, rerun_header, replay)
		if not track_error.is_empty():
			return track_error
	if file.get_length() - file.get_position() != END_MAGIC.length():
		return "trailing or missing data after the frames"
	if file.get_buffer(END_MAGIC.length()).get_string_from_ascii() != END_MAGIC:
		return "missing end marker (truncated or corrupt)"
	return ""


## Reads the re-run track's frames into [param replay]: a file cut inside them is refused; sound
## frames with unsound values leave the replay playable, without a re-run, saying why.
static func _read_track(file: FileAccess, header: Variant, replay: UltraReplay) -> String:
	if file.get_length() - file.get_position() < RERUN_MAGIC.length() + 4:
		return "truncated before the re-run data"
	if file.get_buffer(RERUN_MAGIC.length()).get_string_from_ascii() != RERUN_MAGIC:
		return "corrupt (the header declares re-run data, the file holds none)"
	var size := _read_length(file, MAX_FRAMES * UltraRerunTrack.BYTES_PER_FRAME)
	if size < 0:
		return "truncated or corrupt re-run data"
	var error: Array[String] = []
	replay.rerun = UltraRerunTrack.from_file(header, file.get_buffer(size), error)
	replay.rerun_unavailable = "" if replay.rerun != null else error[0]
	return ""


## A u32 length no larger than [param limit] nor than what remains after it; −1 otherwise.
static func _read_length(file: FileAccess, limit: int) -> int:
	if file.get_length() - file.get_position() < 4:
		return -1
	var value := file.get_32()
	if value > limit or value > file.get_length() - file.get_position():
		return -1
	return value


static func _apply_header(data: Variant, replay: UltraReplay) -> String:
	if not data is Dictionary:
		return "corrupt header (not a dictionary)"
	var header := data as Dictionary
	var rate_value: Variant = header.get("frame_rate")
	var rate := rate_value as float if rate_value is float or rate_value is int else NAN
	if not is_finite(rate) or rate <= 0.0 or rate > 10000.0:
		return "corrupt header (frame rate %s)" % str(rate_value)
	replay.frame_rate = rate
	var names: Variant = header.get("bone_names", [])
	if not names is Array or (names as Array).size() > UltraReplayFrame.MAX_BONES:
		return "corrupt header (bone names)"
	for bone_name: Variant in names as Array:
		if not bone_name is String:
			return "corrupt header (a bone name is not text)"
		replay.bone_names.append(bone_name as String)
	# A file recorded before the mannequin's bones took Godot's humanoid names.
	replay.bone_names = UltraReplayBoneNames.upgraded(replay.bone_names)
	var metadata: Variant = header.get("metadata", {})
	replay.metadata = UltraReplayData.dictionary(UltraReplayData.bounded(metadata))
	return ""
