extends SceneTree
## Makes a player from a scene that holds a Skeleton3D: guesses its bones, adds the six
## animators and writes <name>_player.tscn beside it (UltraPlayerMaker); prints what it guessed
## and could not. Exit code 1 when nothing was written.
##
## [code]make make-player SCENE=path/to/character.tscn[/code], or
## [code]tools/godot.sh --headless --path . -s res://tools/make_player.gd -- character.tscn[/code]
## ([code]--template=res://…[/code] for another player scene than the project's).

const TEMPLATE := "res://scenes/player/player.tscn"


func _init() -> void:
	_run.call_deferred()


func _run() -> void:
	var paths := PackedStringArray()
	var template := TEMPLATE
	for argument in OS.get_cmdline_user_args():
		if argument.begins_with("--template="):
			template = argument.trim_prefix("--template=")
		else:
			paths.append(argument)
	if paths.size() != 1:
		printerr("usage: make_player.gd -- <scene.tscn> [--template=res://player.tscn]")
		quit(2)
		return
	var made := UltraPlayerMaker.make(_resource_path(paths[0]), template)
	for line in made.describe():
		print(line)
	quit(0 if made.error.is_empty() else 1)


## A path inside the project as res://…; any other path as it is.
func _resource_path(path: String) -> String:
	if path.begins_with("res://") or path.begins_with("user://"):
		return path
	var absolute := path if path.is_absolute_path() else OS.get_environment("PWD").path_join(path)
	var project := ProjectSettings.globalize_path("res://")
	if absolute.begins_with(project):
		return "res://" + absolute.trim_prefix(project)
	return absolute
