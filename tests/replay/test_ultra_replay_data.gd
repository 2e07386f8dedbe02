extends ProjectTest
## UltraReplayData and its readers: debug values of unexpected types are shown as text or
## skipped, never a script error; numbers must be finite; deep nesting is cut; bad UTF-8 is
## refused without the engine's decoder.

const UltraFrameDrawer := preload("res://addons/ultraversal/debug_draw/ultra_frame_drawer.gd")
const UltraReplay := preload("res://addons/ultraversal/replay/ultra_replay.gd")
const UltraReplayData := preload("res://addons/ultraversal/replay/ultra_replay_data.gd")
const UltraReplayFrame := preload("res://addons/ultraversal/replay/ultra_replay_frame.gd")
const UltraTimelineModel := preload("res://addons/ultraversal/replay/ultra_timeline_model.gd")
const TimelineDock := preload("res://addons/ultraversal/editor/timeline_dock.gd")
const ReplayPreview := preload("res://addons/ultraversal/editor/replay_preview.gd")


func after_each() -> void:
	UltraDebugDraw.clear()
	super()


static func _deep(levels: int) -> Variant:
	var value: Variant = 1.0
	for i in levels:
		value = [value]
	return value


static func _depth(value: Variant) -> int:
	var depth := 0
	while value is Array and not (value as Array).is_empty():
		depth += 1
		value = (value as Array)[0]
	return depth


func test_text_shows_any_value_as_it_is_and_shortens_long_or_deep_ones() -> void:
	assert_eq(UltraReplayData.text("Moving"), "Moving")
	assert_eq(UltraReplayData.text(3.5), "3.5")
	assert_eq(UltraReplayData.text(true), "true")
	assert_eq(UltraReplayData.text(null, "-"), "-")
	assert_eq(UltraReplayData.text([1, "a"]), '[1, "a"]')
	assert_eq(UltraReplayData.text({"a": [1, 2]}), "{a: [1, 2]}")
	assert_eq(UltraReplayData.text("x".repeat(500)).length(), UltraReplayData.MAX_TEXT)
	assert_eq(UltraReplayData.text(_deep(300)), "[[[[…]]]]", "three levels, then cut")
	assert_no_engine_errors()


func test_numbers_flags_and_vectors_take_only_what_they_say() -> void:
	assert_eq(UltraReplayData.number(2.5), 2.5)
	assert_eq(UltraReplayData.number(7), 7.0)
	for odd: Variant in ["2.5", true, null, [1], {}, INF, -INF, NAN, 1e30]:
		assert_eq(UltraReplayData.number(odd, -1.0), -1.0, "%s is not a usable number" % [odd])
	assert_true(UltraReplayData.flag(true))
	for odd: Variant in [1.0, "true", [true], {"a": true}, null]:
		assert_false(UltraReplayData.flag(odd), "%s is not the flag true" % [odd])
	assert_false(UltraReplayData.flag_or(1.0, false))
	assert_true(UltraReplayData.flag_or("x", true))
	assert_eq(UltraReplayData.vector3([1, 2.5, -3]), Vector3(1, 2.5, -3))
	assert_eq(UltraReplayData.vector3([1, INF, 0], Vector3.ONE), Vector3.ONE)
	assert_eq(UltraReplayData.vector3(["1", 2, 3], Vector3.ONE), Vector3.ONE)
	assert_eq(UltraReplayData.vector3(Vector3(NAN, 0, 0), Vector3.ONE), Vector3.ONE)
	assert_eq(UltraReplayData.vector2([0.5, -1]), Vector2(0.5, -1))
	assert_eq(UltraReplayData.vector2({"x": 1}, Vector2.ONE), Vector2.ONE)
	var t := Transform3D(Basis(Vector3.UP, 0.5), Vector3(1, 2, 3))
	assert_eq(UltraReplayData.transform(UltraReplayFrame.plain_transform(t)), t)
	var bad := UltraReplayFrame.plain_transform(t)
	bad[4] = INF
	assert_eq(UltraReplayData.transform(bad), Transform3D.IDENTITY)
	assert_eq(UltraReplayData.array({"a": 1}), [])
	assert_eq(UltraReplayData.dictionary([1]), {})


func test_names_read_lists_and_true_flags_and_skip_the_rest() -> void:
	assert_eq(UltraReplayData.names(["Jump", 2.0, null]), ["Jump", "2.0", "null"] as Array[String])
	var flags := {"Jump": true, "Vault": 1.0, "Run": "yes", "Roll": [true], "Slide": true}
	assert_eq(UltraReplayData.names(flags), ["Jump", "Slide"] as Array[String])
	assert_eq(UltraReplayData.names(3.0), [] as Array[String])
	var many: Array = []
	for i in 1000:
		many.append("a%d" % i)
	assert_eq(UltraReplayData.names(many).size(), UltraReplayData.MAX_NAMES)
	assert_no_engine_errors()


func test_bounded_cuts_nesting_past_the_limit_and_keeps_the_rest() -> void:
	var shallow := {"a": [1, {"b": [2]}]}
	assert_true(is_same(UltraReplayData.bounded(shallow), shallow), "kept as it is, no copy")
	var cut: Variant = UltraReplayData.bounded(_deep(200))
	assert_eq(_depth(cut), UltraReplayData.MAX_DEPTH)
	assert_eq(str(cut).length() > 0, true, "printable without the engine's recursion error")
	assert_true(UltraReplayData.json_within(JSON.stringify(_deep(16)), 16))
	assert_false(UltraReplayData.json_within(JSON.stringify(_deep(17)), 16))
	assert_true(
		UltraReplayData.json_within('{"a": "[[[[[[[[[[[[[[[[[[[[[[[[\\"[["}', 2),
		"brackets in strings do not count"
	)
	assert_no_engine_errors()


func test_utf8_is_checked_without_the_engine_decoder() -> void:
	assert_true(UltraReplayData.is_utf8("plain ascii".to_utf8_buffer()))
	assert_true(UltraReplayData.is_utf8("héllo → ∆ 😀".to_utf8_buffer()))
	for bad: Array in [[0xff], [0xc3], [0xc0, 0x80], [0xed, 0xa0, 0x80], [0xf4, 0x90, 0x80, 0x80]]:
		var bytes := "ab".to_utf8_buffer()
		bytes.append_array(PackedByteArray(bad))
		bytes.append_array("cd".to_utf8_buffer())
		assert_false(UltraReplayData.is_utf8(bytes), "%s is not UTF-8" % [bad])
		assert_null(UltraReplayData.utf8_text(bytes))
	for line in printed_lines():
		assert_false(line.contains("Unicode parsing error"), "the engine's decoder never ran")


func test_a_frame_with_bad_utf8_debug_data_is_refused_with_a_message() -> void:
	var frame := UltraReplayFrame.new()
	frame.player = {"state": "Moving"}
	var record := frame.encode()
	record[record.size() - 4] = 0xff
	var error: Array[String] = []
	assert_null(UltraReplayFrame.decode(record, error))
	assert_eq(error, ["frame debug data is not UTF-8 text"] as Array[String])


func test_a_decoded_frame_has_its_deep_nesting_cut() -> void:
	var frame := UltraReplayFrame.new()
	frame.player = {"state": _deep(150)}
	var decoded := UltraReplayFrame.decode(frame.encode())
	assert_not_null(decoded)
	# The debug root {"player": {"state": …}} takes two of the levels.
	assert_eq(_depth(decoded.player["state"]), UltraReplayData.MAX_DEPTH - 2)
	assert_no_engine_errors()


func test_the_timeline_takes_flags_and_names_of_other_types() -> void:
	var replay := UltraReplay.new()
	var values: Array = [{"Jump": 1.0, "Run": true}, "Jump", 3.0, [["x"]], {"a": {}}, null]
	for i in values.size():
		var frame := UltraReplayFrame.new()
		frame.player = {"state": 7.0 if i == 2 else [1, 2], "abilities": values[i]}
		frame.game = {"actions": values[values.size() - 1 - i], "errors": values[i]}
		replay.push_frame(frame)
	var model := UltraTimelineModel.from_replay(replay)
	assert_eq(model.frame_count, values.size())
	assert_eq(model.state_spans[1].label, "7.0", "a number shown as its text")
	assert_eq(model.state_spans[0].label, "[1, 2]", "a list shown as its text")
	assert_eq(model.ability_spans.keys(), ["Run", '["x"]'], "true flags and list items only")
	assert_eq(model.markers_of("error").size(), 2, "one for the flag, one for the list item")
	assert_no_engine_errors()


func test_the_overlay_dock_and_drawer_take_values_of_other_types() -> void:
	var frame := UltraReplayFrame.new()
	frame.player = {
		"state": {"a": 1},
		"switch_initiator": 3.0,
		"abilities": "Jump",
		"position": ["x", 1, 2],
		"velocity": [INF, 0, 0],
		"movement": [1, "y"],
		"look_angle": 5.0,
		"limb_targets": [1, 2, 3],
		"casts": [{"from": [0, 1, 0], "to": 3.0, "success": 1.0, "hit": "yes"}, 5, {"shape": []}],
		"colliders": {"a": 1},
		"extra_shapes": [{"shape": {"type": "BoxShape3D", "size": [-1, INF, 2]}}],
		"state_text": "text",
	}
	frame.game = {"fps": "fast", "physics_frame": [1], "actions": {"jump": 1.0}, "errors": 4.0}
	var main := UltraDebugOverlay.main_text(frame, "")
	assert_true(main.contains("state [color=#8eef97]{a: 1}"), "shown as its text: " + main)
	assert_true(UltraDebugOverlay.side_text(frame, "").contains("none"), "no held action")
	var cast := UltraDebugOverlay.describe_cast(frame.player["casts"][0] as Dictionary)
	assert_true(cast.contains("failure (miss"), "a number is not a flag")
	assert_true(TimelineDock.describe(frame).contains("state: {a}"))
	UltraFrameDrawer.draw(frame)
	# The player's position (the frame's), one ray with its origin, the extra box; nothing else
	# is drawable.
	assert_eq(UltraDebugDraw.item_count(), 4)
	var box := UltraFrameDrawer.shape_from({"type": "BoxShape3D", "size": [-1, INF, 2]})
	assert_eq((box as BoxShape3D).size, Vector3(0.1, 0.1, 0.1), "an unusable size: the default")
	assert_no_engine_errors()


func test_a_frame_with_a_non_finite_pose_moves_no_bone() -> void:
	var player := UltraReplayPlayer.new()
	var model := (load("res://scenes/mannequin/mannequin.tscn") as PackedScene).instantiate()
	player.add_child(model)
	player.skeleton = (model as UltraPlayerModel).skeleton
	add_node(player)
	var frame := UltraReplayFrame.new()
	frame.has_model = true
	for i in player.skeleton.get_bone_count():
		frame.bone_poses.append(Transform3D(Basis.IDENTITY, Vector3(0, 0.1, 0)))
	frame.bone_poses[3].origin.x = NAN
	var before := player.skeleton.get_bone_pose(3)
	assert_false(player.show_frame(frame))
	assert_eq(player.skeleton.get_bone_pose(3), before)
	frame.bone_poses[3].origin.x = 0.0
	frame.model_transform.origin.y = INF
	assert_false(player.show_frame(frame), "nor with a non-finite placement")
	assert_true(player.global_transform.is_finite())


func test_the_live_message_takes_values_of_other_types() -> void:
	var back := UltraReplayRecorder.frame_from_live_message(
		["x", [1, 2, 3], [4], {"Jump": true, "Run": 1.0}, "jump", [2.0]]
	)
	assert_not_null(back)
	assert_eq(back.player["state"], "[4]")
	assert_eq(back.player["abilities"], ["Jump"])
	assert_eq(back.game["actions"], [])
	assert_eq(back.game["errors"], ["2.0"])
	assert_null(
		UltraReplayRecorder.frame_from_live_message([0, [NAN, 0, 0], "", [], [], []]),
		"a position that is not finite"
	)


func test_a_loaded_frame_asked_for_twice_is_decoded_once() -> void:
	var replay := UltraReplay.new()
	for i in 2:
		var frame := UltraReplayFrame.new()
		frame.player = {"state": "S%d" % i}
		replay.push_record(frame.encode())
	var first := replay.get_frame(0)
	assert_true(is_same(replay.get_frame(0), first))
	assert_eq(replay.get_frame(1).player["state"], "S1")
	assert_false(is_same(replay.get_frame(0), first), "another frame in between: decoded again")
	assert_eq(replay.get_frame(0).player["state"], "S0")
