extends PlayerStatesTest
## Default: standing on slopes and edges, and the body turning after the look.

const UltraFloorMatrix := preload("res://addons/ultraversal/casts/ultra_floor_matrix.gd")


func test_on_a_20_degree_slope_the_feet_touch_and_the_body_does_not_slide() -> void:
	level.add_floor()
	level.add_slope(20.0, Vector3(0, 0, 0), 6.0, 3.0)
	var on_slope := 3.0 * tan(deg_to_rad(20.0))
	await spawn(Vector3(0, on_slope + 0.02, -3.0), 60)
	assert_eq(state(), "Default")
	var settled := player.global_position
	await step_physics(120)
	assert_eq(state(), "Default", "still standing")
	assert_vector3_near(player.global_position, settled, 0.005, "the body does not slide")
	for i in 2:
		var foot := feet[i]
		var surface := floor_under(foot)
		var sole := foot.y - 0.08
		assert_almost_eq(sole, surface, 0.02, "foot %d within 2 cm of the slope under it" % i)
	assert_no_engine_errors()


func test_on_flat_ground_the_feet_stand_on_the_floor() -> void:
	level.add_floor()
	await spawn(Vector3.ZERO, 60)
	for i in 2:
		assert_almost_eq(feet[i].y - 0.08, 0.0, 0.02, "foot %d on the floor" % i)
	assert_gt(skeleton_updates, 30, "the skeleton is updated")


func test_standing_on_a_post_balances_on_one_foot() -> void:
	level.add_box(Vector3(0.1, 1.0, 0.1), Vector3(0, 0.5, 0))
	await spawn(Vector3(0, 1.0, 0), 60)
	assert_eq(state(), "Default", "the centre supports the body")
	var standing := StateMachine.get_current_state(player) as ParkourDefault
	assert_true(standing.is_balancing, "only the centre cell: balancing")
	assert_gt(feet[0].y - feet[1].y, 0.08, "the balancing layer lifts the left foot")


func test_a_foot_over_a_gap_keeps_the_other_pair() -> void:
	level.add_box(Vector3(2.0, 1.0, 2.0), Vector3(0, -0.5, 0))
	await spawn(Vector3(0.95, 0.0, 0), 30)
	assert_eq(state(), "Default", "a pair of cells still supports the body")
	var standing := StateMachine.get_current_state(player) as ParkourDefault
	assert_false(standing.is_balancing, "a pair supports it")
	assert_eq(standing.floor.choice, UltraFloorMatrix.Choice.ORTHOGONAL_PAIR, "the front/back pair")


func test_with_no_support_the_player_falls() -> void:
	level.add_floor(Vector2(4, 4), -3.0)
	await spawn(Vector3(0, 0.0, 0), 3)
	assert_has(states, "Falling", "nothing under the feet: Falling")
	var landed := await until_state("Default", 180)
	assert_true(landed, "lands and stands on the floor below")
	assert_almost_eq(player.global_position.y, -3.0, 0.02)


func test_body_yaw_follows_the_look_past_the_soft_threshold_never_past_the_hard() -> void:
	level.add_floor()
	await spawn(Vector3.ZERO, 10)
	var config := (
		(player.get_node("States/Default/BodyRotation") as UltraNaturalBodyRotationHelper).config
	)
	# A small look: only the head turns.
	player.look_angle.x = deg_to_rad(20.0)
	await step_physics(30)
	assert_almost_eq(player.body_y_rotation, 0.0, 0.001, "within the soft threshold")
	# A fast turn of the look: the body follows, never lagging past the hard threshold.
	var max_lag := 0.0
	for i in 90:
		player.look_angle.x = wrapf(player.look_angle.x + deg_to_rad(6.0), -PI, PI)
		await step_physics(1)
		max_lag = maxf(max_lag, absf(angle_difference(player.body_y_rotation, player.look_angle.x)))
	assert_lt(max_lag, config.head_follow_angle_hard_threshold + 0.001, "never past the hard one")
	assert_gt(max_lag, config.head_follow_angle_soft_threshold, "the turn was fast enough to lag")
	await step_physics(90)
	var lag := absf(angle_difference(player.body_y_rotation, player.look_angle.x))
	assert_lt(lag, config.head_follow_angle_soft_threshold + 0.01, "caught up past the soft one")
	assert_gt(absf(player.body_y_rotation), 0.5, "the body turned")
