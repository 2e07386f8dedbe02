extends RefCounted
## The docs check's rules for what the docs claim about the code: controls tables against the
## player's input map, the counts of states, abilities, tutorials and animation channels, and a
## few kinds of sentence the code can answer (which file F6 writes, which `make` target plays
## the tutorials' tours, the physics rate, the collider slots, what the template holds), plus
## the retired terms of tests/docs/retired_terms.txt. One message per problem,
## "file:line: what is wrong" (docs/DESIGN.md, "Checked docs").

const MarkdownDoc := preload("markdown_doc.gd")
const DocsFacts := preload("docs_facts.gd")
const DocsChecker := preload("docs_checker.gd")

## Number words the counts may be written in.
const NUMBERS := {
	"one": 1,
	"two": 2,
	"three": 3,
	"four": 4,
	"five": 5,
	"six": 6,
	"seven": 7,
	"eight": 8,
	"nine": 9,
	"ten": 10,
	"eleven": 11,
	"twelve": 12,
	"thirteen": 13,
	"fourteen": 14,
	"fifteen": 15,
	"sixteen": 16,
	"seventeen": 17,
	"eighteen": 18,
	"nineteen": 19,
	"twenty": 20,
	"thirty": 30,
}
## The player's scene: the states and abilities a count means when it names no other subject.
const PLAYER_SCENE := "res://scenes/player/player.tscn"
## The gamepad names of a controls table → their buttons.
const JOY_BUTTONS := {
	"A": JOY_BUTTON_A,
	"B": JOY_BUTTON_B,
	"X": JOY_BUTTON_X,
	"Y": JOY_BUTTON_Y,
	"Back": JOY_BUTTON_BACK,
	"Start": JOY_BUTTON_START,
	"L3": JOY_BUTTON_LEFT_STICK,
	"R3": JOY_BUTTON_RIGHT_STICK,
	"LB": JOY_BUTTON_LEFT_SHOULDER,
	"RB": JOY_BUTTON_RIGHT_SHOULDER,
	"Guide": JOY_BUTTON_GUIDE,
}
## Keyboard words of a controls table → the key names Godot gives ([method OS.get_keycode_string]).
const KEY_WORDS := {
	"Esc": "Escape",
	"Ctrl": "Ctrl",
	"↑": "Up",
	"↓": "Down",
	"←": "Left",
	"→": "Right",
	"PgUp": "PageUp",
	"PgDn": "PageDown",
	"Enter": "Enter",
	"Tab": "Tab",
	"Shift": "Shift",
	"Space": "Space",
	"Alt": "Alt",
}

## What the project holds.
var facts: DocsFacts
## The retired terms: [code]{"term": RegEx, "text", "glob", "why"}[/code] each.
var retired: Array[Dictionary] = []

var _count := (
	RegEx
	. create_from_string(
		(
			"(?i)\\b(\\d+|(?:twenty|thirty)-(?:one|two|three|four|five|six|seven|eight|nine)|"
			+ "one|two|three|four|five|six|seven|eight|nine|ten|eleven|twelve|thirteen|fourteen|fifteen|"
			+ "sixteen|seventeen|eighteen|nineteen|twenty|thirty)\\s+(?:(?:parkour|animation)\\s+)?"
			+ "(states|abilities|tutorials|channels)\\b"
		)
	)
)
var _ticks := RegEx.create_from_string("(\\d+) physics ticks")
var _tutorial := RegEx.create_from_string("(?i)\\btutorial (\\d\\d)\\b")


func _init(with_facts: DocsFacts, retired_text: String = "") -> void:
	facts = with_facts
	retired = parse_retired(retired_text)


## Reads the retired terms: "term | glob | why" a line, "#" lines are comments. A doc may use the
## term (case-insensitive, whole words) only while a project file matches the glob.
static func parse_retired(text: String) -> Array[Dictionary]:
	var result: Array[Dictionary] = []
	for line in text.split("\n"):
		if line.strip_edges().is_empty() or line.strip_edges().begins_with("#"):
			continue
		var fields := line.split("|")
		if fields.size() < 3:
			continue
		var term := fields[0].strip_edges()
		(
			result
			. append(
				{
					"text": term,
					"term":
					RegEx.create_from_string("(?i)\\b" + term.replace(" ", "\\s+") + "s?\\b"),
					"glob": fields[1].strip_edges(),
					"why": fields[2].strip_edges(),
				}
			)
		)
	return result


## Every claim problem of [param doc].
func check(doc: MarkdownDoc) -> PackedStringArray:
	var problems := PackedStringArray()
	for table in doc.tables:
		problems.append_array(check_controls(doc, table))
	problems.append_array(check_counts(doc))
	problems.append_array(check_sentences(doc))
	problems.append_array(check_template_list(doc))
	return problems


#region Controls tables
## A table with an "Action" column is a controls table: each row's keys and gamepad inputs must
## be bound to its actions in the map the player registers ([UltraInputActions]), and every
## binding of every action must be in the table. "A / B" in a key cell pairs with "`a` / `b`" in
## the action cell; within a part, n keys for n actions (or 2n: "W A S D, arrows") pair in
## order, else each key must belong to one of the part's actions.
func check_controls(doc: MarkdownDoc, table: MarkdownDoc.Table) -> PackedStringArray:
	var problems := PackedStringArray()
	var action_column := -1
	var columns := {}
	for i in table.header.size():
		var title := table.header[i].to_lower()
		if title.begins_with("action"):
			action_column = i
		elif title.contains("keyboard") or title.begins_with("key"):
			columns[i] = "key"
		elif title.contains("gamepad"):
			columns[i] = "joy"
	if action_column < 0:
		return problems
	var bindings := DocsFacts.bindings()
	var listed := {}
	for r in table.rows.size():
		var row := table.rows[r]
		var line := table.row_lines[r]
		if row.size() <= action_column:
			continue
		for column: int in columns:
			if column >= row.size():
				continue
			var action_parts := row[action_column].split(" / ")
			var key_parts := row[column].split(" / ")
			if key_parts.size() != action_parts.size():
				key_parts = PackedStringArray([row[column]])
				action_parts = PackedStringArray([row[action_column]])
			for p in key_parts.size():
				var actions := _actions_in(action_parts[p])
				for action in actions:
					if not bindings.has(action):
						problems.append(
							(
								"%s:%d: `%s` is not an action the player registers"
								% [doc.path, line, action]
							)
						)
				var inputs := _inputs_in(key_parts[p], str(columns[column]))
				problems.append_array(_pair(doc, line, inputs, actions, bindings, listed))
		for action in _actions_in(row[action_column]):
			if not listed.has(action):
				listed[action] = {}
	# Every action and binding the player registers is in the table.
	for action: String in bindings:
		if not listed.has(action):
			problems.append(
				(
					"%s:%d: the controls table has no row for `%s` (an action the player registers)"
					% [doc.path, table.line, action]
				)
			)
			continue
		for binding: String in bindings[action]:
			var kind := binding.split(":")[0]
			if kind == "key" and not columns.values().has("key"):
				continue
			if kind in ["joy", "axis"] and not columns.values().has("joy"):
				continue
			if not (listed[action] as Dictionary).has(binding):
				problems.append(
					(
						"%s:%d: the controls table does not show `%s`'s binding %s"
						% [doc.path, table.line, action, _shown(binding)]
					)
				)
	return problems


func _pair(
	doc: MarkdownDoc,
	line: int,
	inputs: PackedStringArray,
	actions: PackedStringArray,
	bindings: Dictionary,
	listed: Dictionary
) -> PackedStringArray:
	var problems := PackedStringArray()
	if actions.is_empty():
		return problems
	var paired := inputs.size() % actions.size() == 0 and inputs.size() > 0
	for i in inputs.size():
		var input := inputs[i]
		var candidates := PackedStringArray([actions[i % actions.size()]]) if paired else actions
		var found := false
		for action in candidates:
			if (bindings.get(action, {}) as Dictionary).has(input):
				found = true
				if not listed.has(action):
					listed[action] = {}
				(listed[action] as Dictionary)[input] = true
		if not found:
			problems.append(
				(
					"%s:%d: %s is not bound to %s in the map the player registers"
					% [doc.path, line, _shown(input), " or ".join(candidates.duplicate())]
				)
			)
	return problems


func _actions_in(cell: String) -> PackedStringArray:
	var found := PackedStringArray()
	for found_span in RegEx.create_from_string("`([a-z0-9_]+)`").search_all(cell):
		found.append(found_span.get_string(1))
	return found


## The bindings a cell names, in order: "key:W", "joy:0", "axis:left". Words in parentheses and
## words that name no key ("held", "or", "mouse") are left out.
func _inputs_in(cell: String, kind: String) -> PackedStringArray:
	var text := RegEx.create_from_string("\\([^)]*\\)").sub(cell, " ", true)
	text = text.replace(",", " ").replace("+", " ")
	var found := PackedStringArray()
	var words := text.split(" ", false)
	var i := 0
	while i < words.size():
		var word := words[i]
		if kind == "joy":
			if word in ["left", "right"] and i + 1 < words.size() and words[i + 1] == "stick":
				found.append("axis:" + word)
				i += 2
				continue
			if JOY_BUTTONS.has(word):
				found.append("joy:%d" % JOY_BUTTONS[word])
		else:
			if word == "arrows":
				found.append_array(["key:Up", "key:Left", "key:Down", "key:Right"])
			elif KEY_WORDS.has(word):
				found.append("key:" + str(KEY_WORDS[word]))
			elif (
				word.length() == 1 and (word >= "A" and word <= "Z" or word >= "0" and word <= "9")
			):
				found.append("key:" + word)
			elif word.length() <= 3 and word.begins_with("F") and word.substr(1).is_valid_int():
				found.append("key:" + word)
		i += 1
	return found


static func _shown(binding: String) -> String:
	if binding.begins_with("joy:"):
		var index := binding.trim_prefix("joy:").to_int()
		for name: String in JOY_BUTTONS:
			if JOY_BUTTONS[name] == index:
				return "gamepad " + name
	if binding.begins_with("axis:"):
		return "the %s stick" % binding.trim_prefix("axis:")
	return binding.trim_prefix("key:")


#endregion


#region Counts
## Every "N states", "N abilities", "N tutorials", "N (animation) channels" the prose states is
## checked: tutorials against the tutorial folders, channels against
## [constant UltraAnimationChannels.NAMES], states and abilities against a tutorial's scene
## (in a tutorial's README, or a sentence naming "Tutorial NN" or the capsule of tutorial 01)
## or else the player's scene. A count inside parentheses that name a commit, and a sentence
## about the thesis, are history and not checked.
func check_counts(doc: MarkdownDoc) -> PackedStringArray:
	var problems := PackedStringArray()
	for block in doc.text_blocks:
		var plain := _plain(block.text)
		for found in _count.search_all(plain):
			var stated := _number(found.get_string(1))
			var noun := found.get_string(2).to_lower()
			var sentence := MarkdownDoc._sentence(plain, plain, found.get_start())
			if sentence.to_lower().contains("thesis") or _in_history(plain, found.get_start()):
				continue
			if plain.substr(0, found.get_start()).strip_edges(false, true).ends_with(" of"):
				continue  # "one of two states": not a count of anything
			var subject := _subject(doc, sentence)
			var actual := _actual(noun, subject)
			if actual >= 0 and actual != stated:
				var line := block.line + MarkdownDoc.lines_before(plain, found.get_start())
				problems.append(
					(
						'%s:%d: "%s": %s has %d %s'
						% [
							doc.path,
							line,
							found.get_string(),
							subject.trim_prefix("res://"),
							actual,
							noun
						]
					)
				)
	return problems


## The text without code spans and emphasis markers.
static func _plain(text: String) -> String:
	var masked := MarkdownDoc.mask_code(text)
	var without := RegEx.create_from_string("`+x*`+").sub(masked, "", true)
	return without.replace("**", "").replace("*", "")


static func _number(word: String) -> int:
	if word.is_valid_int():
		return word.to_int()
	var lower := word.to_lower()
	if lower.contains("-"):
		var parts := lower.split("-")
		return (NUMBERS.get(parts[0], 0) as int) + (NUMBERS.get(parts[1], 0) as int)
	return NUMBERS.get(lower, -1)


static func _in_history(text: String, at: int) -> bool:
	var open := text.rfind("(", at)
	if open < 0 or text.find(")", open) < at:
		return false
	var inside := text.substr(open, text.find(")", open) - open)
	return inside.contains("commit") or inside.contains("before")


## Whose states and abilities a sentence counts: a tutorial folder or the player's scene.
func _subject(doc: MarkdownDoc, sentence: String) -> String:
	if doc.path.begins_with("tutorials/"):
		return doc.path.get_base_dir()
	var named := _tutorial.search(sentence)
	if named != null:
		for dir in facts.tutorials():
			if dir.get_file().begins_with(named.get_string(1)):
				return dir
	if sentence.to_lower().contains("capsule"):
		var dirs := facts.tutorials()
		return dirs[0] if not dirs.is_empty() else PLAYER_SCENE
	return PLAYER_SCENE


func _actual(noun: String, subject: String) -> int:
	match noun:
		"tutorials":
			return facts.tutorials().size()
		"channels":
			return UltraAnimationChannels.NAMES.size()
	var counts := {"states": 0, "abilities": 0}
	if subject.ends_with(".tscn"):
		counts = facts.components_in(subject)
	else:
		for scene in facts.tutorial_scenes(subject):
			var found := facts.components_in(scene)
			if (found[noun] as int) > (counts[noun] as int):
				counts = found
	return counts[noun] as int


#endregion


#region Sentences
## The kinds of sentence the code can answer, and the retired terms.
func check_sentences(doc: MarkdownDoc) -> PackedStringArray:
	var problems := PackedStringArray()
	var lines: Array[Dictionary] = []
	for block in doc.text_blocks:
		var plain := MarkdownDoc.mask_code(block.text)
		var parts := block.text.split("\n")
		for i in parts.size():
			lines.append({"text": parts[i], "masked": plain.split("\n")[i], "line": block.line + i})
	for block in doc.blocks:
		if block.language() in ["", "text"]:
			for i in block.code.size():
				lines.append(
					{"text": block.code[i], "masked": block.code[i], "line": block.line + 1 + i}
				)
	for entry in lines:
		problems.append_array(_line_problems(doc, entry))
	for span in doc.spans:
		problems.append_array(_span_claims(doc, span))
	for term in doc.emphasis:
		problems.append_array(_slot_claim(doc, term))
	return problems


func _line_problems(doc: MarkdownDoc, entry: Dictionary) -> PackedStringArray:
	var problems := PackedStringArray()
	var text: String = entry["text"]
	var masked: String = entry["masked"]
	for term in retired:
		var found := (term["term"] as RegEx).search(masked)
		if found != null and not facts.glob(str(term["glob"])):
			problems.append(
				'%s:%d: "%s": %s' % [doc.path, entry["line"], found.get_string(), term["why"]]
			)
	var ticks := _ticks.search(masked)
	if ticks != null:
		var stated := ticks.get_string(1).to_int()
		var key := "physics/common/physics_ticks_per_second"
		if text.contains("project.godot"):
			var project := FileAccess.get_file_as_string("res://project.godot")
			if not project.contains("physics_ticks_per_second=%d" % stated):
				problems.append(
					(
						'%s:%d: "%s": project.godot does not set %s (Godot\'s default is %d)'
						% [
							doc.path,
							entry["line"],
							ticks.get_string(),
							key,
							ProjectSettings.get_setting(key)
						]
					)
				)
		elif ProjectSettings.get_setting(key) != stated:
			problems.append(
				(
					'%s:%d: "%s": the project runs %d physics ticks a second'
					% [
						doc.path,
						entry["line"],
						ticks.get_string(),
						ProjectSettings.get_setting(key)
					]
				)
			)
	return problems


func _span_claims(doc: MarkdownDoc, span: MarkdownDoc.Span) -> PackedStringArray:
	var problems := PackedStringArray()
	# The file F6 (debug_replay_save) writes: the recorder's replay_<date and time>.uvreplay.
	if span.text.begins_with("user://") and span.sentence.contains("F6"):
		var glob := RegEx.create_from_string("<[^>]*>|…").sub(span.text, "*", true)
		if not f6_file().match(glob):
			problems.append(
				(
					"%s:%d: `%s`: F6 writes %s (UltraReplayRecorder.save_replay)"
					% [doc.path, span.line, span.text, f6_file()]
				)
			)
	# "tour_steps() … `make X`": X must be the target that plays the tutorials' tours.
	if span.text.begins_with("make ") and span.sentence.contains("tour_steps"):
		var target := span.text.split(" ", false)[1]
		var recipe := str(facts.make_targets.get(target, ""))
		if not recipe.contains("tutorials/"):
			(
				problems
				. append(
					(
						"%s:%d: `%s` does not play the tutorials' tours (their scenes are not in its recipe)"
						% [doc.path, span.line, span.text]
					)
				)
			)
	return problems


## An example of the file F6 writes ([method UltraReplayRecorder.save_replay]'s default name).
static func f6_file() -> String:
	var recorder := UltraReplayRecorder.new()
	var directory := recorder.replay_directory
	recorder.free()
	return directory.path_join("replay_2026-01-01T00-00-00.uvreplay")


## "on the **X** slot", "add a box on **X**" in a sentence about slots: X must be a collider slot
## as the inspector shows it ([enum UltraPlayerCollider.Slot]: "Hand R" for HAND_R).
func _slot_claim(doc: MarkdownDoc, term: MarkdownDoc.Span) -> PackedStringArray:
	var problems := PackedStringArray()
	var before := term.before.strip_edges(false, true)
	var text := term.text.strip_edges()
	if text.is_empty() or text[0] != text[0].to_upper() or not term.sentence.contains("slot"):
		return problems
	if not (before.ends_with(" on") or before.ends_with(" on the") or before.ends_with(" to the")):
		return problems
	var names := PackedStringArray()
	for key: String in UltraPlayerCollider.Slot:
		names.append(key.capitalize())
	if not names.has(text):
		problems.append(
			(
				'%s:%d: "%s" is not a collider slot (UltraPlayerCollider.Slot: %s)'
				% [doc.path, term.line, text, ", ".join(names)]
			)
		)
	return problems


#endregion


#region The template's contents
## A paragraph marked [code]<!-- docs: the template's files -->[/code] names, in backticks,
## every top-level file and folder of the project template (tools/package.py) and nothing else
## (what it names in parentheses are remarks).
func check_template_list(doc: MarkdownDoc) -> PackedStringArray:
	var problems := PackedStringArray()
	for b in doc.text_blocks.size():
		var block := doc.text_blocks[b]
		if not block.marker.begins_with("the template's files"):
			continue
		if facts.template.is_empty():
			problems.append("%s:%d: %s" % [doc.path, block.line, facts.package_error])
			continue
		var top := {}
		for path in facts.template:
			var first := path.split("/")[0]
			if not path.contains("/") and (path.ends_with(".import") or path.ends_with(".uid")):
				continue
			top[first + ("/" if path.contains("/") else "")] = true
		var named := {}
		var masked := MarkdownDoc.mask_code(block.text)
		for span in doc.spans:
			if span.block != b:
				continue
			var before := masked.substr(0, span.offset)
			if before.count("(") > before.count(")"):
				continue  # a remark in parentheses, not an entry of the list
			if DocsChecker.looks_like_path(span.text) or top.has(span.text):
				named[span.text.split("/")[0] + ("/" if span.text.contains("/") else "")] = span
		for entry: String in top:
			if not named.has(entry):
				problems.append(
					(
						"%s:%d: the template holds `%s`, which this list leaves out"
						% [doc.path, block.line, entry]
					)
				)
		for entry: String in named:
			if not top.has(entry):
				var span: MarkdownDoc.Span = named[entry]
				problems.append(
					"%s:%d: `%s` is not in the template" % [doc.path, span.line, span.text]
				)
	return problems
#endregion
