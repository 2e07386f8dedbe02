extends ProjectTest
## The test course has what it promises: slopes at their angles, steps at their heights, the low
## passage's clearance, the drops, all on the world layer, and a player finds its feet on it.

const SCENE := "res://scenes/levels/test_course.tscn"

var course: Node3D
var player: UltraPlayer


func before_each() -> void:
	super()
	course = add_scene(SCENE) as Node3D
	player = LevelBuilder.make_player()
	player.position = Vector3(0, 0, 5)
	course.add_child(player)
	await step_physics(2)


func _spawn(feature: String) -> Vector3:
	return course.call(&"spawn_point", feature) as Vector3


func _down(at: Vector3) -> UltraCastRecord:
	return player.ray_cast(at + Vector3.UP * 10.0, at + Vector3.DOWN * 1.0, false, true, "probe")


func test_every_feature_has_a_spawn_point() -> void:
	var names := course.call(&"spawn_names") as PackedStringArray
	for feature: String in [
		"Start",
		"Slope10",
		"Slope20",
		"Slope35",
		"Slope50",
		"Step10cm",
		"Step20cm",
		"Step30cm",
		"Staircase",
		"Beam",
		"Rubble",
		"LowCeiling",
		"Drop1",
		"Drop3",
		"Drop6"
	]:
		assert_has(names, feature)


func test_slopes_have_their_angles() -> void:
	for angle: float in [10.0, 20.0, 35.0, 50.0]:
		var on_slope := _spawn("Slope%d" % roundi(angle)) + Vector3(0, 0, -4.0)
		var hit := _down(on_slope)
		assert_true(hit.hit)
		assert_almost_eq(
			rad_to_deg(hit.normal.angle_to(Vector3.UP)), angle, 0.1, "slope %d°" % angle
		)


func test_steps_have_their_heights() -> void:
	for cm: int in [10, 20, 30]:
		var hit := _down(_spawn("Step%dcm" % cm) + Vector3(0, 0, -1.5))
		assert_almost_eq(hit.point.y, cm / 100.0, 1e-3, "step %d cm" % cm)


func test_staircase_climbs() -> void:
	var base := _spawn("Staircase")
	var heights: Array[float] = []
	for i in 8:
		heights.append(_down(base + Vector3(0, 0, -2.0 - 0.3 * i - 0.15)).point.y)
	for i in 8:
		assert_almost_eq(heights[i], 0.18 * (i + 1), 1e-3, "stair %d" % i)


func test_low_ceiling_leaves_1_2_m() -> void:
	var under := _spawn("LowCeiling") + Vector3(0, 0.1, -4.0)
	var up := player.ray_cast(under, under + Vector3.UP * 3.0)
	assert_true(up.hit)
	assert_almost_eq(up.point.y, 1.2, 1e-3)


func test_drops_and_the_beam_are_at_their_heights() -> void:
	for metres: int in [1, 3, 6]:
		var top := _down(_spawn("Drop%d" % metres))
		assert_almost_eq(top.point.y, float(metres), 1e-3, "drop %d m" % metres)
		var below := _down(_spawn("Drop%d" % metres) + Vector3(0, -metres, 2.5))
		assert_almost_eq(below.point.y, 0.0, 1e-3, "the ground after the edge")
	var beam := _down(_spawn("Beam") + Vector3(0, 0, -3.0))
	assert_almost_eq(beam.point.y, 0.6, 1e-3, "on the beam")
	var beside := _down(_spawn("Beam") + Vector3(0.2, 0, -3.0))
	assert_almost_eq(beside.point.y, 0.0, 1e-3, "20 cm beside it is the ground")


func test_rubble_is_uneven() -> void:
	var base := _spawn("Rubble")
	var heights: Array[float] = []
	for i in 30:
		heights.append(_down(base + Vector3(-1.0 + 0.07 * i, 0, -4.0)).point.y)
	assert_gt(heights.max() as float, 0.05, "stones stick out")
	assert_almost_eq(heights.min() as float, 0.0, 1e-3, "with ground between")


func test_all_geometry_is_on_the_world_layer() -> void:
	var bodies := course.find_children("*", "StaticBody3D", true, false)
	assert_gt(bodies.size(), 40)
	for node in bodies:
		assert_eq((node as StaticBody3D).collision_layer, 1, str(node.name))


func test_a_player_on_the_20_degree_slope_finds_a_pair() -> void:
	var at := _spawn("Slope20") + Vector3(0, 0, -3.0)
	at.y = _down(at).point.y
	player.global_position = at
	var matrix := player.floor_matrix(0.4, 0.5, -0.5)
	assert_true(matrix.can_stand, str(matrix))
	assert_ne(matrix.left_cell, matrix.right_cell, "a pair, not the centre alone")
	assert_almost_eq(matrix.body_y, at.y, 0.01)


func test_a_player_on_the_50_degree_slope_cannot_stand() -> void:
	var at := _spawn("Slope50") + Vector3(0, 0, -3.0)
	at.y = _down(at).point.y
	player.global_position = at
	assert_false(player.floor_matrix(0.4, 0.5, -0.5).can_stand, "50° is steeper than 45°")
