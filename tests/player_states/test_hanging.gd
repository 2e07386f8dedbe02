extends LedgeStatesTest
## Hanging, Clinging and Shimmy: where the hands and feet are, the switch between hanging free
## and bracing, the shimmy's stops; and the ledge states' presets.

## The overhang's top, metres.
const SLAB_TOP := 2.2


## A slab sticking out [param reach] metres from a wall set back behind it: the top at
## [constant SLAB_TOP], the face at [constant LedgeStatesTest.FACE_Z], nothing under it near the
## feet.
func add_overhang(width: float = 4.0) -> StaticBody3D:
	var slab := add_wall(SLAB_TOP, FACE_Z, width, 1.5, SLAB_TOP - 0.3)
	add_wall(SLAB_TOP - 0.3, FACE_Z - 1.2, width, 1.0)
	return slab


## Jumps at the ledge ahead and steps [param settle] frames after it hangs or clings.
func catch_and_settle(settle: int = 20) -> void:
	assert_true(await jump_and_catch(), "catches: %s" % [states])
	await step_physics(settle)


func test_hangs_free_under_an_overhang_with_the_hands_on_the_edge() -> void:
	level.add_floor()
	var slab := add_overhang()
	await spawn(Vector3.ZERO)
	await catch_and_settle()
	assert_eq(state(), "Hanging", "no wall under the feet: %s" % [states])
	for i in 30:
		await step_physics()
		assert_hands_on_edge("frame %d" % i)
		assert_out_of(slab, "frame %d" % i)
		assert_bones_finite("frame %d" % i)
	assert_all_finite()
	assert_no_engine_errors()


func test_clings_to_a_solid_wall_with_the_feet_on_it() -> void:
	level.add_floor()
	var wall := add_wall(SLAB_TOP)
	await spawn(Vector3.ZERO)
	await catch_and_settle()
	assert_eq(state(), "Clinging", "a wall under the feet: %s" % [states])
	for i in 30:
		await step_physics()
		assert_hands_on_edge("frame %d" % i)
		for foot in feet:
			assert_lt(
				absf(foot.z - FACE_Z), FOOT_TOLERANCE, "frame %d: foot %s on the wall" % [i, foot]
			)
		assert_out_of(wall, "frame %d" % i)
		assert_bones_finite("frame %d" % i)
	assert_all_finite()
	assert_no_engine_errors()


func test_switches_between_hanging_and_clinging_as_the_wall_under_the_feet_comes_and_goes() -> void:
	level.add_floor()
	add_overhang()
	await spawn(Vector3.ZERO)
	await catch_and_settle()
	assert_eq(state(), "Hanging", "free at first: %s" % [states])
	var below := add_wall(SLAB_TOP - 0.3, FACE_Z, 4.0, 1.0)
	await step_physics(3)
	assert_eq(state(), "Clinging", "a wall came under the feet: %s" % [states])
	below.free()
	await step_physics(3)
	assert_eq(state(), "Hanging", "the wall went: %s" % [states])
	assert_all_finite()
	assert_no_engine_errors()


func test_shimmies_along_the_edge_with_the_hands_on_it() -> void:
	level.add_floor()
	var wall := add_wall(SLAB_TOP, FACE_Z, 8.0)
	await spawn(Vector3.ZERO)
	await catch_and_settle()
	var start := player.global_position
	hold(&"move_right")
	for i in 60:
		await step_physics()
		if i > 2:
			assert_hands_on_edge("frame %d" % i)
		assert_out_of(wall, "frame %d" % i)
	release_all()
	var shimmy := player.get_node("Abilities/Shimmy") as ParkourShimmy
	assert_almost_eq(
		player.global_position.x - start.x, shimmy.speed * 60.0 / 60.0, 0.05, "a second's shimmy"
	)
	assert_almost_eq(player.global_position.z, start.z, 0.001, "along the edge")
	assert_true(on_ledge(), "still on the ledge: %s" % [states])
	assert_bones_finite()
	assert_no_engine_errors()


func test_the_shimmy_goes_hand_over_hand() -> void:
	level.add_floor()
	add_wall(SLAB_TOP, FACE_Z, 8.0)
	await spawn(Vector3.ZERO)
	await catch_and_settle()
	var data := ledge()
	var last: Array[Vector3] = [data.left_hand_point, data.right_hand_point]
	var moved_by_frame: Array[int] = []
	hold(&"move_right")
	for i in 60:
		await step_physics()
		var now: Array[Vector3] = [data.left_hand_point, data.right_hand_point]
		var left_moved := now[0].distance_to(last[0]) > 1e-4
		var right_moved := now[1].distance_to(last[1]) > 1e-4
		if i > 0:
			assert_true(left_moved or right_moved, "frame %d: a hand slides" % i)
		if left_moved != right_moved:
			moved_by_frame.append(0 if left_moved else 1)
		last = now
	release_all()
	assert_eq(moved_by_frame[0], 1, "the leading (right) hand goes first")
	var turns := 0
	for i in range(1, moved_by_frame.size()):
		if moved_by_frame[i] != moved_by_frame[i - 1]:
			turns += 1
	# 0.7 m/s for a second with a 0.3 m stride: the hands swap every 0.15 m (the first after 0.075).
	assert_between(turns, 3, 5, "the hands took turns: %s" % [moved_by_frame])
	var spacing := data.right_hand_point.distance_to(data.left_hand_point)
	var half := data.hand_half_spacing
	var quarter := data.shimmy_stride * 0.25
	assert_between(spacing, 2.0 * (half - quarter) - 0.001, 2.0 * (half + quarter) + 0.001)
	assert_no_engine_errors()


func test_hand_turns_follow_the_stride() -> void:
	# The leading hand (right, going right) slides first: the left one falls behind.
	var turn := ParkourLedgeData.next_hand_turn(0.0, 0, 0.05, 0.3)
	assert_almost_eq(turn.x, -0.05, 1e-6, "the left hand holds: 5 cm behind the centre")
	assert_eq(int(turn.y), 1, "the right hand still slides")
	turn = ParkourLedgeData.next_hand_turn(-0.05, 1, 0.05, 0.3)
	assert_almost_eq(turn.x, -0.05, 1e-6, "past stride / 4 (7.5 cm) it swaps, then slides back")
	assert_eq(int(turn.y), -1, "now the left hand slides")
	turn = ParkourLedgeData.next_hand_turn(0.0, 0, -0.05, 0.3)
	assert_almost_eq(turn.x, -0.05, 1e-6, "going left the left hand leads")
	assert_eq(int(turn.y), -1)
	turn = ParkourLedgeData.next_hand_turn(0.02, -1, 0.0, 0.3)
	assert_eq(turn, Vector2(0.02, -1), "no step, no change")
	turn = ParkourLedgeData.next_hand_turn(0.02, -1, 0.05, 0.0)
	assert_eq(turn, Vector2(0.02, -1), "no stride: both hands slide together")
	turn = ParkourLedgeData.next_hand_turn(0.0, 0, 10.0, 0.3)
	assert_between(turn.x, -0.0751, 0.0751, "a long step still keeps the hands within stride / 4")


func test_the_shimmy_stops_at_the_ledge_end() -> void:
	level.add_floor()
	add_wall(SLAB_TOP, FACE_Z, 2.0)
	await spawn(Vector3.ZERO)
	watch_casts()
	await catch_and_settle()
	await hold_for(&"move_right", 150)
	var data := ledge()
	assert_lt(data.right_hand_point.x, 1.0, "the right hand stays on the ledge")
	assert_gt(data.right_hand_point.x, 0.8, "it went to the end")
	assert_gt(failed_casts("shimmy/top").size(), 0, "the end is a failed top ray")
	assert_true(on_ledge(), "still on the ledge: %s" % [states])
	assert_no_engine_errors()


func test_the_shimmy_stops_at_a_pillar() -> void:
	level.add_floor()
	add_wall(SLAB_TOP, FACE_Z, 8.0)
	# A pillar on the floor in front of the wall, taller than the ledge, from x = 1.5.
	var pillar := level.add_box(Vector3(0.5, 3.0, 0.8), Vector3(1.75, 1.5, FACE_Z + 0.3))
	await spawn(Vector3.ZERO)
	watch_casts()
	await catch_and_settle()
	await hold_for(&"move_right", 150)
	assert_lt(player.global_position.x, 1.5 - 0.28, "the body stops before the pillar")
	assert_gt(player.global_position.x, 0.7, "it went up to it")
	var blocked := failed_casts("shimmy/body").size() + failed_casts("shimmy/hand_room").size()
	assert_gt(blocked, 0, "the pillar is a failed ray")
	assert_out_of(pillar)
	assert_true(on_ledge(), "still on the ledge: %s" % [states])
	assert_no_engine_errors()


func test_sway_and_feet_points_follow_their_formulas() -> void:
	assert_vector3_near(ParkourHanging.sway_offset(0.04, 0.5, 0.5, true), Vector3(0, 0, 0.04), 1e-6)
	assert_vector3_near(
		ParkourHanging.sway_offset(0.04, 0.5, 0.5, false), Vector3(0, 0, -0.04), 1e-6
	)
	assert_vector3_near(
		ParkourClinging.foot_point(Vector3(0, 0.5, -1), Vector3.BACK, 0.02),
		Vector3(0, 0.5, -0.98),
		1e-6
	)


func test_every_ledge_preset_loads_and_drives_its_channels() -> void:
	var names: Array[String] = [
		"catching_ledge",
		"hanging_recovering",
		"hanging",
		"clinging",
		"climbing_up_muscle_up",
		"climbing_up_top_out",
		"wall_jumping",
	]
	var channels: Array[UltraAnimationChannels.Channel] = [
		UltraAnimationChannels.Channel.CORE_Y_OFFSET,
		UltraAnimationChannels.Channel.CORE_TILT,
		UltraAnimationChannels.Channel.SPINE_CURL,
		UltraAnimationChannels.Channel.LEFT_FOOT_POSITION,
		UltraAnimationChannels.Channel.RIGHT_FOOT_POSITION,
		UltraAnimationChannels.Channel.LEFT_KNEE_Y_ROTATION,
		UltraAnimationChannels.Channel.RIGHT_KNEE_Y_ROTATION,
		UltraAnimationChannels.Channel.LEFT_HAND_POSITION,
		UltraAnimationChannels.Channel.RIGHT_HAND_POSITION,
		UltraAnimationChannels.Channel.LEFT_ELBOW_Y_ROTATION,
		UltraAnimationChannels.Channel.RIGHT_ELBOW_Y_ROTATION,
	]
	for preset_name in names:
		var path := "res://drivers/states/%s.tres" % preset_name
		var layer := load(path) as UltraDriverLayer
		assert_not_null(layer, "%s loads as a driver layer" % path)
		if layer == null:
			continue
		var context := UltraDriverContext.new()
		for channel in channels:
			var driver := layer.get_channel_driver(channel, context)
			var channel_name := UltraAnimationChannels.NAMES[channel]
			assert_not_null(driver, "%s drives %s" % [preset_name, channel_name])
			if driver is UltraFloatDriver:
				var value := 0.0
				for i in 30:
					value = (driver as UltraFloatDriver).drive(value, 1.0 / 60.0, context)
				assert_true(is_finite(value), "%s %s finite" % [preset_name, channel_name])
			elif driver is UltraVector3Driver:
				var point := Vector3(0.3, 1.0, 0.2)
				for i in 30:
					point = (driver as UltraVector3Driver).drive(point, 1.0 / 60.0, context)
				assert_true(point.is_finite(), "%s %s finite" % [preset_name, channel_name])
		# The elbows bend the way the preset says.
		var elbow := (
			layer.get_channel_driver(UltraAnimationChannels.Channel.LEFT_ELBOW_Y_ROTATION, context)
			as UltraFloatDriver
		)
		var bent := 0.0
		for i in 120:
			bent = elbow.drive(bent, 1.0 / 60.0, context)
		assert_gt(bent, deg_to_rad(30.0), "%s bends the left elbow" % preset_name)
