class_name UltraReplayUI
extends Control
## The playback bar ([2.6.3], fig. 2.14): exit, copy errors, pause, step, a seek slider, the
## current time and frame with the totals, the camera mode and the debug options.
##
## Built in code and bound to an [UltraReplayPlayback] and an [UltraReplayCamera]; it runs while
## the game is paused.

## Emitted when the user leaves playback.
signal exit_requested
## Emitted when a debug option is toggled (its id in [enum DebugOption] and its new state).
signal debug_option_toggled(option: DebugOption, enabled: bool)

## The debug options of the drop-down.
enum DebugOption { DEBUG_DRAW, OVERLAY }

const UltraReplayData := preload("res://addons/ultraversal/replay/ultra_replay_data.gd")
const UltraReplayFrame := preload("res://addons/ultraversal/replay/ultra_replay_frame.gd")
const UltraTimelineModel := preload("res://addons/ultraversal/replay/ultra_timeline_model.gd")

## The playback controlled.
var playback: UltraReplayPlayback
## The camera whose mode the camera button cycles.
var replay_camera: UltraReplayCamera

var _pause: Button
var _slider: HSlider
var _time: Label
var _frame: Label
var _camera_button: Button
var _options: MenuButton
var _updating := false


## Binds the bar to [param p_playback] and [param p_camera] and builds it.
func setup(p_playback: UltraReplayPlayback, p_camera: UltraReplayCamera) -> void:
	playback = p_playback
	replay_camera = p_camera
	process_mode = Node.PROCESS_MODE_ALWAYS
	set_anchors_and_offsets_preset(Control.PRESET_BOTTOM_WIDE)
	offset_top = -56.0
	var panel := PanelContainer.new()
	panel.set_anchors_and_offsets_preset(Control.PRESET_FULL_RECT)
	add_child(panel)
	var row := HBoxContainer.new()
	panel.add_child(row)
	_button(row, "Exit", func() -> void: exit_requested.emit())
	_button(row, "Copy errors", copy_errors)
	_button(row, "◀", func() -> void: playback.step(-1))
	_pause = _button(row, "Play", func() -> void: playback.toggle())
	_button(row, "▶", func() -> void: playback.step(1))
	_slider = HSlider.new()
	_slider.size_flags_horizontal = Control.SIZE_EXPAND_FILL
	_slider.size_flags_vertical = Control.SIZE_SHRINK_CENTER
	_slider.step = 1.0
	_slider.value_changed.connect(_on_slider)
	row.add_child(_slider)
	_time = Label.new()
	row.add_child(_time)
	_frame = Label.new()
	row.add_child(_frame)
	_camera_button = _button(row, "", _cycle_camera)
	_options = MenuButton.new()
	_options.text = "Debug ▾"
	var popup := _options.get_popup()
	popup.add_check_item("Debug drawing", DebugOption.DEBUG_DRAW)
	popup.add_check_item("Overlay", DebugOption.OVERLAY)
	popup.id_pressed.connect(_on_option)
	row.add_child(_options)
	playback.frame_shown.connect(func(_i: int, _f: UltraReplayFrame) -> void: refresh())
	refresh()


## Updates every label from the playback.
func refresh() -> void:
	if playback == null or _slider == null:
		return
	_updating = true
	var count := playback.frame_count()
	_slider.max_value = maxi(count - 1, 0)
	_slider.value = playback.current_frame
	_updating = false
	_pause.text = "Pause" if playback.playing else "Play"
	var total := 0.0 if playback.replay == null else playback.replay.duration()
	_time.text = "%s / %s" % [format_time(playback.current_time()), format_time(total)]
	_frame.text = "frame %d / %d" % [playback.current_frame + 1 if count > 0 else 0, count]
	_camera_button.text = "Camera: " + (replay_camera.mode_name() if replay_camera else "-")


## Copies every recorded error, with its frame and time, to the clipboard; returns the text.
func copy_errors() -> String:
	var lines: PackedStringArray = []
	if playback != null and playback.replay != null:
		var replay := playback.replay
		for i in replay.frame_count():
			var frame := replay.get_frame(i)
			if frame == null:
				continue
			var errors := UltraReplayData.names(
				frame.game.get(UltraTimelineModel.ERRORS_KEY), UltraTimelineModel.MESSAGE_CHARS
			)
			for message in errors:
				lines.append("[frame %d, %s] %s" % [i, format_time(i / replay.frame_rate), message])
	var text := "\n".join(lines) if not lines.is_empty() else "no errors recorded"
	DisplayServer.clipboard_set(text)
	return text


## [param seconds] as m:ss.cc.
static func format_time(seconds: float) -> String:
	var total := maxf(seconds, 0.0)
	return "%d:%05.2f" % [floori(total / 60.0), fmod(total, 60.0)]


func _button(row: HBoxContainer, text: String, pressed: Callable) -> Button:
	var button := Button.new()
	button.text = text
	button.pressed.connect(pressed)
	button.focus_mode = Control.FOCUS_NONE
	row.add_child(button)
	return button


func _on_slider(value: float) -> void:
	if not _updating and playback != null:
		playback.pause()
		playback.seek(roundi(value))


func _cycle_camera() -> void:
	if replay_camera != null:
		replay_camera.cycle_mode()
	refresh()


func _on_option(id: int) -> void:
	var popup := _options.get_popup()
	var index := popup.get_item_index(id)
	var checked := not popup.is_item_checked(index)
	popup.set_item_checked(index, checked)
	debug_option_toggled.emit(id as DebugOption, checked)
