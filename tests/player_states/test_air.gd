extends PlayerStatesTest
## Jumping, falling and the three landings.


func _tower(height: float) -> void:
	level.add_floor(Vector2(40, 40))
	level.add_box(Vector3(3, height, 3), Vector3(0, height * 0.5, 0))


func _walk_off(height: float) -> void:
	await spawn(Vector3(0, height, 0.9), 10)
	hold(&"move_forward")
	var fell := await until_state("Falling", 120)
	assert_true(fell, "walks off the edge")


func test_jump_falls_lands_and_moves_on() -> void:
	level.add_floor()
	await spawn(Vector3.ZERO)
	hold(&"move_forward")
	await step_physics(30)
	tap(&"jump")
	await step_physics(1)
	assert_eq(state(), "Jumping", "jump pressed while moving")
	var peak: Array[float] = [player.global_position.y]
	var moving_again := await step_until(
		func() -> bool:
			peak[0] = maxf(peak[0], player.global_position.y)
			return states.size() >= 6,
		120
	)
	assert_true(moving_again, "lands")
	assert_true(
		went_through(["Moving", "Jumping", "Falling", "LandingContact", "Moving"]),
		"the sequence: %s" % [states]
	)
	assert_gt(peak[0], 0.8, "the jump went up")
	assert_almost_eq(player.global_position.y, 0.0, 0.02, "back on the floor")
	assert_no_engine_errors()


func test_a_6_m_drop_lands_harshly_then_crouches() -> void:
	_tower(6.0)
	await _walk_off(6.0)
	release_all()
	var crouched := await until_state("Crouching", 240)
	assert_true(crouched, "ends crouched")
	assert_true(
		went_through(["Falling", "LandingContact", "LandingHarshly", "Crouching"]),
		"the sequence: %s" % [states]
	)
	assert_almost_eq(player.global_position.y, 0.0, 0.02, "on the floor")


func test_a_2_m_drop_with_crouch_held_lands_softly() -> void:
	_tower(2.0)
	await _walk_off(2.0)
	hold(&"crouch")
	var soft := await until_state("LandingSoftly", 120)
	assert_true(soft, "crouch held at touch-down: a soft landing (%s)" % [states])
	release(&"crouch")
	var moving := await until_state("Moving", 60)
	assert_true(moving or state() == "Default", "goes on")
	assert_true(went_through(["Falling", "LandingContact", "LandingSoftly"]), "%s" % [states])
	assert_false(states.has("LandingHarshly"))


func test_a_3_m_drop_waits_then_moves_on_without_a_harsh_landing() -> void:
	_tower(3.0)
	await _walk_off(3.0)
	var moving := await step_until(func() -> bool: return states.size() >= 5, 180)
	assert_true(moving, "lands")
	assert_true(went_through(["Falling", "LandingContact", "Moving"]), "%s" % [states])
	assert_false(states.has("LandingHarshly"), "below the critical speed")


func test_a_fall_casts_the_floor_rays_only_near_something() -> void:
	_tower(6.0)
	await _walk_off(6.0)
	release_all()
	var ids_by_frame: Array[PackedStringArray] = []
	var heights: Array[float] = []
	var successes: Array[bool] = []
	var collect := func(records: Array[UltraCastRecord]) -> void:
		var ids := PackedStringArray()
		var box_ok := true
		for record in records:
			if record.id == "falling/floor_reach" or record.id.begins_with("floor_matrix/"):
				ids.append(record.id)
			if record.id == "falling/floor_reach":
				box_ok = box_ok and record.success
		successes.append(box_ok)
		ids_by_frame.append(ids)
		heights.append(player.global_position.y)
	player.frame_casts_finished.connect(collect)
	var landed := await until_state("LandingContact", 120)
	player.frame_casts_finished.disconnect(collect)
	assert_true(landed, "lands: %s" % [states])
	var far_frames := 0
	var near_frames := 0
	for i in ids_by_frame.size():
		var ids := ids_by_frame[i]
		if ids.is_empty():
			continue  # a frame of another state
		assert_eq(ids[0], "falling/floor_reach", "the box comes first")
		assert_true(successes[i], "the box is never a failed cast")
		# Away from the tower's edge (just left at 6 m) and above the floor: nothing is near.
		if heights[i] > 1.5 and heights[i] < 5.0:
			far_frames += 1
			assert_eq(ids.size(), 1, "%.2f m up: no floor ray" % heights[i])
		elif ids.size() == 10:
			near_frames += 1
	assert_gt(far_frames, 20, "most of the fall is far from the floor")
	assert_gt(near_frames, 0, "near the floor the nine rays are cast")
	assert_almost_eq(player.global_position.y, 0.0, 0.05, "and the landing is found")
	assert_no_engine_errors()


## Jumps from the floor, [param clearance] metres under a ceiling (none when 0), and returns how
## many frames the player stayed in Jumping and the highest its feet went.
func _jump_under(clearance: float) -> Vector2:
	level.add_floor()
	if clearance > 0.0:
		level.add_ceiling(clearance, Vector3.ZERO, Vector2(4, 4))
	await spawn(Vector3.ZERO)
	await tap(&"jump")
	var jumping := 0
	var highest := 0.0
	for _i in 60:
		if state() == "Jumping":
			jumping += 1
		highest = maxf(highest, player.global_position.y)
		await step_physics(1)
	return Vector2(jumping, highest)


func test_a_jump_under_a_low_ceiling_falls_when_the_head_meets_it() -> void:
	# 2 m of room: the 1.8 m body rises 0.2 m, then its head is against the ceiling.
	var jump := await _jump_under(2.0)
	assert_lt(jump.x, 6.0, "falls within a few frames of the head meeting it")
	assert_almost_eq(jump.y, 0.2, 0.02, "the feet rose until the head met the ceiling")
	assert_true(went_through(["Jumping", "Falling", "LandingContact"]), "lands: %s" % [states])
	assert_no_engine_errors()


func test_the_same_jump_in_the_open_rises_for_its_whole_arc() -> void:
	# The control: without the ceiling the rise lasts until v₀ is spent (4.5 m/s: ~27 frames).
	var jump := await _jump_under(0.0)
	assert_gt(jump.x, 20.0, "rises for its whole arc")
	assert_gt(jump.y, 0.9, "about a metre up")
	assert_no_engine_errors()
