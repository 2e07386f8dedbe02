extends RefCounted
## Reads the two sides of the transition table: the state switch calls in the sources (which
## file, which target state class) and the rows of docs/DESIGN.md's "State transitions" table.
##
## A call is [code]queue_state_switch(...)[/code] or [code]switch_state(...)[/code], over as many
## lines as it takes, comments and strings skipped. Its first argument names the target: class
## names in it count (both of [code]A if c else B[/code]); a bare [code]f()[/code] counts the
## classes that [code]f[/code]'s [code]return[/code] lines name (looked up in the file, then in
## its base scripts); a bare variable counts the classes of the lines that assign it.

## The methods that switch states.
const CALL_NAMES: Array[String] = ["queue_state_switch", "switch_state"]
## The table's section heading in docs/DESIGN.md.
const SECTION := "## State transitions"
## The prefix that turns a state's short name in the table (Falling) into its class.
const CLASS_PREFIX := "Parkour"

var _classes: Dictionary = {}


func _init() -> void:
	for entry: Dictionary in ProjectSettings.get_global_class_list():
		_classes[entry["class"] as String] = entry


## Whether [param class_id] is a global class that extends UltraState.
func is_state_class(class_id: String) -> bool:
	var current := class_id
	while _classes.has(current):
		if current == "UltraState":
			return true
		current = (_classes[current]["base"] as String)
	return current == "UltraState"


## The script path of the global class [param class_id], or "".
func class_path(class_id: String) -> String:
	return (_classes[class_id]["path"] as String) if _classes.has(class_id) else ""


## Whether the global class [param class_id] is the class of [param path] or extends it.
func class_extends_path(class_id: String, path: String) -> bool:
	var current := class_id
	while _classes.has(current):
		if (_classes[current]["path"] as String) == path:
			return true
		current = (_classes[current]["base"] as String)
	return false


## Every [code].gd[/code] file directly in [param dirs] (res:// paths), sorted.
static func scripts_in(dirs: Array[String]) -> Array[String]:
	var found: Array[String] = []
	for dir in dirs:
		for file in DirAccess.get_files_at(dir):
			if file.ends_with(".gd"):
				found.append(dir.path_join(file))
	found.sort()
	return found


## [param text] with every comment cut and every string's content blanked out (the quotes and
## the line breaks kept).
static func code_only(text: String) -> String:
	var out := PackedStringArray()
	for line in text.split("\n"):
		var quote := ""
		var kept := ""
		var i := 0
		while i < line.length():
			var ch := line[i]
			if quote != "":
				if ch == quote:
					quote = ""
					kept += ch
				elif ch == "\\":
					kept += "  "
					i += 1
				else:
					kept += " "
			elif ch == '"' or ch == "'":
				quote = ch
				kept += ch
			elif ch == "#":
				break
			else:
				kept += ch
			i += 1
		out.append(kept)
	return "\n".join(out)


## The switch calls of the script [param text] (at [param path]): one dictionary per call with
## [code]path[/code], [code]line[/code] (1-based), [code]argument[/code] (the first argument's
## text, on one line) and [code]targets[/code] (the state classes it can switch to; empty when
## they cannot be told).
func calls_in(text: String, path: String) -> Array[Dictionary]:
	var code := code_only(text)
	var calls: Array[Dictionary] = []
	var pattern := RegEx.create_from_string("\\b(%s)\\s*\\(" % "|".join(CALL_NAMES))
	for found in pattern.search_all(code):
		var before := code.substr(0, found.get_start())
		if RegEx.create_from_string("func\\s*$").search(before) != null:
			continue  # a definition, not a call
		var argument := _first_argument(code, found.get_end())
		(
			calls
			. append(
				{
					"path": path,
					"line": before.count("\n") + 1,
					"argument": argument,
					"targets": targets_of(argument, code, path),
				}
			)
		)
	return calls


## The state classes the expression [param argument] of a call in [param code] can be.
func targets_of(argument: String, code: String, path: String) -> PackedStringArray:
	var targets := _state_classes_in(argument)
	if not targets.is_empty():
		return targets
	var called := RegEx.create_from_string("^(\\w+)\\s*\\(\\s*\\)$").search(argument)
	if called != null:
		return _returned_by(called.get_string(1), code, path)
	var variable := RegEx.create_from_string("^\\w+$").search(argument)
	if variable != null:
		var assigned := RegEx.create_from_string(
			"(?m)^\\s*(?:var\\s+)?%s\\s*(?::[^=]*)?=(?!=)(.*)$" % argument
		)
		for line in assigned.search_all(code):
			for class_id in _state_classes_in(line.get_string(1)):
				if not targets.has(class_id):
					targets.append(class_id)
	return targets


## The rows of the transition table in [param design] (docs/DESIGN.md's text): one dictionary
## per row with [code]row[/code] (the line, trimmed), [code]from[/code] (state classes),
## [code]to[/code] (a class name, "" when the cell names none), [code]trigger[/code] and
## [code]path[/code] (the res:// path of the Decided by file, "" when the cell names none).
func table_rows(design: String) -> Array[Dictionary]:
	var rows: Array[Dictionary] = []
	var inside := false
	var seen_header := false
	for raw in design.split("\n"):
		var line := raw.strip_edges()
		if line.begins_with("## "):
			inside = line == SECTION
			continue
		if not inside or not line.begins_with("|"):
			continue
		var cells := line.trim_prefix("|").trim_suffix("|").split("|")
		if not seen_header:
			seen_header = true  # the header row
			continue
		if cells.size() > 0 and cells[0].strip_edges().begins_with("---"):
			continue
		while cells.size() < 4:
			cells.append("")
		var from: Array[String] = []
		var from_text := RegEx.create_from_string("\\([^)]*\\)").sub(cells[0], "", true)
		for short in from_text.split(","):
			if short.strip_edges() != "":
				from.append(state_class_of(short))
		var decided := RegEx.create_from_string("`([^`]+\\.gd)`").search(cells[3])
		(
			rows
			. append(
				{
					"row": line,
					"from": from,
					"to": state_class_of(cells[1]),
					"trigger": cells[2].strip_edges(),
					"path": "" if decided == null else "res://" + decided.get_string(1),
				}
			)
		)
	return rows


## The class a table cell names: a state class as written, or its short name (Falling →
## ParkourFalling); "" for anything else.
func state_class_of(cell: String) -> String:
	var class_id := cell.strip_edges().trim_prefix("`").trim_suffix("`").strip_edges()
	if is_state_class(class_id):
		return class_id
	if is_state_class(CLASS_PREFIX + class_id):
		return CLASS_PREFIX + class_id
	return ""


## [code]"res://a.gd → ParkourX"[/code]: what a call and a row are matched on.
static func key(path: String, target: String) -> String:
	return "%s → %s" % [path, target]


func _state_classes_in(expression: String) -> PackedStringArray:
	var names := PackedStringArray()
	for found in RegEx.create_from_string("\\b[A-Z][A-Za-z0-9_]*\\b").search_all(expression):
		var class_id := found.get_string()
		if is_state_class(class_id) and not names.has(class_id):
			names.append(class_id)
	return names


func _returned_by(function: String, code: String, path: String) -> PackedStringArray:
	var source := code
	var script_path := path
	var visited: Array[String] = []
	while source != "" and not visited.has(script_path):
		visited.append(script_path)
		var body := _function_body(source, function)
		if body != "":
			var targets := PackedStringArray()
			for line in RegEx.create_from_string("(?m)^\\s*return\\b(.*)$").search_all(body):
				for class_id in _state_classes_in(line.get_string(1)):
					if not targets.has(class_id):
						targets.append(class_id)
			return targets
		var base := RegEx.create_from_string("(?m)^extends\\s+(\\w+)").search(source)
		if base == null or class_path(base.get_string(1)) == "":
			break
		script_path = class_path(base.get_string(1))
		source = code_only(FileAccess.get_file_as_string(script_path))
	return PackedStringArray()


## The lines of [param function]'s body in [param code] (up to the next unindented line).
static func _function_body(code: String, function: String) -> String:
	var head := RegEx.create_from_string("(?m)^(static\\s+)?func\\s+%s\\s*\\(" % function)
	var found := head.search(code)
	if found == null:
		return ""
	var body := PackedStringArray()
	var lines := code.substr(found.get_end()).split("\n")
	for i in range(1, lines.size()):
		var line := lines[i]
		if line.strip_edges() != "" and not line.begins_with("\t") and not line.begins_with(" "):
			break
		body.append(line)
	return "\n".join(body)


## The first argument of the call whose "(" ends just before [param start], on one line.
static func _first_argument(code: String, start: int) -> String:
	var depth := 0
	var quote := ""
	var i := start
	while i < code.length():
		var ch := code[i]
		if quote != "":
			if ch == "\\":
				i += 1
			elif ch == quote:
				quote = ""
		elif ch == '"' or ch == "'":
			quote = ch
		elif ch in ["(", "[", "{"]:
			depth += 1
		elif ch in [")", "]", "}"]:
			if depth == 0:
				break
			depth -= 1
		elif ch == "," and depth == 0:
			break
		i += 1
	var argument := code.substr(start, i - start)
	return " ".join(argument.split("\n")).replace("\t", " ").strip_edges()
