extends ProjectTest
## docs/DESIGN.md's "State transitions" table against the code: every state switch call in the
## states, abilities and mixins has its row (file and target), every row has its call, and the
## rows name real states. A failure names the call or the row.

const Sources := preload("transition_sources.gd")
const DESIGN := "res://docs/DESIGN.md"
const SOURCE_DIRS: Array[String] = [
	"res://states", "res://states/abilities", "res://addons/ultraversal/mixins"
]

var sources: Sources
var calls: Array[Dictionary] = []
var rows: Array[Dictionary] = []


func before_each() -> void:
	super()
	sources = Sources.new()
	calls.clear()
	for path in Sources.scripts_in(SOURCE_DIRS):
		calls.append_array(sources.calls_in(FileAccess.get_file_as_string(path), path))
	rows = sources.table_rows(FileAccess.get_file_as_string(DESIGN))


## How many (call, target) pairs and rows each "file → target" key has.
func _count(by_calls: bool) -> Dictionary:
	var counts := {}
	if by_calls:
		for call in calls:
			for target: String in call["targets"]:
				var key := Sources.key(call["path"] as String, target)
				counts[key] = (counts.get(key, 0) as int) + 1
	else:
		for row in rows:
			var key := Sources.key(row["path"] as String, row["to"] as String)
			counts[key] = (counts.get(key, 0) as int) + 1
	return counts


func test_the_sources_and_the_table_are_found() -> void:
	assert_gt(calls.size(), 40, "the switch calls of states/ and states/abilities/")
	assert_gt(rows.size(), 40, "the rows of '%s' in %s" % [Sources.SECTION, DESIGN])


func test_every_switch_call_names_its_target_states() -> void:
	for call in calls:
		assert_false(
			(call["targets"] as PackedStringArray).is_empty(),
			(
				"%s:%d: cannot tell which state '%s' switches to"
				% [call["path"], call["line"], call["argument"]]
			)
		)


func test_every_switch_call_has_its_row() -> void:
	var in_table := _count(false)
	var in_code := _count(true)
	for call in calls:
		for target: String in call["targets"]:
			var key := Sources.key(call["path"] as String, target)
			assert_true(
				(in_table.get(key, 0) as int) >= (in_code[key] as int),
				(
					(
						"%s:%d switches to %s (%s): add a row '… | %s | … | `%s` |' to %s "
						+ "(%d row(s) for %d call(s))"
					)
					% [
						call["path"],
						call["line"],
						target,
						call["argument"],
						target.trim_prefix(Sources.CLASS_PREFIX),
						(call["path"] as String).trim_prefix("res://"),
						DESIGN,
						in_table.get(key, 0) as int,
						in_code[key] as int,
					]
				)
			)


func test_every_row_has_its_switch_call() -> void:
	var in_table := _count(false)
	var in_code := _count(true)
	for row in rows:
		var key := Sources.key(row["path"] as String, row["to"] as String)
		assert_true(
			(in_code.get(key, 0) as int) >= (in_table[key] as int),
			(
				"row '%s': no switch call to %s in '%s' for it (%d call(s) for %d row(s))"
				% [
					row["row"],
					row["to"],
					row["path"],
					in_code.get(key, 0) as int,
					in_table[key] as int
				]
			)
		)


func test_every_row_names_states_and_an_existing_file() -> void:
	for row in rows:
		assert_ne(row["to"], "", "row '%s': its To is not a state" % row["row"])
		assert_false((row["from"] as Array).is_empty(), "row '%s': no From" % row["row"])
		for from: String in row["from"]:
			assert_ne(from, "", "row '%s': a From is not a state" % row["row"])
		assert_true(
			(row["path"] as String) != "" and FileAccess.file_exists(row["path"] as String),
			"row '%s': Decided by names no file" % row["row"]
		)
		assert_ne(row["trigger"], "", "row '%s': no trigger" % row["row"])


func test_a_state_row_starts_from_that_state() -> void:
	for row in rows:
		var path: String = row["path"]
		if path.contains("/abilities/"):
			continue
		for from: String in row["from"]:
			assert_true(
				sources.class_extends_path(from, path),
				"row '%s': %s is not the state of %s" % [row["row"], from, path]
			)


#region The parser
func test_the_parser_reads_multi_line_calls_and_skips_comments() -> void:
	var text := (
		"extends ParkourState\n"
		+ "## queue_state_switch(ParkourRolling) in a doc comment\n"
		+ "func _component_physics_process(_delta: float) -> void:\n"
		+ "\t# switch_state(ParkourSliding)\n"
		+ "\tqueue_state_switch(\n"
		+ "\t\tParkourFalling,\n"
		+ "\t\tQueuePolicy.OVERWRITE\n"
		+ "\t)\n"
		+ "\tswitch_state(ParkourCrouching if crouched else ParkourDefault)  # ParkourMoving\n"
		+ "\tprint(\"switch_state(ParkourJumping)\" + '#')\n"
	)
	var found := sources.calls_in(text, "res://x.gd")
	assert_eq(found.size(), 2, "two calls: the comment, the doc and the string are not calls")
	assert_eq(found[0]["line"], 5)
	assert_eq(found[0]["targets"], PackedStringArray(["ParkourFalling"]))
	assert_eq(found[1]["targets"], PackedStringArray(["ParkourCrouching", "ParkourDefault"]))


func test_the_parser_follows_a_function_and_a_variable() -> void:
	var text := (
		"extends ParkourLedgeState\n"
		+ "func _a() -> void:\n"
		+ "\tqueue_state_switch(settled_state())\n"
		+ "func _b() -> void:\n"
		+ "\tvar target: Script = ParkourClimbingUpMuscleUp if h else ParkourClimbingUpTopOut\n"
		+ "\tqueue_state_switch(target, QueuePolicy.OVERWRITE)\n"
		+ "func queue_state_switch(state: Script) -> void:\n"
		+ "\tpass\n"
	)
	var found := sources.calls_in(text, "res://x.gd")
	assert_eq(found.size(), 2, "the definition is not a call")
	assert_eq(
		found[0]["targets"],
		PackedStringArray(["ParkourClinging", "ParkourHanging"]),
		"settled_state() found in the base script, states/ledge_state_base.gd"
	)
	assert_eq(
		found[1]["targets"],
		PackedStringArray(["ParkourClimbingUpMuscleUp", "ParkourClimbingUpTopOut"])
	)


func test_the_parser_reads_the_table() -> void:
	var design := (
		"## Other\n| A | B | C | D |\n|---|---|---|---|\n| x | y | z | w |\n"
		+ "## State transitions\n\n| From | To | Trigger | Decided by |\n|---|---|---|---|\n"
		+ "| Default, `ParkourMoving` (when fast) | Jumping | jump | `states/abilities/jump.gd` |\n"
		+ "| Nothing | Falling | | |\n"
		+ "## Next\n| a | b | c | d |\n"
	)
	var found := sources.table_rows(design)
	assert_eq(found.size(), 2)
	assert_eq(found[0]["from"], ["ParkourDefault", "ParkourMoving"])
	assert_eq(found[0]["to"], "ParkourJumping")
	assert_eq(found[0]["path"], "res://states/abilities/jump.gd")
	assert_eq(found[1]["from"], [""], "not a state")
	assert_eq(found[1]["path"], "")
#endregion
