extends SceneTree
## Prints a replay file's summary, or a one-line error and exit code 1 for a bad file.
##
## [code]make replay-check FILE=path/to/run.uvreplay[/code], or
## [code]tools/godot.sh --headless -s tools/replay_check.gd -- path/to/run.uvreplay[/code].

const UltraReplayFile := preload("res://addons/ultraversal/replay/ultra_replay_file.gd")


func _init() -> void:
	var args := OS.get_cmdline_user_args()
	if args.size() != 1:
		printerr("usage: replay_check.gd -- <file.uvreplay>")
		quit(2)
		return
	var path := args[0]
	if not path.begins_with("res://") and not path.begins_with("user://"):
		path = path if path.is_absolute_path() else OS.get_environment("PWD").path_join(path)
	var line := UltraReplayFile.summary(path)
	if line.begins_with("error: "):
		printerr(line)
		quit(1)
	else:
		print(line)
		quit(0)
