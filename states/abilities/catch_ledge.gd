@tool
@icon("res://addons/ultraversal/icons/ability.svg")
class_name ParkourCatchLedge
extends UltraAbility
## Catches a ledge [3.3] (design: docs/DESIGN.md, "Ledges and walls"): while Jumping, Falling or
## WallJumping and moving or pushing towards a wall, finds its top edge within the hands' reach
## and switches to CatchingLedge.
##
## Four checks, each a recorded cast the debug drawing and the replay colour green or red:
## [br]1. [code]ledge/wall/<i>[/code]: a column of forward rays at chest-to-head height; the
## highest that hits a near-vertical face (normal within [member max_wall_angle] of horizontal)
## is the wall. A face leaning more is refused and its ray marked failed.
## [br]2. [code]ledge/top/<l|r>[/code]: two downward rays just beyond the face (at the hands' grip,
## [member ParkourLedgeData.grip_inset]), one per hand,
## from above the reach band; each must land on the top (not start inside the wall: a wall
## taller than the reach) no steeper than [member max_surface_steepness], at most
## [member max_reach] and at least [member min_above_feet] above the feet; while Jumping (when
## the Vault competes) also at least [member min_reach] above the feet or above the ground the
## jump left: lower tops are the Vault's.
## [br]3. [code]ledge/hands_room[/code]: a sphere just above the edge must be free.
## [br]4. [code]ledge/hang_floor[/code]: a ray down at the hang; a floor there less than
## [member min_reach] below the top (a low wall met falling) refuses the catch, a lower one is
## where the feet stand.
## [br]A ledge let go of by a drop or a wall jump is not caught again within
## [member ParkourLedgeData.no_catch_window].

const AbilityWarnings := preload("ability_warnings.gd")
## How far below the top the ray looking for a floor under the hang starts, metres.
const HANG_FLOOR_RAY_DROP := 0.05

@export_group("Ledge")
## Where the found ledge goes (the ledge states read the same resource).
@export var ledge_data: ParkourLedgeData:
	set(value):
		ledge_data = value
		update_configuration_warnings()
@export_group("Wall")
## Height of the lowest forward ray above the feet, metres (the waist).
@export_range(0.0, 3.0, 0.01, "suffix:m") var wall_ray_bottom := 0.9
## Height of the highest forward ray above the feet, metres (the head).
@export_range(0.0, 3.0, 0.01, "suffix:m") var wall_ray_top := 1.9
## How many forward rays between the two heights (at least 1).
@export_range(1, 8, 1) var wall_ray_count := 4
## How far ahead of the body's origin the forward rays reach, metres (at least as far as the
## Vault's hand rays, so a ledge is seen before a vault is).
@export_range(0.1, 3.0, 0.01, "suffix:m") var wall_ray_length := 1.0
## How far from horizontal a wall's normal may lean.
@export_range(0.0, 60.0, 0.1, "radians_as_degrees") var max_wall_angle := deg_to_rad(20.0)
## How far off the body's forward a wall may face and still be caught.
@export_range(0.0, 89.0, 0.1, "radians_as_degrees") var max_approach_angle := deg_to_rad(50.0)
@export_group("Top")
## The lowest top caught, metres above the feet or above the ground left (lower tops are
## vaulted).
@export_range(0.0, 3.0, 0.01, "suffix:m") var min_reach := 1.3
## The lowest top caught, metres above the feet, whatever the ground (the hands reach no lower).
@export_range(0.0, 3.0, 0.01, "suffix:m") var min_above_feet := 0.5
## The highest top caught, metres above the feet.
@export_range(0.0, 4.0, 0.01, "suffix:m") var max_reach := 2.3
## How far above the reach band the top rays start, metres.
@export_range(0.0, 1.0, 0.01, "suffix:m") var top_probe_margin := 0.3
## The steepest top the hands grip.
@export_range(0.0, 89.0, 0.1, "radians_as_degrees") var max_surface_steepness := deg_to_rad(30.0)
## How far apart the two hands' tops may be in height, metres.
@export_range(0.0, 0.5, 0.01, "suffix:m") var max_top_difference := 0.1
@export_group("Room")
## The sphere that must fit just above the edge for the hands.
@export var hands_room_shape: Shape3D:
	set(value):
		hands_room_shape = value
		update_configuration_warnings()
## Height of the sphere's centre above the top, metres.
@export_range(0.0, 0.5, 0.01, "suffix:m") var hands_room_height := 0.14
@export_group("Approach")
## The least speed towards the wall (or input towards it) that counts as going for it, m/s.
@export_range(0.0, 5.0, 0.01, "suffix:m/s") var min_approach_speed := 0.1

## The feet's height the last time the player was not in the air (the ground it left).
var ground_y := 0.0


## The lengths the body fit scales ([UltraBodyFit]), each by the measure it follows.
static func body_fit_table() -> Dictionary:
	return {
		&"wall_ray_bottom": UltraBodyFit.Rule.HEIGHT,
		&"wall_ray_top": UltraBodyFit.Rule.HEIGHT,
		&"wall_ray_length": UltraBodyFit.Rule.HEIGHT,
		&"min_reach": UltraBodyFit.Rule.HEIGHT,
		&"min_above_feet": UltraBodyFit.Rule.LEG,
		&"max_reach": UltraBodyFit.Rule.REACH,
		&"top_probe_margin": UltraBodyFit.Rule.HEIGHT,
		&"max_top_difference": UltraBodyFit.Rule.HEIGHT,
		&"hands_room_height": UltraBodyFit.Rule.HEIGHT,
		&"hands_room_shape": UltraBodyFit.Rule.HEIGHT,
		&"ledge_data": UltraBodyFit.Rule.OWN,
	}


## Acts in the air: jumping, falling, wall-jumping.
func _acts_in(state: UltraState) -> bool:
	return state is ParkourJumping or state is ParkourFalling or state is ParkourWallJumping


## Entering the air, the feet's height is the ground left.
func _acting_changed(now_acting: bool) -> void:
	var player := entity as UltraPlayer
	if now_acting and player != null:
		ground_y = player.global_position.y


func _component_physics_process(_delta: float) -> void:
	var player := entity as UltraPlayer
	if player == null or ledge_data == null:
		return
	if find_ledge(player):
		queue_state_switch(ParkourCatchingLedge, QueuePolicy.OVERWRITE)


## Looks for a ledge in front of [param player] (every check recorded); true when one was found,
## then [member ledge_data] holds it.
func find_ledge(player: UltraPlayer) -> bool:
	var wall := find_wall(player)
	if wall == null:
		return false
	var normal := Vector3(wall.normal.x, 0.0, wall.normal.z).normalized()
	if not _going_for(player, normal) or not ledge_data.may_catch(wall.collider):
		return false
	var grips := find_grips(player, wall)
	if grips.is_empty():
		return false
	if hands_room_shape != null:
		var center := (grips[0].point + grips[1].point) * 0.5
		center.y = maxf(grips[0].point.y, grips[1].point.y) + hands_room_height
		var at := Transform3D(Basis.IDENTITY, center)
		if player.try_shape_cast(at, hands_room_shape, false, "ledge/hands_room").hit:
			return false
	var top := maxf(grips[0].point.y, grips[1].point.y)
	var hang := ParkourLedgeData.hang_position_for(
		(grips[0].point + grips[1].point) * 0.5,
		normal,
		top,
		ledge_data.grip_inset,
		ledge_data.wall_distance,
		ledge_data.hang_depth
	)
	var floor_record := floor_under_hang(player, hang, top)
	var hang_floor := floor_record.point.y if floor_record.hit else -INF
	if not is_high_enough(top, hang_floor, hang_floor, min_reach):
		# A low wall on the ground in front of the body (met falling, not jumping): its top is
		# the Vault's and a landing's, not a ledge to hang from. The ledge data is untouched.
		floor_record.hit_intended = false
		return false
	ledge_data.set_hands(grips[0].point, grips[1].point, normal)
	ledge_data.hang_floor = hang_floor
	ledge_data.wall_point = wall.point
	ledge_data.collider = wall.collider
	ledge_data.catch_velocity = player.velocity
	ledge_data.can_brace = false
	return true


## The two hands' grips on the top above [param wall] (the left's top ray, the right's), or an
## empty array when either is refused or they are at heights too different.
func find_grips(player: UltraPlayer, wall: UltraCastRecord) -> Array[UltraCastRecord]:
	var grips: Array[UltraCastRecord] = []
	var normal := Vector3(wall.normal.x, 0.0, wall.normal.z).normalized()
	var feet_y := player.global_position.y
	var edge := ParkourLedgeData.edge_direction_of(normal)
	# The hands' centre: on the face straight in front of the body, the grip inset beyond it.
	var center := wall.point - edge * (wall.point - player.global_position).dot(edge)
	center -= normal * ledge_data.grip_inset
	var half := ledge_data.hand_half_spacing
	var left := _find_top(player, center - edge * half, feet_y, "ledge/top/l")
	if left == null:
		return grips
	var right := _find_top(player, center + edge * half, feet_y, "ledge/top/r")
	if right == null:
		return grips
	if absf(left.point.y - right.point.y) > max_top_difference:
		right.hit_intended = false
		return grips
	grips.append(left)
	grips.append(right)
	return grips


## The wall the forward rays find (the highest near-vertical hit), or [code]null[/code]. A hit
## on a face leaning more than [member max_wall_angle] is marked failed.
func find_wall(player: UltraPlayer) -> UltraCastRecord:
	var forward := player.direction_vector
	var origin := player.global_position
	var count := maxi(wall_ray_count, 1)
	for i in count:
		var share := 1.0 if count == 1 else 1.0 - float(i) / (count - 1)
		var height := lerpf(wall_ray_bottom, wall_ray_top, share)
		var from := origin + Vector3.UP * height
		var record := player.ray_cast(
			from, from + forward * wall_ray_length, false, true, "ledge/wall/%d" % i
		)
		if not record.hit:
			continue
		if not is_wall(record.normal, max_wall_angle):
			record.hit_intended = false
			return null
		return record
	return null


## The floor under the hang at [param hang] (global, the body's origin hanging from a top at
## [param top_y]): one ray down from just below the top to just below the hang, recorded as
## [code]ledge/hang_floor[/code]. A floor it hits is where the feet stand when it is higher than
## they would hang (a wall standing on the ground); one less than [member min_reach] below the
## top refuses the catch ([method find_ledge]: the wall is low enough to vault, whatever state the
## body is in), and only then is the ray marked failed.
func floor_under_hang(player: UltraPlayer, hang: Vector3, top_y: float) -> UltraCastRecord:
	var from := Vector3(hang.x, top_y - HANG_FLOOR_RAY_DROP, hang.z)
	var record := player.ray_cast(from, hang + Vector3.DOWN * 0.05, false, true, "ledge/hang_floor")
	# A hit or a miss is no failure by itself (the feet stand on it, or hang free).
	record.hit_intended = record.hit
	return record


## Whether a surface with [param normal] is a wall: its normal within [param max_angle] of
## horizontal ([code]|angle(n, up) − 90°| ≤ max_angle[/code]).
static func is_wall(normal: Vector3, max_angle: float) -> bool:
	if normal.is_zero_approx():
		return false
	return absf(normal.angle_to(Vector3.UP) - PI * 0.5) <= max_angle


## Whether a top at [param top_y] is too high to vault: at least [param low] metres above the
## feet at [param feet_y] or the ground left at [param left_y],
## [code]top − min(feet, ground) ≥ low[/code].
static func is_high_enough(top_y: float, feet_y: float, left_y: float, low: float) -> bool:
	return top_y - minf(feet_y, left_y) >= low


## Whether a top at [param top_y] is within reach of feet at [param feet_y]: from
## [param low] to [param high] metres above them.
static func is_in_reach(top_y: float, feet_y: float, low: float, high: float) -> bool:
	var above := top_y - feet_y
	return above >= low and above <= high


func _find_top(player: UltraPlayer, at: Vector3, feet_y: float, id: String) -> UltraCastRecord:
	var from := Vector3(at.x, feet_y + max_reach + top_probe_margin, at.z)
	var to := Vector3(at.x, feet_y + min_above_feet - 0.05, at.z)
	var record := player.ray_cast(from, to, true, true, id)
	if not record.hit:
		return null
	if (
		record.inside
		or not record.is_within_steepness(max_surface_steepness)
		or not is_in_reach(record.point.y, feet_y, min_above_feet, max_reach)
		or (
			current_state is ParkourJumping
			and not is_high_enough(record.point.y, feet_y, ground_y, min_reach)
		)
	):
		# Recorded as failed: a top is there but out of reach, or too steep.
		record.hit_intended = false
		return null
	return record


func _going_for(player: UltraPlayer, normal: Vector3) -> bool:
	var towards := Vector2(-normal.x, -normal.z)
	if player.velocity_h.dot(towards) >= min_approach_speed:
		return true
	if player.movement_to_velocity().dot(towards) > 0.3:
		return true
	var forward := player.direction_vector
	return forward.dot(-normal) >= cos(max_approach_angle) and player.movement.y > 0.3


func _get_configuration_warnings() -> PackedStringArray:
	var warnings := super() + AbilityWarnings.of(self, false, [ParkourCatchingLedge])
	if ledge_data == null:
		warnings.append("Set Ledge Data: the resource the ledge states read the ledge from.")
	if hands_room_shape == null:
		warnings.append("Set Hands Room Shape: without it the room for the hands is not checked.")
	return warnings
