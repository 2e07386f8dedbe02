@tool
extends Control
## The replay timeline, drawn from an UltraTimelineModel: the state as coloured spans, a row per
## ability and per held input, markers for switches (white), errors (red) and events such as a
## respawn (an amber diamond), and the playhead.
## Click or drag to pick a frame.

## Emitted when the user picks a frame (click or drag).
signal frame_selected(index: int)

const UltraTimelineModel := preload("res://addons/ultraversal/replay/ultra_timeline_model.gd")

## Height of one track, in pixels.
const ROW := 18.0
## Width of the track names on the left, in pixels.
const GUTTER := 110.0

## What is drawn.
var model: UltraTimelineModel:
	set(value):
		model = value
		_update_size()
		queue_redraw()
## The frame under the playhead.
var current_frame := 0:
	set(value):
		current_frame = value
		queue_redraw()

var _dragging := false


func _init() -> void:
	custom_minimum_size = Vector2(200, ROW * 3)
	mouse_filter = Control.MOUSE_FILTER_STOP


## The tracks top to bottom: [code][name, spans][/code] (the state track first).
func tracks() -> Array[Array]:
	var rows: Array[Array] = []
	if model == null:
		return rows
	rows.append(["State", model.state_spans])
	var abilities: Array = model.ability_spans.keys()
	abilities.sort()
	for ability: String in abilities:
		rows.append(["✦ " + ability, model.ability_spans[ability]])
	var actions: Array = model.action_spans.keys()
	actions.sort()
	for action: String in actions:
		rows.append(["⌨ " + action, model.action_spans[action]])
	return rows


## The frame under [param x] (in this control's coordinates).
func frame_at(x: float) -> int:
	if model == null:
		return 0
	return model.x_to_frame(x - GUTTER, maxf(size.x - GUTTER, 1.0))


## A stable colour for a state or track name.
static func color_for(label: String) -> Color:
	var hue := float(hash(label) % 1000) / 1000.0
	return Color.from_hsv(hue, 0.55, 0.85)


func _gui_input(event: InputEvent) -> void:
	var button := event as InputEventMouseButton
	if button != null and button.button_index == MOUSE_BUTTON_LEFT:
		_dragging = button.pressed
		if button.pressed:
			_pick(button.position.x)
		accept_event()
	var motion := event as InputEventMouseMotion
	if motion != null and _dragging:
		_pick(motion.position.x)
		accept_event()


func _pick(x: float) -> void:
	var frame := frame_at(x)
	current_frame = frame
	frame_selected.emit(frame)


func _update_size() -> void:
	custom_minimum_size.y = ROW * maxi(tracks().size(), 1) + ROW


func _draw() -> void:
	var font := get_theme_default_font()
	var font_size := get_theme_default_font_size() - 2
	draw_rect(Rect2(Vector2.ZERO, size), Color(0.1, 0.11, 0.13))
	if model == null or model.frame_count == 0:
		draw_string(font, Vector2(8, ROW), "No replay: open a file, or run the game with Live on.")
		return
	var width := maxf(size.x - GUTTER, 1.0)
	var rows := tracks()
	for r in rows.size():
		var y := ROW * r
		var label := str(rows[r][0])
		draw_string(
			font, Vector2(4, y + ROW - 5), label, HORIZONTAL_ALIGNMENT_LEFT, GUTTER - 8, font_size
		)
		for span: UltraTimelineModel.Span in rows[r][1]:
			var x0 := GUTTER + model.frame_to_x(span.first, width)
			var x1 := GUTTER + model.frame_to_x(span.last + 1, width)
			var color := color_for(span.label if r == 0 else label)
			draw_rect(Rect2(x0, y + 2, maxf(x1 - x0, 1.0), ROW - 4), color)
			if r == 0 and x1 - x0 > 40.0:
				draw_string(
					font,
					Vector2(x0 + 3, y + ROW - 5),
					span.label,
					HORIZONTAL_ALIGNMENT_LEFT,
					x1 - x0 - 6,
					font_size,
					Color.BLACK
				)
	var bottom := ROW * rows.size()
	for marker in model.markers:
		var x := GUTTER + model.frame_to_x(marker.frame, width)
		if marker.kind == "error":
			draw_colored_polygon(
				PackedVector2Array(
					[
						Vector2(x - 5, bottom + ROW),
						Vector2(x + 5, bottom + ROW),
						Vector2(x, bottom + 4)
					]
				),
				Color(1, 0.3, 0.3)
			)
		elif marker.kind == "event":
			var mid := bottom + 4 + (ROW - 4) * 0.5
			draw_colored_polygon(
				PackedVector2Array(
					[
						Vector2(x, bottom + 4),
						Vector2(x + 5, mid),
						Vector2(x, bottom + ROW),
						Vector2(x - 5, mid)
					]
				),
				Color(1, 0.7, 0.2)
			)
		else:
			draw_line(Vector2(x, bottom + 4), Vector2(x, bottom + ROW), Color(1, 1, 1, 0.6))
	var head := GUTTER + model.frame_to_x(current_frame, width)
	draw_line(Vector2(head, 0), Vector2(head, size.y), Color(1, 0.85, 0.3), 2.0)
