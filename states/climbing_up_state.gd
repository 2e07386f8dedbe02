@tool
class_name ParkourClimbingUp
extends ParkourLedgeState
## Base of the two climbs onto a ledge [3.3], ClimbingUpMuscleUp and ClimbingUpTopOut (design:
## docs/DESIGN.md, "Ledges and walls"): the body rises on a path — straight up in front of the
## wall until the feet clear the top, then forward onto it ([method path_point]) — with the
## hands planted on the edge.
##
## The ClimbUp ability checked the room on top and chose the ending
## ([member ParkourLedgeData.climb_crouched]). For the TimeDuration helper's duration the body
## is placed directly on the path, in the crouched colliders; then → Crouching (low room) or
## Default on the top.

@export_group("Path")
## How far beyond the edge (onto the top) the feet end, metres.
@export_range(0.0, 1.5, 0.01, "or_greater", "suffix:m") var climb_forward := 0.45
## How high above the top the feet are when the rise ends, metres.
@export_range(0.0, 0.5, 0.01, "or_greater", "suffix:m") var clearance := 0.05
## The share of the climb spent rising (the rest goes forward onto the top).
@export_range(0.05, 0.95, 0.01) var rise_share := 0.6

## Where the climb started (feet, global).
var start_position := Vector3.ZERO
## Where the climb ends on the top (feet, global).
var end_position := Vector3.ZERO
## The feet's height when the rise ends (global y).
var rise_height := 0.0


## The lengths the body fit scales ([UltraBodyFit]), each by the measure it follows.
static func body_fit_table() -> Dictionary:
	return {
		&"climb_forward": UltraBodyFit.Rule.HEIGHT,
		&"clearance": UltraBodyFit.Rule.HEIGHT,
	}


func _enter() -> void:
	var body := player
	body.velocity = Vector3.ZERO
	start_position = body.global_position
	end_position = start_position
	rise_height = start_position.y
	if ledge_data != null:
		var end := end_on_top(ledge_data, climb_forward)
		if end.is_finite():
			end_position = end
			rise_height = end.y + clearance
		body.body_y_rotation = ledge_data.facing_yaw()
	plant_hands()


func _component_physics_process(_delta: float) -> void:
	var body := player
	body.global_position = path_point(
		start_position, end_position, rise_height, rise_share, progress
	)
	plant_hands()
	if time == null or time.is_elapsed:
		body.global_position = end_position
		body.velocity = Vector3.ZERO
		var crouched := ledge_data != null and ledge_data.climb_crouched
		queue_state_switch(ParkourCrouching if crouched else ParkourDefault)


## Where a climb over the edge in [param data] ends: [param forward] metres beyond the hands'
## centre, away from the wall, on the top ([code]hands − normal · forward, y = top[/code]).
static func end_on_top(data: ParkourLedgeData, forward: float) -> Vector3:
	var end := data.hands_center() - data.wall_normal * forward
	end.y = data.top_height
	return end


## The body's place (feet, global) at [param p] (0 → 1) of a climb from [param start] to
## [param end]: over the first [param share] straight up to [param rise_y], easing out
## ([code]y = lerp(start.y, rise_y, 1 − (1 − p/s)²)[/code], x and z at the start); then forward,
## [code]xz = lerp(start, end, smooth((p − s)/(1 − s)))[/code] and
## [code]y = lerp(rise_y, end.y, (p − s)/(1 − s))[/code].
static func path_point(
	start: Vector3, end: Vector3, rise_y: float, share: float, p: float
) -> Vector3:
	var t := clampf(p, 0.0, 1.0)
	var s := clampf(share, 0.0, 1.0)
	if s >= 1.0 or t < s:
		var r := 1.0 - t / s if s > 0.0 else 0.0
		var rising := start
		rising.y = lerpf(start.y, rise_y, 1.0 - r * r)
		return rising
	var q := (t - s) / (1.0 - s)
	var point := start.lerp(end, ParkourCatchingLedge.smooth(q))
	point.y = lerpf(rise_y, end.y, q)
	return point


func get_debug_text() -> Array[String]:
	var lines := super()
	lines.append("climb %s → %s" % [start_position, end_position])
	return lines


func _required_helpers() -> Array[Script]:
	return [UltraAnimatorHelper, UltraTimeDurationHelper]
