@tool
extends Control
## A dial that draws an [UltraGaitState]: the cycle (−1 … 1) as a needle on a half circle, the
## phase as which foot is the stance foot, the step's progress and the counters.
##
## Left is blue and right is red, like the mannequin. While the left foot bears the weight
## ([member UltraGaitState.phase] true) the needle swings right (the right foot comes
## forward); then the roles switch and it swings back.

## Colour of everything about the left foot (the mannequin's left side).
const LEFT_COLOUR := Color(0.35, 0.55, 1.0)
## Colour of everything about the right foot.
const RIGHT_COLOUR := Color(1.0, 0.4, 0.35)
## Colour of the scale and the text.
const INK := Color(0.92, 0.93, 0.95)
## Colour of the panel behind the dial.
const PANEL := Color(0.08, 0.09, 0.11, 0.78)

## The gait to draw (redrawn every frame while set).
var gait: UltraGaitState:
	set(value):
		gait = value
		queue_redraw()


func _process(_delta: float) -> void:
	if gait != null:
		queue_redraw()


func _draw() -> void:
	var font := get_theme_default_font()
	draw_rect(Rect2(Vector2.ZERO, size), PANEL)
	var radius := minf(size.x * 0.36, 120.0)
	var centre := Vector2(size.x * 0.5, 44.0 + radius)
	_draw_scale(font, centre, radius)
	if gait == null:
		return
	var left_stance := gait.phase
	var colour := LEFT_COLOUR if left_stance else RIGHT_COLOUR
	# The needle: −1 at the left end of the arc, 0 at the top, 1 at the right end.
	var angle := PI + (gait.cycle + 1.0) * 0.5 * PI
	var tip := centre + Vector2.from_angle(angle) * radius * 0.92
	draw_line(centre, tip, colour, 5.0, true)
	draw_circle(centre, 7.0, INK)
	# The step's progress, 0 … 1, as a bar.
	var bar := Rect2(Vector2(16, centre.y + 34), Vector2(size.x - 32, 10))
	draw_rect(bar, Color(1, 1, 1, 0.12))
	draw_rect(Rect2(bar.position, Vector2(bar.size.x * gait.step_progress, bar.size.y)), colour)
	var progress := "step progress %.2f" % gait.step_progress
	_text(font, Vector2(16, bar.end.y + 18), progress, 14, INK)
	# The two feet: the stance foot filled, the swing foot outlined.
	var feet_y := bar.end.y + 54
	_draw_foot(font, Vector2(size.x * 0.3, feet_y), "L", LEFT_COLOUR, left_stance)
	_draw_foot(font, Vector2(size.x * 0.7, feet_y), "R", RIGHT_COLOUR, not left_stance)
	var lines: Array[String] = [
		(
			"cycle %+.2f   phase %s"
			% [gait.cycle, "true: L stance" if left_stance else "false: R stance"]
		),
		"steps %d   cycles %d" % [gait.stance_switch_count, gait.cycle_count],
		"step length %.2f m  (queued %.2f)" % [gait.current_step_length, gait.queued_step_length],
	]
	var y := feet_y + 66
	for line in lines:
		_text(font, Vector2(16, y), line, 15, INK)
		y += 20


func _draw_scale(font: Font, centre: Vector2, radius: float) -> void:
	draw_arc(centre, radius, PI, TAU, 48, INK, 2.0, true)
	for i in 5:
		var angle := PI + i * 0.25 * PI
		var direction := Vector2.from_angle(angle)
		var inner := 0.84 if i % 2 == 0 else 0.92
		draw_line(centre + direction * radius * inner, centre + direction * radius, INK, 2.0)
	_text(font, Vector2(12, 24), "UltraGaitState", 16, INK)
	var below := centre.y + 20
	_text(font, Vector2(centre.x - radius - 10, below), "−1 R behind", 13, RIGHT_COLOUR)
	_text(font, Vector2(centre.x - 4, centre.y - radius - 8), "0", 13, INK)
	_text(font, Vector2(centre.x + radius - 60, below), "1 L behind", 13, LEFT_COLOUR)


func _text(font: Font, at: Vector2, text: String, font_size: int, colour: Color) -> void:
	draw_string(font, at, text, HORIZONTAL_ALIGNMENT_LEFT, -1, font_size, colour)


func _draw_foot(font: Font, at: Vector2, side: String, colour: Color, stance: bool) -> void:
	var sole := Rect2(at - Vector2(14, 22), Vector2(28, 44))
	if stance:
		draw_rect(sole, colour)
	else:
		draw_rect(sole, colour, false, 2.0)
	var label := "%s %s" % [side, "stance" if stance else "swing"]
	_text(font, at + Vector2(-28, 40), label, 13, INK)
