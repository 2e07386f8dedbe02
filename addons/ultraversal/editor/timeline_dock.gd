@tool
extends VBoxContainer
## The bottom-panel dock: open a replay file or watch the running game live, scrub the timeline,
## play, step, and read the selected frame's data.
##
## Two runs compare on one timeline: "Compare with…" opens a second file, "Re-run with the
## current values" re-runs the opened file's input through the real player in a second Godot
## (RerunClient) and shows the new run as the second. Both state bands show one above the other,
## with the first divergence marked and a strip of the distance between the bodies; the details
## list what differs on the selected frame (UltraReplayCompare), and the 3D preview poses the
## second run as a translucent ghost.

## Emitted when a frame is selected (the 3D preview follows it).
signal frame_selected(frame: UltraReplayFrame)
## Emitted with the second run's frame at the selected frame when comparing
## ([code]null[/code] when not comparing, or when the second run has no such frame).
signal compare_frame_selected(frame: UltraReplayFrame)
## Emitted when the user asks the running game to pause or resume its recording.
signal live_recording_toggled(recording: bool)
## Emitted when the user asks the running game to save its captured span.
signal live_save_requested

const UltraReplay := preload("res://addons/ultraversal/replay/ultra_replay.gd")
const UltraReplayCompare := preload("res://addons/ultraversal/replay/ultra_replay_compare.gd")
const UltraReplayData := preload("res://addons/ultraversal/replay/ultra_replay_data.gd")
const UltraReplayFile := preload("res://addons/ultraversal/replay/ultra_replay_file.gd")
const UltraReplayFrame := preload("res://addons/ultraversal/replay/ultra_replay_frame.gd")
const UltraTimelineModel := preload("res://addons/ultraversal/replay/ultra_timeline_model.gd")
const TimelineView := preload("timeline_view.gd")
const RerunClient := preload("rerun_client.gd")
## Most differences of a frame listed in the details (the rest are counted).
const MAX_DIFFERENCES_SHOWN := 12

## The replay shown (a file's, or the frames streamed from the running game).
var replay: UltraReplay
## The timeline model of [member replay].
var model: UltraTimelineModel
## The selected frame.
var current_frame := 0
## Whether frames from the running game are shown as they arrive.
var live := true
## The file [member replay] was opened from ("" for the live stream): what a re-run re-runs.
var replay_path := ""
## The second run compared with [member replay] ([code]null[/code]: not comparing).
var compare_replay: UltraReplay
## Where the second run came from (its file's name, shown in the status).
var compare_name := ""
## The comparison of [member replay] with [member compare_replay], or [code]null[/code].
var comparison: UltraReplayCompare
## The last re-run's answer ([code]null[/code] before the first).
var last_rerun: RerunClient.Result
## The runner of "Re-run with the current values".
var rerun_client := RerunClient.new()

var _view: TimelineView
var _status: Label
var _details: RichTextLabel
var _play: Button
var _playing := false
var _file_dialog: FileDialog
var _live_toggle: CheckButton
var _recording_toggle: CheckButton
var _compare_dialog: FileDialog
var _rerun_button: Button
var _clear_compare_button: Button
var _notice := ""
var _compare_status: Label


func _init() -> void:
	name = "UltraversalReplay"
	custom_minimum_size = Vector2(400, 180)
	var bar := HBoxContainer.new()
	add_child(bar)
	_add_button(bar, "Open…", _open_dialog)
	_add_button(bar, "◀", func() -> void: select_frame(current_frame - 1))
	_play = _add_button(bar, "Play", _toggle_play)
	_add_button(bar, "▶", func() -> void: select_frame(current_frame + 1))
	_add_button(bar, "Next error", _next_error)
	_status = Label.new()
	_status.size_flags_horizontal = Control.SIZE_EXPAND_FILL
	bar.add_child(_status)
	_live_toggle = CheckButton.new()
	_live_toggle.text = "Live"
	_live_toggle.button_pressed = live
	_live_toggle.toggled.connect(func(on: bool) -> void: live = on)
	bar.add_child(_live_toggle)
	_recording_toggle = CheckButton.new()
	_recording_toggle.text = "Game records"
	_recording_toggle.button_pressed = true
	_recording_toggle.toggled.connect(func(on: bool) -> void: live_recording_toggled.emit(on))
	bar.add_child(_recording_toggle)
	_add_button(bar, "Save game's span", func() -> void: live_save_requested.emit())
	var compare_bar := HBoxContainer.new()
	add_child(compare_bar)
	_add_button(compare_bar, "Compare with…", _open_compare_dialog)
	_rerun_button = _add_button(
		compare_bar, "Re-run with the current values", func() -> void: rerun()
	)
	_clear_compare_button = _add_button(compare_bar, "✕ Second run", clear_comparison)
	_clear_compare_button.disabled = true
	_compare_status = Label.new()
	_compare_status.size_flags_horizontal = Control.SIZE_EXPAND_FILL
	_compare_status.clip_text = true
	compare_bar.add_child(_compare_status)
	rerun_client.finished.connect(_on_rerun_finished)
	var split := HSplitContainer.new()
	split.size_flags_vertical = Control.SIZE_EXPAND_FILL
	add_child(split)
	var scroll := ScrollContainer.new()
	scroll.size_flags_horizontal = Control.SIZE_EXPAND_FILL
	split.add_child(scroll)
	_view = TimelineView.new()
	_view.size_flags_horizontal = Control.SIZE_EXPAND_FILL
	_view.frame_selected.connect(select_frame)
	scroll.add_child(_view)
	_details = RichTextLabel.new()
	_details.custom_minimum_size = Vector2(260, 0)
	_details.bbcode_enabled = true
	split.add_child(_details)
	_refresh_status()


## Shows [param shown] (a loaded file's replay); a second run shown is compared with it anew.
func show_replay(shown: UltraReplay) -> void:
	replay = shown
	model = UltraTimelineModel.from_replay(shown)
	_view.model = model
	if compare_replay != null:
		_compare()
	select_frame(0)


## Opens the replay file at [param path]; returns the error message ("" on success).
func open_file(path: String) -> String:
	var result := UltraReplayFile.load_file(path)
	if result.replay == null:
		_status.text = result.error
		return result.error
	live = false
	_live_toggle.button_pressed = false
	replay_path = path
	_notice = ""
	show_replay(result.replay)
	return ""


## Opens the replay file at [param path] as the second run, compared with the one shown;
## returns the error message ("" on success; on failure the shown runs stay).
func compare_file(path: String) -> String:
	var result := UltraReplayFile.load_file(path)
	if result.replay == null:
		_notice = "second run refused: %s" % result.error
		_refresh_status()
		return result.error
	show_comparison(result.replay, path.get_file())
	return ""


## Shows [param second] as the second run (named [param label]), compared with the one shown.
func show_comparison(second: UltraReplay, label: String = "second run") -> void:
	compare_replay = second
	compare_name = label
	_notice = ""
	_compare()
	select_frame(current_frame)


## Stops comparing: the second run goes.
func clear_comparison() -> void:
	compare_replay = null
	compare_name = ""
	comparison = null
	_view.comparison = null
	_view.compare_model = null
	_clear_compare_button.disabled = true
	select_frame(current_frame)


## "Re-run with the current values": saves the edited scenes and resources (in the editor),
## then re-runs the opened file in a second Godot; its new replay becomes the second run when it
## is done. Returns "" when started, else why not (also shown in the status).
func rerun() -> String:
	if Engine.is_editor_hint() and is_inside_tree():
		EditorInterface.save_all_scenes()
	var problem := rerun_client.start(
		"" if replay_path.is_empty() else ProjectSettings.globalize_path(replay_path)
	)
	if not problem.is_empty():
		_notice = "Re-run unavailable: %s" % problem
	else:
		_notice = "Re-running %s…" % replay_path.get_file()
		_rerun_button.disabled = true
	_refresh_status()
	return problem


## Takes a re-run's answer: its new replay becomes the second run, or the refusal is shown.
func take_rerun_result(result: RerunClient.Result) -> void:
	last_rerun = result
	_rerun_button.disabled = false
	if result.ok:
		var problem := compare_file(result.out_path)
		_notice = result.summary() if problem.is_empty() else "Re-run's replay refused: " + problem
	else:
		_notice = result.summary()
	_refresh_status()


## Adds a frame streamed from the running game (shown when [member live] is on).
func add_live_frame(frame: UltraReplayFrame) -> void:
	if not live:
		return
	if replay == null or replay.capacity == 0:
		replay = UltraReplay.new()
		replay.capacity = 1800
		replay_path = ""
		if compare_replay != null:
			clear_comparison()  # the live run is compared with nothing
	replay.push_frame(frame)
	if Engine.get_process_frames() % 6 == 0:
		model = UltraTimelineModel.from_replay(replay)
		_view.model = model
		select_frame(replay.frame_count() - 1)


## Selects frame [param index] (clamped): the playhead, the status and the details follow.
func select_frame(index: int) -> void:
	var count := 0 if replay == null else replay.frame_count()
	if comparison != null:
		count = maxi(count, comparison.frame_count)
	current_frame = clampi(index, 0, maxi(count - 1, 0))
	_view.current_frame = current_frame
	var frame: UltraReplayFrame = null
	if replay != null:
		frame = replay.get_frame(current_frame)
	_details.text = describe(frame)
	if comparison != null:
		_details.text = describe_differences(comparison, current_frame) + "\n" + _details.text
	_refresh_status()
	if frame != null:
		frame_selected.emit(frame)
	if compare_replay != null:
		compare_frame_selected.emit(compare_replay.get_frame(current_frame))


## The details' comparison part for [param frame]: the deviation and every difference.
static func describe_differences(compared: UltraReplayCompare, frame: int) -> String:
	var lines: PackedStringArray = []
	var part := (
		"none" if compared.first_divergence < 0 else "frame %d" % (compared.first_divergence + 1)
	)
	lines.append("[b]compared[/b] first divergence %s" % part)
	var apart := compared.deviation_at(frame)
	if apart >= 0.0:
		lines.append("  deviation %.4f m (max %.4f m)" % [apart, compared.max_deviation])
	var found := compared.differences(frame)
	if found.is_empty():
		lines.append("  [i]the same on this frame[/i]")
	for i in mini(found.size(), MAX_DIFFERENCES_SHOWN):
		var line := UltraReplayData.escaped(found[i].text())
		lines.append("  [color=#ff9a6a]%s[/color]" % line)
	if found.size() > MAX_DIFFERENCES_SHOWN:
		lines.append("  … %d more" % (found.size() - MAX_DIFFERENCES_SHOWN))
	return "\n".join(lines)


## The details panel's text for [param frame]: every debug entry, values of any type as text.
static func describe(frame: UltraReplayFrame) -> String:
	if frame == null:
		return "[i]no frame[/i]"
	var lines: PackedStringArray = []
	lines.append("[b]position[/b] %s" % frame.position)
	for part: String in ["player", "game"]:
		var data: Dictionary = frame.player if part == "player" else frame.game
		lines.append("[b]%s[/b]" % part)
		var keys: Array[String] = []
		for key: Variant in data:
			keys.append(UltraReplayData.text(key))
		keys.sort()
		for key in keys:
			lines.append(
				(
					"  %s: %s"
					% [
						UltraReplayData.escaped(key),
						UltraReplayData.escaped(_summary(data.get(key)))
					]
				)
			)
	return "\n".join(lines)


## A short form of a debug value: lists of records become a count, number lists are rounded.
static func _summary(value: Variant) -> String:
	if value is Array:
		var items := value as Array
		if items.size() <= 4 and items.all(func(x: Variant) -> bool: return x is float or x is int):
			return (
				"(%s)"
				% ", ".join(items.map(func(x: Variant) -> String: return "%.2f" % (x as float)))
			)
		if items.all(func(x: Variant) -> bool: return x is String):
			return ", ".join(UltraReplayData.names(items))
		return "%d items" % items.size()
	if value is Dictionary:
		var keys: Array[String] = []
		for key: Variant in value as Dictionary:
			keys.append(UltraReplayData.text(key))
		return "{%s}" % UltraReplayData.text(", ".join(keys))
	if value is float:
		return "%.3f" % (value as float)
	return UltraReplayData.text(value, "null")


func _process(_delta: float) -> void:
	if _playing and replay != null:
		if current_frame + 1 >= replay.frame_count():
			_toggle_play()
		else:
			select_frame(current_frame + 1)


func _refresh_status() -> void:
	var text := "no replay"
	if replay != null and replay.frame_count() > 0:
		text = (
			"frame %d / %d   %s / %s"
			% [
				current_frame + 1,
				replay.frame_count(),
				UltraReplayUI.format_time(current_frame / replay.frame_rate),
				UltraReplayUI.format_time(replay.duration()),
			]
		)
	_status.text = text
	var compared := "One run: open a second with Compare with…, or re-run this one."
	if comparison != null:
		compared = (
			"Second run (ghost): %s   first divergence %s   max deviation %.4f m"
			% [
				compare_name,
				(
					"none"
					if comparison.first_divergence < 0
					else "frame %d" % (comparison.first_divergence + 1)
				),
				comparison.max_deviation,
			]
		)
	_compare_status.text = compared if _notice.is_empty() else _notice + "   " + compared


func _compare() -> void:
	comparison = UltraReplayCompare.compare(
		replay if replay != null else UltraReplay.new(), compare_replay
	)
	_view.compare_model = UltraTimelineModel.from_replay(compare_replay)
	_view.comparison = comparison
	_clear_compare_button.disabled = false


func _on_rerun_finished(result: RerunClient.Result) -> void:
	take_rerun_result(result)


func _exit_tree() -> void:
	rerun_client.stop()


func _toggle_play() -> void:
	_playing = not _playing
	_play.text = "Pause" if _playing else "Play"


func _next_error() -> void:
	if model == null:
		return
	var marker := model.next_marker(current_frame, "error")
	if marker != null:
		select_frame(marker.frame)


func _open_dialog() -> void:
	if _file_dialog == null:
		_file_dialog = EditorFileDialog.new() if Engine.is_editor_hint() else FileDialog.new()
		_file_dialog.file_mode = FileDialog.FILE_MODE_OPEN_FILE
		_file_dialog.access = FileDialog.ACCESS_FILESYSTEM
		_file_dialog.filters = PackedStringArray(
			["*.%s ; Ultraversal replays" % UltraReplayFile.EXTENSION]
		)
		_file_dialog.file_selected.connect(func(path: String) -> void: open_file(path))
		add_child(_file_dialog)
	_file_dialog.popup_centered_ratio(0.6)


func _open_compare_dialog() -> void:
	if _compare_dialog == null:
		_compare_dialog = EditorFileDialog.new() if Engine.is_editor_hint() else FileDialog.new()
		_compare_dialog.file_mode = FileDialog.FILE_MODE_OPEN_FILE
		_compare_dialog.access = FileDialog.ACCESS_FILESYSTEM
		_compare_dialog.title = "Compare with…"
		_compare_dialog.filters = PackedStringArray(
			["*.%s ; Ultraversal replays" % UltraReplayFile.EXTENSION]
		)
		_compare_dialog.file_selected.connect(func(path: String) -> void: compare_file(path))
		add_child(_compare_dialog)
	_compare_dialog.popup_centered_ratio(0.6)


func _add_button(bar: HBoxContainer, text: String, pressed: Callable) -> Button:
	var button := Button.new()
	button.text = text
	button.pressed.connect(pressed)
	bar.add_child(button)
	return button
