@tool
@icon("res://addons/ultraversal/icons/ability.svg")
class_name ParkourWallJump
extends UltraAbility
## Jumps off a wall [3.3] (design: docs/DESIGN.md, "Ledges and walls"): jump pressed while
## Clinging (without forward input, which climbs, or back input, which drops), or while Jumping
## or Falling with a near-vertical wall close in front → WallJumping, pushed away from that wall.
## Not while WallJumping (the state is active already: the next wall jump comes once it has
## turned into Falling at the top), and not off the wall just left within its no-catch window
## ([method ParkourLedgeData.may_catch]): one push per wall, the opposite wall of a shaft next.
##
## In the air the wall is found by one forward ray at chest height ([code]wall_jump/wall[/code],
## [member wall_ray_height], [member wall_ray_length]); it is cast only while a jump press waits
## in the InputBuffer ability (pressed at most its window ago: a press just before the wall is in
## reach jumps off it once it is), so the ability costs nothing otherwise. A wall leaning more than
## [member max_wall_angle] is refused and its ray marked failed. The wall's normal and collider
## go into [member ledge_data] for the WallJumping state.

const AbilityWarnings := preload("ability_warnings.gd")

@export_group("Ledge")
## Where the wall goes (the WallJumping state reads the same resource).
@export var ledge_data: ParkourLedgeData:
	set(value):
		ledge_data = value
		update_configuration_warnings()
@export_group("Wall in the air")
## Height of the forward ray above the feet, metres.
@export_range(0.0, 2.5, 0.01, "suffix:m") var wall_ray_height := 1.1
## How far ahead of the body's origin the ray reaches, metres.
@export_range(0.1, 2.0, 0.01, "suffix:m") var wall_ray_length := 0.7
## How far from horizontal the wall's normal may lean.
@export_range(0.0, 60.0, 0.1, "radians_as_degrees") var max_wall_angle := deg_to_rad(20.0)
@export_group("Input")
## Forward input at or above this climbs instead (Clinging).
@export_range(0.0, 1.0, 0.01) var min_forward_input := 0.5
## Backward input at or above this drops instead (Clinging).
@export_range(0.0, 1.0, 0.01) var min_back_input := 0.5


## The lengths the body fit scales ([UltraBodyFit]), each by the measure it follows.
static func body_fit_table() -> Dictionary:
	return {
		&"wall_ray_height": UltraBodyFit.Rule.HEIGHT,
		&"wall_ray_length": UltraBodyFit.Rule.HEIGHT,
		&"ledge_data": UltraBodyFit.Rule.OWN,
	}


## Acts on the wall (clinging) and in the air (jumping, falling).
func _acts_in(state: UltraState) -> bool:
	return state is ParkourClinging or state is ParkourJumping or state is ParkourFalling


func _component_physics_process(_delta: float) -> void:
	if ledge_data == null or not ParkourInputBuffer.has_press(self, UltraInputActions.JUMP):
		return
	var state := current_state
	var player := entity as UltraPlayer
	if player == null:
		return
	if state is ParkourClinging:
		if player.movement.y >= min_forward_input or player.movement.y <= -min_back_input:
			return
		ParkourInputBuffer.take_press(self, UltraInputActions.JUMP)
		queue_state_switch(ParkourWallJumping, QueuePolicy.OVERWRITE)
		return
	var wall := find_wall(player)
	if wall == null:
		return
	ledge_data.wall_normal = Vector3(wall.normal.x, 0.0, wall.normal.z).normalized()
	ledge_data.edge_direction = ParkourLedgeData.edge_direction_of(ledge_data.wall_normal)
	ledge_data.wall_point = wall.point
	ledge_data.collider = wall.collider
	ParkourInputBuffer.take_press(self, UltraInputActions.JUMP)
	queue_state_switch(ParkourWallJumping, QueuePolicy.OVERWRITE)


## The wall close in front of [param player] (one recorded forward ray), or [code]null[/code]:
## also when it is the wall just pushed off, within its no-catch window (the ray then failed).
func find_wall(player: UltraPlayer) -> UltraCastRecord:
	var from := player.global_position + Vector3.UP * wall_ray_height
	var to := from + player.direction_vector * wall_ray_length
	var record := player.ray_cast(from, to, false, true, "wall_jump/wall")
	if not record.hit:
		return null
	if (
		not ParkourCatchLedge.is_wall(record.normal, max_wall_angle)
		or (ledge_data != null and not ledge_data.may_catch(record.collider))
	):
		record.hit_intended = false
		return null
	return record


func _get_configuration_warnings() -> PackedStringArray:
	var warnings := super() + AbilityWarnings.of(self, true, [ParkourWallJumping])
	if ledge_data == null:
		warnings.append("Set Ledge Data: the resource the WallJumping state reads the wall from.")
	return warnings
