@tool
extends RefCounted
## The Replay dock's "Re-run with the current values": runs the re-run script in a second,
## headless Godot on a replay file and reads what it prints.
##
## The re-run script ([method default_script]) feeds the replay's recorded input to the real
## player in a fresh scene and writes a new replay beside the old one. The protocol, one line
## each:
## [codeblock]
## <godot> --headless --fixed-fps 60 --path <project> -s <the script> -- <replay>
## RERUN frames=<n> max_deviation=<metres> first_divergence=<frame or none>
## RERUN_OUT <absolute path of the new replay>          (exit code 0)
## RERUN_ERROR <reason>                                  (refused: exit code not 0)
## [/codeblock]
## The process runs on a thread (the editor stays responsive); [signal finished] comes on the
## main thread with the [method parse]d result. [method parse] is pure and tested directly.

## Emitted on the main thread when the re-run ended (or could not start).
signal finished(result: Result)

## A script of the replay folder, the re-run script's neighbour.
const _REPLAY_FILE_SCRIPT: Script = preload("res://addons/ultraversal/replay/ultra_replay_file.gd")

## The re-run script's file name: it sits beside the replay scripts, in the addon's
## [code]replay/[/code] folder (wherever the addon is installed).
const SCRIPT_NAME := "ultra_rerun_main.gd"

## The summary line's prefix.
const SUMMARY_PREFIX := "RERUN "
## The new replay's line prefix.
const OUT_PREFIX := "RERUN_OUT "
## The refusal's line prefix.
const ERROR_PREFIX := "RERUN_ERROR "


## What a re-run answered.
class Result:
	extends RefCounted
	## Whether it ran and wrote a new replay ([member out_path]).
	var ok := false
	## Why not, when not [member ok] (the script's RERUN_ERROR reason, or what went wrong).
	var error := ""
	## Frames re-run (−1 when not printed).
	var frames := -1
	## The largest distance between the recorded and the re-run body, metres (−1 when not printed).
	var max_deviation := -1.0
	## The first frame where the runs part, −1 for [code]none[/code] (or when not printed).
	var first_divergence := -1
	## The new replay's absolute path.
	var out_path := ""

	## One line for the dock's status.
	func summary() -> String:
		if not ok:
			return "Re-run refused: %s" % error
		var part := "none" if first_divergence < 0 else "frame %d" % (first_divergence + 1)
		return (
			"Re-run: %d frames, max deviation %.4f m, first divergence %s"
			% [frames, max_deviation, part]
		)


## Whether a re-run is running.
var running := false
## The script the second Godot runs (a project may put its own re-run there).
var script_path := default_script()

var _thread: Thread


## The re-run script the second Godot runs: [constant SCRIPT_NAME] in the folder of the replay
## scripts (the addon's [code]replay/[/code] folder, wherever the addon is installed).
static func default_script() -> String:
	return _REPLAY_FILE_SCRIPT.resource_path.get_base_dir().path_join(SCRIPT_NAME)


## Reads a re-run's [param output] (stdout and stderr, any other lines ignored) and its
## [param exit_code]: a result with the summary and the new replay's path, or the reason it was
## refused (the RERUN_ERROR line; else the exit code and the last line printed).
static func parse(output: String, exit_code: int) -> Result:
	var result := Result.new()
	var last_line := ""
	var summary_seen := false
	for raw in output.split("\n"):
		var line := raw.strip_edges()
		if line.is_empty():
			continue
		last_line = line
		if line.begins_with(ERROR_PREFIX):
			result.error = line.substr(ERROR_PREFIX.length()).strip_edges()
		elif line.begins_with(OUT_PREFIX):
			result.out_path = line.substr(OUT_PREFIX.length()).strip_edges()
		elif line.begins_with(SUMMARY_PREFIX):
			summary_seen = _read_summary(line.substr(SUMMARY_PREFIX.length()), result)
	if exit_code != 0:
		if result.error.is_empty():
			result.error = (
				"the re-run exited with code %d%s"
				% [exit_code, "" if last_line.is_empty() else " (%s)" % last_line]
			)
		return result
	if not result.error.is_empty():
		return result
	if not summary_seen:
		result.error = "the re-run printed no RERUN summary line"
	elif result.out_path.is_empty():
		result.error = "the re-run printed no RERUN_OUT line"
	else:
		result.ok = true
	return result


## The second Godot's arguments for re-running [param replay_path] in the project at
## [param project_dir] (both absolute) with [param script] (default: [method default_script]).
static func arguments(
	project_dir: String, replay_path: String, script: String = ""
) -> PackedStringArray:
	if script.is_empty():
		script = default_script()
	return PackedStringArray(
		[
			"--headless",
			"--fixed-fps",
			"60",
			"--path",
			project_dir,
			"-s",
			script,
			"--",
			replay_path,
		]
	)


## Why [param replay_path] cannot be re-run from here ("" when it can): no file, or no re-run
## script in this project.
static func unavailable_reason(replay_path: String, script: String = "") -> String:
	if script.is_empty():
		script = default_script()
	if replay_path.is_empty():
		return "re-run needs a replay file: open one (or save the game's span, then open it)"
	if not FileAccess.file_exists(replay_path):
		return "the replay file %s is gone" % replay_path
	if not FileAccess.file_exists(script):
		return "the re-run script %s is missing from this project" % script
	return ""


## Starts re-running [param replay_path] (absolute) in a second Godot; returns "" when started
## ([signal finished] follows), else why not (nothing started).
func start(replay_path: String) -> String:
	if running:
		return "a re-run is already running"
	var reason := unavailable_reason(replay_path, script_path)
	if not reason.is_empty():
		return reason
	var executable := OS.get_executable_path()
	var args := arguments(ProjectSettings.globalize_path("res://"), replay_path, script_path)
	running = true
	_thread = Thread.new()
	_thread.start(_run.bind(executable, args))
	return ""


## Waits for a running re-run (the dock leaving the editor).
func stop() -> void:
	if _thread != null and _thread.is_started():
		_thread.wait_to_finish()
	_thread = null
	running = false


func _run(executable: String, args: PackedStringArray) -> void:
	var output: Array = []
	var code := OS.execute(executable, args, output, true)
	var text := "\n".join(PackedStringArray(output))
	_finish.call_deferred(text, code)


func _finish(text: String, code: int) -> void:
	if _thread != null and _thread.is_started():
		_thread.wait_to_finish()
	_thread = null
	running = false
	finished.emit(parse(text, code))


## Reads [code]frames=… max_deviation=… first_divergence=…[/code] into [param result]; whether
## all three were there and well formed.
static func _read_summary(fields: String, result: Result) -> bool:
	var seen := 0
	for field in fields.split(" ", false):
		var pair := field.split("=", true, 1)
		if pair.size() != 2:
			continue
		var value := pair[1]
		match pair[0]:
			"frames":
				if value.is_valid_int():
					result.frames = value.to_int()
					seen += 1
			"max_deviation":
				if value.is_valid_float() and is_finite(value.to_float()):
					result.max_deviation = value.to_float()
					seen += 1
			"first_divergence":
				if value == "none":
					result.first_divergence = -1
					seen += 1
				elif value.is_valid_int():
					result.first_divergence = value.to_int()
					seen += 1
	return seen == 3
