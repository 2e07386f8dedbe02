extends AnimTest
## UltraLimbIK: reach within 1 mm, bone lengths kept, elbow on the bend side, straight limb when
## out of reach, and no NaN from degenerate input.

const UltraLimbIK := preload("res://addons/ultraversal/ik/ultra_limb_ik.gd")
const UltraLimbPose := preload("res://addons/ultraversal/ik/ultra_limb_pose.gd")
const SEED := 20240601
const SAMPLES := 1000
const MM := 0.001

var rng: RandomNumberGenerator


func before_each() -> void:
	super()
	rng = RandomNumberGenerator.new()
	rng.seed = SEED


func _random_unit() -> Vector3:
	var v := Vector3(rng.randf_range(-1, 1), rng.randf_range(-1, 1), rng.randf_range(-1, 1))
	while v.length_squared() < 0.01 or v.length_squared() > 1.0:
		v = Vector3(rng.randf_range(-1, 1), rng.randf_range(-1, 1), rng.randf_range(-1, 1))
	return v.normalized()


## Random limbs and targets strictly inside the reachable shell.
func _random_case() -> Dictionary:
	var a := rng.randf_range(0.1, 0.6)
	var b := rng.randf_range(0.1, 0.6)
	var c_min := absf(a - b) + UltraLimbIK.EPSILON
	var c := rng.randf_range(c_min + 0.002, a + b - 0.002)
	var root := Vector3(rng.randf_range(-2, 2), rng.randf_range(-2, 2), rng.randf_range(-2, 2))
	return {
		"a": a,
		"b": b,
		"root": root,
		"target": root + _random_unit() * c,
		"bend": _random_unit(),
		"spin": rng.randf_range(-PI, PI),
		"yaw": rng.randf_range(-PI, PI),
	}


func _solve(case: Dictionary, pose: UltraLimbPose = null) -> UltraLimbPose:
	return UltraLimbIK.solve(
		case["root"] as Vector3,
		case["target"] as Vector3,
		case["a"] as float,
		case["b"] as float,
		case["bend"] as Vector3,
		case["spin"] as float,
		case["yaw"] as float,
		pose
	)


static func _pose_is_finite(pose: UltraLimbPose) -> bool:
	return (
		pose.root.is_finite()
		and pose.elbow.is_finite()
		and pose.end.is_finite()
		and pose.bend_direction.is_finite()
		and pose.upper_rotation.is_finite()
		and pose.lower_rotation.is_finite()
		and is_finite(pose.limb_length)
	)


func test_random_reachable_targets_are_reached_within_a_millimetre() -> void:
	var pose := UltraLimbPose.new()
	var worst_end := 0.0
	var worst_fk := 0.0
	var missed := 0
	for i in SAMPLES:
		var case := _random_case()
		_solve(case, pose)
		var target := case["target"] as Vector3
		worst_end = maxf(worst_end, pose.end.distance_to(target))
		var fk := pose.forward_end(case["a"] as float, case["b"] as float)
		worst_fk = maxf(worst_fk, fk.distance_to(target))
		if not pose.reached:
			missed += 1
	assert_lt(worst_end, MM, "end position on the target")
	assert_lt(worst_fk, MM, "the two bone rotations put the end on the target")
	assert_eq(missed, 0, "every reachable target reports reached")


func test_random_solves_keep_both_bone_lengths() -> void:
	var worst := 0.0
	for i in SAMPLES:
		var case := _random_case()
		var pose := _solve(case)
		var upper := pose.elbow.distance_to(pose.root)
		var lower := pose.end.distance_to(pose.elbow)
		worst = maxf(worst, absf(upper - (case["a"] as float)))
		worst = maxf(worst, absf(lower - (case["b"] as float)))
	assert_lt(worst, 1e-5, "bone lengths kept (worst error %.7f m)" % worst)


func test_bone_rotations_point_along_the_bones() -> void:
	var worst := 0.0
	for i in SAMPLES:
		var case := _random_case()
		var pose := _solve(case)
		var upper_dir := (pose.elbow - pose.root).normalized()
		var lower_dir := (pose.end - pose.elbow).normalized()
		worst = maxf(worst, (pose.upper_rotation * Vector3.UP).distance_to(upper_dir))
		worst = maxf(worst, (pose.lower_rotation * Vector3.UP).distance_to(lower_dir))
	assert_lt(worst, 1e-4)


func test_middle_joint_folds_about_the_bones_x_axis_towards_minus_z() -> void:
	# The canonical bone frame: the lower bone leaves the elbow toward the upper bone's −Z.
	var worst := 0.0
	for i in 200:
		var pose := _solve(_random_case())
		var hinge_upper := pose.upper_rotation * Vector3.RIGHT
		var hinge_lower := pose.lower_rotation * Vector3.RIGHT
		worst = maxf(worst, hinge_upper.distance_to(hinge_lower))
		var lower_dir := (pose.end - pose.elbow).normalized()
		var forward := pose.upper_rotation * Vector3.FORWARD
		assert_true(forward.dot(lower_dir) >= -1e-4, "fold toward −Z")
	assert_lt(worst, 1e-4, "one hinge axis shared by both bones")


func test_elbow_lies_on_the_bend_side() -> void:
	var wrong_side := 0
	for i in SAMPLES:
		var case := _random_case()
		case["spin"] = 0.0
		case["yaw"] = 0.0
		var pose := _solve(case)
		var limb := ((case["target"] as Vector3) - pose.root).normalized()
		# The bend vector is given for a limb hanging DOWN; rotate it onto this limb.
		var bend := UltraLimbIK.shortest_arc(UltraLimbIK.DOWN, limb) * (case["bend"] as Vector3)
		var bend_perp := bend - limb * limb.dot(bend)
		var elbow_offset := pose.elbow - pose.root
		var elbow_perp := elbow_offset - limb * limb.dot(elbow_offset)
		if bend_perp.length() > 0.05 and elbow_perp.dot(bend_perp) <= 0.0:
			wrong_side += 1
	assert_eq(wrong_side, 0, "elbows on the bend side")


func test_knee_bends_forward_for_a_leg_hanging_down() -> void:
	var pose := UltraLimbIK.solve(
		Vector3(0, 1, 0), Vector3(0, 0.3, 0), 0.45, 0.42, Vector3.FORWARD, 0.0, 0.0
	)
	assert_lt(pose.elbow.z, -0.1, "knee in front (−Z)")
	assert_almost_eq(pose.elbow.x, 0.0, 1e-6)


func test_core_yaw_turns_the_bend_vector_with_the_torso() -> void:
	var yaw := deg_to_rad(90.0)
	var pose := UltraLimbIK.solve(
		Vector3(0, 1, 0), Vector3(0, 0.3, 0), 0.45, 0.42, Vector3.FORWARD, 0.0, yaw
	)
	# Forward turned 90° to the left (about UP) is −X.
	var expected := Quaternion(Vector3.UP, yaw) * Vector3.FORWARD
	assert_vector3_near(pose.bend_direction, expected, 1e-5)
	assert_lt(pose.elbow.x, -0.1)


func test_joint_spin_rotates_the_elbow_about_the_limb() -> void:
	var straight := UltraLimbIK.solve(
		Vector3.ZERO, Vector3(0, -0.5, 0), 0.3, 0.3, Vector3.FORWARD, 0.0, 0.0
	)
	var spun := UltraLimbIK.solve(
		Vector3.ZERO, Vector3(0, -0.5, 0), 0.3, 0.3, Vector3.FORWARD, PI / 2.0, 0.0
	)
	var expected := Quaternion(Vector3.DOWN, PI / 2.0) * straight.elbow
	assert_vector3_near(spun.elbow, expected, 1e-5)


func test_unreachable_targets_give_a_straight_limb_pointing_at_the_target() -> void:
	for i in 200:
		var case := _random_case()
		var a := case["a"] as float
		var b := case["b"] as float
		var root := case["root"] as Vector3
		var direction := _random_unit()
		var target := root + direction * (a + b) * rng.randf_range(1.01, 5.0)
		case["target"] = target
		var pose := _solve(case)
		assert_false(pose.reached, "out of reach")
		assert_vector3_near(pose.end, root + direction * (a + b), 1e-5, "end at full reach")
		var upper_dir := (pose.elbow - root).normalized()
		assert_vector3_near(upper_dir, direction, 1e-4, "upper bone points at the target")
		var lower_dir := (pose.end - pose.elbow).normalized()
		assert_vector3_near(lower_dir, direction, 1e-4, "lower bone points at the target")
		assert_vector3_near(
			pose.forward_end(a, b), pose.end, 1e-4, "rotations agree with the straight limb"
		)


func test_too_close_targets_fold_to_the_shortest_limb() -> void:
	var pose := UltraLimbIK.solve(
		Vector3.ZERO, Vector3(0, -0.05, 0), 0.4, 0.2, Vector3.FORWARD, 0.0, 0.0
	)
	assert_false(pose.reached)
	assert_almost_eq(pose.limb_length, 0.2 + UltraLimbIK.EPSILON, 1e-6)
	assert_almost_eq(pose.elbow.distance_to(pose.root), 0.4, 1e-5)
	assert_almost_eq(pose.end.distance_to(pose.elbow), 0.2, 1e-5)


func test_obtuse_root_angle_keeps_both_lengths() -> void:
	# Lower bone much longer than the upper: the elbow's foot lies behind the root.
	var pose := UltraLimbIK.solve(
		Vector3.ZERO, Vector3(0, -0.25, 0), 0.3, 0.5, Vector3.FORWARD, 0.0, 0.0
	)
	assert_true(pose.reached)
	assert_almost_eq(pose.elbow.distance_to(pose.root), 0.3, 1e-5)
	assert_almost_eq(pose.end.distance_to(pose.elbow), 0.5, 1e-5)
	assert_gt(pose.elbow.y, 0.0, "elbow behind (above) the root")


func test_degenerate_inputs_give_no_nan() -> void:
	var nan3 := Vector3(NAN, 0, 0)
	var inf3 := Vector3(0, INF, -INF)
	var cases: Array[Array] = [
		[Vector3.ZERO, Vector3.ZERO, 0.3, 0.3, Vector3.FORWARD, 0.0, 0.0],
		[Vector3.ONE, Vector3.ONE, 0.3, 0.2, Vector3.ZERO, 0.0, 0.0],
		[Vector3.ZERO, Vector3(0, -0.4, 0), 0.3, 0.3, Vector3.DOWN, 0.0, 0.0],
		[Vector3.ZERO, Vector3(0, 0.4, 0), 0.3, 0.3, Vector3.UP, 0.0, 0.0],
		[Vector3.ZERO, Vector3(0, 0, -0.4), 0.3, 0.3, Vector3.FORWARD, 0.0, 0.0],
		[Vector3.ZERO, nan3, 0.3, 0.3, Vector3.FORWARD, 0.0, 0.0],
		[Vector3.ZERO, inf3, 0.3, 0.3, Vector3.FORWARD, 0.0, 0.0],
		[Vector3.ZERO, Vector3(0, -0.4, 0), 0.3, 0.3, nan3, 0.0, 0.0],
		[Vector3.ZERO, Vector3(0, -0.4, 0), 0.3, 0.3, inf3, 0.0, 0.0],
		[nan3, Vector3(0, -0.4, 0), 0.3, 0.3, Vector3.FORWARD, NAN, INF],
		[Vector3.ZERO, Vector3(0, -0.4, 0), 0.0, NAN, Vector3.FORWARD, 0.0, 0.0],
		[Vector3.ZERO, Vector3(0, -0.4, 0), -1.0, INF, Vector3.FORWARD, 0.0, 0.0],
		[Vector3.ZERO, Vector3(1e30, 0, 0), 0.3, 0.3, Vector3.FORWARD, 0.0, 0.0],
		[Vector3.ZERO, Vector3(1e-12, 0, 0), 0.3, 0.3, Vector3(1e-20, 0, 0), 0.0, 0.0],
	]
	var bad: Array[int] = []
	for i in cases.size():
		var c := cases[i]
		var pose := UltraLimbIK.solve(
			c[0] as Vector3,
			c[1] as Vector3,
			c[2] as float,
			c[3] as float,
			c[4] as Vector3,
			c[5] as float,
			c[6] as float
		)
		if not _pose_is_finite(pose):
			bad.append(i)
		elif absf(pose.upper_rotation.length() - 1.0) > 1e-4:
			bad.append(i)
	assert_eq(bad, [] as Array[int], "cases giving NaN or invalid rotations: %s" % [bad])
	assert_no_engine_errors()


func test_invalid_target_is_not_reported_reached() -> void:
	var pose := UltraLimbIK.solve(
		Vector3.ZERO, Vector3(NAN, 0, 0), 0.3, 0.3, Vector3.FORWARD, 0.0, 0.0
	)
	assert_false(pose.reached)


func test_solve_reuses_the_given_pose() -> void:
	var pose := UltraLimbPose.new()
	var returned := UltraLimbIK.solve(
		Vector3.ZERO, Vector3(0, -0.4, 0), 0.3, 0.3, Vector3.FORWARD, 0.0, 0.0, pose
	)
	assert_true(returned == pose, "the same object")


func test_end_rotation_global_ignores_the_lower_bone_local_adds_to_it() -> void:
	var lower := Quaternion(Vector3.RIGHT, 0.7)
	var value := Quaternion(Vector3.UP, 0.3)
	var global := UltraLimbIK.end_rotation(UltraLimbIK.EndMode.GLOBAL, lower, value)
	var local := UltraLimbIK.end_rotation(UltraLimbIK.EndMode.LOCAL, lower, value)
	assert_quaternion_near(global, value, 1e-6)
	assert_quaternion_near(local, lower * value, 1e-6)


func test_shortest_arc_handles_opposite_vectors() -> void:
	var q := UltraLimbIK.shortest_arc(Vector3.DOWN, Vector3.UP)
	assert_vector3_near(q * Vector3.DOWN, Vector3.UP, 1e-6)
	var r := UltraLimbIK.shortest_arc(Vector3.DOWN, Vector3.RIGHT)
	assert_vector3_near(r * Vector3.DOWN, Vector3.RIGHT, 1e-6)


func test_bone_frame_is_the_frame_stage_3_gives_the_upper_bone() -> void:
	var worst := 0.0
	for i in SAMPLES:
		var pose := _solve(_random_case())
		var along_upper := (pose.elbow - pose.root).normalized()
		var along_lower := (pose.end - pose.elbow).normalized()
		var frame := UltraLimbIK.bone_frame(along_upper, along_lower)
		worst = maxf(worst, rotation_between(frame, pose.upper_rotation))
	assert_lt(worst, 1e-3, "bone_frame(upper, lower) = stage 3's upper rotation")
	# The fold side's part along the bone does not count; a fold side along it still gives a frame.
	var frame := UltraLimbIK.bone_frame(Vector3.DOWN, Vector3(0.0, -5.0, 1.0))
	assert_vector3_near(frame * Vector3.UP, Vector3.DOWN, 1e-6, "+Y along the bone")
	assert_vector3_near(frame * Vector3.FORWARD, Vector3.BACK, 1e-6, "−Z toward the fold side")
	assert_true(UltraLimbIK.bone_frame(Vector3.DOWN, Vector3.DOWN).is_finite(), "degenerate")
