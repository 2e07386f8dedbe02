extends ProjectTest
## The docs are checked like the code: README.md, CHANGELOG.md, docs/*.md and every
## tutorials/*/README.md. Every GDScript block compiles; every path, link, `make` target, class,
## member, method and name in backticks exists; controls tables agree with the input map the
## player registers; the counts and the claims the code can answer hold. A failure names the
## file and the line. docs/DESIGN.md, "Checked docs", tells how to mark a block and allow a word.

const MarkdownDoc := preload("markdown_doc.gd")
const DocsFacts := preload("docs_facts.gd")
const DocsChecker := preload("docs_checker.gd")
const DocClaims := preload("doc_claims.gd")
## Words in backticks that only look like names (one a line, "#" and why).
const ALLOWED := "res://tests/docs/allowed_names.txt"
## Terms a doc may use only while the code has what they name ("term | glob | why").
const RETIRED := "res://tests/docs/retired_terms.txt"
## Scripts whose class doc's [codeblock]s are compiled too, as fragments of a script extending
## the class (the README repeats UltraState's example).
const CLASS_DOCS: PackedStringArray = ["res://addons/ultraversal/state_machine/ultra_state.gd"]

## What the project holds: read once per run (it walks the project and runs tools/package.py).
static var _facts: DocsFacts

var checker: DocsChecker
var claims: DocClaims


func before_each() -> void:
	super()
	if _facts == null:
		_facts = DocsFacts.new()
	checker = DocsChecker.new(_facts, FileAccess.get_file_as_string(ALLOWED))
	claims = DocClaims.new(_facts, FileAccess.get_file_as_string(RETIRED))


## The checked docs' paths, relative to the project.
static func doc_paths() -> PackedStringArray:
	var paths := PackedStringArray(["README.md", "CHANGELOG.md"])
	for name in DirAccess.get_files_at("res://docs"):
		if name.ends_with(".md"):
			paths.append("docs/" + name)
	for dir in DirAccess.get_directories_at("res://tutorials"):
		if FileAccess.file_exists("res://tutorials/%s/README.md" % dir):
			paths.append("tutorials/%s/README.md" % dir)
	return paths


static func _read(path: String) -> MarkdownDoc:
	return MarkdownDoc.new(path, FileAccess.get_file_as_string("res://" + path))


## Compiles every GDScript block of [param doc]; the problems.
func _compile_problems(doc: MarkdownDoc) -> PackedStringArray:
	var problems := PackedStringArray()
	for snippet in checker.snippets(doc):
		var errors := _facts.compile(str(snippet["source"]))
		problems.append_array(DocsChecker.compile_problems(snippet, errors))
	return problems


## The [codeblock]s of a script's class doc as fragments: [code]{"source", "offset", "line",
## "path"}[/code] each, the line being the script's.
func _class_doc_snippets(script_path: String) -> Array[Dictionary]:
	var found: Array[Dictionary] = []
	var lines := FileAccess.get_file_as_string(script_path).split("\n")
	var code := PackedStringArray()
	var start := -1
	for i in lines.size():
		var line := lines[i]
		if not line.begins_with("##"):
			if line.begins_with("func ") or line.begins_with("var ") or line.begins_with("signal "):
				break
			continue
		var text := line.trim_prefix("##").trim_prefix(" ")
		if text.strip_edges() == "[codeblock]":
			start = i + 2
			code.clear()
		elif text.strip_edges() == "[/codeblock]" and start > 0:
			var entry := checker.fragment_source(code, '"%s"' % script_path, PackedStringArray())
			entry["line"] = start
			entry["path"] = script_path.trim_prefix("res://")
			found.append(entry)
			start = -1
		elif start > 0:
			code.append(text)
	return found


#region The real docs
func test_the_docs_are_found() -> void:
	var paths := doc_paths()
	for path: String in [
		"README.md", "CHANGELOG.md", "docs/DESIGN.md", "docs/USING.md", "docs/PACKAGING.md"
	]:
		assert_true(paths.has(path), "%s is checked" % path)
	assert_eq(paths.size(), 5 + _facts.tutorials().size(), "and every tutorial's README")
	assert_eq(_facts.package_error, "", "tools/package.py --manifest gave the download's files")


func test_every_gdscript_block_compiles() -> void:
	var problems := PackedStringArray()
	var count := 0
	for path in doc_paths():
		var doc := _read(path)
		count += checker.snippets(doc).size()
		problems.append_array(_compile_problems(doc))
	for script_path in CLASS_DOCS:
		var snippets := _class_doc_snippets(script_path)
		assert_gt(snippets.size(), 0, "%s has a [codeblock]" % script_path)
		for snippet in snippets:
			count += 1
			problems.append_array(
				DocsChecker.compile_problems(snippet, _facts.compile(str(snippet["source"])))
			)
	assert_gte(count, 4, "the README's, USING.md's and tutorial 02's blocks, UltraState's doc")
	assert_eq("\n".join(problems), "", "every GDScript block compiles")


func test_every_path_target_and_name_exists() -> void:
	var problems := PackedStringArray()
	for path in doc_paths():
		problems.append_array(checker.check(_read(path)))
	assert_eq("\n".join(problems), "", "every name in backticks exists")


func test_the_claims_hold() -> void:
	var problems := PackedStringArray()
	for path in doc_paths():
		problems.append_array(claims.check(_read(path)))
	assert_eq("\n".join(problems), "", "the controls, counts and claims agree with the code")
#endregion
