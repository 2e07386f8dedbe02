extends RefCounted
## What the docs check asks the project and Godot: which files, folders, classes, members,
## methods, node paths, input bindings, `make` targets and counts exist. The rules that read
## the Markdown are in docs_checker.gd; this side knows the project (tests/docs/test_docs.gd).
##
## Files are the project's own: every folder under [code]res://[/code] but those starting with a
## dot, [code]out/[/code] and the test runners' deployed addons (the git-ignored ones, which
## [method is_ignored] reads from [code].gitignore[/code]). The addon download's files come from
## [code]tools/package.py --manifest[/code] (its relocation map), so a
## [code]res://addons/ultraversal/parkour/…[/code] path is checked against what the build makes.

## The file suffixes whose text is "the code": names in backticks must be found in it.
const CODE_SUFFIXES: PackedStringArray = [
	"gd", "tscn", "tres", "cfg", "godot", "gdshader", "json", "toml", "py", "sh"
]
## Folders of the project never walked (caches, outputs, the deployed test addons).
const SKIPPED_DIRS: PackedStringArray = [
	"out",
	"addons/gd-tools-test",
	"addons/gd-tools-coverage",
	"addons/gd-tools-editor",
	"addons/gut"
]
## Where a compile's messages come from when a snippet fails (a Godot of its own, see
## [method compile]).
const COMPILER := "res://tests/docs/compile_snippet.gd"
## What [code]compile_snippet.gd[/code] prints before each error.
const COMPILER_PREFIX := "DOCS_COMPILE_ERROR "

## Every file of the project, relative ("addons/ultraversal/plugin.cfg").
var files: PackedStringArray = []
## Every folder that holds one of [member files] (relative, no trailing slash).
var dirs := {}
## The addon download's files (its paths, "addons/ultraversal/parkour/…") → their sources.
var package := {}
## The project template's files (relative).
var template: PackedStringArray = []
## Why the download manifest could not be read ("" when it was).
var package_error := ""
## Every `make` target of the Makefile → its recipe (variables it uses expanded once).
var make_targets := {}

var _code := ""
var _words := {}
var _functions := {}
var _preloads := {}
var _inner_classes := {}
var _node_paths := {}
var _global_classes := {}
var _autoloads := {}
var _ignored: PackedStringArray = []
var _members := {}
## A static variable's declaration: [code]static var name[/code] at the start of a line.
var _static_var := RegEx.create_from_string("(?m)^static var ([A-Za-z_][A-Za-z0-9_]*)")
var _native_methods := {}
var _counts := {}
var _names := {}


func _init() -> void:
	_walk("")
	for path in files:
		var parts := path.split("/")
		for i in range(1, parts.size()):
			dirs["/".join(parts.slice(0, i))] = true
	for path in files:
		_add_name(path.get_file(), path)
	for dir: String in dirs:
		_add_name(dir.get_file() + "/", dir)
	_read_code()
	for entry: Dictionary in ProjectSettings.get_global_class_list():
		_global_classes[str(entry["class"])] = str(entry["path"])
	for property: Dictionary in ProjectSettings.get_property_list():
		var name := str(property["name"])
		if name.begins_with("autoload/"):
			var value := str(ProjectSettings.get_setting(name)).trim_prefix("*")
			_autoloads[name.trim_prefix("autoload/")] = value
	_read_gitignore()
	_read_makefile()
	_read_manifest()


#region Files
func _walk(relative: String) -> void:
	var dir := DirAccess.open("res://" + relative)
	if dir == null:
		return
	dir.include_hidden = true
	for name in dir.get_files():
		files.append(relative + name)
	for name in dir.get_directories():
		var sub := relative + name
		if name.begins_with(".") and name != ".ci":
			continue
		if SKIPPED_DIRS.has(sub):
			continue
		_walk(sub + "/")


func _add_name(name: String, path: String) -> void:
	var paths: PackedStringArray = _names.get(name, PackedStringArray())
	paths.append(path)
	_names[name] = paths


## The files (or, for "name/", the folders) of the project named [param name], under [param
## under] ("" for anywhere).
func named(name: String, under: String = "") -> PackedStringArray:
	var found := PackedStringArray()
	for path: String in _names.get(name, PackedStringArray()):
		if under.is_empty() or path.begins_with(under + "/"):
			found.append(path)
	return found


## Whether some file of the project has the suffix [param extension] ("tres").
func has_extension(extension: String) -> bool:
	for path in files:
		if path.get_extension() == extension:
			return true
	return false


## "file", "dir" or "" for a path relative to the project (a trailing "/" asks for a folder).
func kind_of(path: String) -> String:
	var clean := path.trim_suffix("/")
	if clean.is_empty() or clean == ".":
		return "dir"
	if not path.ends_with("/") and FileAccess.file_exists("res://" + clean):
		return "file"
	if DirAccess.dir_exists_absolute("res://" + clean):
		return "dir"
	return ""


## Whether some file or folder of the project matches [param pattern] ([code]*[/code] and
## [code]?[/code] wildcards; a trailing "/" asks for a folder).
func glob(pattern: String) -> bool:
	if pattern.ends_with("/"):
		var folder := pattern.trim_suffix("/")
		for dir: String in dirs:
			if dir.match(folder):
				return true
		return false
	for path in files:
		if path.match(pattern):
			return true
	for dir: String in dirs:
		if dir.match(pattern):
			return true
	return false


## Whether the addon download holds [param path] ("addons/ultraversal/…", a file or folder;
## wildcards allowed).
func in_package(path: String) -> bool:
	var clean := path.trim_suffix("/")
	for file: String in package:
		if file == clean or file.begins_with(clean + "/") or file.match(clean):
			return true
	return false


## Whether git ignores [param path] (a generated file: a cache, an output, a deployed addon),
## by the project's [code].gitignore[/code].
func is_ignored(path: String) -> bool:
	var parts := path.trim_suffix("/").split("/")
	for pattern in _ignored:
		var anchored := pattern.trim_prefix("/").contains("/")
		var clean := pattern.trim_prefix("/")
		for i in parts.size():
			if anchored:
				if "/".join(parts.slice(0, i + 1)).match(clean):
					return true
			elif parts[i].match(clean):
				return true
	return false


func _read_gitignore() -> void:
	for line in FileAccess.get_file_as_string("res://.gitignore").split("\n"):
		var pattern := line.strip_edges()
		if pattern.is_empty() or pattern.begins_with("#") or pattern.begins_with("!"):
			continue
		_ignored.append(pattern.trim_suffix("/"))


func _read_manifest() -> void:
	var output: Array = []
	var script := ProjectSettings.globalize_path("res://tools/package.py")
	# The project's Godot launcher gives this process its own libraries (tools/godot.sh); a
	# program of the system must not inherit them.
	var libraries := OS.get_environment("LD_LIBRARY_PATH")
	OS.unset_environment("LD_LIBRARY_PATH")
	for python: String in ["python3", "python"]:
		output.clear()
		var status := OS.execute(python, [script, "--manifest"], output, true)
		if status == 0:
			var parsed: Variant = JSON.parse_string(str(output[0]))
			if parsed is Dictionary:
				package = (parsed as Dictionary).get("addon", {})
				template = PackedStringArray((parsed as Dictionary).get("project", []) as Array)
				break
	if not libraries.is_empty():
		OS.set_environment("LD_LIBRARY_PATH", libraries)
	if not package.is_empty():
		return
	package_error = (
		"tools/package.py --manifest gave no manifest: %s"
		% ("no output" if output.is_empty() else str(output[0]).strip_edges().left(300))
	)


#endregion


#region Code
func _read_code() -> void:
	var chunks := PackedStringArray()
	var word := RegEx.create_from_string("[A-Za-z_][A-Za-z0-9_]*")
	var function := RegEx.create_from_string("(?m)^\\s*(?:static\\s+)?func\\s+(\\w+)")
	var preload_const := RegEx.create_from_string(
		'(?m)^\\s*const\\s+(\\w+)\\s*:?=\\s*preload\\(\\s*"([^"]+\\.gd)"\\s*\\)'
	)
	var inner := RegEx.create_from_string("(?m)^\\s*class\\s+(\\w+)")
	var node := RegEx.create_from_string('(?m)^\\[node name="([^"]+)"(?:[^\\]]*?parent="([^"]*)")?')
	for path in files:
		if not CODE_SUFFIXES.has(path.get_extension()) and path != "Makefile":
			continue
		if path.begins_with("tests/docs/") or path.begins_with("docs/"):
			continue  # the docs check's fixtures, the listings' prose: not names of the code
		var text := FileAccess.get_file_as_string("res://" + path)
		chunks.append(text)
		for found in word.search_all(text):
			_words[found.get_string()] = true
		if path.ends_with(".gd"):
			for found in function.search_all(text):
				_functions[found.get_string(1)] = true
			for found in inner.search_all(text):
				_inner_classes[found.get_string(1)] = true
			for found in preload_const.search_all(text):
				var target := found.get_string(2)
				if not target.begins_with("res://"):
					target = ("res://" + path).get_base_dir().path_join(target).simplify_path()
				if not _preloads.has(found.get_string(1)):
					_preloads[found.get_string(1)] = target
		elif path.ends_with(".tscn"):
			for found in node.search_all(text):
				var parent := found.get_string(2)
				var name := found.get_string(1)
				_node_paths[name if parent in ["", "."] else parent + "/" + name] = true
	_code = "\n".join(chunks)


## Whether [param text] occurs in the project's code, scenes, resources or settings.
func code_has(text: String) -> bool:
	return _code.contains(text)


## Whether [param word] is an identifier (or a word of a string) in the project's code.
func has_word(word: String) -> bool:
	return _words.has(word)


## Whether a scene has a node at [param node_path] below some node ("Skeleton3D/LeftArm"), or
## a node named [param node_path].
func has_node_path(node_path: String) -> bool:
	if _node_paths.has(node_path):
		return true
	for known: String in _node_paths:
		if known.ends_with("/" + node_path) or known.get_file() == node_path:
			return true
	return false


## Whether a project script defines a function [param name], or a Godot class has that method.
func has_method_anywhere(name: String) -> bool:
	if _functions.has(name):
		return true
	if _native_methods.is_empty():
		for native in ClassDB.get_class_list():
			for method: Dictionary in ClassDB.class_get_method_list(native, true):
				_native_methods[str(method["name"])] = true
		for function: String in [
			"print", "lerp", "preload", "load", "range", "str", "len", "push_error", "super"
		]:
			_native_methods[function] = true
	if _native_methods.has(name):
		return true
	# Methods of Godot's value types (Vector3.normalized, Transform3D.affine_inverse, …). Asking
	# for a method a type lacks logs an engine error: printing is off meanwhile.
	var printing := Engine.print_error_messages
	Engine.print_error_messages = false
	var found := false
	for type in TYPE_MAX:
		if type in [TYPE_NIL, TYPE_OBJECT]:
			continue
		var value: Variant = type_convert(null, type)
		if value != null and Callable.create(value, name).is_valid():
			found = true
			break
	Engine.print_error_messages = printing
	return found


## The script (res:// path) or Godot class ("native:Node3D") a type name stands for: a global
## class, a class of Godot, an autoload, a script constant preloading a script, an inner class
## ("inner:Name"), or "" for none.
func type_of(name: String) -> String:
	var found := ""
	if _global_classes.has(name):
		found = str(_global_classes[name])
	elif ClassDB.class_exists(name) or Engine.has_singleton(name):
		found = "native:" + name
	elif _autoloads.has(name):
		found = str(_autoloads[name])
	elif _preloads.has(name):
		found = str(_preloads[name])
	elif _inner_classes.has(name):
		found = "inner:" + name
	else:
		for type in TYPE_MAX:
			if type_string(type) == name:
				found = "builtin:" + name
	return found


## Every type name [method type_of] knows that matches [param pattern] ("Ultra*", "*Helper").
func types_matching(pattern: String) -> PackedStringArray:
	var found := PackedStringArray()
	for names: Dictionary in [_global_classes, _preloads, _inner_classes, _autoloads]:
		for name: String in names:
			if name.match(pattern):
				found.append(name)
	return found


## The names of every method, property, signal, constant and enum of a type (its scripts'
## and its Godot base class's), as a set; enums map to their keys.
func members_of(type: String) -> Dictionary:
	if _members.has(type):
		return _members[type]
	var members := {}
	var native := ""
	if type.begins_with("native:"):
		native = type.trim_prefix("native:")
	elif type.begins_with("res://") and ResourceLoader.exists(type):
		var script := load(type) as Script
		while script != null:
			for list: Array[Dictionary] in [
				script.get_script_method_list(),
				script.get_script_property_list(),
				script.get_script_signal_list()
			]:
				for entry in list:
					members[str(entry["name"])] = true
			var constants := script.get_script_constant_map()
			for constant: String in constants:
				members[constant] = (
					constants[constant] if constants[constant] is Dictionary else true
				)
			# Static variables are in no list Godot gives: read them from the source.
			for found in _static_var.search_all(script.source_code):
				members[found.get_string(1)] = true
			native = script.get_instance_base_type()
			script = script.get_base_script()
	if not native.is_empty() and ClassDB.class_exists(native):
		for method: Dictionary in ClassDB.class_get_method_list(native):
			members[str(method["name"])] = true
		for property: Dictionary in ClassDB.class_get_property_list(native):
			members[str(property["name"])] = true
		for entry: Dictionary in ClassDB.class_get_signal_list(native):
			members[str(entry["name"])] = true
		for constant in ClassDB.class_get_integer_constant_list(native):
			members[constant] = true
		for enum_name in ClassDB.class_get_enum_list(native):
			members[enum_name] = true
	_members[type] = members
	return members


#endregion


#region Make
func _read_makefile() -> void:
	var text := FileAccess.get_file_as_string("res://Makefile")
	var variables := {}
	var assignment := RegEx.create_from_string("^([A-Z_]+)\\s*[?:]?=\\s*(.*)$")
	var rule := RegEx.create_from_string("^([A-Za-z0-9_.-]+)\\s*:(?!=)")
	var current := ""
	for line in text.split("\n"):
		var found := assignment.search(line)
		if found != null:
			variables[found.get_string(1)] = found.get_string(2)
			current = ""
			continue
		found = rule.search(line)
		if found != null:
			current = found.get_string(1)
			make_targets[current] = line
			continue
		if line.begins_with("\t") and not current.is_empty():
			make_targets[current] = str(make_targets[current]) + "\n" + line
	for target: String in make_targets:
		var recipe := str(make_targets[target])
		for variable: String in variables:
			if recipe.contains("$(" + variable + ")"):
				recipe += "\n# " + variable + " = " + str(variables[variable])
		make_targets[target] = recipe


#endregion


#region Counts and bindings
## How many states and abilities the scene at [param scene_path] holds:
## [code]{"states": n, "abilities": n}[/code] (nodes that are an [UltraState] / [UltraAbility]).
func components_in(scene_path: String) -> Dictionary:
	if _counts.has(scene_path):
		return _counts[scene_path]
	var counts := {"states": 0, "abilities": 0}
	var scene := load(scene_path) as PackedScene
	if scene != null:
		var root := scene.instantiate()
		var pending: Array[Node] = [root]
		while not pending.is_empty():
			var node: Node = pending.pop_back()
			if node is UltraState:
				counts["states"] = (counts["states"] as int) + 1
			elif node is UltraAbility:
				counts["abilities"] = (counts["abilities"] as int) + 1
			pending.append_array(node.get_children())
		root.free()
	_counts[scene_path] = counts
	return counts


## The tutorials: every folder [code]tutorials/NN_topic/[/code] with a README.md.
func tutorials() -> PackedStringArray:
	var found := PackedStringArray()
	for dir: String in dirs:
		if dir.count("/") == 1 and dir.begins_with("tutorials/") and files.has(dir + "/README.md"):
			found.append(dir)
	found.sort()
	return found


## The top-level scenes of a tutorial folder ("tutorials/01_state_machine").
func tutorial_scenes(dir: String) -> PackedStringArray:
	var found := PackedStringArray()
	for path in files:
		if path.get_base_dir() == dir and path.ends_with(".tscn"):
			found.append("res://" + path)
	return found


## The player's default bindings, as [UltraInputActions] registers them: action → the set of
## its bindings' names ("key:W", "key:Space", "joy:A", "axis:left").
static func bindings() -> Dictionary:
	var result := {}
	for action: StringName in UltraInputActions.BINDINGS:
		var names := {}
		for event in UltraInputActions.events_for(action):
			names[binding_name(event)] = true
		result[str(action)] = names
	return result


## The name the docs' controls tables use for an input event.
static func binding_name(event: InputEvent) -> String:
	if event is InputEventKey:
		var key := event as InputEventKey
		var code := key.physical_keycode if key.physical_keycode != KEY_NONE else key.keycode
		return "key:" + OS.get_keycode_string(code)
	if event is InputEventJoypadButton:
		return "joy:%d" % (event as InputEventJoypadButton).button_index
	if event is InputEventJoypadMotion:
		var axis := (event as InputEventJoypadMotion).axis
		match axis:
			JOY_AXIS_LEFT_X, JOY_AXIS_LEFT_Y:
				return "axis:left"
			JOY_AXIS_RIGHT_X, JOY_AXIS_RIGHT_Y:
				return "axis:right"
			JOY_AXIS_TRIGGER_LEFT:
				return "axis:lt"
			JOY_AXIS_TRIGGER_RIGHT:
				return "axis:rt"
	return "other:" + event.as_text()


#endregion


#region Compiling
## Compiles [param source] as a script of its own (no path: the project's warning rules for
## [code]res://[/code] apply, strict typing included) and returns its errors, each
## [code]{"line": n, "message": "…"}[/code] (empty when it compiles).
## [br]The compile runs here with the engine's error printing off, so that a failing snippet does
## not log an engine error (both runners would fail the test for it); only a failing snippet is
## compiled again by a Godot of its own ([constant COMPILER]) for the parser's messages.
func compile(source: String) -> Array[Dictionary]:
	var script := GDScript.new()
	script.source_code = source
	var printing := Engine.print_error_messages
	Engine.print_error_messages = false
	var error := script.reload()
	Engine.print_error_messages = printing
	if error == OK:
		return []
	return _compile_messages(source)


func _compile_messages(source: String) -> Array[Dictionary]:
	var path := "user://docs_check_snippet.gd.txt"
	var file := FileAccess.open(path, FileAccess.WRITE)
	file.store_string(source)
	file.close()
	var output: Array = []
	var arguments := [
		"--headless",
		"--path",
		ProjectSettings.globalize_path("res://"),
		"-s",
		COMPILER,
		"--",
		ProjectSettings.globalize_path(path),
	]
	OS.execute(OS.get_executable_path(), arguments, output, true)
	DirAccess.remove_absolute(ProjectSettings.globalize_path(path))
	var errors: Array[Dictionary] = []
	for line in "\n".join(PackedStringArray(output)).split("\n"):
		if line.begins_with(COMPILER_PREFIX):
			var rest := line.trim_prefix(COMPILER_PREFIX)
			var space := rest.find(" ")
			errors.append({"line": rest.left(space).to_int(), "message": rest.substr(space + 1)})
	if errors.is_empty():
		errors.append(
			{"line": 0, "message": "does not compile (the parser's message was not read)"}
		)
	return errors
#endregion
