extends RefCounted
## Where the feet can stand: 9 vertical rays around the body and the thesis' choice of a pair of
## cells for the feet (state Default, [3.2.1]).
##
## The cells form a 3 × 3 matrix in the body's space, index [code]x + 3 · z[/code] with x and z in
## 0..2 (x: left → right, z: front → back). The centre (index 4) is under the body; the other 8
## lie on a circle of radius [code]stance_width / 2[/code], one every 45°:
## [codeblock]
##        front (−z)
##    0 ── 1 ── 2        0 and 8, 2 and 6: the diagonal pairs (preferred)
##    3 ── 4 ── 5        3 and 5, 1 and 7: the orthogonal pairs
##    6 ── 7 ── 8        4: the centre
##        back (+z)
## [/codeblock]
## A cell is kept if its ray hit and the normal is within [member max_floor_angle] (45°) of up.
## The body can stand if an opposite pair or the centre is kept; the choice prefers the diagonal
## pairs (in [constant PAIR_PREFERENCE] order), then the orthogonal ones, then the centre. With a
## pair, [member body_y] is the mean of the two feet's floor heights and
## [member core_y_offset_adjustment] = min(foot y) − body y (≤ 0), fed to the uneven-ground
## transformers so the core drops to reach the lower foot.
## [br][br]The choice is pure ([method choose]); [method cast] makes the 9 rays with a player.

## What the choice found.
enum Choice {
	NONE,  ## No pair and no centre: the body cannot stand (→ Falling).
	CENTRE,  ## Only the centre cell: both feet under the body.
	DIAGONAL_PAIR,  ## A pair of cells at 45° to the body's axes.
	ORTHOGONAL_PAIR,  ## A pair of cells on the body's axes (left/right or front/back).
}

const UltraFloorMatrix := preload("res://addons/ultraversal/casts/ultra_floor_matrix.gd")

## The choices' names, by choice (for the debug text).
const CHOICE_NAMES: PackedStringArray = ["NONE", "CENTRE", "DIAGONAL_PAIR", "ORTHOGONAL_PAIR"]
## The index of the centre cell.
const CENTRE := 4
## The opposite pairs in order of preference: the two diagonals, then left/right, then front/back.
## Each pair is (left foot cell, right foot cell): the first cell has the smaller x, or for the
## front/back pair, is the front one.
const PAIR_PREFERENCE: Array[Vector2i] = [
	Vector2i(0, 8), Vector2i(6, 2), Vector2i(3, 5), Vector2i(1, 7)
]
## The default steepest floor a cell accepts: 45°.
const DEFAULT_MAX_FLOOR_ANGLE := PI / 4.0

# Prefix → its 9 ray ids; each cell's offset direction (cell_offset(i, 2.0)).
static var _ids_by_prefix: Dictionary = {}
static var _unit_offsets: PackedVector3Array = PackedVector3Array()

## The 9 casts, by cell index.
var cells: Array[UltraCastRecord] = []
## Which cells are usable floor (hit and not too steep), by cell index.
var valid: Array[bool] = []
## The steepest floor a cell accepted, in radians.
var max_floor_angle := DEFAULT_MAX_FLOOR_ANGLE
## What was chosen.
var choice := Choice.NONE
## The left foot's cell ([constant CENTRE] for a centre choice, −1 for none).
var left_cell := -1
## The right foot's cell ([constant CENTRE] for a centre choice, −1 for none).
var right_cell := -1
## The body's floor height: the mean of the two feet's floor heights (the centre's for a centre
## choice; NAN when it cannot stand).
var body_y := NAN
## min(foot y) − body y: how far the core drops to reach the lower foot (0 for a centre choice).
var core_y_offset_adjustment := 0.0

## Whether the body can stand here.
var can_stand: bool:
	get:
		return choice != Choice.NONE
## The left foot's floor point (global; zero when it cannot stand).
var left_foot: Vector3:
	get:
		return cells[left_cell].point if left_cell >= 0 else Vector3.ZERO
## The right foot's floor point (global; zero when it cannot stand).
var right_foot: Vector3:
	get:
		return cells[right_cell].point if right_cell >= 0 else Vector3.ZERO


## Chooses the feet's cells from the 9 casts [param cell_casts] (by cell index; missing entries
## count as misses). Pure: no physics, only the records' hit, point and normal.
static func choose(
	cell_casts: Array[UltraCastRecord], floor_angle: float = DEFAULT_MAX_FLOOR_ANGLE
) -> UltraFloorMatrix:
	var matrix := UltraFloorMatrix.new()
	matrix.max_floor_angle = floor_angle
	matrix.cells.resize(9)
	matrix.valid.resize(9)
	var count := cell_casts.size()
	for i in 9:
		var cast: UltraCastRecord = cell_casts[i] if i < count else null
		if cast == null:
			cast = UltraCastRecord.miss()
		matrix.cells[i] = cast
		# is_floor(cast, floor_angle), written out: nine cells every frame of a standing player.
		matrix.valid[i] = (
			cast.hit
			and not cast.inside
			and not cast.normal.is_zero_approx()
			and cast.normal.angle_to(Vector3.UP) <= floor_angle
		)
	for pair in PAIR_PREFERENCE:
		if matrix.valid[pair.x] and matrix.valid[pair.y]:
			matrix.choice = Choice.DIAGONAL_PAIR if is_diagonal(pair.x) else Choice.ORTHOGONAL_PAIR
			matrix.left_cell = pair.x
			matrix.right_cell = pair.y
			var left_y := matrix.cells[pair.x].point.y
			var right_y := matrix.cells[pair.y].point.y
			matrix.body_y = (left_y + right_y) * 0.5
			matrix.core_y_offset_adjustment = minf(left_y, right_y) - matrix.body_y
			return matrix
	if matrix.valid[CENTRE]:
		matrix.choice = Choice.CENTRE
		matrix.left_cell = CENTRE
		matrix.right_cell = CENTRE
		matrix.body_y = matrix.cells[CENTRE].point.y
	return matrix


## Whether [param cast] is usable floor: it hit a surface (not from inside) within
## [param floor_angle] radians of up.
static func is_floor(cast: UltraCastRecord, floor_angle: float = DEFAULT_MAX_FLOOR_ANGLE) -> bool:
	return cast != null and cast.hit and not cast.inside and cast.is_within_steepness(floor_angle)


## Whether cell [param index] is a corner of the matrix (on a diagonal of the body).
static func is_diagonal(index: int) -> bool:
	return index in [0, 2, 6, 8]


## Cell [param index]'s horizontal offset from the body in the body's space: zero for the centre,
## else on the circle of radius [param stance_width] / 2 (x right, −z forward).
static func cell_offset(index: int, stance_width: float) -> Vector3:
	var grid := Vector3(index % 3 - 1, 0.0, floori(index / 3.0) - 1)
	if grid.is_zero_approx():
		return Vector3.ZERO
	return grid.normalized() * stance_width * 0.5


## The 9 rays in global space: from [param from_y] to [param to_y] metres above the body's origin
## (negative: below), at each cell's offset rotated by [param body_transform]'s basis.
## Returns pairs [code][from, to][/code] by cell index.
static func ray_segments(
	body_transform: Transform3D, stance_width: float, from_y: float, to_y: float
) -> Array[PackedVector3Array]:
	var segments: Array[PackedVector3Array] = []
	for i in 9:
		var local := cell_offset(i, stance_width)
		var from := body_transform * (local + Vector3.UP * from_y)
		var to := body_transform * (local + Vector3.UP * to_y)
		segments.append(PackedVector3Array([from, to]))
	return segments


## The box (in the body's frame, the body's origin at zero) that holds every ray of
## [method ray_segments] whatever the body's yaw, [param margin] metres larger on each side:
## where nothing overlaps it, none of the rays can hit.
static func bounds(stance_width: float, from_y: float, to_y: float, margin: float = 0.01) -> AABB:
	var half := absf(stance_width) * 0.5 + margin
	var low := minf(from_y, to_y) - margin
	var high := maxf(from_y, to_y) + margin
	return AABB(Vector3(-half, low, -half), Vector3(half * 2.0, high - low, half * 2.0))


## Casts the 9 rays with [param player] (recorded as [code]"<id_prefix>/<cell>"[/code]) and
## chooses. The rays run from [param from_y] to [param to_y] metres relative to the body.
static func cast(
	player: UltraPlayer,
	stance_width: float,
	from_y: float,
	to_y: float,
	floor_angle: float = DEFAULT_MAX_FLOOR_ANGLE,
	id_prefix: String = "floor_matrix"
) -> UltraFloorMatrix:
	# The rays of ray_segments(), without its arrays; the ids are made once per prefix.
	var ids := _ids_for(id_prefix)
	if _unit_offsets.is_empty():
		for i in 9:
			var grid := Vector3(i % 3 - 1, 0.0, floori(i / 3.0) - 1)
			_unit_offsets.append(Vector3.ZERO if grid.is_zero_approx() else grid.normalized())
	var frame := player.body_transform
	var casts: Array[UltraCastRecord] = []
	casts.resize(9)
	for i in 9:
		var local := _unit_offsets[i] * stance_width * 0.5
		casts[i] = player.ray_cast(
			frame * (local + Vector3.UP * from_y),
			frame * (local + Vector3.UP * to_y),
			false,
			true,
			ids[i]
		)
	return choose(casts, floor_angle)


## The 9 ray ids [code]"<id_prefix>/<cell>"[/code], formatted once per prefix.
static func _ids_for(id_prefix: String) -> PackedStringArray:
	var known: Variant = _ids_by_prefix.get(id_prefix)
	if known != null:
		return known
	var ids := PackedStringArray()
	for i in 9:
		ids.append("%s/%d" % [id_prefix, i])
	_ids_by_prefix[id_prefix] = ids
	return ids


func _to_string() -> String:
	return (
		"<FloorMatrix %s cells %d,%d y %.3f adj %.3f>"
		% [CHOICE_NAMES[choice], left_cell, right_cell, body_y, core_y_offset_adjustment]
	)
