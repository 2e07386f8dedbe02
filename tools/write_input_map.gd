extends SceneTree
## Writes Ultraversal's default input map (UltraInputActions.BINDINGS) into project.godot.
##
## Run after changing the bindings:
## [code]tools/godot.sh --headless -s tools/write_input_map.gd[/code].


func _init() -> void:
	var actions: GDScript = load("res://addons/ultraversal/input/ultra_input_actions.gd")
	var bindings: Dictionary = actions.get("BINDINGS")
	for action: StringName in bindings:
		ProjectSettings.set_setting("input/" + action, actions.call("project_setting_for", action))
	var error := ProjectSettings.save()
	print("input map written: %d actions (%s)" % [bindings.size(), error_string(error)])
	quit(0 if error == OK else 1)
