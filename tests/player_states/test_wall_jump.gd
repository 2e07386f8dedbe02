extends LedgeStatesTest
## WallJump and WallJumping (a shaft climbed from wall to wall) and HangingRecovering (a hard
## catch swings and settles).

## The shaft's walls' height, metres.
const SHAFT_TOP := 6.0
## The near wall's face (the player starts looking at it).
const NEAR_FACE_Z := -0.45
## The far wall's face, behind the player.
const FAR_FACE_Z := 1.05


func _add_shaft() -> Array[StaticBody3D]:
	var near := add_wall(SHAFT_TOP, NEAR_FACE_Z, 3.0)
	var far := level.add_box(
		Vector3(3.0, SHAFT_TOP, 1.0), Vector3(0, SHAFT_TOP * 0.5, FAR_FACE_Z + 0.5)
	)
	return [near, far]


func test_a_two_wall_shaft_is_climbed_by_wall_jumps_and_a_final_catch() -> void:
	level.add_floor()
	var walls := _add_shaft()
	await spawn(Vector3.ZERO)
	var caught := false
	for i in 60:
		await tap(&"jump")
		await step_physics(3)
		for wall in walls:
			assert_out_of(wall, "frame %d in %s" % [i * 4, state()])
		if states.has("CatchingLedge"):
			caught = await step_until(on_ledge, 30)
			break
	assert_true(caught, "catches the top: %s" % [states])
	assert_gt(states.count("WallJumping"), 1, "jumps from wall to wall: %s" % [states])
	assert_almost_eq(ledge().top_height, SHAFT_TOP, 0.02, "the shaft's top")
	hold(&"move_forward")
	await tap(&"jump")
	release_all()
	await step_physics(70)
	assert_almost_eq(player.global_position.y, SHAFT_TOP, 0.02, "climbed out on the top")
	assert_true(state() == "Default" or state() == "Crouching", "on the top: %s" % state())
	assert_all_finite()
	assert_bones_finite()
	assert_no_engine_errors()


func test_a_wall_jump_pushes_away_and_turns_body_and_look() -> void:
	level.add_floor()
	add_wall(2.2)
	await spawn(Vector3.ZERO)
	assert_true(await jump_and_catch(), "catches: %s" % [states])
	await step_physics(10)
	assert_eq(state(), "Clinging", "braced: %s" % [states])
	await tap(&"jump")
	assert_eq(state(), "WallJumping", "wall-jumps: %s" % [states])
	var jumping := player.get_node("States/WallJumping") as ParkourWallJumping
	assert_gt(player.velocity.z, jumping.push_speed * 0.8, "pushed out of the wall (+Z)")
	assert_gt(player.velocity.y, 0.0, "and up")
	assert_almost_eq(absf(wrapf(player.body_y_rotation, -PI, PI)), PI, 0.05, "the body faces +Z")
	assert_almost_eq(absf(wrapf(player.look_angle.x, -PI, PI)), PI, 0.05, "so does the look")
	await step_physics(40)
	assert_true(went_through(["WallJumping", "Falling"]), "then falls: %s" % [states])
	assert_no_engine_errors()


func test_no_wall_jump_in_the_air_without_a_wall_in_front() -> void:
	level.add_floor()
	await spawn(Vector3.ZERO)
	watch_casts()
	await tap(&"jump")
	await step_physics(10)
	await tap(&"jump")
	await step_physics(10)
	assert_false(states.has("WallJumping"), "no wall: %s" % [states])
	assert_gt(failed_casts("wall_jump/wall").size(), 0, "the wall ray found nothing")


func test_push_velocity_keeps_only_the_input_along_the_wall() -> void:
	var velocity := ParkourWallJumping.push_velocity(Vector3.BACK, 3.5, 6.0, Vector3(1, 0, -1), 1.0)
	assert_vector3_near(velocity, Vector3(1, 6, 3.5), 1e-6)


func test_a_hard_catch_swings_in_hanging_recovering_before_it_settles() -> void:
	level.add_floor()
	add_wall(3.0)
	# Falls 3 m in 0.8 s while steering 1.2 m towards the wall: at the catch it falls fast.
	await spawn(Vector3(0, 5.0, 1.2), 1)
	hold(&"move_forward")
	var caught := await step_until(func() -> bool: return state() == "CatchingLedge", 60)
	release_all()
	assert_true(caught, "catches while falling: %s" % [states])
	var data := ledge()
	var catching := player.get_node("States/CatchingLedge") as ParkourCatchingLedge
	assert_gt(-data.catch_velocity.y, catching.recover_speed_threshold, "a hard catch")
	var offsets: Array[float] = []
	assert_true(await until_state("HangingRecovering", 20), "recovers: %s" % [states])
	while state() == "HangingRecovering":
		await step_physics()
		offsets.append(UltraAnimationChannels.for_node(player).core_z_offset)
		assert_bones_finite()
	assert_true(on_ledge(), "then hangs: %s" % [states])
	var largest := 0.0
	for offset in offsets:
		largest = maxf(largest, absf(offset))
	assert_gt(largest, 0.02, "the core swings")
	assert_lt(absf(offsets[-1]), largest * 0.5, "and settles")
	assert_no_engine_errors()


func test_a_gentle_catch_does_not_recover() -> void:
	level.add_floor()
	add_wall(2.2)
	await spawn(Vector3.ZERO)
	assert_true(await jump_and_catch(), "catches: %s" % [states])
	assert_false(states.has("HangingRecovering"), "no swing: %s" % [states])


func test_swing_is_a_damped_sine() -> void:
	assert_almost_eq(ParkourHangingRecovering.swing(0.1, 1.0, 2.0, 0.0), 0.0, 1e-6)
	# t = 0.25 s at 1 Hz: sin = 1, e^(−0.5).
	assert_almost_eq(ParkourHangingRecovering.swing(0.1, 1.0, 2.0, 0.25), 0.1 * exp(-0.5), 1e-6)
	assert_almost_eq(ParkourHangingRecovering.swing_amplitude(10.0, 0.012, 0.1), 0.1, 1e-6)
	assert_almost_eq(ParkourHangingRecovering.swing_amplitude(5.0, 0.012, 0.1), 0.06, 1e-6)
	assert_almost_eq(ParkourHangingRecovering.swing_amplitude(NAN, 0.012, 0.1), 0.0, 1e-6)


func test_a_running_jump_catch_is_gentle() -> void:
	level.add_floor()
	add_wall(2.2, -6.0)
	await spawn(Vector3.ZERO)
	hold(&"run")
	hold(&"move_forward")
	await step_physics(45)
	var speed := player.velocity_h.length()
	await tap(&"jump")
	hold(&"move_forward")
	var caught := await step_until(func() -> bool: return state() == "CatchingLedge", 90)
	assert_true(caught, "catches the 2.2 m top on the run: %s" % [states])
	var data := ledge()
	var catching := player.get_node("States/CatchingLedge") as ParkourCatchingLedge
	assert_gt(speed, 3.0, "ran up at %.2f m/s" % speed)
	assert_gt(data.catch_velocity.length(), 3.0, "fast over the ground at the catch")
	assert_lt(-data.catch_velocity.y, catching.recover_speed_threshold, "but not falling fast")
	assert_true(await step_until(on_ledge, 90), "hangs: %s" % [states])
	release_all()
	assert_false(states.has("HangingRecovering"), "a gentle catch: %s" % [states])
	assert_no_engine_errors()


func test_a_hard_catch_is_a_fast_fall_whatever_the_speed_over_the_ground() -> void:
	assert_true(ParkourCatchingLedge.is_hard_catch(Vector3(0, -5.5, 0), 5.0), "falling 5.5 m/s")
	assert_false(ParkourCatchingLedge.is_hard_catch(Vector3(6, -1, 0), 5.0), "running 6 m/s")
	assert_false(ParkourCatchingLedge.is_hard_catch(Vector3(0, 6, 0), 5.0), "rising 6 m/s")
	# A fall from rest of 1.5 m: √(2 · 9.8 · 1.5) ≈ 5.42 m/s, hard under the default threshold.
	var falling := Vector3(0, -sqrt(2.0 * 9.8 * 1.5), 0)
	assert_true(ParkourCatchingLedge.is_hard_catch(falling, 5.0), "after a 1.5 m fall")


func test_jump_while_wall_jumping_towards_a_wall_neither_errs_nor_jumps_again() -> void:
	level.add_floor()
	add_wall(2.2)
	# The wall the jump goes towards, 1.2 m behind the hang.
	level.add_box(Vector3(4.0, 6.0, 1.0), Vector3(0, 3.0, 0.9 + 0.5))
	await spawn(Vector3.ZERO)
	assert_true(await jump_and_catch(), "catches: %s" % [states])
	await step_physics(10)
	assert_eq(state(), "Clinging", "braced: %s" % [states])
	await tap(&"jump")
	assert_eq(state(), "WallJumping", "wall-jumps: %s" % [states])
	var walls_ahead := 0
	var wall_jump := player.get_node("Abilities/WallJump") as ParkourWallJump
	for i in 10:
		var wall_ahead := state() == "WallJumping" and wall_jump.find_wall(player) != null
		await tap(&"jump")
		await step_physics()
		if wall_ahead:
			walls_ahead += 1
	assert_gt(walls_ahead, 0, "jump pressed with the wall ahead while wall-jumping: %s" % [states])
	assert_eq(states.count("WallJumping"), 1, "no second wall jump at once: %s" % [states])
	assert_eq(reported_errors.size(), 0, "no state machine error: %s" % [reported_errors])
	assert_no_engine_errors()


## Runs at a 5 m wall (its face 2.5 m ahead), jumps, and taps jump again on the jump's frames in
## [param taps] (1: the first frame of Jumping); returns on which of them the wall jump was
## decided (−1: none).
func _jump_at_a_wall(taps: Array[int]) -> int:
	if player != null:
		player.free()
		player = null
	level.free()
	level = add_node(LevelBuilder.new()) as LevelBuilder
	states.clear()
	level.add_floor()
	add_wall(5.0, -2.5)
	await spawn(Vector3.ZERO)
	hold(&"move_forward")
	await step_physics(10)
	await tap(&"jump")
	hold(&"move_forward")
	for frame in range(1, 70):
		if taps.has(frame):
			tap(&"jump")
		await step_physics(1)
		if state() == "WallJumping":
			release_all()
			return frame
	release_all()
	return -1


func test_a_wall_jump_pressed_4_frames_before_the_wall_is_in_reach_jumps_off_it() -> void:
	var every: Array[int] = []
	for frame in range(2, 70, 2):
		every.append(frame)
	var in_reach := await _jump_at_a_wall(every)
	assert_gt(in_reach, 13, "the wall comes in reach during the jump: %s" % [states])
	var pushed := await _jump_at_a_wall([in_reach - 4] as Array[int])
	assert_eq(
		pushed, in_reach, "pressed 4 frames early, it wall-jumps once in reach: %s" % [states]
	)
	# Control: pressed too early (beyond the buffer's window) it does not.
	var early := await _jump_at_a_wall([in_reach - 12] as Array[int])
	assert_eq(early, -1, "pressed 12 frames early: forgotten (%s)" % [states])
	assert_no_engine_errors()
