@tool
class_name ParkourLedgeData
extends Resource
## What the ledge abilities found for the ledge and wall states [3.3] (design: docs/DESIGN.md,
## "Ledges and walls"): where the hands grip the top edge, which way the edge and the wall face,
## how high the top is, whether the feet can brace on the wall below, and how fast the player
## was when it caught. Shared by CatchLedge, ClimbUp, Shimmy, Drop, WallJump and the ledge
## states of one player (keep it local to the scene: it holds that player's runtime values).
##
## The hang is placed from the hands: the feet hang [member hang_depth] below the top, the body's
## origin [member wall_distance] out from the wall face ([method hang_position]):
## [codeblock]
##        hands ●━━━━━━━━━━━━━━━ top (top_height)
##   body │    ┃ wall
##  (hang)│    ┃        wall_normal ← (out of the wall)
##   feet ●    ┃        edge_direction: along the edge, to the right facing the wall
## [/codeblock]

@export_group("Hang")
## How far below the top the feet hang, metres (arms almost straight).
@export_range(0.5, 3.0, 0.01, "or_greater", "suffix:m") var hang_depth := 1.8:
	set(value):
		hang_depth = value
		emit_changed()
## How far out from the wall face the body's origin hangs, metres (its collider's radius plus a
## hand's width of air).
@export_range(0.1, 1.0, 0.01, "or_greater", "suffix:m") var wall_distance := 0.36:
	set(value):
		wall_distance = value
		emit_changed()
## Half the distance between the hands along the edge, metres.
@export_range(0.05, 0.6, 0.01, "suffix:m") var hand_half_spacing := 0.22:
	set(value):
		hand_half_spacing = value
		emit_changed()
## How far beyond the wall face the hands grip the top, metres.
@export_range(0.0, 0.3, 0.005, "suffix:m") var grip_inset := 0.04:
	set(value):
		grip_inset = value
		emit_changed()
@export_group("Shimmy")
## How far the hands' centre moves along the edge while the two hands take one turn each
## (hand over hand: one slides ahead while the other holds), metres; 0 slides both together.
@export_range(0.0, 1.0, 0.01, "suffix:m") var shimmy_stride := 0.3:
	set(value):
		shimmy_stride = value
		emit_changed()
@export_group("Release")
## How long after a drop or a wall jump the same ledge (the same collider) cannot be caught,
## seconds.
@export_range(0.0, 2.0, 0.01, "or_greater", "suffix:s") var no_catch_window := 0.4:
	set(value):
		no_catch_window = value
		emit_changed()

## Where the left hand grips the edge (global).
var left_hand_point := Vector3.ZERO
## Where the right hand grips the edge (global).
var right_hand_point := Vector3.ZERO
## Along the edge, to the player's right when facing the wall (horizontal, unit length).
var edge_direction := Vector3.RIGHT
## Out of the wall face, towards the player (horizontal, unit length).
var wall_normal := Vector3.BACK
## A point on the wall face (global): the face is the plane through it with [member wall_normal].
var wall_point := Vector3.ZERO
## The top surface's height at the hands (global y).
var top_height := 0.0
## Whether a wall under the ledge is in reach of the feet (Clinging rather than Hanging).
var can_brace := false
## The player's velocity when it caught the ledge.
var catch_velocity := Vector3.ZERO
## The ledge's collider (the no-catch window compares it).
var collider: Object
## The floor under the hang (global y; −INF for none): the feet never hang below it.
var hang_floor := -INF
## Whether the climb up ends crouched (the room on top is too low to stand).
var climb_crouched := false

## How far the left hand is ahead of its place at the catch, along [member edge_direction] and
## relative to the hands' centre, metres; the right hand is as far the other way.
var left_hand_offset := 0.0
## The hand that slides on the next shimmy step: −1 the left, +1 the right, 0 none yet (the
## leading hand starts).
var moving_hand := 0

## The collider last let go of ([method release]); the window keeps it from being caught.
var released_collider_id := 0
## The physics frame of the last release.
var released_frame := -1000000


## The lengths the body fit scales ([UltraBodyFit]), each by the measure it follows.
static func body_fit_table() -> Dictionary:
	return {
		&"hang_depth": UltraBodyFit.Rule.REACH,
		&"wall_distance": UltraBodyFit.Rule.HEIGHT,
		&"hand_half_spacing": UltraBodyFit.Rule.HEIGHT,
		&"grip_inset": UltraBodyFit.Rule.HEIGHT,
		&"shimmy_stride": UltraBodyFit.Rule.ARM,
	}


## Fills the edge from the two hands' grips [param left] and [param right] on the top (global,
## the real points the rays found) and the wall's [param normal] (made horizontal); the top's
## height is the higher grip's.
func set_hands(left: Vector3, right: Vector3, normal: Vector3) -> void:
	var flat := Vector3(normal.x, 0.0, normal.z)
	if flat.length_squared() < 1e-8 or not left.is_finite() or not right.is_finite():
		push_error("ParkourLedgeData.set_hands: finite points and a non-vertical normal")
		return
	wall_normal = flat.normalized()
	edge_direction = edge_direction_of(wall_normal)
	left_hand_point = left
	right_hand_point = right
	top_height = maxf(left.y, right.y)
	left_hand_offset = 0.0
	moving_hand = 0


## The point between the two hands (global).
func hands_center() -> Vector3:
	return (left_hand_point + right_hand_point) * 0.5


## Where the body's origin (the feet) hangs (global): see [method hang_position_for]; never
## below [member hang_floor].
func hang_position() -> Vector3:
	var at := hang_position_for(
		hands_center(), wall_normal, top_height, grip_inset, wall_distance, hang_depth
	)
	at.y = maxf(at.y, hang_floor)
	return at


## The body's yaw that faces the wall (see [method yaw_facing]).
func facing_yaw() -> float:
	return yaw_facing(wall_normal)


## Moves the hands' centre [param distance] metres along the edge (positive: right), hand over
## hand ([method next_hand_turn]): the sliding hand moves twice as far, the other holds.
func move_along(distance: float) -> void:
	if not is_finite(distance):
		return
	var before := left_hand_offset
	var turn := next_hand_turn(left_hand_offset, moving_hand, distance, shimmy_stride)
	left_hand_offset = turn.x
	moving_hand = int(turn.y)
	var shift := left_hand_offset - before
	left_hand_point += edge_direction * (distance + shift)
	right_hand_point += edge_direction * (distance - shift)


## One shimmy step of the hands' centre, [param distance] metres along the edge, hand over hand:
## returns the left hand's new offset from its place (x; the right hand's is its negative) and
## the hand that slides next (y: −1 left, +1 right). The sliding hand moves ahead relative to
## the centre as fast as the centre moves (so twice as fast in the world) and the holding hand
## falls behind as fast (it stays put); when the sliding one is [param stride] / 4 ahead in the
## direction of travel, they swap. The leading hand slides first. The centre, and so the body,
## moves evenly.
## [codeblock]
## offset ahead of the centre  +stride/4 ┤   /\      /\        (the two hands take turns:
##                                    0 ┤  /  \    /  \         while one rises the other
##                            −stride/4 ┤ /    \  /    \        falls, and holds in the world)
## [/codeblock]
static func next_hand_turn(
	left_offset: float, moving: int, distance: float, stride: float
) -> Vector2:
	if stride <= 0.0 or distance == 0.0 or not is_finite(distance):
		return Vector2(left_offset, moving)
	var limit := stride * 0.25
	var side := signf(distance)
	if moving == 0:
		moving = 1 if side > 0.0 else -1
	var left := left_offset
	var remaining := absf(distance)
	# A turn covers at least stride / 4 of the distance: a few rounds at most per frame.
	for _i in 64:
		if remaining <= 0.0:
			break
		var ahead := (left if moving < 0 else -left) * side
		var room := limit - ahead
		var take := minf(maxf(room, 0.0), remaining)
		left += take * side * (1.0 if moving < 0 else -1.0)
		remaining -= take
		if take >= room:
			moving = -moving
	return Vector2(left, moving)


## Lets go of the ledge now: the no-catch window starts for its collider.
func release() -> void:
	released_collider_id = 0 if collider == null else collider.get_instance_id()
	released_frame = Engine.get_physics_frames()


## Whether [param candidate] may be caught now: not the released collider within the window.
func may_catch(candidate: Object) -> bool:
	if candidate == null or candidate.get_instance_id() != released_collider_id:
		return true
	var frames := Engine.get_physics_frames() - released_frame
	return frames >= no_catch_window * Engine.physics_ticks_per_second


## The hang position for hands centred at [param hands] on an edge whose wall faces
## [param normal] (horizontal, unit) with its top at [param top]: the face is
## [param inset] behind the hands, the body's origin [param distance] out from the face and
## [param depth] below the top:
## [code]hands + normal · (distance + inset), y = top − depth[/code].
static func hang_position_for(
	hands: Vector3, normal: Vector3, top: float, inset: float, distance: float, depth: float
) -> Vector3:
	var at := hands + normal * (distance + inset)
	at.y = top - depth
	return at


## The edge's direction for a wall facing [param normal]: the player's right when it faces the
## wall, [code]up × normal[/code] (for a wall facing +Z, +X).
static func edge_direction_of(normal: Vector3) -> Vector3:
	return Vector3.UP.cross(normal).normalized()


## The body yaw that faces a wall whose face points along [param normal]: the body's forward
## ([code]−Z[/code] turned by the yaw) is [code]−normal[/code], so [code]atan2(n.x, n.z)[/code].
static func yaw_facing(normal: Vector3) -> float:
	return atan2(normal.x, normal.z)


## The yaw whose forward is the horizontal direction [param direction]:
## [code]atan2(−d.x, −d.z)[/code].
static func yaw_along(direction: Vector3) -> float:
	return atan2(-direction.x, -direction.z)
