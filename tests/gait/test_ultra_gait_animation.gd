extends ProjectTest
## UltraGaitAnimation: the curve blend of the thesis and the pose it samples.

const UltraGaitPose := preload("res://addons/ultraversal/gait/ultra_gait_pose.gd")


func _line(from: float, to: float, x0: float = -1.0, x1: float = 1.0) -> Curve:
	var curve := Curve.new()
	curve.min_domain = x0
	curve.max_domain = x1
	curve.min_value = minf(from, to) - 1.0
	curve.max_value = maxf(from, to) + 1.0
	curve.add_point(Vector2(x0, from), 0, 0, Curve.TANGENT_LINEAR, Curve.TANGENT_LINEAR)
	curve.add_point(Vector2(x1, to), 0, 0, Curve.TANGENT_LINEAR, Curve.TANGENT_LINEAR)
	return curve


func _bump(height: float) -> Curve:
	var curve := Curve.new()
	curve.max_value = height
	curve.add_point(Vector2(0.0, 0.0), 0, 0, Curve.TANGENT_LINEAR, Curve.TANGENT_LINEAR)
	curve.add_point(Vector2(0.5, height), 0, 0, Curve.TANGENT_LINEAR, Curve.TANGENT_LINEAR)
	curve.add_point(Vector2(1.0, 0.0), 0, 0, Curve.TANGENT_LINEAR, Curve.TANGENT_LINEAR)
	return curve


func _animation(lift: float) -> UltraGaitAnimation:
	var animation := UltraGaitAnimation.new()
	animation.foot_z_curve = _line(-1.0, 1.0)
	animation.swing_foot_y_offset_curve = _bump(lift)
	animation.stance_half_width = 0.1
	return animation


func test_curve_blend_picks_the_first_at_zero_and_the_second_at_one() -> void:
	var a := _line(0.0, 0.0)
	var b := _line(2.0, 2.0)
	assert_almost_eq(UltraGaitAnimation.sample_curve_blend(a, b, 0.0, 0.0), 0.0, 1e-5)
	assert_almost_eq(UltraGaitAnimation.sample_curve_blend(a, b, 0.0, -3.0), 0.0, 1e-5)
	assert_almost_eq(UltraGaitAnimation.sample_curve_blend(a, b, 0.0, 1.0), 2.0, 1e-5)
	assert_almost_eq(UltraGaitAnimation.sample_curve_blend(a, b, 0.0, 7.0), 2.0, 1e-5)
	assert_almost_eq(UltraGaitAnimation.sample_curve_blend(a, b, 0.0, 0.25), 0.5, 1e-5)


func test_a_missing_curve_samples_as_zero() -> void:
	assert_eq(UltraGaitAnimation.sample_curve_blend(null, null, 0.3, 0.5), 0.0)
	assert_almost_eq(
		UltraGaitAnimation.sample_curve_blend(null, _line(4.0, 4.0), 0.0, 0.5), 2.0, 1e-5
	)


func test_feet_mirror_each_other_along_the_step() -> void:
	var gait := UltraGaitState.new()
	gait.current_step_length = 0.8
	var pose := _animation(0.1).sample_pose(gait)
	# cycle −1: the right foot is behind (+z), the left in front.
	assert_vector3_near(pose.left_foot, Vector3(-0.1, 0.0, -0.4), 1e-4)
	assert_vector3_near(pose.right_foot, Vector3(0.1, 0.0, 0.4), 1e-4)


func test_the_swing_foot_lifts_mid_step_and_the_stance_foot_stays_down() -> void:
	var gait := UltraGaitState.new()
	gait.advance(0.5)
	var pose := _animation(0.12).sample_pose(gait)
	assert_almost_eq(pose.right_foot.y, 0.12, 1e-4, "right swings while the left bears")
	assert_almost_eq(pose.left_foot.y, 0.0, 1e-4)
	gait.advance(1.0)
	pose = _animation(0.12).sample_pose(gait)
	assert_almost_eq(pose.left_foot.y, 0.12, 1e-4, "then the left swings")
	assert_almost_eq(pose.right_foot.y, 0.0, 1e-4)


func test_blend_weight_mixes_walk_and_run() -> void:
	var gait := UltraGaitState.new()
	gait.advance(0.5)
	var walk := _animation(0.1)
	var run := _animation(0.3)
	var pose := UltraGaitAnimation.sample_blend(walk, run, gait, 0.5)
	assert_almost_eq(pose.right_foot.y, 0.2, 1e-4)
	pose = UltraGaitAnimation.sample_blend(walk, run, gait, NAN)
	assert_almost_eq(pose.right_foot.y, 0.1, 1e-4, "a NaN weight falls back to walk")


func test_hands_swing_against_the_feet() -> void:
	var animation := _animation(0.1)
	animation.hand_z_offset_curve = _line(0.2, -0.2)
	var gait := UltraGaitState.new()
	var pose := animation.sample_pose(gait)
	# cycle −1: left foot forward, so the left hand is back (+z) and the right hand forward.
	assert_gt(pose.left_hand.z, 0.0)
	assert_lt(pose.right_hand.z, 0.0)
	assert_almost_eq(pose.left_hand.x, -pose.right_hand.x, 1e-5, "mirrored sideways")


func test_damping_curve_halves_the_distance_smoothness_times_a_second() -> void:
	var damping := UltraDampingCurve.new()
	damping.curve = _line(1.0, 1.0)
	damping.smoothness = 10.0
	assert_almost_eq(damping.sample_damped(0.0, 0.0, 0.1), 0.5, 1e-5)
	assert_almost_eq(damping.sample_damped(0.0, 0.0, 0.2), 0.75, 1e-5)
	assert_almost_eq(damping.sample_damped(0.0, 0.0, 0.1, false), 1.0, 1e-5, "undamped")


func test_damping_curves_are_followed_from_the_current_values_then_blended() -> void:
	var walk := _animation(0.1)
	var run := _animation(0.2)
	walk.core_y_offset_curve = UltraDampingCurve.new()
	walk.core_y_offset_curve.curve = _line(1.0, 1.0)
	walk.core_y_offset_curve.smoothness = 10.0
	run.core_y_offset_curve = UltraDampingCurve.new()
	run.core_y_offset_curve.curve = _line(3.0, 3.0)
	run.core_y_offset_curve.smoothness = 20.0
	var gait := UltraGaitState.new()
	var from := UltraGaitPose.new()
	from.core_y_offset = 0.2
	# Walk: lerp(0.2, 1, 1 − 2^(−0.1·10)) = 0.6; run: lerp(0.2, 3, 1 − 2^(−0.1·20)) = 2.3.
	var walking := UltraGaitAnimation.sample_blend(walk, run, gait, 0.0, null, 0.1, from)
	assert_almost_eq(walking.core_y_offset, 0.6, 1e-5, "walk alone, damped by its smoothness")
	var half := UltraGaitAnimation.sample_blend(walk, run, gait, 0.5, null, 0.1, from)
	assert_almost_eq(half.core_y_offset, lerpf(0.6, 2.3, 0.5), 1e-5, "each damped, then blended")
	var undamped := UltraGaitAnimation.sample_blend(walk, run, gait, 0.5)
	assert_almost_eq(undamped.core_y_offset, 2.0, 1e-5, "no delta: the curves' values")
	walk.core_y_offset_curve.smoothness = 0.0
	var snapped := UltraGaitAnimation.sample_blend(walk, run, gait, 0.0, null, 0.1, from)
	assert_almost_eq(snapped.core_y_offset, 1.0, 1e-5, "smoothness 0: no damping")


func test_editing_a_nested_curve_notifies_the_animation() -> void:
	var animation := _animation(0.1)
	watch_signals(animation)
	animation.swing_foot_y_offset_curve.set_point_value(1, 0.2)
	assert_signal_emitted(animation, "changed")


func test_walk_and_run_presets_give_a_plausible_mid_step() -> void:
	var walk := load("res://drivers/gait/walk_animation.tres") as UltraGaitAnimation
	var run := load("res://drivers/gait/run_animation.tres") as UltraGaitAnimation
	assert_not_null(walk)
	assert_not_null(run)
	var gait := UltraGaitState.new()
	gait.current_step_length = 0.7
	gait.advance(0.5)
	var walking := walk.sample_pose(gait)
	var running := run.sample_pose(gait)
	assert_between(walking.right_foot.y, 0.05, 0.2, "walk lifts the swinging foot")
	assert_gt(running.right_foot.y, walking.right_foot.y, "run lifts it higher")
	assert_lt(absf(walking.left_foot.z), 0.36, "feet stay within half a step")
	assert_lt(running.core_tilt, walking.core_tilt, "run leans further forward")


func test_editing_a_damping_curves_inner_curve_notifies_the_animation() -> void:
	var animation := _animation(0.1)
	var bob := UltraDampingCurve.new()
	bob.curve = _bump(0.03)
	animation.core_y_offset_curve = bob
	watch_signals(animation)
	bob.curve.set_point_value(1, 0.05)
	assert_signal_emitted(animation, "changed")
