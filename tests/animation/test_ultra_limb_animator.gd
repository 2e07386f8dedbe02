extends AnimTest
## UltraLimbAnimator on the mannequin: hands and feet land on their targets, the bones keep their
## lengths, the elbow and knee bend to their side, end bones follow the mode, no NaN on bones.

const UltraLimbIK := preload("res://addons/ultraversal/ik/ultra_limb_ik.gd")
const MM := 0.001

var model: UltraPlayerModel
var skeleton: Skeleton3D


func before_each() -> void:
	super()
	model = add_mannequin()
	skeleton = model.skeleton


func _bone_origin(bone_name: String) -> Vector3:
	return bone_pose(skeleton, bone_name).origin


func _bone_rotation(bone_name: String) -> Quaternion:
	return bone_pose(skeleton, bone_name).basis.get_rotation_quaternion()


func test_hand_lands_on_its_target_within_a_millimetre() -> void:
	var target := Vector3(-0.35, 1.2, -0.3)
	model.left_arm.target_position = target
	await advance(model)
	assert_vector3_near(_bone_origin("LeftHand"), target, MM)


func test_feet_land_on_their_targets_while_the_torso_moves() -> void:
	var rng := RandomNumberGenerator.new()
	rng.seed = 7
	for i in 20:
		model.torso.core_y_offset = rng.randf_range(-0.3, 0.0)
		model.torso.core_yaw = rng.randf_range(-1.0, 1.0)
		model.torso.core_tilt = rng.randf_range(-0.4, 0.4)
		var left := Vector3(rng.randf_range(-0.3, 0.1), rng.randf_range(0.05, 0.4), -0.2)
		var right := Vector3(rng.randf_range(-0.1, 0.3), rng.randf_range(0.05, 0.4), 0.1)
		model.left_leg.target_position = left
		model.right_leg.target_position = right
		await advance(model)
		assert_vector3_near(_bone_origin("LeftFoot"), left, MM, "left foot, pose %d" % i)
		assert_vector3_near(_bone_origin("RightFoot"), right, MM, "right foot, pose %d" % i)


func test_random_hand_targets_are_reached_and_bone_lengths_kept() -> void:
	var rng := RandomNumberGenerator.new()
	rng.seed = 11
	var lengths := model.right_arm.bone_lengths()
	var missed := 0
	for i in 100:
		var shoulder := _bone_origin("RightUpperArm")
		var direction := Vector3(
			rng.randf_range(-1, 1), rng.randf_range(-1, 1), rng.randf_range(-1, 1)
		)
		if direction.length_squared() < 0.01:
			continue
		var reach := rng.randf_range(0.05, 0.52)
		var target := shoulder + direction.normalized() * reach
		model.right_arm.target_position = target
		await advance(model)
		if _bone_origin("RightHand").distance_to(target) > MM:
			missed += 1
		var upper := _bone_origin("RightLowerArm").distance_to(_bone_origin("RightUpperArm"))
		var lower := _bone_origin("RightHand").distance_to(_bone_origin("RightLowerArm"))
		assert_almost_eq(upper, lengths.x, 1e-4, "upper arm length")
		assert_almost_eq(lower, lengths.y, 1e-4, "forearm length")
	assert_eq(missed, 0, "every reachable hand target reached")


func test_knee_bends_forward_when_the_pelvis_drops() -> void:
	model.torso.core_y_offset = -0.25
	model.left_leg.target_position = Vector3(-0.1, 0.08, 0.0)
	await advance(model)
	var knee := _bone_origin("LeftLowerLeg")
	assert_lt(knee.z, -0.1, "knee in front of the hip and ankle")


func test_knee_follows_the_torso_yaw() -> void:
	model.torso.core_y_offset = -0.25
	model.torso.core_yaw = deg_to_rad(90.0)
	model.left_leg.target_position = Vector3(-0.1, 0.08, 0.0)
	await advance(model)
	var knee := _bone_origin("LeftLowerLeg") - _bone_origin("LeftUpperLeg")
	assert_lt(knee.x, -0.1, "turned 90° left, the knee points to −X")


func test_unreachable_target_stretches_the_arm_toward_it() -> void:
	var shoulder := _bone_origin("LeftUpperArm")
	var target := shoulder + Vector3(0, 0, -3.0)
	model.left_arm.target_position = target
	await advance(model)
	var lengths := model.left_arm.bone_lengths()
	var expected := shoulder + Vector3(0, 0, -1) * (lengths.x + lengths.y)
	assert_vector3_near(_bone_origin("LeftHand"), expected, MM)
	assert_false(model.left_arm.pose.reached)


func test_target_node_overrides_the_target_position() -> void:
	var marker := Marker3D.new()
	model.add_child(marker)
	model.position = Vector3(5, 0, 2)
	marker.global_position = Vector3(5.3, 1.1, 1.7)
	model.right_arm.target_node = marker
	await advance(model)
	var hand := skeleton.global_transform * _bone_origin("RightHand")
	assert_vector3_near(hand, marker.global_position, MM)


func test_global_end_mode_keeps_the_foot_level_whatever_the_shin_does() -> void:
	var rest := skeleton.get_bone_global_rest(skeleton.find_bone("LeftFoot"))
	model.left_leg.end_rotation_mode = UltraLimbIK.EndMode.GLOBAL
	model.left_leg.end_rotation = Vector3.ZERO
	model.torso.core_y_offset = -0.3
	model.left_leg.target_position = Vector3(-0.1, 0.2, -0.2)
	await advance(model)
	assert_quaternion_near(_bone_rotation("LeftFoot"), rest.basis.get_rotation_quaternion(), 1e-4)
	var yaw := Vector3(0, deg_to_rad(30.0), 0)
	model.left_leg.end_rotation = yaw
	await advance(model)
	var expected := Quaternion.from_euler(yaw) * rest.basis.get_rotation_quaternion()
	assert_quaternion_near(_bone_rotation("LeftFoot"), expected, 1e-4)


func test_local_end_mode_rotates_the_hand_on_top_of_the_forearm() -> void:
	var hand := skeleton.find_bone("LeftHand")
	model.left_arm.end_rotation_mode = UltraLimbIK.EndMode.LOCAL
	model.left_arm.end_rotation = Vector3(0.4, 0, 0)
	model.left_arm.target_position = Vector3(-0.4, 1.1, -0.3)
	await advance(model)
	var forearm := _bone_rotation("LeftLowerArm")
	var rest_local := skeleton.get_bone_rest(hand).basis.get_rotation_quaternion()
	var expected := forearm * rest_local * Quaternion.from_euler(Vector3(0.4, 0, 0))
	assert_quaternion_near(_bone_rotation("LeftHand"), expected, 1e-4)


func test_nan_parameters_never_reach_a_bone() -> void:
	await advance(model)
	model.left_arm.target_position = Vector3(NAN, 1.0, 0.0)
	model.left_arm.bend_vector = Vector3(INF, 0, 0)
	model.left_arm.joint_spin_angle = NAN
	model.left_arm.end_rotation = Vector3(NAN, 0, 0)
	model.torso.core_yaw = NAN
	model.torso.core_x_offset = INF
	model.head.look_angle = Vector2(NAN, INF)
	await advance(model)
	var bad: Array[String] = []
	for bone in skeleton.get_bone_count():
		var pose := bone_pose(skeleton, skeleton.get_bone_name(bone))
		if not pose.is_finite():
			bad.append(skeleton.get_bone_name(bone))
	assert_eq(bad, [] as Array[String], "bones with non-finite poses")
	assert_no_engine_errors()


func test_limb_slots_are_published_after_an_update() -> void:
	var target := Vector3(0.3, 1.0, -0.2)
	model.right_arm.target_position = target
	await advance(model)
	var slot := (
		model.slot_transforms.get(UltraModelAnimator.Slot.HAND_R, Transform3D()) as Transform3D
	)
	assert_vector3_near(slot.origin, target, MM, "hand slot on the target")
	var world := model.get_slot_global_transform(UltraModelAnimator.Slot.HAND_R)
	assert_vector3_near(world.origin, skeleton.global_transform * target, MM)


func test_missing_bones_leave_the_skeleton_alone_and_warn() -> void:
	model.left_arm.upper_bone = &"NoSuchBone"
	model.left_arm.target_position = Vector3(-0.3, 1.6, -0.4)
	await advance(model)
	var rest := skeleton.get_bone_global_rest(skeleton.find_bone("LeftHand")).origin
	assert_vector3_near(_bone_origin("LeftHand"), rest, 1e-5, "left arm stays at rest")
	var warnings := model.left_arm._get_configuration_warnings()
	assert_eq(warnings.size(), 1)
