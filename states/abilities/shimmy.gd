@tool
@icon("res://addons/ultraversal/icons/ability.svg")
class_name ParkourShimmy
extends UltraAbility
## Shimmies along the ledge [3.3] (design: docs/DESIGN.md, "Ledges and walls"): while Hanging or
## Clinging, sideways input moves the hands along the edge at [member speed], hand over hand
## ([method ParkourLedgeData.move_along]; the state places the body under them).
##
## Before each step, rays ahead of the leading hand check the way: [code]shimmy/top[/code] (down
## onto the top just ahead of the hand: it must find the top within
## [member max_height_change] of the current one — no top is the edge's end) and
## [code]shimmy/hand_room[/code] and [code]shimmy/body[/code] (along the edge at the hand and
## at the chest: anything there, such as a pillar, is in the way). A refused step is a failed
## cast; the hands stay. The top ray's hit keeps the hands on the real edge (its height).

const AbilityWarnings := preload("ability_warnings.gd")

@export_group("Ledge")
## The resource the ledge states read (the same one).
@export var ledge_data: ParkourLedgeData:
	set(value):
		ledge_data = value
		update_configuration_warnings()
@export_group("Shimmy")
## How fast the hands slide along the edge, m/s.
@export_range(0.0, 3.0, 0.01, "or_greater", "suffix:m/s") var speed := 0.7
## The least sideways input (|movement x|) that shimmies.
@export_range(0.0, 1.0, 0.01) var min_input := 0.3
@export_group("Checks")
## How far ahead of the leading hand the way is checked, metres.
@export_range(0.0, 0.5, 0.01, "suffix:m") var look_ahead := 0.08
## The largest change of the top's height between two steps, metres.
@export_range(0.0, 0.3, 0.01, "suffix:m") var max_height_change := 0.08
## Height above the hanging feet of the chest ray, metres.
@export_range(0.0, 2.5, 0.01, "suffix:m") var body_ray_height := 1.3
## How far beside the body's origin the chest ray reaches, metres (its radius and a margin).
@export_range(0.0, 1.0, 0.01, "suffix:m") var body_ray_length := 0.4


## The lengths the body fit scales ([UltraBodyFit]), each by the measure it follows.
static func body_fit_table() -> Dictionary:
	return {
		&"look_ahead": UltraBodyFit.Rule.HEIGHT,
		&"max_height_change": UltraBodyFit.Rule.HEIGHT,
		&"body_ray_height": UltraBodyFit.Rule.HEIGHT,
		&"body_ray_length": UltraBodyFit.Rule.HEIGHT,
		&"ledge_data": UltraBodyFit.Rule.OWN,
	}


## Acts in the hang: hanging and clinging.
func _acts_in(state: UltraState) -> bool:
	return state is ParkourHanging or state is ParkourClinging


func _component_physics_process(delta: float) -> void:
	var player := entity as UltraPlayer
	if player == null or ledge_data == null or absf(player.movement.x) < min_input:
		return
	var side := signf(player.movement.x)
	var step := side * speed * delta
	var top := check_way(player, side, absf(step))
	if is_nan(top):
		return
	ledge_data.move_along(step)
	ledge_data.left_hand_point.y = top
	ledge_data.right_hand_point.y = top
	ledge_data.top_height = top


## Checks the way [param step] metres along the edge towards [param side] (+1 right, −1 left);
## returns the top's height there, or NAN when the way is refused (each ray recorded).
func check_way(player: UltraPlayer, side: float, step: float) -> float:
	var data := ledge_data
	var lead := data.right_hand_point if side > 0.0 else data.left_hand_point
	var along := data.edge_direction * side
	var ahead := lead + along * (step + look_ahead)
	var probe := player.ray_cast(
		ahead + Vector3.UP * 0.3, ahead + Vector3.DOWN * 0.3, true, true, "shimmy/top"
	)
	if not probe.hit or probe.inside or absf(probe.point.y - data.top_height) > max_height_change:
		if probe.hit:
			# Recorded as failed: a surface is there but no edge to hold on to.
			probe.hit_intended = false
		return NAN
	var hand_from := lead + Vector3.UP * 0.08 + data.wall_normal * 0.02
	var hand_to := hand_from + along * (step + look_ahead + 0.06)
	if player.ray_cast(hand_from, hand_to, false, false, "shimmy/hand_room").hit:
		return NAN
	var body_from := player.global_position + Vector3.UP * body_ray_height
	var body_to := body_from + along * (step + body_ray_length)
	if player.ray_cast(body_from, body_to, false, false, "shimmy/body").hit:
		return NAN
	return probe.point.y


func _get_configuration_warnings() -> PackedStringArray:
	var warnings := super() + AbilityWarnings.of(self, false)
	if ledge_data == null:
		warnings.append("Set Ledge Data: the ledge whose hands the shimmy moves.")
	return warnings
