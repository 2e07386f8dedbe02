@tool
extends CourseSection
## The test course: every kind of ground the parkour states must handle, side by side in lanes
## that run forward (−Z) from a start line at z = 0.
##
## Built in code when the scene enters the tree (also in the editor, where the blocks are not
## saved: the script is the source). Each feature has a spawn point, a [Marker3D] under
## [code]Spawns[/code] named after it, standing on the ground just before it, and a label.
## [codeblock]
## x   −15  −12   −9   −6   −3    0    3     6     9      12      16   20   24
##     10°  20°  35°  50°  steps open stairs beam rubble ceiling drop1 drop3 drop6
## [/codeblock]
## Everything is on the [code]world[/code] physics layer (layer 1).

## The slopes' angles, in degrees.
const SLOPE_ANGLES: Array[float] = [10.0, 20.0, 35.0, 50.0]
## The single steps' heights, in metres.
const STEP_HEIGHTS: Array[float] = [0.1, 0.2, 0.3]
## The drop platforms' heights, in metres.
const DROP_HEIGHTS: Array[float] = [1.0, 3.0, 6.0]
## The low passage's clearance, in metres.
const CEILING_CLEARANCE := 1.2
## The beam's width and the height of its top, in metres.
const BEAM_WIDTH := 0.15
const BEAM_HEIGHT := 0.6
## Where the features start along −Z.
const FEATURE_Z := -3.0

## The seed of the rubble's layout (the same rubble on every run).
@export var rubble_seed := 7:
	set(value):
		rubble_seed = value
		if is_inside_tree():
			rebuild()


func _build() -> void:
	CourseGeometry.flat_floor(_geometry, Vector2(80.0, 80.0))
	add_spawn("Start", Vector3.ZERO)
	_build_slopes()
	_build_steps()
	_build_stairs()
	_build_beam()
	_build_rubble()
	_build_ceiling()
	_build_drops()


## The scripted tour of `make play` / `tools/tour.gd`: one overview picture.
func tour_steps() -> Array[Dictionary]:
	return [{"wait": 5}, {"shot": "overview"}]


func _build_slopes() -> void:
	for i in SLOPE_ANGLES.size():
		var angle := SLOPE_ANGLES[i]
		var x := -15.0 + 3.0 * i
		CourseGeometry.slope(_geometry, angle, Vector3(x, 0.0, FEATURE_Z), 7.0, 2.5)
		add_feature("Slope%d" % roundi(angle), "%d°" % roundi(angle), Vector3(x, 0.0, -1.0))


func _build_steps() -> void:
	for i in STEP_HEIGHTS.size():
		var height := STEP_HEIGHTS[i]
		var z := FEATURE_Z - 0.5 - 3.0 * i
		CourseGeometry.step(_geometry, height, Vector3(-3.0, 0.0, z), Vector2(2.0, 1.0))
		var label := "Step%dcm" % roundi(height * 100.0)
		add_feature(label, "%d cm" % roundi(height * 100.0), Vector3(-3.0, 0.0, z + 1.5))


func _build_stairs() -> void:
	var count := 8
	var rise := 0.18
	var run := 0.3
	CourseGeometry.staircase(_geometry, Vector3(3.0, 0.0, FEATURE_Z), count, rise, run, 2.0)
	var top := rise * count
	var landing_z := FEATURE_Z - run * count - 1.5
	CourseGeometry.step(_geometry, top, Vector3(3.0, 0.0, landing_z), Vector2(2.0, 3.0))
	add_feature("Staircase", "stairs", Vector3(3.0, 0.0, -1.0))


func _build_beam() -> void:
	var length := 8.0
	var center := Vector3(6.0, BEAM_HEIGHT - BEAM_WIDTH * 0.5, FEATURE_Z - length * 0.5)
	(
		CourseGeometry
		. box(
			_geometry,
			Vector3(BEAM_WIDTH, BEAM_WIDTH, length),
			Transform3D(Basis.IDENTITY, center),
			Color(0.7, 0.6, 0.35),
			"Beam",
		)
	)
	for z: float in [FEATURE_Z - 0.5, FEATURE_Z - length + 0.5]:
		var post_height := BEAM_HEIGHT - BEAM_WIDTH
		CourseGeometry.step(_geometry, post_height, Vector3(6.0, 0.0, z), Vector2(0.1, 0.1))
	CourseGeometry.step(_geometry, BEAM_HEIGHT, Vector3(6.0, 0.0, FEATURE_Z + 0.5))
	add_feature("Beam", "beam", Vector3(6.0, BEAM_HEIGHT, FEATURE_Z + 0.5))


func _build_rubble() -> void:
	var random := RandomNumberGenerator.new()
	random.seed = rubble_seed
	var rubble := Node3D.new()
	rubble.name = "Rubble"
	_geometry.add_child(rubble)
	for i in 40:
		var size := Vector3(
			random.randf_range(0.2, 0.6),
			random.randf_range(0.05, 0.25),
			random.randf_range(0.2, 0.6)
		)
		var at := Vector3(
			9.0 + random.randf_range(-1.2, 1.2),
			size.y * 0.3,
			FEATURE_Z - random.randf_range(0.0, 6.0)
		)
		var basis := Basis.from_euler(
			Vector3(
				random.randf_range(-0.2, 0.2),
				random.randf_range(-PI, PI),
				random.randf_range(-0.2, 0.2)
			)
		)
		CourseGeometry.box(
			rubble, size, Transform3D(basis, at), Color(0.5, 0.47, 0.42), "Stone%d" % i
		)
	add_feature("Rubble", "rubble", Vector3(9.0, 0.0, -1.0))


func _build_ceiling() -> void:
	var length := 6.0
	var base := Vector3(12.0, 0.0, FEATURE_Z - length * 0.5)
	CourseGeometry.ceiling(_geometry, CEILING_CLEARANCE, base, Vector2(3.0, length))
	for side: float in [-1.75, 1.75]:
		var wall_size := Vector2(0.5, length)
		CourseGeometry.step(_geometry, CEILING_CLEARANCE, base + Vector3(side, 0.0, 0.0), wall_size)
	add_feature("LowCeiling", "1.2 m", Vector3(12.0, 0.0, -1.0))


func _build_drops() -> void:
	for i in DROP_HEIGHTS.size():
		var height := DROP_HEIGHTS[i]
		var x := 16.0 + 4.0 * i
		var base := Vector3(x, 0.0, FEATURE_Z - 1.5)
		var tower := CourseGeometry.step(_geometry, height, base, Vector2(3.0, 3.0))
		tower.name = "Drop%dm" % roundi(height)
		add_feature("Drop%d" % roundi(height), "%d m" % roundi(height), base + Vector3.UP * height)
