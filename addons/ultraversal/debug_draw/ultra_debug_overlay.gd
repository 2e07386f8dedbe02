@tool
class_name UltraDebugOverlay
extends Control
## The debug overlay [2.6.4]: two panels built from a replay frame — live or played back.
##
## Main panel: [b]Game[/b] (frame rate, physics frame, time), [b]Player[/b] (state, abilities,
## position, velocity, look, the state's own lines) and [b]Replay[/b] (how much the debug replay
## holds, or in playback the errors recorded). Side panel: [b]Current Inputs[/b] and
## [b]Extra Data[/b] (the ray under the mouse, in playback).
## [br]Live: give it a [member recorder]; [code]debug_overlay[/code] (F3) shows and hides it and
## [code]debug_draw[/code] (F4) draws the frame's casts, targets and colliders in the world.

const UltraFrameDrawer := preload("res://addons/ultraversal/debug_draw/ultra_frame_drawer.gd")
const UltraReplayData := preload("res://addons/ultraversal/replay/ultra_replay_data.gd")
const UltraReplayFrame := preload("res://addons/ultraversal/replay/ultra_replay_frame.gd")
const UltraTimelineModel := preload("res://addons/ultraversal/replay/ultra_timeline_model.gd")

## The recorder whose latest frame is shown live (none: call [method show_frame] yourself).
@export var recorder: UltraReplayRecorder:
	set(value):
		recorder = value
		update_configuration_warnings()
## Whether the live frame is also drawn in the world (UltraFrameDrawer).
@export var draw_live := false

## The frame shown last.
var frame: UltraReplayFrame
## Details of the ray under the mouse ("" when none).
var hovered_text := ""

var _main: RichTextLabel
var _side: RichTextLabel


func _get_configuration_warnings() -> PackedStringArray:
	var warnings := PackedStringArray()
	if recorder == null:
		warnings.append("Set Recorder: the UltraReplayRecorder whose live frames it shows.")
	return warnings


func _ready() -> void:
	if Engine.is_editor_hint():
		return
	process_mode = Node.PROCESS_MODE_ALWAYS
	mouse_filter = Control.MOUSE_FILTER_IGNORE
	set_anchors_and_offsets_preset(Control.PRESET_FULL_RECT)
	_main = _panel(Vector2(8, 48), Vector2(360, 0))
	_side = _panel(Vector2(-268, 8), Vector2(260, 0), true)
	if recorder != null:
		recorder.frame_recorded.connect(_on_live_frame)


func _unhandled_input(event: InputEvent) -> void:
	if Engine.is_editor_hint():
		return
	if event.is_action_pressed(UltraInputActions.DEBUG_OVERLAY):
		visible = not visible
	elif event.is_action_pressed(UltraInputActions.DEBUG_DRAW):
		draw_live = not draw_live


## Shows [param shown]; [param replay_line] is the Replay section's text (what the debug replay
## holds, or the errors of a played-back recording).
func show_frame(shown: UltraReplayFrame, replay_line: String = "") -> void:
	frame = shown
	if _main == null:
		return
	_main.text = main_text(shown, replay_line)
	_side.text = side_text(shown, hovered_text)


## Describes the ray [param cast] (plain cast data) in the Extra Data section.
func set_hovered_cast(cast: Dictionary) -> void:
	hovered_text = describe_cast(cast)
	if frame != null and _side != null:
		_side.text = side_text(frame, hovered_text)


## The main panel's text. Values of unexpected types (an odd file) are shown as their text.
static func main_text(shown: UltraReplayFrame, replay_line: String) -> String:
	if shown == null:
		return "[i]no frame[/i]"
	var game := shown.game
	var player := shown.player
	var lines: PackedStringArray = []
	lines.append("[b]Game[/b]")
	lines.append(
		"  fps %s   physics frame %s" % [_num(game.get("fps")), _num(game.get("physics_frame"))]
	)
	lines.append("[b]Player[/b]")
	lines.append(
		(
			"  state [color=#8eef97]%s[/color]  (by %s)"
			% [_text(player.get("state"), "-"), _text(player.get("switch_initiator"), "-")]
		)
	)
	lines.append("  abilities %s" % ", ".join(_strings(player.get("abilities"))))
	var position := UltraFrameDrawer.vector(player.get("position"), shown.position)
	var velocity := UltraFrameDrawer.vector(player.get("velocity"), Vector3.ZERO)
	lines.append("  position %s" % _vec(position))
	lines.append(
		(
			"  velocity %s  (%.2f m/s flat)"
			% [_vec(velocity), Vector2(velocity.x, velocity.z).length()]
		)
	)
	if player.has("look_angle"):
		lines.append(
			(
				"  look %s   yaw %s"
				% [_text(player.get("look_angle"), "-"), _num(player.get("body_y_rotation"))]
			)
		)
	for row: Variant in UltraReplayData.array(player.get("state_text")):
		lines.append("  " + (" ".join(_strings(row)) if row is Array else _text(row, "")))
	lines.append("[b]Replay[/b]")
	lines.append("  " + (replay_line if not replay_line.is_empty() else "-"))
	var errors := _strings(game.get(UltraTimelineModel.ERRORS_KEY))
	if not errors.is_empty():
		lines.append("[color=#ff6b6b]  errors this frame: %s[/color]" % " | ".join(errors))
	return "\n".join(lines)


## The side panel's text.
static func side_text(shown: UltraReplayFrame, hovered: String) -> String:
	var lines: PackedStringArray = ["[b]Current Inputs[/b]"]
	var held := _strings(null if shown == null else shown.game.get(UltraTimelineModel.ACTIONS_KEY))
	lines.append("  " + (", ".join(held) if not held.is_empty() else "none"))
	if shown != null and shown.player.get("movement") is Array:
		lines.append("  movement %s" % _text(shown.player.get("movement"), "-"))
	lines.append("[b]Extra Data[/b]")
	lines.append(hovered if not hovered.is_empty() else "  hover a ray (playback)")
	return "\n".join(lines)


## A ray's details: id, hit or miss against what was intended, point and normal.
static func describe_cast(cast: Dictionary) -> String:
	if cast.is_empty():
		return ""
	var verdict := "success" if UltraReplayData.flag(cast.get("success")) else "failure"
	var outcome := "hit" if UltraReplayData.flag(cast.get("hit")) else "miss"
	var intended := "a hit" if UltraReplayData.flag_or(cast.get("hit_intended"), true) else "a miss"
	return (
		"  [b]%s[/b]: %s (%s, wanted %s)\n  from %s\n  to %s\n  point %s normal %s"
		% [
			_text(cast.get("id"), "?"),
			verdict,
			outcome,
			intended,
			_vec(UltraFrameDrawer.vector(cast.get("from"), Vector3.ZERO)),
			_vec(UltraFrameDrawer.vector(cast.get("to"), Vector3.ZERO)),
			_vec(UltraFrameDrawer.vector(cast.get("point"), Vector3.ZERO)),
			_vec(UltraFrameDrawer.vector(cast.get("normal"), Vector3.ZERO)),
		]
	)


func _on_live_frame(recorded: UltraReplayFrame) -> void:
	if draw_live:
		UltraFrameDrawer.draw(recorded)
	if visible:
		var held := recorder.replay.frame_count()
		show_frame(
			recorded, "debug replay: %d frames (%.1f s)" % [held, recorder.replay.duration()]
		)


func _panel(at: Vector2, min_size: Vector2, right: bool = false) -> RichTextLabel:
	var panel := PanelContainer.new()
	panel.mouse_filter = Control.MOUSE_FILTER_IGNORE
	if right:
		panel.set_anchors_preset(Control.PRESET_TOP_RIGHT)
	panel.position = at if not right else Vector2(size.x + at.x, at.y)
	panel.custom_minimum_size = min_size
	add_child(panel)
	var label := RichTextLabel.new()
	label.bbcode_enabled = true
	label.fit_content = true
	label.scroll_active = false
	label.custom_minimum_size = min_size
	label.mouse_filter = Control.MOUSE_FILTER_IGNORE
	panel.add_child(label)
	if right:
		panel.offset_left = at.x
		panel.offset_right = at.x + min_size.x
	return label


# The names a value lists, as text safe for BBCode.
static func _strings(value: Variant) -> PackedStringArray:
	var result := PackedStringArray()
	for name_text in UltraReplayData.names(value):
		result.append(UltraReplayData.escaped(name_text))
	return result


# Any value as text safe for BBCode ([param default] for null).
static func _text(value: Variant, default: String) -> String:
	return UltraReplayData.escaped(UltraReplayData.text(value, default))


static func _num(value: Variant) -> String:
	if value is float:
		return "%.2f" % (value as float)
	return _text(value, "-")


static func _vec(v: Vector3) -> String:
	return "(%.2f, %.2f, %.2f)" % [v.x, v.y, v.z]
