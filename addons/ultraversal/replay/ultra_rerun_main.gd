extends SceneTree
## Re-runs a replay from the command line (UltraRerun) and saves the new run beside it.
##
## [codeblock]
## godot --headless --fixed-fps 60 --path <project> \
##     -s res://addons/ultraversal/replay/ultra_rerun_main.gd -- <replay path> [change …]
## [/codeblock]
## Prints [code]RERUN frames=<n> max_deviation=<metres> first_divergence=<frame or none>[/code],
## then [code]RERUN_OUT <absolute path of the new replay>[/code], and exits with 0. A replay that
## cannot be re-run (or a change that does not apply) prints one line
## [code]RERUN_ERROR <reason>[/code] and exits with 1 (2: no replay given). The editor's dock
## and [code]make rerun[/code] run it.

const UltraReplayFile := preload("res://addons/ultraversal/replay/ultra_replay_file.gd")
const UltraRerun := preload("res://addons/ultraversal/replay/ultra_rerun.gd")


func _init() -> void:
	_run.call_deferred()


func _run() -> void:
	var arguments := OS.get_cmdline_user_args()
	if arguments.is_empty():
		_refuse("usage: -- <replay path> [res://<file>:<property>=<value> …]", 2)
		return
	var path := arguments[0]
	var loaded := UltraReplayFile.load_file(path)
	if loaded.replay == null:
		_refuse(loaded.error, 1)
		return
	var result: UltraRerun.Result = await UltraRerun.run(self, loaded.replay, arguments.slice(1))
	if not result.error.is_empty():
		_refuse("%s: %s" % [path.get_file(), result.error], 1)
		return
	var out := UltraRerun.output_path(path)
	var error := UltraReplayFile.save(result.replay, out)
	if error != OK:
		_refuse("saving %s failed: %s" % [out, error_string(error)], 1)
		return
	print(result.line())
	print("RERUN_OUT " + ProjectSettings.globalize_path(out))
	quit(0)


func _refuse(reason: String, code: int) -> void:
	print("RERUN_ERROR " + reason.replace("\n", " "))
	quit(code)
