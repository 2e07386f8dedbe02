extends SceneTree
## Loads every GDScript of the project (not the deployed tool addons) and reports those that fail
## to compile. Exit code 1 when any does.
## [br]Run: [code]tools/godot.sh --headless -s tools/check_scripts.gd[/code].

const ROOTS: Array[String] = [
	"res://addons/ultraversal",
	"res://scenes",
	"res://states",
	"res://drivers",
	"res://tests",
	"res://tutorials",
	"res://tools",
]


func _init() -> void:
	# Autoloads (StateMachine) are global names only once the tree runs.
	_check.call_deferred()


func _check() -> void:
	var failed := 0
	var total := 0
	for root in ROOTS:
		for path in _scripts_under(root):
			total += 1
			var script := load(path) as GDScript
			if script == null or not script.can_instantiate():
				failed += 1
				printerr("does not compile: ", path)
	print("%d scripts, %d failed to compile" % [total, failed])
	quit(1 if failed > 0 else 0)


func _scripts_under(dir_path: String) -> Array[String]:
	var found: Array[String] = []
	var dir := DirAccess.open(dir_path)
	# A folder holding a .gdignore is not part of the project for Godot.
	if dir == null or FileAccess.file_exists(dir_path.path_join(".gdignore")):
		return found
	for file in dir.get_files():
		if file.ends_with(".gd"):
			found.append(dir_path.path_join(file))
	for sub in dir.get_directories():
		found.append_array(_scripts_under(dir_path.path_join(sub)))
	return found
