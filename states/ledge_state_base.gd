@tool
class_name ParkourLedgeState
extends ParkourState
## Base of the states on a ledge [3.3] (CatchingLedge, HangingRecovering, Hanging, Clinging and
## the two climbs; design: docs/DESIGN.md, "Ledges and walls"): the ledge they hang on
## ([member ledge_data]) and what they all do with it — place the body at the hang, face the
## wall, plant the hands on the edge's real points, look for a wall under the feet.
##
## These states place the body directly (no Physics helper: the thesis' hybrid movement of
## fixed animations), so [member UltraPlayer.velocity] is only what a leaving move gives it.

@export_group("Ledge")
## The resource the ledge abilities filled (the same one as theirs).
@export var ledge_data: ParkourLedgeData:
	set(value):
		ledge_data = value
		update_configuration_warnings()
@export_group("Feet on the wall")
## Height above the hanging feet of the rays that look for the wall under the ledge, metres.
@export_range(0.0, 1.5, 0.01, "suffix:m") var brace_height := 0.45
## How far beyond the wall face those rays reach, metres.
@export_range(0.0, 1.0, 0.01, "suffix:m") var brace_reach := 0.25
## Half the distance between the two feet rays across the body, metres.
@export_range(0.0, 0.5, 0.01, "suffix:m") var brace_half_spacing := 0.12

## Where the feet rays last found the wall (global; [constant Vector3.INF] for a miss):
## x left foot, y right foot.
var brace_points: Array[Vector3] = [Vector3.INF, Vector3.INF]


## The lengths the body fit scales ([UltraBodyFit]), each by the measure it follows.
static func body_fit_table() -> Dictionary:
	return {
		&"brace_height": UltraBodyFit.Rule.LEG,
		&"brace_reach": UltraBodyFit.Rule.LEG,
		&"brace_half_spacing": UltraBodyFit.Rule.HEIGHT,
		&"ledge_data": UltraBodyFit.Rule.OWN,
	}


## Puts the body at the hang position, facing the wall.
func place_on_ledge() -> void:
	if ledge_data == null:
		return
	var at := ledge_data.hang_position()
	if not at.is_finite():
		return
	player.global_position = at
	player.body_y_rotation = ledge_data.facing_yaw()


## Aims both hands' channels at the edge's points.
func plant_hands() -> void:
	if animator == null or ledge_data == null:
		return
	animator.set_target(
		UltraAnimationChannels.Channel.LEFT_HAND_POSITION, ledge_data.left_hand_point
	)
	animator.set_target(
		UltraAnimationChannels.Channel.RIGHT_HAND_POSITION, ledge_data.right_hand_point
	)


## Casts the two feet rays from the hang towards the wall (recorded as [code]cling/feet/l[/code]
## and [code]cling/feet/r[/code]) into [member brace_points]; true when either finds the wall.
## [param intended] is whether a wall is wanted (Clinging) or not (Hanging): it only colours
## the rays.
func find_wall_under_feet(intended: bool = true) -> bool:
	if ledge_data == null:
		return false
	var base := ledge_data.hang_position() + Vector3.UP * brace_height
	var reach := -ledge_data.wall_normal * (ledge_data.wall_distance + brace_reach)
	var found := false
	for i in 2:
		var side := (-1.0 if i == 0 else 1.0) * brace_half_spacing
		var from := base + ledge_data.edge_direction * side
		var record := player.ray_cast(
			from, from + reach, false, intended, "cling/feet/%s" % ("l" if i == 0 else "r")
		)
		brace_points[i] = record.point if record.hit else Vector3.INF
		found = found or record.hit
	return found


## The state a settled hang goes to: Clinging when the feet find the wall, else Hanging.
func settled_state() -> Script:
	if ledge_data != null and ledge_data.can_brace:
		return ParkourClinging
	return ParkourHanging


func get_debug_text() -> Array[String]:
	var lines := super()
	if ledge_data != null:
		lines.append("ledge top %.2f, brace %s" % [ledge_data.top_height, ledge_data.can_brace])
	return lines


func _get_configuration_warnings() -> PackedStringArray:
	var warnings := super()
	if ledge_data == null:
		warnings.append("Set Ledge Data: the same resource as the ledge abilities'.")
	return warnings
