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
## The ten fixes (and the README snippet broken): file, the fixed text, what it said before
## (and how many lines above the fix the report may be, 1 unless given).
const REVERTS: Array[Array] = [
	[
		"README.md",
		"    var body := entity as CharacterBody3D  # the entity this state belongs to\n",
		"",
	],
	["README.md", "switch_state(Falling)              #", "switch_state(Falling             #"],
	["CHANGELOG.md", "so the player's 19 abilities", "so the player's twenty abilities"],
	[
		"docs/PACKAGING.md",
		"(the Godot launcher, the test runner, the\ntour, screenshot, soak and check scripts, packaging)",
		"(launcher, tour and preset scripts,\npackaging)",
	],
	["docs/PACKAGING.md", "`CHANGELOG.md`, `.gutconfig.json` (GUT's", "`CHANGELOG.md`, (GUT's"],
	[
		"tutorials/09_replay_and_debugging/README.md",
		"`replay_tutorial.gd`'s `open_replay_at_the_jump()`",
		"`tutorial.gd`'s `open_replay_at_the_jump()`",
	],
	[
		"tutorials/09_replay_and_debugging/README.md",
		"**F6** saves the recording to `user://replays/replay_<date and time>.uvreplay`",
		(
			"**F6** saves the recording (this scene's `save_replay()` writes\n"
			+ "`user://replays/tutorial_09.uvreplay`)"
		),
	],
	[
		"tutorials/01_state_machine/README.md",
		"`tour_steps()` is the scripted input `make shots` plays",
		"`tour_steps()` is the scripted input `make play` runs",
	],
	# A tree that leaves a folder out is reported at the line of the folder it lists (up to
	# the fourth number of lines above the fix).
	["docs/USING.md", "input/ level/ camera/", "input/ camera/", 4],
	[
		"README.md",
		(
			"  level/                 UltraKillPlane: puts a body that falls off the level back "
			+ "at a checkpoint\n"
		),
		"",
		18,
	],
	[
		"README.md",
		"Godot 4.6, input map, physics layers, Jolt (physics at Godot's 60 Hz)",
		"Godot 4.6, 60 physics ticks, input map, physics layers, Jolt",
	],
	[
		"tutorials/07_dynamic_colliders/README.md",
		"or add a box on the **Hand R** slot (`HAND_R`)",
		"or add a box on **Hand.R**",
	],
]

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


#region Each kind of problem, on fixture texts
## The problems of a fixture Markdown text (path "fixture.md" unless given), compiling included.
func _problems(text: String, path: String = "fixture.md") -> PackedStringArray:
	var doc := MarkdownDoc.new(path, text)
	var problems := checker.check(doc)
	problems.append_array(claims.check(doc))
	problems.append_array(_compile_problems(doc))
	return problems


## Asserts exactly one problem, at [param line] of fixture.md, that says [param says].
func _assert_one(problems: PackedStringArray, line: int, says: String, what: String) -> void:
	assert_eq(problems.size(), 1, "%s: one problem (%s)" % [what, "\n".join(problems)])
	if problems.size() == 1:
		_assert_has(problems[0], "fixture.md:%d: " % line, what + ": the file and line")
		_assert_has(problems[0], says, what)


## Asserts [param text] contains [param part].
func _assert_has(text: String, part: String, what: String) -> void:
	assert_true(text.contains(part), "%s: '%s' in:\n%s" % [what, part, text])


func test_a_block_that_does_not_compile_fails_at_its_line() -> void:
	var good := "# T\n\n```gdscript\nextends UltraState\n\nfunc _enter() -> void:\n"
	good += "\tprint(entity)\n```\n"
	assert_eq(_problems(good), PackedStringArray(), "a script that compiles")
	var bad := good.replace("print(entity)", "print(body)")
	_assert_one(_problems(bad), 7, 'Identifier "body" not declared', "the parser's message")


func test_a_fragment_compiles_in_its_stub_and_an_outline_is_skipped() -> void:
	var fragment := (
		"<!-- docs: fragment extends UltraState\nvar speed: float\n-->\n"
		+ "```gdscript\nif speed > 1.0:\n    switch_state(ParkourFalling)\n```\n"
	)
	assert_eq(_problems(fragment), PackedStringArray(), "statements in the stub's function")
	_assert_one(
		_problems(fragment.replace("var speed: float\n", "")),
		4,
		'Identifier "speed" not declared',
		"without the stub's declaration"
	)
	var members := "<!-- docs: fragment -->\n```gdscript\nfunc f() -> int:\n\treturn 1\n```\n"
	assert_eq(_problems(members), PackedStringArray(), "members go into the stub as they are")
	var outline := "<!-- docs: outline -->\n```gdscript\nfunc f() -> int:\n\treturn hp\n```\n"
	assert_eq(_problems(outline), PackedStringArray(), "an outline is not compiled")
	_assert_one(
		_problems(outline.replace("<!-- docs: outline -->\n", "")),
		3,
		'Identifier "hp" not declared',
		"the same block unmarked"
	)


func test_a_missing_file_folder_or_link_fails() -> void:
	var good := (
		"See `states/vaulting_state.gd`, `scenes/levels/`, `tools/godot.sh --fixed --headless`,\n"
		+ "`res://addons/ultraversal/parkour/scenes/player/player.tscn` (the download's),\n"
		+ "`out/junit.xml` (generated), [the design](docs/DESIGN.md#names), ![](icon.svg).\n"
	)
	assert_eq(_problems(good), PackedStringArray(), "paths that exist")
	_assert_one(
		_problems(good + "\nAnd `states/no_such_state.gd`.\n"),
		5,
		"`states/no_such_state.gd`: no such file",
		"a missing file"
	)
	_assert_one(
		_problems(good + "\n`res://addons/ultraversal/parkour/tests/`\n"),
		5,
		"no such file or folder",
		"a folder the download does not have"
	)
	_assert_one(_problems(good + "\n[x](docs/NONE.md)\n"), 5, "no such file", "a link")
	# In two parts: tests/test_project.gd checks every anchor the project's files cite.
	_assert_one(
		_problems(good + "\n[x](docs/DESIGN.md" + "#no-such-heading)\n"),
		5,
		"has no heading",
		"an anchor"
	)


func test_a_make_target_must_be_in_the_makefile() -> void:
	var good := "Run `make test` or `make replay-check FILE=x`.\n\n```sh\nmake bench  # numbers\n```\n"
	assert_eq(_problems(good), PackedStringArray(), "targets of the Makefile")
	_assert_one(_problems("x\n`make tests`\n"), 2, "no target `tests`", "a span")
	_assert_one(_problems(good.replace("make bench", "make benches")), 4, "`benches`", "a sh line")


func test_a_class_member_method_or_name_must_exist() -> void:
	var good := (
		"`UltraPlayer`, `UltraPlayer.frame_casts_finished`, `UltraLimbIK.solve()`, `tour_steps()`,\n"
		+ "`Skeleton3D.skeleton_updated`, `move_forward`, `UltraPlayerCollider.Slot.HAND_R`,\n"
		+ "`StateMachine.error_reported`, `HUD/DebugOverlay`, `vault/left_hand/*`.\n"
	)
	assert_eq(_problems(good), PackedStringArray(), "names that exist")
	var cases := {
		"`UltraNoSuchClass`": "no class",
		"`UltraPlayer.no_such_signal`": "has no member `no_such_signal`",
		"`no_such_method_anywhere()`": "no method",
		"`UltraPlayerCollider.Slot.HAND_X`": "has no `HAND_X`",
		"`no_such_action_name`": "not a name",
		"`vault/no_such_cast`": "cast id",
	}
	for span: String in cases:
		_assert_one(_problems("x\n" + span + "\n"), 2, str(cases[span]), span)


func test_a_method_of_a_named_script_must_be_that_scripts() -> void:
	var text := "In `%s`'s `open_replay_at_the_jump()`.\n"
	var right := "tutorials/09_replay_and_debugging/replay_tutorial.gd"
	assert_eq(_problems(text % right), PackedStringArray(), "the method is there")
	_assert_one(
		_problems(text % "tutorials/01_state_machine/tutorial.gd"),
		1,
		"has no method `open_replay_at_the_jump()`",
		"another script"
	)


func test_an_allowed_word_is_not_checked() -> void:
	var text := "x\n`NoSuchThing` and `ultraversal-addon-<version>.zip`\n"
	_assert_one(_problems(text), 2, "`NoSuchThing`", "not allowed yet")
	checker = DocsChecker.new(
		_facts, FileAccess.get_file_as_string(ALLOWED) + "\nfixture.md: NoSuchThing # a test\n"
	)
	assert_eq(_problems(text), PackedStringArray(), "allowed in this file")


func test_a_file_tree_lists_every_folder_of_a_folder_it_opens() -> void:
	var folders := PackedStringArray()
	for dir: String in _facts.dirs:
		if dir.get_base_dir() == "addons/ultraversal":
			folders.append(dir.get_file() + "/")
	folders.sort()
	var tree := "```\naddons/ultraversal/      the framework\n"
	for folder in folders:
		tree += "  %s  what it holds\n" % folder
	tree += "  no_such_folder/        what it holds\n```\n"
	_assert_one(
		_problems(tree), 2 + folders.size() + 1, "`addons/ultraversal/no_such_folder/`", "a tree"
	)
	var short := tree.replace("  no_such_folder/        what it holds\n", "").replace(
		"  %s  what it holds\n" % folders[0], ""
	)
	_assert_one(_problems(short), 2, "but not %s" % folders[0], "a folder left out")


func test_a_controls_table_agrees_with_the_input_map() -> void:
	var using := FileAccess.get_file_as_string("res://docs/USING.md")
	var table := MarkdownDoc.new("docs/USING.md", using).tables[0]
	var text := "| " + " | ".join(table.header) + " |\n|---|---|---|---|\n"
	for row in table.rows:
		text += "| " + " | ".join(row) + " |\n"
	assert_eq(_problems(text), PackedStringArray(), "USING.md's table")
	var wrong := "\n".join(_problems(text.replace("| Roll | Q | Y |", "| Roll | R | Y |")))
	_assert_has(wrong, "fixture.md:11: R is not bound to roll", "a wrong key")
	_assert_has(wrong, "fixture.md:1: the controls table does not show `roll`'s binding Q", "Q")
	var problems := _problems(text.replace("| Run | Shift | L3 | `run` |\n", ""))
	assert_eq(problems.size(), 1, "a missing row: %s" % "\n".join(problems))
	_assert_has("\n".join(problems), "fixture.md:1: the controls table has no row for `run`", "row")
	problems = _problems(
		text.replace("| Slide (while running) | X |", "| Slide (while running) | |")
	)
	_assert_has("\n".join(problems), "does not show `slide`'s binding X", "a missing key")


func test_counts_agree_with_the_code() -> void:
	var player := _facts.components_in(DocClaims.PLAYER_SCENE)
	var good := (
		"The player has %d abilities and %d states; %d tutorials; %d animation channels.\n"
		% [
			player["abilities"],
			player["states"],
			_facts.tutorials().size(),
			UltraAnimationChannels.NAMES.size()
		]
	)
	assert_eq(_problems(good), PackedStringArray(), "the real counts")
	_assert_one(
		_problems("x\nthe player's %d abilities\n" % ((player["abilities"] as int) + 1)),
		2,
		"has %d abilities" % player["abilities"],
		"a wrong count"
	)
	_assert_one(_problems("x\nthe twenty-one tutorials\n"), 2, "tutorials", "a number word")
	assert_eq(
		_problems("Tutorial 01's capsule: four states and four abilities.\n"),
		PackedStringArray(),
		"a sentence about tutorial 01 counts its scene"
	)
	assert_eq(
		_problems("before (commit 3418364, 13 abilities), one of two states\n"),
		PackedStringArray(),
		"history and 'one of two' are not counts of the player"
	)


func test_the_claims_the_code_can_answer() -> void:
	var cases := {
		"F6 saves it to `user://replays/replay_<date>.uvreplay`.": "",
		"F6 saves it to `user://replays/run.uvreplay`.": "F6 writes",
		"`tour_steps()` is the input `make shots` plays.": "",
		"`tour_steps()` is the input `make play` runs.": "does not play the tutorials' tours",
		"The states are tuned for 60 physics ticks a second.": "",
		"`project.godot`: 60 physics ticks.": "project.godot does not set",
		"A box on the **Hand R** slot.": "",
		"A box on **Hand.R**, or on the **Head** slot.": '"Hand.R" is not a collider slot',
		"The launcher and the preset scripts.": "tools/ has no preset script",
	}
	for text: String in cases:
		var problems := _problems("x\n" + text + "\n")
		if str(cases[text]).is_empty():
			assert_eq(problems, PackedStringArray(), text)
		else:
			_assert_one(problems, 2, str(cases[text]), text)


func test_a_list_of_the_templates_files_names_each_of_them() -> void:
	var packaging := FileAccess.get_file_as_string("res://docs/PACKAGING.md")
	var at := packaging.find("<!-- docs: the template's files -->")
	var paragraph := packaging.substr(at, packaging.find("\n\n", at) - at) + "\n"
	assert_eq(_problems(paragraph), PackedStringArray(), "PACKAGING.md's list")
	var missing := "\n".join(_problems(paragraph.replace("`LICENSE`, ", "")))
	_assert_has(missing, "fixture.md:2: the template holds `LICENSE`", "a file left out")
	var extra := "\n".join(_problems(paragraph.replace("`icon.svg`", "`icon.svg`, `tools/`")))
	_assert_has(extra, "`tools/` is not in the template", "a folder it lacks")


#endregion


#region Each fix of issue 19, reverted, fails naming its file and line
## Reverts fix [param index] in its file's text and asserts a problem at its lines.
func _assert_revert_fails(index: int) -> void:
	var path: String = REVERTS[index][0]
	var fixed: String = REVERTS[index][1]
	var before: String = REVERTS[index][2]
	var text := FileAccess.get_file_as_string("res://" + path)
	var at := text.find(fixed)
	assert_gt(at, -1, "%s still holds the fix %s" % [path, fixed.left(60)])
	if at < 0:
		return
	var first := text.count("\n", 0, at) + 1 if at > 0 else 1
	var last := first + maxi(fixed.count("\n"), before.count("\n")) + 1
	var above: int = REVERTS[index][3] if REVERTS[index].size() > 3 else 1
	var problems := _problems(text.replace(fixed, before), path)
	var named := PackedStringArray()
	for problem in problems:
		var line := problem.trim_prefix(path + ":").get_slice(":", 0).to_int()
		if problem.begins_with(path + ":") and line >= first - above and line <= last:
			named.append(problem)
	assert_false(
		named.is_empty(),
		"reverting %s:%d (%s) is reported there: %s" % [path, first, before, "\n".join(problems)]
	)


func test_reverting_the_readme_snippet_fix_fails() -> void:
	_assert_revert_fails(0)


func test_breaking_the_readme_snippet_fails() -> void:
	_assert_revert_fails(1)


func test_reverting_the_ability_count_fails() -> void:
	_assert_revert_fails(2)


func test_reverting_the_tools_folder_description_fails() -> void:
	_assert_revert_fails(3)


func test_leaving_gutconfig_out_of_the_template_list_fails() -> void:
	_assert_revert_fails(4)


func test_reverting_the_replay_tutorial_script_name_fails() -> void:
	_assert_revert_fails(5)


func test_reverting_the_file_f6_writes_fails() -> void:
	_assert_revert_fails(6)


func test_reverting_the_target_that_plays_the_tours_fails() -> void:
	_assert_revert_fails(7)


func test_leaving_level_out_of_the_download_list_fails() -> void:
	_assert_revert_fails(8)


func test_leaving_level_out_of_the_readme_layout_fails() -> void:
	_assert_revert_fails(9)


func test_reverting_the_physics_ticks_claim_fails() -> void:
	_assert_revert_fails(10)


func test_reverting_the_slot_name_fails() -> void:
	_assert_revert_fails(11)


func test_reverting_the_ultra_state_doc_example_fails() -> void:
	var path := CLASS_DOCS[0]
	var source := FileAccess.get_file_as_string(path)
	var fixed := "##     var body := entity as CharacterBody3D\n"
	_assert_has(source, fixed, "UltraState's example declares its body")
	var lines := source.replace(fixed, "").split("\n")
	var snippets: Array[Dictionary] = []
	# The reverted doc, read as the suite reads the file.
	var reverted := "user://docs_check_ultra_state.gd"
	var file := FileAccess.open(reverted, FileAccess.WRITE)
	file.store_string("\n".join(lines))
	file.close()
	snippets = _class_doc_snippets(reverted)
	DirAccess.remove_absolute(ProjectSettings.globalize_path(reverted))
	assert_eq(snippets.size(), 1, "its one [codeblock]")
	if snippets.size() == 1:
		snippets[0]["source"] = str(snippets[0]["source"]).replace(reverted, path)
		var problems := DocsChecker.compile_problems(
			snippets[0], _facts.compile(str(snippets[0]["source"]))
		)
		var said := "\n".join(problems)
		_assert_has(said, ":14: the GDScript block does not compile", "at the line of `body`")
		_assert_has(said, 'Identifier "body" not declared', "the parser's message")
#endregion
