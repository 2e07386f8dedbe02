extends ProjectTest
## FloorMatrix [3.2.1]: the pure choice of the feet's cells, its numbers, the ring geometry,
## and the matrix on a real 20° slope.

const UltraFloorMatrix := preload("res://addons/ultraversal/casts/ultra_floor_matrix.gd")
const FLAT := Vector3.UP


## 9 cells: [param hits] maps a cell index to the floor height under it (flat normal).
func _cells(hits: Dictionary, normals: Dictionary = {}) -> Array[UltraCastRecord]:
	var cells: Array[UltraCastRecord] = []
	for i in 9:
		if hits.has(i):
			var y: float = hits[i]
			var normal: Vector3 = normals.get(i, FLAT)
			var offset := UltraFloorMatrix.cell_offset(i, 0.4)
			cells.append(UltraCastRecord.floor_hit(Vector3(offset.x, y, offset.z), normal))
		else:
			cells.append(UltraCastRecord.miss())
	return cells


func test_centre_alone_stands_on_the_centre() -> void:
	var matrix := UltraFloorMatrix.choose(_cells({4: 0.25}))
	assert_true(matrix.can_stand)
	assert_eq(matrix.choice, UltraFloorMatrix.Choice.CENTRE)
	assert_eq([matrix.left_cell, matrix.right_cell], [4, 4])
	assert_almost_eq(matrix.body_y, 0.25, 1e-6)
	assert_eq(matrix.core_y_offset_adjustment, 0.0)


func test_diagonal_pair_is_preferred_over_orthogonal_pairs_and_the_centre() -> void:
	var all := {}
	for i in 9:
		all[i] = 0.0
	var matrix := UltraFloorMatrix.choose(_cells(all))
	assert_eq(matrix.choice, UltraFloorMatrix.Choice.DIAGONAL_PAIR)
	assert_eq([matrix.left_cell, matrix.right_cell], [0, 8], "front-left and back-right")


func test_second_diagonal_when_the_first_is_broken() -> void:
	var matrix := UltraFloorMatrix.choose(_cells({2: 0.0, 6: 0.0, 3: 0.0, 5: 0.0, 0: 0.0}))
	assert_eq(matrix.choice, UltraFloorMatrix.Choice.DIAGONAL_PAIR)
	assert_eq([matrix.left_cell, matrix.right_cell], [6, 2], "left foot back-left")


func test_orthogonal_pair_without_a_diagonal() -> void:
	var matrix := UltraFloorMatrix.choose(_cells({3: 0.0, 5: 0.0, 4: 0.0, 0: 0.0}))
	assert_eq(matrix.choice, UltraFloorMatrix.Choice.ORTHOGONAL_PAIR)
	assert_eq([matrix.left_cell, matrix.right_cell], [3, 5])
	var front_back := UltraFloorMatrix.choose(_cells({1: 0.0, 7: 0.0}))
	assert_eq([front_back.left_cell, front_back.right_cell], [1, 7])


func test_pair_is_chosen_over_the_centre() -> void:
	var matrix := UltraFloorMatrix.choose(_cells({4: 0.5, 1: 0.0, 7: 0.0}))
	assert_eq(matrix.choice, UltraFloorMatrix.Choice.ORTHOGONAL_PAIR)


func test_steep_normals_are_rejected() -> void:
	var steep := Vector3(sin(deg_to_rad(50.0)), cos(deg_to_rad(50.0)), 0.0)
	var gentle := Vector3(sin(deg_to_rad(40.0)), cos(deg_to_rad(40.0)), 0.0)
	var matrix := UltraFloorMatrix.choose(
		_cells({0: 0.0, 8: 0.0, 3: 0.0, 5: 0.0}, {0: steep, 3: gentle, 5: gentle})
	)
	assert_false(matrix.valid[0], "50° is too steep")
	assert_true(matrix.valid[3], "40° is floor")
	assert_eq(matrix.choice, UltraFloorMatrix.Choice.ORTHOGONAL_PAIR, "the diagonal lost a cell")
	var none := UltraFloorMatrix.choose(_cells({4: 0.0}, {4: steep}))
	assert_false(none.can_stand, "a steep centre alone is no floor")
	var custom := UltraFloorMatrix.choose(_cells({4: 0.0}, {4: gentle}), deg_to_rad(30.0))
	assert_false(custom.can_stand, "a stricter max angle rejects 40°")


func test_no_pair_and_no_centre_cannot_stand() -> void:
	var matrix := UltraFloorMatrix.choose(_cells({0: 0.0, 1: 0.0, 2: 0.0}))
	assert_false(matrix.can_stand, "three cells on one side make no opposite pair")
	assert_eq(matrix.choice, UltraFloorMatrix.Choice.NONE)
	assert_eq([matrix.left_cell, matrix.right_cell], [-1, -1])
	assert_true(is_nan(matrix.body_y))
	assert_false(UltraFloorMatrix.choose(_cells({})).can_stand, "nothing hit")


func test_hits_from_inside_are_no_floor() -> void:
	var cells := _cells({4: 0.0})
	cells[4].inside = true
	cells[4].normal = Vector3.ZERO
	assert_false(UltraFloorMatrix.choose(cells).can_stand)


func test_body_y_is_the_feet_mean_and_the_adjustment_reaches_the_lower_foot() -> void:
	var matrix := UltraFloorMatrix.choose(_cells({0: 0.1, 8: 0.3}))
	assert_almost_eq(matrix.body_y, 0.2, 1e-6)
	assert_almost_eq(matrix.core_y_offset_adjustment, -0.1, 1e-6, "min(0.1, 0.3) − 0.2")
	assert_almost_eq(matrix.left_foot.y, 0.1, 1e-6)
	assert_almost_eq(matrix.right_foot.y, 0.3, 1e-6)
	var level := UltraFloorMatrix.choose(_cells({0: 0.4, 8: 0.4}))
	assert_almost_eq(level.core_y_offset_adjustment, 0.0, 1e-6, "level feet: no adjustment")


func test_ring_cells_lie_on_the_stance_circle() -> void:
	assert_eq(UltraFloorMatrix.cell_offset(4, 0.5), Vector3.ZERO)
	for i: int in [0, 1, 2, 3, 5, 6, 7, 8]:
		var offset := UltraFloorMatrix.cell_offset(i, 0.5)
		assert_almost_eq(offset.length(), 0.25, 1e-6, "cell %d on the circle" % i)
		assert_eq(offset.y, 0.0)
	assert_vector3_near(UltraFloorMatrix.cell_offset(3, 0.5), Vector3(-0.25, 0, 0), 1e-6, "left")
	assert_vector3_near(UltraFloorMatrix.cell_offset(1, 0.5), Vector3(0, 0, -0.25), 1e-6, "front")
	var d := 0.25 / sqrt(2.0)
	assert_vector3_near(UltraFloorMatrix.cell_offset(8, 0.5), Vector3(d, 0, d), 1e-6, "45°")


func test_ray_segments_turn_with_the_body() -> void:
	var body := Transform3D(Basis(Vector3.UP, PI / 2.0), Vector3(1, 2, 3))
	var segments := UltraFloorMatrix.ray_segments(body, 0.5, 0.5, -0.5)
	assert_eq(segments.size(), 9)
	assert_vector3_near(segments[4][0], Vector3(1, 2.5, 3), 1e-6, "centre starts above the body")
	assert_vector3_near(segments[4][1], Vector3(1, 1.5, 3), 1e-6)
	assert_vector3_near(segments[3][0], Vector3(1, 2.5, 3.25), 1e-6, "left turned by yaw 90°")


func test_on_a_20_degree_slope_the_player_finds_a_pair() -> void:
	var level := add_node(LevelBuilder.new()) as LevelBuilder
	level.add_floor()
	level.add_slope(20.0, Vector3(0, 0, 0), 8.0, 3.0)
	var player := level.add_player(Vector3(0.0, 1.5, -3.0))
	await step_physics(2)
	var height := tan(deg_to_rad(20.0)) * 3.0
	player.global_position = Vector3(0.0, height, -3.0)
	var matrix := player.floor_matrix(0.4, 0.5, -0.5)
	assert_true(matrix.can_stand, str(matrix))
	assert_eq(matrix.choice, UltraFloorMatrix.Choice.DIAGONAL_PAIR)
	assert_almost_eq(matrix.body_y, height, 0.01, "the feet's mean is the slope under the body")
	var d := 0.2 / sqrt(2.0)
	var rise := tan(deg_to_rad(20.0)) * d
	assert_almost_eq(matrix.left_foot.y, height + rise, 0.01, "front-left foot is uphill")
	assert_almost_eq(matrix.core_y_offset_adjustment, -rise, 0.01)
	for i in 9:
		assert_almost_eq(matrix.cells[i].normal.angle_to(Vector3.UP), deg_to_rad(20.0), 0.01)
	assert_eq(player.get_frame_casts().size(), 9, "9 rays recorded")
	assert_eq(player.get_frame_casts()[4].id, "floor_matrix/4")


func test_choice_names_match_the_choices() -> void:
	assert_eq(UltraFloorMatrix.CHOICE_NAMES, PackedStringArray(UltraFloorMatrix.Choice.keys()))
	assert_true(str(UltraFloorMatrix.choose([] as Array[UltraCastRecord])).contains("NONE"))


func test_the_cells_kept_are_the_ones_is_floor_accepts() -> void:
	var rng := RandomNumberGenerator.new()
	rng.seed = 7
	for round in 40:
		var casts: Array[UltraCastRecord] = []
		for i in 9:
			var normal := Vector3(rng.randf_range(-1, 1), rng.randf_range(-0.2, 1), 0.0)
			if rng.randf() < 0.1:
				normal = Vector3.ZERO
			var cast := UltraCastRecord.ray(
				"", Vector3.UP, Vector3.DOWN, rng.randf() < 0.8, Vector3.ZERO, normal.normalized()
			)
			cast.inside = rng.randf() < 0.1
			casts.append(cast)
		var angle := rng.randf_range(0.1, 1.4)
		var matrix := UltraFloorMatrix.choose(casts, angle)
		for i in 9:
			assert_eq(matrix.valid[i], UltraFloorMatrix.is_floor(casts[i], angle), "cell %d" % i)


func test_bounds_hold_every_ray_whatever_the_yaw() -> void:
	var box := UltraFloorMatrix.bounds(0.3, 0.3, -0.4)
	assert_true(box.size.is_equal_approx(Vector3(0.32, 0.72, 0.32)), "margin 1 cm: %s" % box.size)
	for yaw: float in [0.0, 0.4, PI * 0.25, 2.0, -2.9]:
		var frame := Transform3D(Basis(Vector3.UP, yaw), Vector3(1, 2, 3))
		for segment: PackedVector3Array in UltraFloorMatrix.ray_segments(frame, 0.3, 0.3, -0.4):
			for point: Vector3 in segment:
				assert_true(box.has_point(point - frame.origin), "yaw %.2f: %s" % [yaw, point])
	var flipped := UltraFloorMatrix.bounds(0.3, -0.4, 0.3)
	assert_eq(flipped, box, "either order of the ends")
