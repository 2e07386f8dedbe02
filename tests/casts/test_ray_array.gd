extends ProjectTest
## The ray-array builder without physics: grid offsets for each offset behaviour, ray geometry,
## and the result's questions over hand-made casts.

const UltraRayArrayResult := preload("res://addons/ultraversal/casts/ultra_ray_array_result.gd")


func _config(x: UltraRayArrayAxis, z: UltraRayArrayAxis) -> UltraRayArrayConfig:
	var config := UltraRayArrayConfig.new()
	config.x_axis = x
	config.z_axis = z
	return config


#region Grid
func test_centered_axis_spreads_around_zero() -> void:
	var axis := UltraRayArrayAxis.create(3, 0.2, UltraRayArrayAxis.Offset.CENTERED)
	assert_eq(axis.offsets(), PackedFloat32Array([-0.2, 0.0, 0.2]))
	var even := UltraRayArrayAxis.create(2, 0.5, UltraRayArrayAxis.Offset.CENTERED)
	assert_eq(even.offsets(), PackedFloat32Array([-0.25, 0.25]))


func test_positive_and_negative_axes_start_at_zero() -> void:
	var positive := UltraRayArrayAxis.create(3, 0.2, UltraRayArrayAxis.Offset.POSITIVE)
	assert_eq(positive.offsets(), PackedFloat32Array([0.0, 0.2, 0.4]))
	var negative := UltraRayArrayAxis.create(3, 0.2, UltraRayArrayAxis.Offset.NEGATIVE)
	assert_eq(negative.offsets(), PackedFloat32Array([0.0, -0.2, -0.4]))


func test_count_is_at_least_one() -> void:
	var axis := UltraRayArrayAxis.create(0, 0.2)
	assert_eq(axis.count, 1)


func test_local_rays_form_the_grid_x_fastest() -> void:
	var config := _config(
		UltraRayArrayAxis.create(2, 0.4, UltraRayArrayAxis.Offset.CENTERED),
		UltraRayArrayAxis.create(2, 0.1, UltraRayArrayAxis.Offset.NEGATIVE)
	)
	config.position = Vector3(0.0, 1.0, -0.5)
	config.length = 2.0
	var rays := config.local_rays()
	assert_eq(rays.size(), 4)
	var froms: Array[Vector3] = []
	for ray in rays:
		froms.append(ray.from)
	var expected: Array[Vector3] = [
		Vector3(-0.2, 1.0, -0.5),
		Vector3(0.2, 1.0, -0.5),
		Vector3(-0.2, 1.0, -0.6),
		Vector3(0.2, 1.0, -0.6),
	]
	for i in 4:
		assert_vector3_near(froms[i], expected[i], 1e-6, "ray %d" % i)
		assert_vector3_near(rays[i].to - rays[i].from, Vector3(0, -2, 0), 1e-6, "vertical, 2 m")
	assert_eq([rays[1].x_index, rays[1].z_index], [1, 0])
	assert_eq([rays[2].x_index, rays[2].z_index], [0, 1])
	assert_eq(config.ray_id(1, 0), "ray_array/1,0")


func test_rotation_turns_the_grid_and_the_rays() -> void:
	var config := _config(
		UltraRayArrayAxis.create(1, 0.0, UltraRayArrayAxis.Offset.CENTERED),
		UltraRayArrayAxis.create(2, 1.0, UltraRayArrayAxis.Offset.POSITIVE)
	)
	config.rotation = Vector3(0.0, PI / 2.0, 0.0)
	var rays := config.local_rays()
	assert_vector3_near(rays[1].from, Vector3(1.0, 0.0, 0.0), 1e-6, "+Z turned left is +X")
	assert_vector3_near(rays[1].to - rays[1].from, Vector3.DOWN, 1e-6, "yaw keeps them vertical")
	config.rotation = Vector3(PI / 2.0, 0.0, 0.0)
	assert_vector3_near(
		config.local_rays()[0].to - config.local_rays()[0].from, Vector3.FORWARD, 1e-6, "tilted"
	)


#endregion


#region Results
func _result(casts: Array[UltraCastRecord]) -> UltraRayArrayResult:
	var config := _config(
		UltraRayArrayAxis.create(casts.size(), 0.1, UltraRayArrayAxis.Offset.CENTERED),
		UltraRayArrayAxis.new()
	)
	return UltraRayArrayResult.from_casts(config, casts)


func test_all_and_any_hit_and_miss() -> void:
	var mixed := _result([UltraCastRecord.floor_hit(Vector3.ZERO), UltraCastRecord.miss()])
	assert_false(mixed.all_hit())
	assert_true(mixed.any_hit())
	assert_false(mixed.all_miss())
	assert_true(mixed.any_miss())
	assert_eq(mixed.hit_count(), 1)
	var full := _result(
		[UltraCastRecord.floor_hit(Vector3.ZERO), UltraCastRecord.floor_hit(Vector3.ONE)]
	)
	assert_true(full.all_hit())
	assert_false(full.any_miss())
	var empty := _result([UltraCastRecord.miss(), UltraCastRecord.miss()])
	assert_true(empty.all_miss())
	assert_false(empty.any_hit())


func test_inside_queries() -> void:
	var inside := UltraCastRecord.ray("", Vector3.ZERO, Vector3.DOWN, true)
	inside.inside = true
	var result := _result([inside, UltraCastRecord.floor_hit(Vector3.ZERO)])
	assert_true(result.any_inside())
	assert_false(result.all_inside())
	assert_eq(result.surface_hits().size(), 1, "an inside hit is no surface")
	assert_false(_result([UltraCastRecord.floor_hit(Vector3.ZERO)]).any_inside())


func test_steepness_tests() -> void:
	var flat := UltraCastRecord.floor_hit(Vector3.ZERO)
	var steep := UltraCastRecord.floor_hit(Vector3.ZERO, Vector3(sin(0.8), cos(0.8), 0.0))
	var result := _result([flat, steep])
	assert_false(result.all_within_steepness(0.5))
	assert_true(result.all_within_steepness(0.9))
	assert_true(result.any_steeper_than(0.5))
	assert_false(result.any_steeper_than(0.9))
	assert_eq(result.hits_within_steepness(0.5).size(), 1)
	assert_eq(result.hits_within_steepness(0.5)[0].cast, flat)
	assert_false(_result([UltraCastRecord.miss()]).all_within_steepness(1.0), "a miss fails it")


func test_ordering_by_x_offset_and_by_height() -> void:
	var low := UltraCastRecord.floor_hit(Vector3(0, 0.1, 0))
	var high := UltraCastRecord.floor_hit(Vector3(0, 0.5, 0))
	var middle := UltraCastRecord.floor_hit(Vector3(0, 0.3, 0))
	var result := _result([low, high, UltraCastRecord.miss(), middle])
	var by_x := result.ordered_by_x_offset(true)
	assert_eq(by_x[0].cast, middle, "rightmost first when descending")
	assert_eq(by_x[3].cast, low)
	assert_eq(result.ordered_by_x_offset()[0].cast, low)
	var by_y := result.ordered_by_y()
	assert_eq(by_y.size(), 3, "only hits")
	assert_eq([by_y[0].cast, by_y[1].cast, by_y[2].cast], [high, middle, low])
	assert_eq(result.ordered_by_y(false)[0].cast, low, "lowest first")


func test_closest_to_a_point() -> void:
	var a := UltraCastRecord.floor_hit(Vector3(0, 0, 0))
	var b := UltraCastRecord.floor_hit(Vector3(2, 0, 0))
	var result := _result([a, b, UltraCastRecord.miss()])
	assert_eq(result.closest_to(Vector3(1.8, 1, 0)).cast, b)
	assert_eq(result.closest_to(Vector3(-1, 0, 0)).cast, a)
	assert_null(_result([UltraCastRecord.miss()]).closest_to(Vector3.ZERO), "none hit")

#endregion
