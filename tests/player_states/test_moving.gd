extends PlayerStatesTest
## Moving: walking and running speeds, the gait blend, stopping, walls.

const UltraReplayFrame := preload("res://addons/ultraversal/replay/ultra_replay_frame.gd")

var _phases: Array[int] = []


func _moving() -> ParkourMoving:
	return player.get_node("States/Moving") as ParkourMoving


func test_walking_accelerates_to_the_walk_top_speed() -> void:
	level.add_floor()
	await spawn(Vector3.ZERO)
	hold(&"move_forward")
	await step_physics(90)
	var walk := _moving().walk_configuration
	assert_eq(state(), "Moving")
	assert_almost_eq(player.velocity_h.length(), walk.top_speed, 0.05, "walk top speed")
	assert_almost_eq(_moving().blend_weight, 0.0, 0.001, "walk animation")
	assert_lt(player.global_position.z, -1.5, "went forward (−Z)")


func test_running_reaches_run_speed_and_the_blend_follows_the_speed() -> void:
	level.add_floor(Vector2(80, 80))
	await spawn(Vector3.ZERO)
	hold(&"move_forward")
	hold(&"run")
	var moving := _moving()
	var saw_middle := false
	for i in 150:
		await step_physics(1)
		if state() != "Moving" or moving.configuration == null:
			continue
		var speed := player.velocity_h.length()
		var expected := UltraGaitHelper.blend_for_speed(
			speed, moving.walk_configuration.top_speed, moving.run_configuration.top_speed
		)
		assert_almost_eq(moving.blend_weight, expected, 0.05, "blend follows the speed")
		if moving.blend_weight > 0.2 and moving.blend_weight < 0.8:
			saw_middle = true
	assert_almost_eq(player.velocity_h.length(), moving.run_configuration.top_speed, 0.1, "run")
	assert_almost_eq(moving.blend_weight, 1.0, 0.01, "run animation")
	assert_true(saw_middle, "walk and run blend on the way")


func test_stopping_from_a_run_grinds() -> void:
	level.add_floor(Vector2(80, 80))
	await spawn(Vector3.ZERO)
	hold(&"move_forward")
	hold(&"run")
	await step_physics(120)
	release_all()
	var stopped := await until_state("Default", 240)
	assert_true(stopped, "comes to a stop")
	assert_true(went_through(["Moving", "Grinding", "Default"]), "through Grinding: %s" % [states])
	assert_lt(player.velocity_h.length(), 0.3)
	assert_no_engine_errors()


func test_stopping_from_a_walk_takes_a_step_then_stands() -> void:
	level.add_floor()
	await spawn(Vector3.ZERO)
	hold(&"move_forward")
	await step_physics(60)
	var gait := _moving().get_gait_state()
	release(&"move_forward")
	await step_physics(1)
	assert_eq(_moving().phase, ParkourMoving.Phase.STOPPING, "the stopping phase")
	var steps := gait.stance_switch_count
	var stopped := await until_state("Default", 120)
	assert_true(stopped, "stands")
	assert_eq(gait.stance_switch_count, steps + 1, "after one step")
	assert_false(states.has("Grinding"), "a walk does not grind")


func test_walking_into_a_wall_neither_tunnels_nor_jitters() -> void:
	level.add_floor()
	level.add_box(Vector3(4, 3, 0.4), Vector3(0, 1.5, -2.2))
	await spawn(Vector3.ZERO)
	hold(&"move_forward")
	hold(&"run")
	var positions: Array[Vector3] = []
	for i in 180:
		await step_physics(1)
		assert_gt(player.global_position.z, -2.0 + 0.29, "never inside the wall")
		positions.append(player.global_position)
	var last := positions[positions.size() - 1]
	for i in range(positions.size() - 30, positions.size()):
		assert_vector3_near(positions[i], last, 0.002, "at rest against the wall")
	assert_no_engine_errors()


func test_the_debug_text_names_the_phase() -> void:
	assert_eq(ParkourMoving.PHASE_NAMES, PackedStringArray(ParkourMoving.Phase.keys()))
	level.add_floor()
	await spawn(Vector3.ZERO)
	hold(&"move_forward")
	await step_physics(5)
	var moving := _moving()
	assert_true(
		"\n".join(moving.get_debug_text()).contains(ParkourMoving.PHASE_NAMES[moving.phase]),
		"the current phase's name"
	)


func test_the_replay_records_the_players_casts_and_colliders_of_each_frame() -> void:
	level.add_floor()
	await spawn(Vector3.ZERO)
	var recorder := player.get_node("ReplayRecorder") as UltraReplayRecorder
	hold(&"move_forward")
	await step_physics(20)
	var last := recorder.replay.get_frame(recorder.replay.frame_count() - 1)
	var expected: Array = []
	for cast in player.get_last_frame_casts():
		expected.append(cast.to_plain())
	assert_gt(expected.size(), 0, "Moving casts its floor rays")
	assert_eq(last.player["casts"], expected, "the frame's casts, as plain data")
	var colliders: Array = last.player["colliders"]
	assert_gt(colliders.size(), 0)
	var recorded: Array = (colliders[0] as Dictionary)["transform"]
	var owner_id := -1
	for id in player.get_shape_owners():
		if not player.is_shape_owner_disabled(id):
			owner_id = id
			break
	var placed := player.global_transform * player.shape_owner_get_transform(owner_id)
	assert_eq(recorded, UltraReplayFrame.plain(placed), "where the enabled collider was")
	assert_eq(last.player["abilities"], _enabled_ability_names())
	assert_has(last.player["abilities"], "Roll")
	assert_true(StateMachine.disable_ability(player, ParkourRoll))
	await step_physics(1)
	last = recorder.replay.get_frame(recorder.replay.frame_count() - 1)
	assert_false(
		(last.player["abilities"] as Array).has("Roll"), "the names follow a disabled ability"
	)
	assert_eq(last.player["abilities"], _enabled_ability_names())
	player.get_node("Abilities/Slide").free()
	await step_physics(1)
	last = recorder.replay.get_frame(recorder.replay.frame_count() - 1)
	assert_false((last.player["abilities"] as Array).has("Slide"), "an ability that left")
	assert_eq(last.player["abilities"], _enabled_ability_names())


func test_recorded_casts_are_the_casts_as_they_were_in_their_frame() -> void:
	level.add_floor()
	await spawn(Vector3.ZERO)
	var recorder := player.get_node("ReplayRecorder") as UltraReplayRecorder
	var seen: Array[Array] = []
	var keep := func(frame: UltraReplayFrame) -> void:
		var plain: Array = []
		for cast in player.get_frame_casts():
			plain.append(cast.to_plain())
		seen.append([frame, plain])
	recorder.frame_recorded.connect(keep)
	hold(&"move_forward")
	await step_physics(10)
	hold(&"jump")
	await step_physics(20)
	recorder.frame_recorded.disconnect(keep)
	assert_eq(seen.size(), 30)
	for entry in seen:
		var frame := entry[0] as UltraReplayFrame
		assert_true(frame.has_deferred_casts(), "not read before now")
		assert_eq(frame.player["casts"], entry[1], "nothing changed a record after its frame")


func _enabled_ability_names() -> Array:
	var names: Array = []
	for ability in StateMachine.get_enabled_abilities(player):
		names.append(String(ability.name))
	return names
