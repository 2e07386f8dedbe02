extends ProjectTest
## UltraTimelineModel: frame ↔ time ↔ pixel, state spans, tracks and markers.

const UltraReplay := preload("res://addons/ultraversal/replay/ultra_replay.gd")
const UltraReplayFrame := preload("res://addons/ultraversal/replay/ultra_replay_frame.gd")
const UltraTimelineModel := preload("res://addons/ultraversal/replay/ultra_timeline_model.gd")


func _replay(states: Array[String]) -> UltraReplay:
	var replay := UltraReplay.new()
	replay.frame_rate = 60.0
	for i in states.size():
		var frame := UltraReplayFrame.new()
		frame.player = {"state": states[i], "abilities": ["Move"] if i < 3 else ["Move", "Jump"]}
		frame.game = {"actions": ["jump"] if i == 2 or i == 3 else [], "errors": []}
		if i == 4:
			frame.game["errors"] = ["vault refused"]
		replay.push_frame(frame)
	return replay


func test_frames_and_times_convert_both_ways() -> void:
	var model := UltraTimelineModel.from_replay(_replay(["A", "A", "B", "B", "B", "C"]))
	assert_almost_eq(model.frame_to_time(30), 0.5, 1e-9)
	assert_eq(model.time_to_frame(1.0 / 60.0), 1)
	assert_eq(model.time_to_frame(0.0499), 2)
	assert_eq(model.time_to_frame(-3.0), 0, "clamped at the start")
	assert_eq(model.time_to_frame(99.0), 5, "clamped at the end")
	assert_eq(model.time_to_frame(NAN), 0)
	assert_almost_eq(model.duration(), 0.1, 1e-9)


func test_pixels_and_frames_convert_both_ways() -> void:
	var model := UltraTimelineModel.from_replay(_replay(["A", "A", "B", "B", "B", "C"]))
	assert_eq(model.frame_to_x(3, 600.0), 300.0)
	assert_eq(model.x_to_frame(299.0, 600.0), 2)
	assert_eq(model.x_to_frame(300.0, 600.0), 3)
	assert_eq(model.x_to_frame(-10.0, 600.0), 0)
	assert_eq(model.x_to_frame(601.0, 600.0), 5)


func test_state_spans_cover_each_stay() -> void:
	var model := UltraTimelineModel.from_replay(_replay(["A", "A", "B", "B", "B", "C"]))
	var spans: Array[String] = []
	for span in model.state_spans:
		spans.append("%s:%d-%d" % [span.label, span.first, span.last])
	assert_eq(spans, ["A:0-1", "B:2-4", "C:5-5"] as Array[String])
	assert_eq(model.state_span_at(3).label, "B")
	assert_null(model.state_span_at(9))


func test_switch_and_error_markers() -> void:
	var model := UltraTimelineModel.from_replay(_replay(["A", "A", "B", "B", "B", "C"]))
	var switches := model.markers_of("switch")
	assert_eq(switches.size(), 2)
	assert_eq(switches[0].frame, 2)
	assert_eq(switches[0].text, "A → B")
	var errors := model.markers_of("error")
	assert_eq(errors.size(), 1)
	assert_eq(errors[0].frame, 4)
	assert_eq(errors[0].text, "vault refused")
	assert_eq(model.next_marker(2).frame, 4)
	assert_eq(model.next_marker(0, "error").frame, 4)
	assert_null(model.next_marker(5))


func test_ability_and_action_tracks() -> void:
	var model := UltraTimelineModel.from_replay(_replay(["A", "A", "B", "B", "B", "C"]))
	var move: Array = model.ability_spans["Move"]
	assert_eq(move.size(), 1)
	assert_eq((move[0] as UltraTimelineModel.Span).length(), 6)
	var jump: Array = model.ability_spans["Jump"]
	assert_eq((jump[0] as UltraTimelineModel.Span).first, 3)
	var held: Array = model.action_spans["jump"]
	assert_eq((held[0] as UltraTimelineModel.Span).first, 2)
	assert_eq((held[0] as UltraTimelineModel.Span).last, 3)


func test_an_empty_replay_gives_an_empty_model() -> void:
	var model := UltraTimelineModel.from_replay(UltraReplay.new())
	assert_eq(model.frame_count, 0)
	assert_eq(model.state_spans.size(), 0)
	assert_eq(model.time_to_frame(1.0), 0)
	assert_eq(model.x_to_frame(10.0, 100.0), 0)
