@tool
extends VBoxContainer
## The bottom-panel dock: open a replay file or watch the running game live, scrub the timeline,
## play, step, and read the selected frame's data.

## Emitted when a frame is selected (the 3D preview follows it).
signal frame_selected(frame: UltraReplayFrame)
## Emitted when the user asks the running game to pause or resume its recording.
signal live_recording_toggled(recording: bool)
## Emitted when the user asks the running game to save its captured span.
signal live_save_requested

const UltraReplay := preload("res://addons/ultraversal/replay/ultra_replay.gd")
const UltraReplayData := preload("res://addons/ultraversal/replay/ultra_replay_data.gd")
const UltraReplayFile := preload("res://addons/ultraversal/replay/ultra_replay_file.gd")
const UltraReplayFrame := preload("res://addons/ultraversal/replay/ultra_replay_frame.gd")
const UltraTimelineModel := preload("res://addons/ultraversal/replay/ultra_timeline_model.gd")
const TimelineView := preload("timeline_view.gd")

## The replay shown (a file's, or the frames streamed from the running game).
var replay: UltraReplay
## The timeline model of [member replay].
var model: UltraTimelineModel
## The selected frame.
var current_frame := 0
## Whether frames from the running game are shown as they arrive.
var live := true

var _view: TimelineView
var _status: Label
var _details: RichTextLabel
var _play: Button
var _playing := false
var _file_dialog: FileDialog
var _live_toggle: CheckButton
var _recording_toggle: CheckButton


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


## Shows [param shown] (a loaded file's replay).
func show_replay(shown: UltraReplay) -> void:
	replay = shown
	model = UltraTimelineModel.from_replay(shown)
	_view.model = model
	select_frame(0)


## Opens the replay file at [param path]; returns the error message ("" on success).
func open_file(path: String) -> String:
	var result := UltraReplayFile.load_file(path)
	if result.replay == null:
		_status.text = result.error
		return result.error
	live = false
	_live_toggle.button_pressed = false
	show_replay(result.replay)
	return ""


## Adds a frame streamed from the running game (shown when [member live] is on).
func add_live_frame(frame: UltraReplayFrame) -> void:
	if not live:
		return
	if replay == null or replay.capacity == 0:
		replay = UltraReplay.new()
		replay.capacity = 1800
	replay.push_frame(frame)
	if Engine.get_process_frames() % 6 == 0:
		model = UltraTimelineModel.from_replay(replay)
		_view.model = model
		select_frame(replay.frame_count() - 1)


## Selects frame [param index] (clamped): the playhead, the status and the details follow.
func select_frame(index: int) -> void:
	var count := 0 if replay == null else replay.frame_count()
	current_frame = clampi(index, 0, maxi(count - 1, 0))
	_view.current_frame = current_frame
	var frame: UltraReplayFrame = null
	if replay != null:
		frame = replay.get_frame(current_frame)
	_details.text = describe(frame)
	_refresh_status()
	if frame != null:
		frame_selected.emit(frame)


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
	if replay == null or replay.frame_count() == 0:
		_status.text = "no replay"
		return
	_status.text = (
		"frame %d / %d   %s / %s"
		% [
			current_frame + 1,
			replay.frame_count(),
			UltraReplayUI.format_time(current_frame / replay.frame_rate),
			UltraReplayUI.format_time(replay.duration()),
		]
	)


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


func _add_button(bar: HBoxContainer, text: String, pressed: Callable) -> Button:
	var button := Button.new()
	button.text = text
	button.pressed.connect(pressed)
	bar.add_child(button)
	return button
