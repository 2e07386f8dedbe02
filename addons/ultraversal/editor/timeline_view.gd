@tool
extends Control
## The replay timeline, drawn from an UltraTimelineModel: the state as coloured spans, a row per
## ability and per held input, markers for switches (white), errors (red) and events such as a
## respawn (an amber diamond), and the playhead.
## Comparing two runs, the second run's state band sits right under the first's, a strip under
## both draws the distance between the bodies on each frame (the strip's top is the largest
## distance), and the first divergence is a magenta line across every track.
## Click or drag to pick a frame.

## Emitted when the user picks a frame (click or drag).
signal frame_selected(index: int)

const UltraReplayCompare := preload("res://addons/ultraversal/replay/ultra_replay_compare.gd")
const UltraTimelineModel := preload("res://addons/ultraversal/replay/ultra_timeline_model.gd")

## Height of one track, in pixels.
const ROW := 18.0
## Width of the track names on the left, in pixels.
const GUTTER := 110.0
## Height of the deviation strip, in pixels.
const STRIP := 30.0
## The first divergence's colour.
const DIVERGENCE_COLOR := Color(1.0, 0.3, 0.9)
## The deviation strip's colour.
const DEVIATION_COLOR := Color(1.0, 0.6, 0.35)

## What is drawn.
var model: UltraTimelineModel:
	set(value):
		model = value
		_update_size()
		queue_redraw()
## The second run's model (its state band is drawn under the first's), or [code]null[/code].
var compare_model: UltraTimelineModel:
	set(value):
		compare_model = value
		_update_size()
		queue_redraw()
## The comparison of the two runs (divergence, deviation strip), or [code]null[/code].
var comparison: UltraReplayCompare:
	set(value):
		comparison = value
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
	if compare_model != null:
		rows.append(["State ▸ 2nd", compare_model.state_spans])
	var abilities: Array = model.ability_spans.keys()
	abilities.sort()
	for ability: String in abilities:
		rows.append(["✦ " + ability, model.ability_spans[ability]])
	var actions: Array = model.action_spans.keys()
	actions.sort()
	for action: String in actions:
		rows.append(["⌨ " + action, model.action_spans[action]])
	return rows


## Whether row [param row] of [method tracks] is a state band (coloured by state, labelled).
func is_state_row(row: int) -> bool:
	return row == 0 or (row == 1 and compare_model != null)


## The top of row [param row] of [method tracks], pixels: comparing, the deviation strip sits
## under the two state bands.
func row_y(row: int) -> float:
	if comparison != null and compare_model != null and row >= 2:
		return ROW * row + STRIP + 4.0
	return ROW * row


## Frames the timeline spans: the longer run's when comparing.
func span_frames() -> int:
	if model == null:
		return 0
	return maxi(model.frame_count, 0 if comparison == null else comparison.frame_count)


## The x of [param frame]'s left edge, on a track area [param width] pixels wide.
func x_of(frame: int, width: float) -> float:
	var frames := span_frames()
	return 0.0 if frames == 0 else frame * width / frames


## The frame under [param x] (in this control's coordinates).
func frame_at(x: float) -> int:
	var frames := span_frames()
	var width := maxf(size.x - GUTTER, 1.0)
	if frames == 0 or not is_finite(x):
		return 0
	return clampi(floori((x - GUTTER) / width * frames), 0, frames - 1)


## The deviation strip's bar heights, pixels (0 to [param height]), one per common frame: each
## frame's distance over the largest one (nothing when the runs never part).
static func strip_heights(compared: UltraReplayCompare, height: float) -> PackedFloat32Array:
	var heights := PackedFloat32Array()
	if compared == null:
		return heights
	heights.resize(compared.deviation.size())
	var top := compared.max_deviation
	for i in heights.size():
		var d := compared.deviation[i]
		heights[i] = 0.0 if top <= 0.0 or d <= 0.0 else clampf(d / top, 0.0, 1.0) * height
	return heights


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
	custom_minimum_size.y = row_y(maxi(tracks().size(), 1)) + ROW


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
		var y := row_y(r)
		var label := str(rows[r][0])
		draw_string(
			font, Vector2(4, y + ROW - 5), label, HORIZONTAL_ALIGNMENT_LEFT, GUTTER - 8, font_size
		)
		for span: UltraTimelineModel.Span in rows[r][1]:
			var x0 := GUTTER + x_of(span.first, width)
			var x1 := GUTTER + x_of(span.last + 1, width)
			var color := color_for(span.label if is_state_row(r) else label)
			draw_rect(Rect2(x0, y + 2, maxf(x1 - x0, 1.0), ROW - 4), color)
			if is_state_row(r) and x1 - x0 > 40.0:
				draw_string(
					font,
					Vector2(x0 + 3, y + ROW - 5),
					span.label,
					HORIZONTAL_ALIGNMENT_LEFT,
					x1 - x0 - 6,
					font_size,
					Color.BLACK
				)
	var bottom := row_y(rows.size())
	for marker in model.markers:
		var x := GUTTER + x_of(marker.frame, width)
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
	if comparison != null:
		_draw_comparison(row_y(2) - STRIP - 2.0, bottom + ROW, width, font, font_size)
	var head := GUTTER + x_of(current_frame, width)
	draw_line(Vector2(head, 0), Vector2(head, size.y), Color(1, 0.85, 0.3), 2.0)


## The deviation strip at [param top] and the first divergence's line across every track, down
## to [param bottom].
func _draw_comparison(top: float, bottom: float, width: float, font: Font, font_size: int) -> void:
	draw_rect(Rect2(GUTTER, top, width, STRIP), Color(0.16, 0.17, 0.2))
	draw_string(
		font,
		Vector2(4, top + STRIP * 0.5 + 5),
		"Δ %.3f m" % comparison.max_deviation,
		HORIZONTAL_ALIGNMENT_LEFT,
		GUTTER - 8,
		font_size
	)
	var heights := strip_heights(comparison, STRIP - 2.0)
	for i in heights.size():
		if heights[i] <= 0.0:
			continue
		var x0 := GUTTER + x_of(i, width)
		var x1 := GUTTER + x_of(i + 1, width)
		draw_rect(
			Rect2(x0, top + STRIP - heights[i], maxf(x1 - x0, 1.0), heights[i]), DEVIATION_COLOR
		)
	if comparison.first_divergence >= 0:
		var x := GUTTER + x_of(comparison.first_divergence, width)
		draw_line(Vector2(x, 0), Vector2(x, bottom), DIVERGENCE_COLOR, 2.0)
		draw_string(
			font,
			Vector2(x + 3, top + 12),
			"diverges",
			HORIZONTAL_ALIGNMENT_LEFT,
			-1,
			font_size,
			DIVERGENCE_COLOR
		)
