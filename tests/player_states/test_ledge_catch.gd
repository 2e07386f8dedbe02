extends LedgeStatesTest
## CatchLedge and CatchingLedge: which tops are caught, which are refused (and how the refusal
## is recorded), and the pull to the hang.


func test_catches_a_1_6_m_top_and_stands_the_feet_on_the_floor() -> void:
	level.add_floor()
	var wall := add_wall(1.6)
	await spawn(Vector3.ZERO)
	assert_true(await jump_and_catch(), "catches: %s" % [states])
	assert_true(went_through(["CatchingLedge"]), "through CatchingLedge: %s" % [states])
	assert_almost_eq(ledge().top_height, 1.6, 0.01, "the top's height")
	assert_almost_eq(player.global_position.y, 0.0, 0.01, "the feet on the floor, not in it")
	await step_physics(10)
	assert_hands_on_edge()
	assert_out_of(wall)
	assert_all_finite()
	assert_bones_finite()
	assert_no_engine_errors()


func test_catches_a_2_2_m_top_and_hangs_below_it() -> void:
	level.add_floor()
	var wall := add_wall(2.2)
	await spawn(Vector3.ZERO)
	assert_true(await jump_and_catch(), "catches: %s" % [states])
	var data := ledge()
	assert_almost_eq(data.top_height, 2.2, 0.01, "the top's height")
	assert_almost_eq(player.global_position.y, 2.2 - data.hang_depth, 0.01, "hangs below it")
	assert_almost_eq(
		player.global_position.z, FACE_Z + data.wall_distance, 0.01, "out from the face"
	)
	await step_physics(10)
	assert_hands_on_edge()
	assert_out_of(wall)
	assert_bones_finite()
	assert_no_engine_errors()


func test_catches_a_3_m_top_from_a_box() -> void:
	level.add_floor()
	var wall := add_wall(3.0)
	level.add_box(Vector3(2, 1, 1.4), Vector3(0, 0.5, FACE_Z + 0.7))
	await spawn(Vector3(0, 1, 0))
	assert_true(await jump_and_catch(), "catches: %s" % [states])
	assert_almost_eq(ledge().top_height, 3.0, 0.01, "the top's height")
	await step_physics(10)
	assert_hands_on_edge()
	assert_out_of(wall)
	assert_bones_finite()
	assert_no_engine_errors()


func test_a_top_out_of_reach_is_not_caught_and_recorded_as_failed() -> void:
	level.add_floor()
	add_wall(3.6)
	await spawn(Vector3.ZERO)
	watch_casts()
	assert_false(await jump_and_catch(80), "no catch: %s" % [states])
	assert_false(states.has("CatchingLedge"), "never catches: %s" % [states])
	assert_gt(failed_casts("ledge/top").size(), 0, "the top rays are recorded as failed")
	assert_no_engine_errors()


func test_a_waist_high_box_is_still_vaulted() -> void:
	level.add_floor()
	level.add_box(Vector3(2, 1, 1.5), Vector3(0, 0.5, -1.4 - 0.75))
	await spawn(Vector3.ZERO)
	hold(&"move_forward")
	await step_physics(14)
	await tap(&"jump")
	await step_physics(60)
	release_all()
	assert_true(went_through(["Jumping", "Vaulting"]), "vaults: %s" % [states])
	assert_false(states.has("CatchingLedge"), "no catch: %s" % [states])


func test_a_leaning_wall_is_refused_with_its_ray_failed() -> void:
	level.add_floor()
	# A slab leaning back 40° from vertical: its face's normal is 40° above horizontal.
	level.add_box(
		Vector3(4, 3.0, 0.4), Vector3(0, 1.2, FACE_Z - 0.6), Vector3(deg_to_rad(-40.0), 0, 0)
	)
	await spawn(Vector3.ZERO)
	watch_casts()
	assert_false(await jump_and_catch(80), "no catch: %s" % [states])
	assert_false(states.has("CatchingLedge"), "never catches: %s" % [states])
	var refused := failed_casts("ledge/wall").filter(func(r: UltraCastRecord) -> bool: return r.hit)
	assert_gt(refused.size(), 0, "a wall ray that hit the slab is recorded as failed")
	assert_no_engine_errors()


func test_a_too_steep_top_is_refused_with_its_ray_failed() -> void:
	level.add_floor()
	add_wall(1.8)
	# A ridge on the wall's top: both faces 45° steep.
	level.add_box(
		Vector3(4, 0.5, 0.5), Vector3(0, 1.8, FACE_Z - 0.35), Vector3(deg_to_rad(45.0), 0, 0)
	)
	await spawn(Vector3.ZERO)
	watch_casts()
	assert_false(await jump_and_catch(80), "no catch: %s" % [states])
	var refused := failed_casts("ledge/top").filter(func(r: UltraCastRecord) -> bool: return r.hit)
	assert_gt(refused.size(), 0, "a top ray that hit the ridge is recorded as failed")
	for record: UltraCastRecord in refused:
		if not record.inside and record.point.y - player.global_position.y < 2.3:
			assert_gt(record.steepness(), deg_to_rad(30.0), "refused for steepness: %s" % record)
	assert_no_engine_errors()


func test_the_catch_records_its_casts() -> void:
	level.add_floor()
	add_wall(2.2)
	await spawn(Vector3.ZERO)
	watch_casts()
	assert_true(await jump_and_catch(), "catches: %s" % [states])
	for prefix: String in ["ledge/wall", "ledge/top/l", "ledge/top/r", "ledge/hands_room"]:
		var ok := casts_of(prefix).filter(func(r: UltraCastRecord) -> bool: return r.success)
		assert_gt(ok.size(), 0, "a successful %s cast" % prefix)


func test_the_body_never_overlaps_the_wall_during_the_catch() -> void:
	level.add_floor()
	var wall := add_wall(2.2)
	await spawn(Vector3.ZERO)
	hold(&"move_forward")
	await tap(&"jump")
	for i in 60:
		await step_physics()
		if state() == "CatchingLedge":
			release_all()
		assert_out_of(wall, "frame %d in %s" % [i, state()])
		assert_bones_finite("frame %d" % i)
	release_all()
	assert_true(on_ledge(), "caught: %s" % [states])


func test_pull_point_is_a_smooth_step_from_start_to_end() -> void:
	var start := Vector3(0, 0, 0)
	var end := Vector3(0, 1, -2)
	assert_vector3_near(ParkourCatchingLedge.pull_point(start, end, 0.0), start, 1e-6)
	assert_vector3_near(ParkourCatchingLedge.pull_point(start, end, 1.0), end, 1e-6)
	# 3·0.25² − 2·0.25³ = 0.15625.
	assert_vector3_near(
		ParkourCatchingLedge.pull_point(start, end, 0.25), Vector3(0, 0.15625, -0.3125), 1e-6
	)


func test_walls_and_reach_are_judged_by_angle_and_height() -> void:
	assert_true(ParkourCatchLedge.is_wall(Vector3.BACK, deg_to_rad(20.0)), "vertical")
	var leaning := Vector3(0, sin(deg_to_rad(30.0)), cos(deg_to_rad(30.0)))
	assert_false(ParkourCatchLedge.is_wall(leaning, deg_to_rad(20.0)), "30° off vertical")
	assert_false(ParkourCatchLedge.is_wall(Vector3.ZERO, deg_to_rad(20.0)), "no normal")
	assert_true(ParkourCatchLedge.is_in_reach(2.0, 0.0, 1.3, 2.3), "in the band")
	assert_false(ParkourCatchLedge.is_in_reach(1.0, 0.0, 1.3, 2.3), "too low: the Vault's")
	assert_false(ParkourCatchLedge.is_in_reach(2.5, 0.0, 1.3, 2.3), "too high")
	assert_true(ParkourCatchLedge.is_high_enough(1.6, 0.6, 0.0, 1.3), "1.6 m over the ground")
	assert_false(ParkourCatchLedge.is_high_enough(1.0, 0.3, 0.0, 1.3), "a box: vaulted")


func test_ledge_data_places_the_hang_below_the_hands_and_out_from_the_face() -> void:
	var hang := ParkourLedgeData.hang_position_for(
		Vector3(1, 2, -1), Vector3.BACK, 2.0, 0.04, 0.36, 1.8
	)
	assert_vector3_near(hang, Vector3(1, 0.2, -1 + 0.4), 1e-6)
	assert_vector3_near(ParkourLedgeData.edge_direction_of(Vector3.BACK), Vector3.RIGHT, 1e-6)
	assert_almost_eq(ParkourLedgeData.yaw_facing(Vector3.BACK), 0.0, 1e-6, "faces −Z")
	assert_almost_eq(ParkourLedgeData.yaw_facing(Vector3.RIGHT), PI * 0.5, 1e-6, "faces −X")
	var data := ParkourLedgeData.new()
	data.set_hands(Vector3(-0.2, 2, -1), Vector3(0.2, 2.1, -1), Vector3(0, 0.3, 2))
	assert_vector3_near(data.wall_normal, Vector3.BACK, 1e-6, "made horizontal")
	assert_almost_eq(data.top_height, 2.1, 1e-6, "the higher grip")
	data.hang_floor = 0.5
	assert_almost_eq(data.hang_position().y, 0.5, 1e-6, "never below the floor")


## The highest the feet get in the 60 frames after a jump with forward held.
func _jump_peak() -> float:
	hold(&"move_forward")
	await tap(&"jump")
	hold(&"move_forward")
	var peak := player.global_position.y
	for i in 60:
		await step_physics()
		peak = maxf(peak, player.global_position.y)
	release_all()
	return peak


func test_a_jump_into_a_wall_with_forward_held_peaks_as_in_the_open() -> void:
	level.add_floor()
	await spawn(Vector3.ZERO)
	var open := await _jump_peak()
	player.free()
	# Against a wall too high to catch, walked into first.
	add_wall(5.0, -0.5)
	await spawn(Vector3.ZERO)
	await hold_for(&"move_forward", 20)
	var at_wall := await _jump_peak()
	var jumping := player.get_node("States/Jumping") as ParkourJumping
	var formula := jumping.jump_strength * jumping.jump_strength / (2.0 * -jumping.gravity)
	assert_almost_eq(open, formula, 0.05, "in the open: v²/(2g)")
	assert_almost_eq(at_wall, open, 0.03, "at the wall as high as in the open")
	assert_no_engine_errors()


func test_a_3_6_m_top_is_not_caught_from_a_standing_jump_at_the_wall() -> void:
	level.add_floor()
	add_wall(3.6, -0.5)
	await spawn(Vector3.ZERO)
	await hold_for(&"move_forward", 20)
	hold(&"move_forward")
	await tap(&"jump")
	hold(&"move_forward")
	await step_physics(60)
	release_all()
	assert_false(states.has("CatchingLedge"), "out of reach: %s" % [states])
	assert_no_engine_errors()


## Jumps from [param run_up] frames of running 4 m before a box [param top] high and returns the
## lowest the body went in the next two seconds.
func _fall_at_a_box(top: float, run_up: int) -> float:
	level.add_floor()
	level.add_box(Vector3(2, top, 1.5), Vector3(0, top * 0.5, -4.75))
	await spawn(Vector3.ZERO)
	watch_casts()
	hold(&"move_forward")
	await step_physics(run_up)
	await tap(&"jump")
	var lowest := INF
	for _i in 120:
		await step_physics(1)
		lowest = minf(lowest, player.global_position.y)
	release_all()
	return lowest


func test_a_low_box_met_falling_is_not_hung_from_through_the_floor() -> void:
	# The jump peaks well before the box: the body meets it falling, its top 0.5–1 m above the
	# feet. The floor under the hang is 1 m below that top, less than min_reach: not a ledge.
	var lowest := await _fall_at_a_box(1.0, 18)
	assert_true(went_through(["Jumping", "Falling"]), "meets it falling: %s" % [states])
	assert_false(states.has("CatchingLedge"), "not caught: %s" % [states])
	var refused := failed_casts("ledge/hang_floor")
	assert_gt(refused.size(), 0, "refused by the floor under the hang")
	if not refused.is_empty():
		assert_almost_eq(refused[0].point.y, 0.0, 0.01, "the floor it found, 1 m below the top")
	assert_gt(lowest, -0.02, "never below the floor")
	assert_bones_finite()
	assert_no_engine_errors()


func test_a_ledge_met_falling_the_same_way_is_caught() -> void:
	# The control: the same run-up and jump at a 1.6 m wall is a catch from Falling.
	var lowest := await _fall_at_a_box(1.6, 18)
	assert_true(went_through(["Falling", "CatchingLedge"]), "caught falling: %s" % [states])
	assert_gt(casts_of("ledge/hang_floor").size(), 0, "the floor under the hang was looked for")
	assert_eq(failed_casts("ledge/hang_floor").size(), 0, "a floor 1.6 m down refuses nothing")
	assert_almost_eq(player.global_position.y, 1.6, 0.02, "climbed up on it")
	assert_gt(lowest, -0.02, "never below the floor")
	assert_no_engine_errors()
