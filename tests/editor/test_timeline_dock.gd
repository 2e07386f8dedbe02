extends ProjectTest
## The editor's replay dock and timeline, exercised without the editor: file opening, selection,
## live frames, and the timeline's geometry.

const UltraReplay := preload("res://addons/ultraversal/replay/ultra_replay.gd")
const UltraReplayFile := preload("res://addons/ultraversal/replay/ultra_replay_file.gd")
const UltraReplayFrame := preload("res://addons/ultraversal/replay/ultra_replay_frame.gd")
const UltraTimelineModel := preload("res://addons/ultraversal/replay/ultra_timeline_model.gd")
const TimelineDock := preload("res://addons/ultraversal/editor/timeline_dock.gd")
const TimelineView := preload("res://addons/ultraversal/editor/timeline_view.gd")
const PATH := "user://test_dock.uvreplay"

var dock: TimelineDock


func before_each() -> void:
	super()
	dock = add_node(TimelineDock.new()) as TimelineDock


func after_each() -> void:
	if FileAccess.file_exists(PATH):
		DirAccess.remove_absolute(PATH)
	super()


func _replay() -> UltraReplay:
	var replay := UltraReplay.new()
	for i in 10:
		var frame := UltraReplayFrame.new()
		frame.player = {"state": "Default" if i < 4 else "Moving", "abilities": ["Jump"]}
		frame.game = {
			"actions": ["move_forward"] if i >= 3 else [], "errors": ["bad"] if i == 7 else []
		}
		replay.push_frame(frame)
	return replay


func _live(physics_frame: int, state: String) -> UltraReplayFrame:
	var frame := UltraReplayFrame.new()
	frame.player = {"state": state}
	frame.game = {"physics_frame": physics_frame}
	return frame


func test_opening_a_file_shows_its_timeline() -> void:
	UltraReplayFile.save(_replay(), PATH)
	assert_eq(dock.open_file(PATH), "")
	assert_eq(dock.replay.frame_count(), 10)
	assert_eq(dock.model.state_spans.size(), 2)
	assert_false(dock.live, "a file turns live updates off")
	dock.select_frame(4)
	assert_true(TimelineDock.describe(dock.replay.get_frame(4)).contains("Moving"))


func test_a_bad_file_is_refused_and_the_shown_replay_stays() -> void:
	dock.show_replay(_replay())
	var file := FileAccess.open(PATH, FileAccess.WRITE)
	file.store_string("not a replay")
	file.close()
	assert_ne(dock.open_file(PATH), "")
	assert_eq(dock.replay.frame_count(), 10, "nothing else changed")


func test_selection_clamps_and_next_error_jumps() -> void:
	dock.show_replay(_replay())
	dock.select_frame(99)
	assert_eq(dock.current_frame, 9)
	dock.select_frame(-3)
	assert_eq(dock.current_frame, 0)
	dock._next_error()
	assert_eq(dock.current_frame, 7)


func test_live_frames_arrive_only_while_live_is_on() -> void:
	for i in 12:
		dock.add_live_frame(_live(i, "Default"))
	assert_eq(dock.replay.frame_count(), 12)
	dock.live = false
	dock.add_live_frame(_live(99, "Moving"))
	assert_eq(dock.replay.frame_count(), 12)


func test_the_live_message_round_trips() -> void:
	var frame := UltraReplayFrame.new()
	frame.position = Vector3(1, 2, 3)
	frame.player = {"state": "Falling", "abilities": ["Jump", "Roll"]}
	frame.game = {"physics_frame": 42, "actions": ["jump"], "errors": []}
	var back := UltraReplayRecorder.frame_from_live_message(UltraReplayRecorder.live_message(frame))
	assert_not_null(back)
	assert_eq(back.position, Vector3(1, 2, 3))
	assert_eq(back.player["state"], "Falling")
	assert_eq(back.player["abilities"], ["Jump", "Roll"])
	assert_eq(back.game["actions"], ["jump"])
	assert_null(UltraReplayRecorder.frame_from_live_message([1, 2]), "malformed")
	assert_null(UltraReplayRecorder.frame_from_live_message([0, ["x", 0, 0], "", [], [], []]))


func test_the_timeline_maps_clicks_to_frames_past_the_track_names() -> void:
	var view := add_node(TimelineView.new()) as TimelineView
	view.size = Vector2(TimelineView.GUTTER + 100.0, 80)
	view.model = UltraTimelineModel.from_replay(_replay())
	assert_eq(view.frame_at(TimelineView.GUTTER + 0.0), 0)
	assert_eq(view.frame_at(TimelineView.GUTTER + 55.0), 5)
	assert_eq(view.frame_at(0.0), 0, "the gutter clamps to the start")
	var names: Array[String] = []
	for track in view.tracks():
		names.append(str(track[0]))
	assert_eq(names, ["State", "✦ Jump", "⌨ move_forward"] as Array[String])
	watch_signals(view)
	var click := InputEventMouseButton.new()
	click.button_index = MOUSE_BUTTON_LEFT
	click.pressed = true
	click.position = Vector2(TimelineView.GUTTER + 75.0, 10)
	view._gui_input(click)
	assert_signal_emitted_with_parameters(view, "frame_selected", [7])
	assert_eq(view.current_frame, 7)
