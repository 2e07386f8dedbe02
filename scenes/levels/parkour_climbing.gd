@tool
extends CourseSection
## A course section for ledges and walls, in lanes that run forward (−Z) from its origin: walls
## whose tops are caught and climbed, an overhang to hang from beside a wall to cling to, a long
## ledge to shimmy along with a pillar that stops it, a ledge under a low ceiling (no room to
## climb up), a tower to fall from onto a ledge (a hard catch) and a wall-jump shaft.
##
## Built in code when it enters the tree, like the other sections (the script is the source).
## Each feature has a spawn point (a [Marker3D] under [code]Spawns[/code]) in front of it and a
## label. Lane 0 is the course's run: cling to the 1.6 m wall and top out, hang from the overhang
## and muscle up, then wall-jump up the shaft and climb out at its top.
## [codeblock]
## z \ x  0          5          10              15          20
## −4     Ledge160   Ledge220   Ledge300 (box)  OutOfReach  LowCeiling
## −11    Overhang     HangCling (6.5)     Shimmy (14.5, pillar)
## −18    Shaft        HardCatch (6, tower)
## [/codeblock]
## Heights are of the tops above the floor; the hands reach a top about 1.3–2.3 m above the
## feet (a jump adds about 1 m).

## The tops of the three plain walls, metres: caught from a standing jump, the last from a box.
const LEDGE_HEIGHTS: Array[float] = [1.6, 2.2, 3.0]
## The box in front of the 3 m wall: its top, metres.
const BOX_HEIGHT := 0.8
## A top no jump reaches, metres.
const OUT_OF_REACH_HEIGHT := 4.0
## The overhangs' tops and the thickness of their lips, metres (the wall under a lip is set
## back by [constant OVERHANG_DEPTH], beyond the feet's reach).
const OVERHANG_HEIGHT := 2.6
const HANG_CLING_HEIGHT := 2.4
const LIP_THICKNESS := 1.2
const OVERHANG_DEPTH := 1.5
## The shimmy ledge's top and length, metres; the pillar stands on its face near the right end.
const SHIMMY_HEIGHT := 2.0
const SHIMMY_LENGTH := 7.0
## The ledge under the low ceiling: its top, and the room between the top and the ceiling
## (crouching needs about 1.2 m), metres.
const CEILING_LEDGE_HEIGHT := 1.8
const CEILING_ROOM := 0.8
## The hard catch: the tower fallen from, the gap to the wall and the wall's top, metres.
const TOWER_HEIGHT := 6.0
const TOWER_GAP := 3.1
const HARD_CATCH_HEIGHT := 3.2
## The wall-jump shaft: how deep, how far apart its walls' inner faces are and how long they
## are, metres.
const SHAFT_DEPTH := 6.0
const SHAFT_WIDTH := 1.7
const SHAFT_LENGTH := 3.0
## Where each row of features starts along −Z, metres.
const ROWS: Array[float] = [-4.0, -11.0, -18.0]
## How far in front of a feature's face its spawn point is, metres.
const RUN_UP := 3.0

const _WALL_COLOR := Color(0.5, 0.52, 0.58)
const _LEDGE_COLOR := Color(0.62, 0.55, 0.45)
const _STOP_COLOR := Color(0.8, 0.3, 0.2)

## Whether the section brings its own floor (off when the course has one).
@export var with_floor := false:
	set(value):
		with_floor = value
		if is_inside_tree():
			rebuild()


func _build() -> void:
	if with_floor:
		CourseGeometry.flat_floor(_geometry, Vector2(34.0, 34.0), 0.0, Vector2(10.0, -9.0))
	_build_wall("Ledge160", Vector3(0.0, 0.0, ROWS[0]), LEDGE_HEIGHTS[0], 3.0)
	_build_wall("Ledge220", Vector3(5.0, 0.0, ROWS[0]), LEDGE_HEIGHTS[1], 3.0)
	_build_box_wall(Vector3(10.0, 0.0, ROWS[0]))
	_build_wall("OutOfReach", Vector3(15.0, 0.0, ROWS[0]), OUT_OF_REACH_HEIGHT, 3.0)
	_build_low_ceiling(Vector3(20.0, 0.0, ROWS[0]))
	_build_overhang("Overhang", Vector3(0.0, 0.0, ROWS[1]), OVERHANG_HEIGHT, 3.0)
	_build_hang_cling(Vector3(6.5, 0.0, ROWS[1]))
	_build_shimmy(Vector3(14.5, 0.0, ROWS[1]))
	_build_shaft(Vector3(0.0, 0.0, ROWS[2]))
	_build_hard_catch(Vector3(6.0, 0.0, ROWS[2]))


## The top surface's height of feature [param feature] above the floor, metres (0 for an
## unknown one).
static func ledge_height(feature: String) -> float:
	match feature:
		"Ledge160":
			return LEDGE_HEIGHTS[0]
		"Ledge220":
			return LEDGE_HEIGHTS[1]
		"Ledge300":
			return LEDGE_HEIGHTS[2]
		"OutOfReach":
			return OUT_OF_REACH_HEIGHT
		"Overhang":
			return OVERHANG_HEIGHT
		"HangCling":
			return HANG_CLING_HEIGHT
		"Shimmy":
			return SHIMMY_HEIGHT
		"LowCeiling":
			return CEILING_LEDGE_HEIGHT
		"HardCatch":
			return HARD_CATCH_HEIGHT
		"Shaft":
			return SHAFT_DEPTH
	return 0.0


## Adds the spawn point [param feature] [constant RUN_UP] in front of [param face] and its label
## [param text] over the feature, [param top] high (out of the way of a run at it).
func _add_feature_at(feature: String, text: String, face: Vector3, top: float) -> void:
	add_feature(feature, text, face + Vector3(0.0, 0.0, RUN_UP), Vector3(0.0, top + 0.6, -RUN_UP))


## The scripted input that climbs the wall-jump shaft from its middle, facing into it (steps of
## [code]tools/tour.gd[/code]; the course's run and tutorial 10 play them): turn to face the
## right wall, jump at it and press jump at it, up the left wall, jump off it back to the right
## wall, whose top comes into reach on the way up and is caught (rising: a gentle catch, it
## clings), then W held climbs out onto it. With a [param picture] path, a shot of the first
## wall jump is saved there.
static func shaft_climb_steps(picture: String = "") -> Array[Dictionary]:
	var steps: Array[Dictionary] = [
		{"hold": ["look_right"], "frames": 31},
		{"wait": 15},
		# Jump held (a whole jump) until just before the wall jump's press.
		{"hold": ["move_forward", "jump"], "frames": 10},
		{"hold": ["move_forward"], "frames": 1},
		{"hold": ["jump"], "frames": 1},
		# The view turns up the shaft (the camera's pitch only: the moves follow the body).
		{"hold": ["look_up"], "frames": 8},
	]
	if not picture.is_empty():
		steps.append({"shot": "wall_jumping", "picture": picture})
	var rest: Array[Dictionary] = [
		{"wait": 32},
		{"hold": ["jump"], "frames": 1},
		{"wait": 75},
		{"hold": ["move_forward"], "frames": 40},
		{"wait": 50},
	]
	steps.append_array(rest)
	return steps


## A solid block whose face is at [param face] (its middle, on the floor) and whose top is
## [param height] high, [param width] wide and [param depth] deep behind the face.
func _block(
	face: Vector3,
	height: float,
	width: float,
	depth: float,
	color: Color,
	block_name: String,
	bottom: float = 0.0
) -> StaticBody3D:
	var size := Vector3(width, height - bottom, depth)
	var center := face + Vector3(0.0, (height + bottom) * 0.5, -depth * 0.5)
	return CourseGeometry.box(
		_geometry, size, Transform3D(Basis.IDENTITY, center), color, block_name
	)


## A plain wall with its top [param height] high (2.5 m deep: there is room to stand on it).
func _build_wall(feature: String, face: Vector3, height: float, width: float) -> void:
	_block(face, height, width, 2.5, _WALL_COLOR, feature)
	var text := "%.1f m: jump, catch, W + Space climbs" % height
	if height > 3.3:
		text = "%.1f m: out of reach" % height
	_add_feature_at(feature, text, face, height)


## An overhang: a lip [constant LIP_THICKNESS] thick whose top is [param height] high, the wall
## under it set back [constant OVERHANG_DEPTH] (nothing for the feet to brace on).
func _build_overhang(feature: String, face: Vector3, height: float, width: float) -> void:
	_block(face, height, width, 2.5, _LEDGE_COLOR, feature + "Lip", height - LIP_THICKNESS)
	_block(
		face + Vector3(0.0, 0.0, -OVERHANG_DEPTH),
		height - LIP_THICKNESS,
		width,
		2.5 - OVERHANG_DEPTH,
		_WALL_COLOR,
		feature + "Wall"
	)
	_add_feature_at(feature, "overhang %.1f m: hang, muscle up" % height, face, height)


## The 3 m wall with a box in front of its left half to jump from.
func _build_box_wall(face: Vector3) -> void:
	_block(face, LEDGE_HEIGHTS[2], 3.0, 2.5, _WALL_COLOR, "Ledge300")
	var box_face := face + Vector3(-0.8, 0.0, 1.2)
	_block(box_face, BOX_HEIGHT, 1.2, 1.2, _LEDGE_COLOR, "Ledge300Box")
	add_feature("Ledge300", "3.0 m: from the box", box_face + Vector3(0.0, 0.0, RUN_UP - 1.0))


## One ledge [constant HANG_CLING_HEIGHT] high and 6 m wide: its left half is a wall down to
## the floor (Clinging), its right half an overhang (Hanging).
func _build_hang_cling(face: Vector3) -> void:
	_block(face + Vector3(-1.5, 0.0, 0.0), HANG_CLING_HEIGHT, 3.0, 2.5, _WALL_COLOR, "ClingWall")
	var lip_bottom := HANG_CLING_HEIGHT - LIP_THICKNESS
	_block(
		face + Vector3(1.5, 0.0, 0.0),
		HANG_CLING_HEIGHT,
		3.0,
		2.5,
		_LEDGE_COLOR,
		"HangLip",
		lip_bottom
	)
	_block(
		face + Vector3(1.5, 0.0, -OVERHANG_DEPTH),
		lip_bottom,
		3.0,
		2.5 - OVERHANG_DEPTH,
		_WALL_COLOR,
		"HangWall"
	)
	_add_feature_at("HangCling", "cling (left) · hang (right)", face, HANG_CLING_HEIGHT)
	add_spawn("Cling", face + Vector3(-1.5, 0.0, RUN_UP))
	add_spawn("Hang", face + Vector3(1.5, 0.0, RUN_UP))


## A ledge [constant SHIMMY_LENGTH] long to shimmy along, with a pillar standing out of its face
## 1 m from the right end (the shimmy stops at it) and the plain end on the left.
func _build_shimmy(face: Vector3) -> void:
	_block(face, SHIMMY_HEIGHT, SHIMMY_LENGTH, 2.5, _WALL_COLOR, "Shimmy")
	var pillar_x := SHIMMY_LENGTH * 0.5 - 1.0
	_block(face + Vector3(pillar_x, 0.0, 0.5), SHIMMY_HEIGHT + 1.0, 0.5, 0.5, _STOP_COLOR, "Pillar")
	add_feature("Shimmy", "shimmy: A / D along the edge", face + Vector3(-1.0, 0.0, RUN_UP))


## A ledge [constant CEILING_LEDGE_HEIGHT] high with a ceiling [constant CEILING_ROOM] over its
## top, set back 0.4 m from the edge (room for the hands, none to climb up).
func _build_low_ceiling(face: Vector3) -> void:
	_block(face, CEILING_LEDGE_HEIGHT, 3.0, 2.5, _WALL_COLOR, "LowCeiling")
	var ceiling_bottom := CEILING_LEDGE_HEIGHT + CEILING_ROOM
	_block(
		face + Vector3(0.0, 0.0, -0.4),
		ceiling_bottom + CourseGeometry.SLAB_THICKNESS,
		3.4,
		2.1,
		_STOP_COLOR,
		"LowCeilingSlab",
		ceiling_bottom
	)
	_block(face + Vector3(0.0, 0.0, -2.1), ceiling_bottom, 3.4, 0.4, _STOP_COLOR, "LowCeilingBack")
	var text := "ceiling %.1f m over the top: no climb" % CEILING_ROOM
	_add_feature_at("LowCeiling", text, face, ceiling_bottom + CourseGeometry.SLAB_THICKNESS)


## A tower [constant TOWER_HEIGHT] high and, [constant TOWER_GAP] beyond it, a wall to catch
## while falling fast (a hard catch swings: HangingRecovering).
func _build_hard_catch(face: Vector3) -> void:
	_block(face + Vector3(0.0, 0.0, 2.5), TOWER_HEIGHT, 3.0, 2.5, _WALL_COLOR, "Tower")
	_block(
		face + Vector3(0.0, 0.0, -TOWER_GAP), HARD_CATCH_HEIGHT, 3.0, 2.0, _LEDGE_COLOR, "HardCatch"
	)
	add_feature("HardCatch", "walk off: a hard catch", face + Vector3(0.0, TOWER_HEIGHT, 1.8))


## The wall-jump shaft: two walls [constant SHAFT_DEPTH] high facing each other
## [constant SHAFT_WIDTH] apart (open towards +Z), a back wall between them; their tops are the
## ledge at the top.
func _build_shaft(face: Vector3) -> void:
	var half := SHAFT_WIDTH * 0.5 + 0.5
	for side: float in [-1.0, 1.0]:
		var wall := _block(
			face + Vector3(side * half, 0.0, 0.0),
			SHAFT_DEPTH,
			1.0,
			SHAFT_LENGTH,
			_WALL_COLOR,
			"ShaftWall"
		)
		wall.name = "ShaftLeft" if side < 0.0 else "ShaftRight"
	_block(
		face + Vector3(0.0, 0.0, -SHAFT_LENGTH),
		SHAFT_DEPTH,
		SHAFT_WIDTH + 2.0,
		1.5,
		_WALL_COLOR,
		"ShaftBack"
	)
	_add_feature_at(
		"Shaft", "wall-jump shaft %.0f m: Space at a wall" % SHAFT_DEPTH, face, SHAFT_DEPTH
	)
