extends PlayerStatesTest
## Rolling: the Roll ability's double tap, LandRoll's grace time, the view's turn.


func _crouch() -> void:
	level.add_floor()
	await spawn(Vector3.ZERO)
	hold(&"crouch")
	var crouched := await until_state("Crouching", 30)
	assert_true(crouched, "crouches")


func _double_tap(gap_frames: int) -> void:
	await tap(&"move_forward")
	await step_physics(gap_frames)
	await tap(&"move_forward")


func _tower(height: float) -> void:
	level.add_floor(Vector2(40, 40))
	level.add_box(Vector3(3, height, 3), Vector3(0, height * 0.5, 0))
	await spawn(Vector3(0, height, 0.9), 10)
	hold(&"move_forward")
	var fell := await until_state("Falling", 120)
	assert_true(fell, "walks off the edge")
	release_all()


func _until_below(y: float, max_frames: int) -> bool:
	return await step_until(func() -> bool: return player.global_position.y < y, max_frames)


func test_double_tap_within_the_delay_rolls() -> void:
	await _crouch()
	await _double_tap(6)
	await step_physics(1)
	assert_true(states.has("Rolling"), "rolls: %s" % [states])
	var start_z := player.global_position.z
	var crouched := await until_state("Crouching", 90)
	assert_true(crouched, "ends crouched: %s" % [states])
	# The first tap of a double tap already starts Crawling (movement input while crouched), so
	# the roll starts from Crouching or from that first crawl step.
	var rolled_at := states.find("Rolling")
	assert_has(
		["Crouching", "Crawling"], states[rolled_at - 1], "rolls from crouched: %s" % [states]
	)
	assert_true(went_through(["Rolling", "Crouching"]), "%s" % [states])
	assert_lt(player.global_position.z, start_z - 1.0, "rolled forward")
	assert_almost_eq(player.global_position.y, 0.0, 0.02, "on the floor")
	assert_all_finite()
	assert_no_engine_errors()
	release_all()


func test_double_tap_slower_than_the_delay_does_not_roll() -> void:
	await _crouch()
	await _double_tap(30)
	await step_physics(30)
	assert_false(states.has("Rolling"), "two slow taps: no roll (%s)" % [states])
	release_all()


func test_a_single_tap_does_not_roll() -> void:
	await _crouch()
	await tap(&"move_forward")
	await step_physics(30)
	assert_false(states.has("Rolling"), "one tap: no roll (%s)" % [states])
	release_all()


func test_the_view_turns_a_full_circle_and_returns_to_the_look() -> void:
	await _crouch()
	player.look_angle = Vector2(0.0, deg_to_rad(-25.0))
	await _double_tap(4)
	var lowest: Array[float] = [0.0]
	var done := await step_until(
		func() -> bool:
			lowest[0] = minf(lowest[0], player.look_angle.y)
			return states.size() >= 2 and states[-1] == "Crouching" and states.has("Rolling"),
		120
	)
	assert_true(done, "rolls and crouches: %s" % [states])
	assert_lt(lowest[0], deg_to_rad(-300.0), "the view turned round with the body")
	assert_almost_eq(player.look_angle.y, deg_to_rad(-25.0), 0.001, "back to the player's look")
	assert_all_finite()
	release_all()


func test_roll_pressed_just_before_a_hard_landing_rolls() -> void:
	await _tower(6.0)
	var low := await _until_below(1.2, 120)
	assert_true(low, "falls near the floor")
	await tap(&"roll")
	var rolled := await until_state("Rolling", 30)
	assert_true(rolled, "rolls out of the landing: %s" % [states])
	assert_true(went_through(["Falling", "LandingContact", "Rolling"]), "%s" % [states])
	var crouched := await until_state("Crouching", 90)
	assert_true(crouched, "ends crouched")
	assert_false(states.has("LandingHarshly"), "no harsh landing: %s" % [states])
	assert_all_finite()
	assert_no_engine_errors()


func test_roll_pressed_too_early_lands_harshly() -> void:
	await _tower(6.0)
	await tap(&"roll")
	var crouched := await until_state("Crouching", 240)
	assert_true(crouched, "lands")
	assert_true(states.has("LandingHarshly"), "outside the grace: a harsh landing (%s)" % [states])
	assert_false(states.has("Rolling"), "no roll")


func test_roll_pressed_before_a_mild_landing_does_not_roll() -> void:
	await _tower(3.0)
	var low := await _until_below(0.8, 120)
	assert_true(low, "falls near the floor")
	await tap(&"roll")
	await step_physics(40)
	assert_true(states.has("LandingContact"), "lands: %s" % [states])
	assert_false(states.has("Rolling"), "below the critical speed: no roll (%s)" % [states])
