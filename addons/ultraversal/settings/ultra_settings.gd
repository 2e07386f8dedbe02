class_name UltraSettings
extends RefCounted
## The player's settings (look, view, buttons, rebound actions), read from and written to a
## [ConfigFile], by default [code]user://ultraversal_settings.cfg[/code].
##
## The file's layout, one value a line:
## [codeblock lang=text]
## [look]      mouse_sensitivity, invert_y, stick_speed, stick_deadzone
## [view]      field_of_view, camera_motion, head_bob
## [buttons]   toggle_crouch, toggle_run
## [bindings]  <action> = PackedStringArray("key:Space", "joy_button:0")   (rebound ones only)
## [/codeblock]
## A missing or damaged file gives the defaults and a warning ([method @GlobalScope.push_warning],
## never an error); a value of the wrong type or out of range is that value's default or
## clamped, with a warning. [UltraOptionsMenu] loads it at start and saves it on closing.
## [codeblock]
## var settings := UltraSettings.load_file(UltraSettings.file_path(), UltraSettings.new())
## settings.invert_y = true
## settings.save_file(UltraSettings.file_path())
## [/codeblock]

## Where the settings are kept unless the Project Setting [constant FILE_SETTING] says otherwise.
const DEFAULT_FILE := "user://ultraversal_settings.cfg"
## The Project Setting naming the settings file; an empty path keeps no file (the defaults,
## nothing read or written — what the test suites use).
const FILE_SETTING := "ultraversal/settings/file"
## The largest file read, bytes: anything longer is not a settings file.
const MAX_FILE_SIZE := 65536

## Every value kept: [code][section, property, lowest, highest][/code] (the range for numbers).
const VALUES := [
	["look", "mouse_sensitivity", 0.0001, 0.05],
	["look", "invert_y"],
	["look", "stick_speed", 0.1, 20.0],
	["look", "stick_deadzone", 0.0, 0.95],
	["view", "field_of_view", 30.0, 150.0],
	["view", "camera_motion", 0.0, 1.0],
	["view", "head_bob", 0.0, 1.0],
	["buttons", "toggle_crouch"],
	["buttons", "toggle_run"],
]
## The section of the rebound actions.
const BINDINGS_SECTION := "bindings"

## Radians of look per pixel of mouse motion.
var mouse_sensitivity := 0.003
## Whether moving the mouse (or the right stick) up looks down.
var invert_y := false
## Radians per second of look at full right-stick deflection.
var stick_speed := 3.0
## How far the right stick must move before the look turns (0..1).
var stick_deadzone := 0.2
## The first-person field of view at rest, degrees.
var field_of_view := 80.0
## How much of the camera's motion is shown (0..1; comfort).
var camera_motion := 1.0
## How much of the head bone's bob the camera follows (0..1).
var head_bob := 1.0
## Whether a press of crouch switches crouching on and off (else: crouch while held).
var toggle_crouch := false
## Whether a press of run switches running on and off (else: run while held).
var toggle_run := false
## The rebound actions: action → [PackedStringArray] of [UltraBindings] texts, every binding
## of the action. Actions at their defaults are absent.
var bindings: Dictionary = {}
## The warning the last [method load_file] gave (empty when the file was read whole).
var warning := ""


## Where the settings are kept: the Project Setting [constant FILE_SETTING], else
## [constant DEFAULT_FILE]. Empty: no file.
static func file_path() -> String:
	return str(ProjectSettings.get_setting(FILE_SETTING, DEFAULT_FILE))


## A copy of these settings (its [member bindings] its own).
func copy() -> UltraSettings:
	var result := UltraSettings.new()
	for value: Array in VALUES:
		var property: StringName = value[1]
		result.set(property, get(property))
	result.bindings = bindings.duplicate(true)
	return result


## Whether [param other] holds the same values and bindings.
func equals(other: UltraSettings) -> bool:
	for value: Array in VALUES:
		var property: StringName = value[1]
		if get(property) != other.get(property):
			return false
	return bindings == other.bindings


## Reads the settings at [param path] over a copy of [param defaults]. A missing or damaged file
## gives the defaults; the returned settings' [member warning] says what was wrong, and it is
## pushed as a warning. An empty [param path] reads nothing and warns of nothing.
static func load_file(path: String, defaults: UltraSettings) -> UltraSettings:
	var result := defaults.copy()
	result.warning = ""
	if path.is_empty():
		return result
	var config := _read_config(path, result)
	if config == null:
		push_warning(result.warning)
		return result
	var problems := PackedStringArray()
	for value: Array in VALUES:
		var section: String = value[0]
		var key: String = value[1]
		if config.has_section_key(section, key):
			var problem := result._take(value, config.get_value(section, key))
			if not problem.is_empty():
				problems.append(problem)
	if config.has_section(BINDINGS_SECTION):
		for key in config.get_section_keys(BINDINGS_SECTION):
			var problem := result._take_binding(key, config.get_value(BINDINGS_SECTION, key))
			if not problem.is_empty():
				problems.append(problem)
	if not problems.is_empty():
		result.warning = "Settings file %s: %s." % [path, "; ".join(problems)]
		push_warning(result.warning)
	return result


## Writes these settings to [param path] (creating its folder); returns the error. An empty
## [param path] writes nothing.
func save_file(path: String) -> Error:
	if path.is_empty():
		return OK
	var config := ConfigFile.new()
	for value: Array in VALUES:
		var section: String = value[0]
		var key: String = value[1]
		config.set_value(section, key, get(key))
	var actions := bindings.keys()
	actions.sort()
	for action: String in actions:
		var texts: PackedStringArray = bindings[action]
		config.set_value(BINDINGS_SECTION, action, texts)
	DirAccess.make_dir_recursive_absolute(path.get_base_dir())
	var error := config.save(path)
	if error != OK:
		push_warning("Could not save the settings to %s: %s." % [path, error_string(error)])
	return error


## Puts [member bindings] into the [InputMap] (actions it lacks are left out).
func apply_bindings() -> void:
	for action: String in bindings:
		var events: Array[InputEvent] = []
		for text: String in bindings[action]:
			events.append(UltraBindings.from_text(text))
		UltraBindings.set_events(StringName(action), events)


## Remembers [param action]'s bindings as the [InputMap] has them now (forgets them when they
## are its defaults).
func remember_binding(action: StringName) -> void:
	var texts := UltraBindings.texts_of(action)
	if texts == UltraBindings.default_texts(action):
		bindings.erase(String(action))
	else:
		bindings[String(action)] = texts


## The file parsed, or [code]null[/code] (then [member warning] of [param into] says why).
## [br][ConfigFile] logs an engine error for text it cannot parse, so the text is checked line
## by line first: only sections and one-line [code]key = value[/code] entries of plain values.
static func _read_config(path: String, into: UltraSettings) -> ConfigFile:
	if not FileAccess.file_exists(path):
		into.warning = "No settings file at %s yet: the defaults are used." % path
		return null
	var bytes := FileAccess.get_file_as_bytes(path)
	var problem := ""
	if bytes.is_empty() and FileAccess.get_open_error() != OK:
		problem = "cannot be read (%s)" % error_string(FileAccess.get_open_error())
	elif bytes.size() > MAX_FILE_SIZE:
		problem = "is larger than %d bytes" % MAX_FILE_SIZE
	else:
		problem = _text_problem(bytes)
	var config := ConfigFile.new()
	if problem.is_empty() and config.parse(bytes.get_string_from_ascii()) != OK:
		problem = "cannot be parsed"
	if not problem.is_empty():
		into.warning = "Settings file %s %s: the defaults are used." % [path, problem]
		return null
	return config


## Why [param bytes] are not a settings file's text (empty when they are).
static func _text_problem(bytes: PackedByteArray) -> String:
	for byte in bytes:
		if byte >= 127 or (byte < 32 and byte != 9 and byte != 10 and byte != 13):
			return "holds bytes that are not text"
	var number := 0
	for line in bytes.get_string_from_ascii().split("\n"):
		number += 1
		var text := line.strip_edges()
		if text.is_empty() or text.begins_with(";") or text.begins_with("#"):
			continue
		if text.begins_with("["):
			if not (text.ends_with("]") and _is_key(text.substr(1, text.length() - 2))):
				return "is damaged at line %d (a section's name)" % number
			continue
		var equals := text.find("=")
		var key := text.substr(0, equals).strip_edges() if equals > 0 else ""
		var value := text.substr(equals + 1).strip_edges() if equals > 0 else ""
		if not _is_key(key) or not _is_plain_value(value):
			return "is damaged at line %d" % number
	return ""


static func _is_key(key: String) -> bool:
	if key.is_empty():
		return false
	for character in key:
		if not (character in "_/" or character.is_valid_int() or character.is_valid_identifier()):
			return false
	return true


## Whether [param text] is one value of a settings file: a bool, a number, a string or an array
## of them ([method @GlobalScope.str_to_var] reads it; it builds no object).
static func _is_plain_value(text: String) -> bool:
	if text.is_empty() or text.contains("Object(") or text.contains("Resource("):
		return false
	var value: Variant = str_to_var(text)
	match typeof(value):
		TYPE_BOOL, TYPE_INT, TYPE_FLOAT, TYPE_STRING, TYPE_STRING_NAME:
			return true
		TYPE_PACKED_STRING_ARRAY:
			return true
		TYPE_ARRAY:
			for item: Variant in value:
				if typeof(item) != TYPE_STRING:
					return false
			return true
	return false


## Takes one value of the file; returns the problem (empty when taken as it was).
func _take(value: Array, read: Variant) -> String:
	var name: StringName = value[1]
	var where := "%s/%s" % [value[0], name]
	if typeof(get(name)) == TYPE_BOOL:
		if typeof(read) != TYPE_BOOL:
			return "%s is not true or false" % where
		set(name, read)
		return ""
	if typeof(read) != TYPE_FLOAT and typeof(read) != TYPE_INT:
		return "%s is not a number" % where
	var number: float = read
	if not is_finite(number):
		return "%s is not a finite number" % where
	var low: float = value[2]
	var high: float = value[3]
	var clamped := clampf(number, low, high)
	set(name, clamped)
	if clamped != number:
		return "%s %s is outside %s..%s" % [where, number, low, high]
	return ""


## Takes one action's bindings of the file; returns the problem (empty when taken).
func _take_binding(action: String, read: Variant) -> String:
	if not (read is PackedStringArray or read is Array):
		return "bindings/%s is not a list" % action
	var texts := PackedStringArray()
	for item: Variant in read:
		var text := str(item)
		if typeof(item) != TYPE_STRING or UltraBindings.from_text(text) == null:
			return "bindings/%s: '%s' is no input" % [action, text]
		texts.append(text)
	if texts.is_empty():
		return "bindings/%s is empty" % action
	bindings[action] = texts
	return ""
