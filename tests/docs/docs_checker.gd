extends RefCounted
## The docs check's rules for what a Markdown file names: every path, link, `make` target, class,
## member, method and name in backticks, every file tree drawn in a code block, and the GDScript
## blocks to compile. Each problem is one message "file:line: what is wrong". The knowledge of the
## project comes from [member facts] (docs_facts.gd); the claims about the code (controls
## tables, counts, retired terms …) are in doc_claims.gd. docs/DESIGN.md, "Checked docs", says
## how to mark a block and how to allow a word.

const MarkdownDoc := preload("markdown_doc.gd")
const DocsFacts := preload("docs_facts.gd")

## Suffixes that make a word in backticks a file name.
const FILE_SUFFIXES: PackedStringArray = [
	"gd",
	"tscn",
	"tres",
	"md",
	"png",
	"jpg",
	"svg",
	"json",
	"py",
	"sh",
	"cfg",
	"gdshader",
	"txt",
	"uid",
	"import",
	"godot",
	"toml",
	"uvreplay",
	"zip",
	"gdignore",
	"xml",
	"log"
]
## Names the class rule holds to types: a word with one of these prefixes must be a class (or a
## preloaded script, an inner class, an autoload).
const TYPE_PREFIXES: PackedStringArray = ["Ultra", "Parkour", "Course"]
## The languages whose blocks are compiled.
const GDSCRIPT: PackedStringArray = ["gdscript", "gd"]

## What the project holds.
var facts: DocsFacts
## Allowed words: "word" → why, or "file.md: word" → why (see [method parse_allowed]).
var allowed := {}

var _identifier := RegEx.create_from_string("^[%@]?[A-Za-z_][A-Za-z0-9_]*(\\.[A-Za-z0-9_]+)*$")
var _call := RegEx.create_from_string("^([A-Za-z_][A-Za-z0-9_]*(\\.[A-Za-z_][A-Za-z0-9_]*)*)\\(")
var _res_path := RegEx.create_from_string("res://[A-Za-z0-9_./%<>*…-]*")
var _member_start := RegEx.create_from_string("^(func|var|const|signal|@|class|enum|static|#)")


func _init(with_facts: DocsFacts, allowed_text: String = "") -> void:
	facts = with_facts
	allowed = parse_allowed(allowed_text)


## Reads an allow-list: one word a line as written between the backticks, "#" and why after it;
## "file.md: word" allows it in that file only. Blank lines and lines starting with "#" are
## comments.
static func parse_allowed(text: String) -> Dictionary:
	var result := {}
	for line in text.split("\n"):
		var entry := line.strip_edges()
		if entry.is_empty() or entry.begins_with("#"):
			continue
		var hash_at := entry.find(" #")
		var why := "" if hash_at < 0 else entry.substr(hash_at + 2).strip_edges()
		var word := entry if hash_at < 0 else entry.left(hash_at).strip_edges()
		result[word] = why
	return result


## Every problem of [param doc] but the compiling of its GDScript blocks ([method snippets]).
func check(doc: MarkdownDoc) -> PackedStringArray:
	var problems := PackedStringArray()
	problems.append_array(check_spans(doc))
	problems.append_array(check_links(doc))
	for block in doc.blocks:
		if block.language() in ["", "text"] and is_tree(block):
			problems.append_array(check_tree(doc, block))
		elif block.language() in ["sh", "bash", "shell"]:
			problems.append_array(check_shell(doc, block))
	return problems


func _is_allowed(doc: MarkdownDoc, word: String) -> bool:
	if allowed.has(word) or allowed.has(doc.path + ": " + word):
		return true
	for entry: String in allowed:
		if entry.contains("*"):
			var pattern := entry.trim_prefix(doc.path + ": ")
			if not pattern.contains(": ") and word.match(pattern):
				return true
	return false


#region Spans
## The problems of the code spans: paths, `make` targets, names.
func check_spans(doc: MarkdownDoc) -> PackedStringArray:
	var problems := PackedStringArray()
	# Folders named in each section: a short path ("_axis.gd", "ultra_state.gd") is looked up
	# in the folders of the paths named around it.
	var context := _section_folders(doc)
	var previous: MarkdownDoc.Span = null
	var previous_script := ""
	for span in doc.spans:
		var problem := ""
		if not _is_allowed(doc, span.text):
			problem = _span_problem(doc, span, _folders(context, span.section))
		# "`file.gd`'s `method()`": the method is that script's.
		if (
			problem.is_empty()
			and previous != null
			and span.before.strip_edges() in ["'s", "’s"]
			and previous.block == span.block
			and span.text.ends_with(")")
			and not previous_script.is_empty()
		):
			var method := span.text.left(span.text.find("("))
			if not facts.members_of(previous_script).has(method):
				problem = "`%s` has no method `%s()`" % [previous.text, method]
		if not problem.is_empty():
			problems.append("%s:%d: %s" % [doc.path, span.line, problem])
		previous = span
		previous_script = _script_path(doc, span, _folders(context, span.section))
	return problems


static func _folders(context: Dictionary, section: int) -> PackedStringArray:
	return context.get(section, PackedStringArray()) as PackedStringArray


func _span_problem(doc: MarkdownDoc, span: MarkdownDoc.Span, context: PackedStringArray) -> String:
	var text := span.text
	if text.length() <= 1 or text.begins_with("http") or text.begins_with("-"):
		return ""
	if text == "make" or text.begins_with("make "):
		return _make_problem(text)
	var problem := _res_paths_problem(doc, text, context)
	if not problem.is_empty():
		return problem
	if text.contains(" "):
		problem = _phrase_problem(doc, text, context)
	elif looks_like_path(text):
		problem = _slash_problem(doc, text, context)
	elif _identifier.search(text) != null or text.ends_with(")") or text.contains("*"):
		problem = name_problem(doc, text)
	return problem


## The problem of the first res:// path inside a longer span ("" when none).
func _res_paths_problem(doc: MarkdownDoc, text: String, context: PackedStringArray) -> String:
	for found in _res_path.search_all(text):
		var path := found.get_string().rstrip(".,)")
		if path != text:
			var problem := path_problem(doc, path, context)
			if not problem.is_empty():
				return problem
	return ""


## A path, or a slash name that is no file: a cast id ("vault/left_hand/*"), a node path
## ("HUD/DebugOverlay"), a setting ("ultraversal/replay/preview_model").
func _slash_problem(doc: MarkdownDoc, text: String, context: PackedStringArray) -> String:
	var problem := path_problem(doc, text, context)
	if problem.is_empty() or not text.get_extension().is_empty() or text.ends_with("/"):
		return problem
	if _is_code_name(text):
		return ""
	return "`%s`: no such file or folder, cast id, node path or setting" % text


## Whether a slash name without a suffix is a name the code uses: the text (up to its first
## placeholder) in the code, or a node path of a scene, or the same with its last parts dropped
## (down to two parts).
func _is_code_name(text: String) -> bool:
	var cut := text.length()
	for placeholder: String in ["<", "*", "…", "|", ","]:
		if text.contains(placeholder):
			cut = mini(cut, text.find(placeholder))
	var literal := text.left(cut).trim_suffix("/")
	if facts.code_has(literal) or facts.has_node_path(text):
		return true
	var parts := literal.trim_suffix("/").split("/")
	while parts.size() > 2:
		parts.remove_at(parts.size() - 1)
		if facts.code_has("/".join(parts)):
			return true
	return false


## A span with spaces: a call ("UltraDamping.damp(a, b)"), a command ("tools/godot.sh --gfx …",
## "godot -s addons/gut/gut_cmdln.gd") or a formula (not checked).
func _phrase_problem(doc: MarkdownDoc, text: String, context: PackedStringArray) -> String:
	var call := _call.search(text)
	if call != null and _closes_at_end(text, call.get_end() - 1):
		return name_problem(doc, call.get_string(1) + "()")
	var words := text.split(" ", false)
	var command := looks_like_path(words[0]) or words[0] in ["godot", "git", "python3", "python"]
	if not command:
		return ""
	for word in words:
		if word.begins_with("-") or word.contains("=") or word.contains("://"):
			continue
		if looks_like_path(word) and (word.contains("/") or word == words[0]):
			var problem := path_problem(doc, word, context)
			if not problem.is_empty():
				return problem
	return ""


## Whether the parenthesis at [param open] closes at the text's end (a whole call, not a formula).
static func _closes_at_end(text: String, open: int) -> bool:
	var depth := 0
	for i in range(open, text.length()):
		if text[i] == "(":
			depth += 1
		elif text[i] == ")":
			depth -= 1
			if depth == 0:
				return i == text.length() - 1
	return false


func _make_problem(text: String) -> String:
	var words := text.split(" ", false)
	for word in words.slice(1):
		if word.begins_with("-") or word.contains("="):
			continue
		if not facts.make_targets.has(word):
			return "`%s`: the Makefile has no target `%s`" % [text, word]
		return ""
	return ""


#endregion


#region Paths
## Whether a word reads as a path: it has a "/" (not an URL), a file suffix, or starts with ".".
static func looks_like_path(word: String) -> bool:
	if word.contains("://") and not word.begins_with("res://") and not word.begins_with("user://"):
		return false
	if RegEx.create_from_string("^[A-Za-z0-9_.\\-/*<>…%|,:]+$").search(word) == null:
		return false
	if word.contains("/"):
		return true
	var suffix := word.get_extension()
	return not suffix.is_empty() and FILE_SUFFIXES.has(suffix.to_lower())


## "" when [param raw] names an existing file or folder, else why not. A path is looked up from
## the project's root, the doc's folder, [code]addons/ultraversal/[/code] and the folders named
## in the same section ([param context]); [code]res://[/code] paths from the root only. A path
## of the addon download ([code]addons/ultraversal/parkour/…[/code], [code]parkour/…[/code]) is
## looked up in its manifest; a git-ignored path (generated) is not checked; placeholders
## ([code]<version>[/code], [code]…[/code], [code]*[/code], [code]NN_topic[/code],
## [code]%s[/code]) match anything.
func path_problem(doc: MarkdownDoc, raw: String, context: PackedStringArray) -> String:
	if raw.begins_with("user://") or _is_allowed(doc, raw):
		return ""
	var pattern := as_glob(raw.trim_prefix("res://"))
	if pattern.is_empty() or pattern == "/":
		return ""
	# A suffix (".tres", ".uvreplay"): some file has it, or the code names it.
	if (
		RegEx.create_from_string("^\\.[a-z0-9]+$").search(raw) != null
		and facts.kind_of(raw).is_empty()
	):
		return _suffix_problem(raw)
	if _found(doc, raw, pattern, context):
		return ""
	if not facts.package_error.is_empty() and pattern.contains("parkour/"):
		return "`%s`: cannot check a path of the addon download: %s" % [raw, facts.package_error]
	return "`%s`: no such file or folder" % raw


func _suffix_problem(raw: String) -> String:
	var suffix := raw.substr(1)
	if facts.has_extension(suffix) or facts.has_word(suffix):
		return ""
	return "`%s`: no file has this suffix and the code does not name it" % raw


## Whether a path (made a [param pattern]) is found from one of the bases [method path_problem]
## tells, or is generated.
func _found(doc: MarkdownDoc, raw: String, pattern: String, context: PackedStringArray) -> bool:
	var is_res := raw.begins_with("res://")
	var wild := pattern.contains("*") or pattern.contains("?")
	# A bare name ("player.tscn", "float/"): a file or folder of that name in the doc's folder
	# (a tutorial's) or, for the other docs, anywhere in the project.
	if not is_res and not pattern.trim_suffix("/").contains("/") and not wild:
		var under := doc.path.get_base_dir() if doc.path.begins_with("tutorials/") else ""
		if not facts.named(pattern, under).is_empty():
			return true
	var bases := PackedStringArray([""])
	if not is_res:
		bases.append_array([doc.path.get_base_dir() + "/", "addons/ultraversal/"])
		for folder in context:
			bases.append(folder + "/")
			if folder.contains("/"):
				bases.append(folder.get_base_dir() + "/")
	for base in bases:
		var candidate := (base + pattern).simplify_path() + ("/" if pattern.ends_with("/") else "")
		candidate = candidate.trim_prefix("/")
		if _exists(candidate, wild) or (base.is_empty() and facts.is_ignored(candidate)):
			return true
	return (
		not is_res
		and pattern.begins_with("parkour/")
		and facts.in_package("addons/ultraversal/" + pattern)
	)


func _exists(candidate: String, wild: bool) -> bool:
	if candidate.begins_with("addons/ultraversal/parkour"):
		return facts.in_package(candidate)
	if candidate.begins_with("addons/ultraversal/") and facts.in_package(candidate):
		return true
	if wild:
		return facts.glob(candidate)
	return facts.kind_of(candidate) != ""


## A path with its placeholders made wildcards: [code]<x>[/code], [code]…[/code],
## [code]%s[/code] and a component starting with "NN" become [code]*[/code]; a short name
## starting with "_" ("_axis.gd") matches any name ending so.
static func as_glob(path: String) -> String:
	var result := path
	var placeholder := RegEx.create_from_string("<[^>]*>|<[^>]*$|…|%[sd]|\\bNN[A-Za-z_]*")
	result = placeholder.sub(result, "*", true)
	if result.begins_with("_"):
		result = "*" + result
	return result


## The folders of the paths each section names: section → folders (relative, no slash).
func _section_folders(doc: MarkdownDoc) -> Dictionary:
	var folders := {}
	for span in doc.spans:
		var words := span.text.split(" ", false)
		if words.is_empty() or not looks_like_path(words[0]):
			continue
		var path := words[0].trim_prefix("res://")
		if path.contains("*"):
			path = path.get_base_dir() + "/"
			if path.contains("*") or path == "/":
				continue
		var list: PackedStringArray = folders.get(span.section, PackedStringArray())
		for base: String in ["", doc.path.get_base_dir() + "/", "addons/ultraversal/"]:
			var candidate := (base + path).simplify_path()
			var kind := facts.kind_of(candidate)
			if kind.is_empty() and candidate.begins_with("addons/ultraversal/parkour"):
				kind = "dir" if facts.in_package(candidate + "/x") else "file"
				if not facts.in_package(candidate):
					kind = ""
			if kind.is_empty():
				continue
			var folder := candidate if kind == "dir" else candidate.get_base_dir()
			if not list.has(folder):
				list.append(folder)
			break
		folders[span.section] = list
	return folders


## The res:// path of the script a span names ("" when it names none).
func _script_path(doc: MarkdownDoc, span: MarkdownDoc.Span, context: PackedStringArray) -> String:
	if not span.text.ends_with(".gd") or span.text.contains(" "):
		return ""
	var bases := PackedStringArray(["", doc.path.get_base_dir() + "/", "addons/ultraversal/"])
	for folder in context:
		bases.append(folder + "/")
	for base in bases:
		var candidate := (base + span.text.trim_prefix("res://")).simplify_path()
		if facts.kind_of(candidate) == "file":
			return "res://" + candidate
	return ""


#endregion


#region Names
## "" when [param text] names something that exists: a type and its members
## ([code]UltraPlayer.frame_casts_finished[/code], [code]UltraLimbIK.solve()[/code]), a method
## ([code]tour_steps()[/code]), a name of the code (property, action, constant, group), a node
## path or a bone; else why not.
func name_problem(doc: MarkdownDoc, text: String) -> String:
	if _is_allowed(doc, text):
		return ""
	var name := text.trim_prefix("%").trim_prefix("@")
	var is_call := name.ends_with(")")
	if is_call:
		name = name.left(name.find("("))
	if name.contains("*"):
		var matches := not facts.types_matching(name).is_empty() or facts.glob(name)
		return "" if matches else "`%s`: no class matches" % text
	var parts := name.split(".")
	if parts.size() > 1:
		return _dotted_problem(text, parts, is_call)
	if is_call:
		var known := facts.has_method_anywhere(name) or not facts.type_of(name).is_empty()
		return (
			""
			if known
			else ("`%s`: no method `%s` in the project's scripts or Godot's classes" % [text, name])
		)
	return _word_problem(text, name)


## A name without dots or parentheses: a class, or a word of the code, a node's name.
func _word_problem(text: String, name: String) -> String:
	if _has_type_prefix(name):
		return (
			""
			if not facts.type_of(name).is_empty()
			else "`%s`: no class, preloaded script or autoload of that name" % text
		)
	var is_type := name[0] == name[0].to_upper() and name[0] != "_"
	if is_type and not facts.type_of(name).is_empty():
		return ""
	if facts.has_word(name) or facts.has_node_path(name):
		return ""
	return "`%s`: not a name of the project's code, scenes or settings, nor of Godot" % text


static func _has_type_prefix(name: String) -> bool:
	for prefix in TYPE_PREFIXES:
		var rest := name.trim_prefix(prefix)
		if rest != name and not rest.is_empty() and rest[0] == rest[0].to_upper():
			return true
	return false


func _dotted_problem(text: String, parts: PackedStringArray, is_call: bool) -> String:
	var type := facts.type_of(parts[0])
	if not type.is_empty():
		return _member_problem(text, parts, type)
	if parts[0][0] == parts[0][0].to_lower():
		# A variable's member ("pose.reached", "player.ray_cast_array"): the member's name.
		var member := parts[parts.size() - 1]
		var known := facts.has_method_anywhere(member) or (not is_call and facts.has_word(member))
		return "" if known else "`%s`: no member `%s` in the project's code" % [text, member]
	if _has_type_prefix(parts[0]):
		return "`%s`: no class `%s`" % [text, parts[0]]
	# A bone or node name with a dot ("Hand.R").
	var joined := ".".join(parts)
	if facts.code_has('"' + joined + '"') or facts.has_node_path(joined):
		return ""
	return "`%s`: no class, bone or node `%s`" % [text, parts[0]]


## A member of a type ("UltraPlayer.movement", "UltraPlayerCollider.Slot.HAND_R").
func _member_problem(text: String, parts: PackedStringArray, type: String) -> String:
	if type.begins_with("inner:") or type.begins_with("builtin:"):
		return ""
	var members := facts.members_of(type)
	if not members.has(parts[1]):
		return "`%s`: `%s` has no member `%s`" % [text, parts[0], parts[1]]
	if parts.size() > 2 and members[parts[1]] is Dictionary:
		if not (members[parts[1]] as Dictionary).has(parts[2]):
			return "`%s`: `%s.%s` has no `%s`" % [text, parts[0], parts[1], parts[2]]
	return ""


#endregion


#region Links and trees
## The problems of the links: a relative target must exist, an anchor must be a heading.
func check_links(doc: MarkdownDoc) -> PackedStringArray:
	var problems := PackedStringArray()
	for link in doc.links:
		var target := link.text
		if target.contains("://") or target.begins_with("mailto:"):
			continue
		var anchor := ""
		if target.contains("#"):
			anchor = target.substr(target.find("#") + 1)
			target = target.left(target.find("#"))
		var path := doc.path if target.is_empty() else (doc.path.get_base_dir() + "/" + target)
		path = path.simplify_path().trim_prefix("/")
		if facts.kind_of(path).is_empty():
			problems.append("%s:%d: link to `%s`: no such file" % [doc.path, link.line, link.text])
			continue
		if not anchor.is_empty() and path.ends_with(".md"):
			var linked := (
				doc
				if path == doc.path
				else MarkdownDoc.new(path, FileAccess.get_file_as_string("res://" + path))
			)
			if not linked.anchors.has(anchor):
				problems.append(
					(
						"%s:%d: link to `%s`: %s has no heading #%s"
						% [doc.path, link.line, link.text, path, anchor]
					)
				)
	return problems


## Whether a block without a language draws a file tree: its first word reads as a path.
static func is_tree(block: MarkdownDoc.Block) -> bool:
	for line in block.code:
		if line.strip_edges().is_empty():
			continue
		var first := line.strip_edges().split(" ", false)[0]
		return looks_like_path(first) and not first.contains("=")
	return false


## The problems of a file tree: every path on it exists (an indented line is inside the folder
## above it), and a folder whose contents it lists lists every folder it has.
func check_tree(doc: MarkdownDoc, block: MarkdownDoc.Block) -> PackedStringArray:
	var problems := PackedStringArray()
	# Entries: {path, indent, line, children: PackedStringArray}.
	var entries: Array[Dictionary] = []
	var description_column := 1 << 20
	for i in block.code.size():
		var line := block.code[i]
		var indent := line.length() - line.lstrip(" ").length()
		var words := line.strip_edges().split(" ", false)
		if words.is_empty() or not looks_like_path(words[0]) or indent >= description_column:
			continue
		var parent: Dictionary = {}
		for j in range(entries.size() - 1, -1, -1):
			if (
				(entries[j]["indent"] as int) < indent
				and (entries[j]["path"] as String).ends_with("/")
			):
				parent = entries[j]
				break
		var base := "" if parent.is_empty() else str(parent["path"])
		description_column = 1 << 20
		var after := indent
		for w in words.size():
			var word := words[w]
			var at := line.find(word, after)
			after = at + word.length()
			var is_path := (
				w == 0
				or (
					(
						word.ends_with("/")
						or not word.get_extension().is_empty()
						or facts.kind_of(base + word) != ""
					)
					and line.substr(0, at).ends_with(" ")
					and not line.substr(0, at).ends_with("   ")
				)
			)
			if not is_path or not looks_like_path(word) and facts.kind_of(base + word).is_empty():
				description_column = at
				break
			var path := base + word
			var number := block.line + 1 + i
			var problem := path_problem(doc, path, PackedStringArray())
			if not problem.is_empty():
				problems.append("%s:%d: %s" % [doc.path, number, problem])
			if not parent.is_empty():
				(parent["children"] as Array).append(word.split("/")[0])
			entries.append({"path": path, "indent": indent, "line": number, "children": []})
	for entry in entries:
		var children: Array = entry["children"]
		var folder := str(entry["path"]).trim_suffix("/")
		if children.is_empty() or facts.kind_of(folder) != "dir":
			continue
		var missing := PackedStringArray()
		for dir: String in facts.dirs:
			if dir.get_base_dir() == folder and not children.has(dir.get_file()):
				if not facts.is_ignored(dir):
					missing.append(dir.get_file() + "/")
		missing.sort()
		if not missing.is_empty():
			problems.append(
				(
					"%s:%d: the tree lists what `%s/` holds but not %s"
					% [doc.path, entry["line"], folder, ", ".join(missing)]
				)
			)
	return problems


## The `make` lines of a shell block name real targets.
func check_shell(doc: MarkdownDoc, block: MarkdownDoc.Block) -> PackedStringArray:
	var problems := PackedStringArray()
	for i in block.code.size():
		var line := block.code[i].split("#")[0].strip_edges()
		if line.begins_with("make "):
			var problem := _make_problem(line)
			if not problem.is_empty():
				problems.append("%s:%d: %s" % [doc.path, block.line + 1 + i, problem])
	return problems


#endregion


#region GDScript blocks
## The GDScript blocks to compile: [code]{"source", "offset", "line", "kind"}[/code] each, where
## the block's first line is the source's line [code]offset + 1[/code] and the doc's line
## [code]line[/code]. A block marked [code]outline[/code] is left out; one marked
## [code]fragment[/code] is compiled inside a stub: [code]extends Node[/code] (or the class
## after [code]extends[/code] in the marker), the marker's other lines (declarations the
## fragment uses), then the fragment — inside a function when it holds statements.
func snippets(doc: MarkdownDoc) -> Array[Dictionary]:
	var found: Array[Dictionary] = []
	for block in doc.blocks:
		if not GDSCRIPT.has(block.language()):
			continue
		var marker := block.marker.split(" ", false)
		if marker.has("outline"):
			continue
		var entry := {"line": block.line + 1, "kind": "script", "path": doc.path}
		if marker.has("fragment"):
			var base := "Node"
			var at := marker.find("extends")
			if at >= 0 and at + 1 < marker.size():
				base = marker[at + 1]
			entry.merge(fragment_source(block.code, base, block.marker_body))
			entry["kind"] = "fragment"
		else:
			entry["source"] = "\n".join(block.code) + "\n"
			entry["offset"] = 0
		found.append(entry)
	return found


## A fragment inside its stub: [code]{"source", "offset"}[/code] (see [method snippets]).
func fragment_source(
	code: PackedStringArray, base: String, declarations: PackedStringArray
) -> Dictionary:
	var head := PackedStringArray(["extends " + base])
	for line in declarations:
		if not line.strip_edges().is_empty():
			head.append(line.strip_edges())
	var first := ""
	var indent := "\t"
	for line in code:
		if first.is_empty() and not line.strip_edges().is_empty():
			first = line
		if line.begins_with("    "):
			indent = "    "
	var body := PackedStringArray()
	if _member_start.search(first) != null:
		body = code
	else:
		head.append("func _fragment() -> void:")
		for line in code:
			body.append(indent + line)
	return {"source": "\n".join(head) + "\n" + "\n".join(body) + "\n", "offset": head.size()}


## The messages of a compiled snippet's errors, at the doc's lines.
static func compile_problems(snippet: Dictionary, errors: Array[Dictionary]) -> PackedStringArray:
	var problems := PackedStringArray()
	for error in errors:
		var line := error["line"] as int
		var offset := snippet["offset"] as int
		var at := (snippet["line"] as int) + line - 1 - offset
		var where := "" if line > offset else " (in the fragment's stub)"
		if line <= offset:
			at = (snippet["line"] as int) - 1
		problems.append(
			(
				"%s:%d: the GDScript block does not compile%s: %s"
				% [snippet["path"], at, where, error["message"]]
			)
		)
	return problems
#endregion
