extends AnimTest
## The animators on rigs of other conventions (RigBuilder): bones rolled about their length, T/A/I
## rests, centimetres under a node scaled 0.01, facing +Z, Godot's humanoid profile, a bent rest,
## clavicles, and the rig's measures (UltraRigProportions). Poses are set on the animators
## directly and read when final (skeleton updated by hand).

const UltraLimbIK := preload("res://addons/ultraversal/ik/ultra_limb_ik.gd")
const MM := 0.001
const ONE_DEGREE := PI / 180.0
const SEEDS: Array[int] = [3, 17, 101]
const POSES := 25


## A model (the mannequin's animators) with [param rig]'s bones, in the tree, updated by hand.
func add_rig_model(rig: Skeleton3D, units: float = 1.0) -> UltraPlayerModel:
	var model := (load(MANNEQUIN_PATH) as PackedScene).instantiate() as UltraPlayerModel
	RigBuilder.apply_to_model(model, rig, units)
	add_node(model)
	watch_skeleton(model.skeleton)
	return model


## Random channel values for [param model]: torso, look, hand and foot targets (metres in the
## skeleton's axes, around where a standing body has them).
static func random_pose(rng: RandomNumberGenerator) -> Dictionary:
	return {
		"core": Vector3(rng.randf_range(-0.05, 0.05), rng.randf_range(-0.3, 0.0), 0.0),
		"yaw": rng.randf_range(-0.8, 0.8),
		"tilt": rng.randf_range(-0.4, 0.3),
		"lean": rng.randf_range(-0.2, 0.2),
		"twist": rng.randf_range(-0.5, 0.5),
		"curl": rng.randf_range(-0.4, 0.2),
		"look": Vector2(rng.randf_range(-1.0, 1.0), rng.randf_range(-1.0, 1.0)),
		"hands":
		[
			Vector3(
				rng.randf_range(-0.6, 0.0), rng.randf_range(0.8, 1.9), rng.randf_range(-0.5, 0.3)
			),
			Vector3(
				rng.randf_range(0.0, 0.6), rng.randf_range(0.8, 1.9), rng.randf_range(-0.5, 0.3)
			),
		],
		"feet":
		[
			Vector3(
				rng.randf_range(-0.2, 0.0), rng.randf_range(0.08, 0.4), rng.randf_range(-0.3, 0.3)
			),
			Vector3(
				rng.randf_range(0.0, 0.2), rng.randf_range(0.08, 0.4), rng.randf_range(-0.3, 0.3)
			),
		],
		"spin": rng.randf_range(-0.5, 0.5),
	}


static func apply_pose(model: UltraPlayerModel, values: Dictionary) -> void:
	var core: Vector3 = values["core"]
	model.torso.core_x_offset = core.x
	model.torso.core_y_offset = core.y
	model.torso.core_z_offset = core.z
	model.torso.core_yaw = values["yaw"]
	model.torso.core_tilt = values["tilt"]
	model.torso.core_lean = values["lean"]
	model.torso.spine_twist = values["twist"]
	model.torso.spine_curl = values["curl"]
	model.head.look_angle = values["look"]
	var hands: Array = values["hands"]
	var feet: Array = values["feet"]
	model.left_arm.target_position = hands[0]
	model.right_arm.target_position = hands[1]
	model.left_leg.target_position = feet[0]
	model.right_leg.target_position = feet[1]
	model.left_arm.joint_spin_angle = values["spin"]
	model.right_leg.joint_spin_angle = -(values["spin"] as float)


## Every bone's final pose in world space at the last update.
func world_poses(model: UltraPlayerModel) -> Array[Transform3D]:
	var skeleton := model.skeleton
	var poses: Array[Transform3D] = []
	for bone in skeleton.get_bone_count():
		poses.append(skeleton.global_transform * bone_pose(skeleton, skeleton.get_bone_name(bone)))
	return poses


## A bone's rotation since its rest, in the skeleton's space, at the last update.
func turn_since_rest(skeleton: Skeleton3D, bone_name: String) -> Quaternion:
	var rest := skeleton.get_bone_global_rest(skeleton.find_bone(bone_name))
	var pose := bone_pose(skeleton, bone_name)
	return pose.basis.get_rotation_quaternion() * rest.basis.get_rotation_quaternion().inverse()


func test_the_facing_is_read_from_the_rest_pose() -> void:
	var mannequin := add_mannequin()
	assert_eq(UltraRigProportions.rest_forward(mannequin.skeleton), Vector3.FORWARD, "mannequin")
	var rigs := {
		"humanoid +Z": [RigBuilder.humanoid_skeleton(RigBuilder.Rest.T, true), Vector3.BACK],
		"humanoid −Z": [RigBuilder.humanoid_skeleton(RigBuilder.Rest.A, false), Vector3.FORWARD],
		"humanoid cm": [RigBuilder.humanoid_skeleton(RigBuilder.Rest.I, true, 100.0), Vector3.BACK],
		"profile": [RigBuilder.profile_skeleton(), Vector3.BACK],
	}
	for rig_name: String in rigs:
		var rig: Skeleton3D = rigs[rig_name][0]
		assert_eq(UltraRigProportions.rest_forward(rig), rigs[rig_name][1], rig_name)
		rig.free()


func test_every_bone_rolled_in_the_rest_moves_as_the_plain_mannequin() -> void:
	for seed in SEEDS:
		var plain := add_mannequin()
		# Rolled before it enters the tree: the animators read the rests when they first run.
		var rolled := (load(MANNEQUIN_PATH) as PackedScene).instantiate() as UltraPlayerModel
		RigBuilder.roll_rests(rolled.skeleton, seed)
		add_node(rolled)
		watch_skeleton(rolled.skeleton)
		# Control: the rolled rests really differ.
		var rest_change := 0.0
		for bone in plain.skeleton.get_bone_count():
			var a := plain.skeleton.get_bone_global_rest(bone).basis.get_rotation_quaternion()
			var b := rolled.skeleton.get_bone_global_rest(bone).basis.get_rotation_quaternion()
			rest_change = maxf(rest_change, rotation_between(a, b))
		assert_gt(rest_change, deg_to_rad(30.0), "seed %d rolls the rests" % seed)
		var rng := RandomNumberGenerator.new()
		rng.seed = seed
		var worst_distance := 0.0
		var worst_turn := 0.0
		for i in POSES:
			var values := random_pose(rng)
			apply_pose(plain, values)
			apply_pose(rolled, values)
			await advance(plain)
			await advance(rolled)
			for bone in plain.skeleton.get_bone_count():
				var bone_name := plain.skeleton.get_bone_name(bone)
				var a := bone_pose(plain.skeleton, bone_name).origin
				var b := bone_pose(rolled.skeleton, bone_name).origin
				worst_distance = maxf(worst_distance, a.distance_to(b))
				var turn_a := turn_since_rest(plain.skeleton, bone_name)
				var turn_b := turn_since_rest(rolled.skeleton, bone_name)
				worst_turn = maxf(worst_turn, rotation_between(turn_a, turn_b))
		assert_lt(worst_distance, MM, "seed %d: joints within 1 mm" % seed)
		assert_lt(worst_turn, ONE_DEGREE, "seed %d: each bone's turn since rest within 1°" % seed)


func test_t_a_and_i_rests_put_hands_and_feet_in_the_same_places() -> void:
	var models: Array[UltraPlayerModel] = []
	for rest: RigBuilder.Rest in [RigBuilder.Rest.T, RigBuilder.Rest.A, RigBuilder.Rest.I]:
		models.append(add_rig_model(RigBuilder.humanoid_skeleton(rest)))
	var ends := ["LeftHand", "RightHand", "LeftFoot", "RightFoot"]
	var rng := RandomNumberGenerator.new()
	rng.seed = 5
	var worst := 0.0
	var elbows_apart := 0.0
	for i in POSES:
		var values := random_pose(rng)
		for model: UltraPlayerModel in models:
			apply_pose(model, values)
			await advance(model)
		for end_name: String in ends:
			var t := bone_pose(models[0].skeleton, end_name).origin
			for model: UltraPlayerModel in models.slice(1):
				worst = maxf(worst, t.distance_to(bone_pose(model.skeleton, end_name).origin))
		var rest_elbow := models[2].skeleton.get_bone_global_rest(
			models[2].skeleton.find_bone("LeftLowerArm")
		)
		elbows_apart = maxf(
			elbows_apart,
			rest_elbow.origin.distance_to(
				(
					models[0]
					. skeleton
					. get_bone_global_rest(models[0].skeleton.find_bone("LeftLowerArm"))
					. origin
				)
			)
		)
	assert_lt(worst, MM, "hands and feet within 1 mm across T, A and I rests")
	assert_gt(elbows_apart, 0.2, "control: the rests put the elbows far apart")


func test_a_rig_in_centimetres_moves_as_the_same_rig_in_metres() -> void:
	var metres := add_rig_model(RigBuilder.humanoid_skeleton(RigBuilder.Rest.T, true, 1.0))
	var centimetres := add_rig_model(
		RigBuilder.humanoid_skeleton(RigBuilder.Rest.T, true, 100.0), 100.0
	)
	assert_almost_eq(UltraModelAnimator.units_per_metre(centimetres.skeleton), 100.0, 1e-3)
	var camera_m := Camera3D.new()
	var camera_cm := Camera3D.new()
	metres.add_child(camera_m)
	centimetres.add_child(camera_cm)
	metres.head.camera = camera_m
	centimetres.head.camera = camera_cm
	var rng := RandomNumberGenerator.new()
	rng.seed = 9
	var worst := 0.0
	var worst_camera := 0.0
	for i in POSES:
		var values := random_pose(rng)
		apply_pose(metres, values)
		apply_pose(centimetres, values)
		await advance(metres)
		await advance(centimetres)
		var a := world_poses(metres)
		var b := world_poses(centimetres)
		for bone in a.size():
			worst = maxf(worst, a[bone].origin.distance_to(b[bone].origin))
		worst_camera = maxf(
			worst_camera, camera_m.global_position.distance_to(camera_cm.global_position)
		)
	assert_lt(worst, MM, "every joint within 1 mm in metres")
	assert_lt(worst_camera, MM, "the cameras at the same eyes")
	assert_almost_eq(camera_cm.global_basis.get_scale().x, 1.0, 1e-4, "camera not scaled")


func test_a_rig_facing_plus_z_is_turned_to_face_minus_z() -> void:
	var plus := add_rig_model(RigBuilder.humanoid_skeleton(RigBuilder.Rest.T, true))
	var minus := add_rig_model(RigBuilder.humanoid_skeleton(RigBuilder.Rest.T, false))
	var profile := add_rig_model(RigBuilder.profile_skeleton())
	var rng := RandomNumberGenerator.new()
	rng.seed = 21
	for model: UltraPlayerModel in [plus, minus, profile]:
		var values := random_pose(rng)
		values["core"] = Vector3(0.0, -0.2, 0.0)
		values["yaw"] = 0.0
		values["tilt"] = 0.0
		values["lean"] = 0.0
		values["feet"] = [Vector3(-0.1, 0.1, 0.0), Vector3(0.1, 0.1, 0.0)]
		apply_pose(model, values)
		await advance(model)
		var skeleton: Skeleton3D = model.skeleton
		var toes := bone_pose(skeleton, "LeftToes").origin - bone_pose(skeleton, "LeftFoot").origin
		assert_lt(toes.z, -0.02, "%s: toes ahead (−Z) of the ankle" % skeleton.get_bone_count())
		var hip := bone_pose(skeleton, "LeftUpperLeg").origin
		var knee := bone_pose(skeleton, "LeftLowerLeg").origin
		var ankle := bone_pose(skeleton, "LeftFoot").origin
		var line := hip.lerp(ankle, (knee.y - hip.y) / (ankle.y - hip.y))
		assert_lt(knee.z - line.z, -0.02, "knee bent forward (−Z)")
		assert_lt(bone_pose(skeleton, "LeftUpperArm").origin.x, 0.0, "the left arm on −X")
	# Control: told it faces −Z, the +Z rig is left facing backwards.
	for animator in plus.animators():
		animator.facing = UltraModelAnimator.Facing.NEGATIVE_Z
	await advance(plus)
	var toes := (
		bone_pose(plus.skeleton, "LeftToes").origin - bone_pose(plus.skeleton, "LeftFoot").origin
	)
	assert_gt(toes.z, 0.02, "overridden: the toes point +Z")


func test_a_rest_bent_at_the_knee_keeps_its_pose_at_its_own_target() -> void:
	var skeleton := Skeleton3D.new()
	var joints := [
		[&"Hips", Vector3(0.0, 1.0, 0.0)],
		[&"LeftUpperLeg", Vector3(0.1, 0.95, 0.0)],
		[&"LeftLowerLeg", Vector3(0.1, 0.52, 0.12)],
		[&"LeftFoot", Vector3(0.1, 0.1, 0.0)],
	]
	var previous := Transform3D.IDENTITY
	for i in joints.size():
		var origin: Vector3 = joints[i][1]
		var along := Vector3.UP
		if i + 1 < joints.size():
			along = ((joints[i + 1][1] as Vector3) - origin).normalized()
		var global := Transform3D(Basis(UltraLimbIK.shortest_arc(Vector3.UP, along)), origin)
		skeleton.add_bone(str(joints[i][0]))
		if i > 0:
			skeleton.set_bone_parent(i, i - 1)
		skeleton.set_bone_rest(i, previous.affine_inverse() * global if i > 0 else global)
		previous = global
	skeleton.reset_bone_poses()
	RigBuilder.roll_rests(skeleton, 8)
	var leg := UltraLimbAnimator.new()
	leg.limb = UltraLimbAnimator.Limb.LEFT_LEG
	leg.upper_bone = &"LeftUpperLeg"
	leg.lower_bone = &"LeftLowerLeg"
	leg.end_bone = &"LeftFoot"
	leg.end_rotation_mode = UltraLimbIK.EndMode.GLOBAL
	leg.bend_vector = Vector3(0.0, 0.0, 1.0)
	skeleton.add_child(leg)
	add_node(skeleton)
	watch_skeleton(skeleton)
	leg.target_position = Vector3(0.1, 0.1, 0.0)
	await advance_skeleton(skeleton)
	for bone_name: String in ["LeftUpperLeg", "LeftLowerLeg", "LeftFoot"]:
		var rest := skeleton.get_bone_global_rest(skeleton.find_bone(bone_name))
		assert_transform_near(bone_pose(skeleton, bone_name), rest, 1e-4, 1e-3, bone_name)
	# Control: a target higher up bends the knee further (the pose does change).
	leg.target_position = Vector3(0.1, 0.3, 0.0)
	await advance_skeleton(skeleton)
	var knee := skeleton.find_bone("LeftLowerLeg")
	assert_gt(
		bone_pose(skeleton, "LeftLowerLeg").origin.z, skeleton.get_bone_global_rest(knee).origin.z
	)


func test_the_clavicle_follows_the_arm_raise_by_its_share() -> void:
	var model := add_rig_model(RigBuilder.humanoid_skeleton(RigBuilder.Rest.T, false))
	var skeleton := model.skeleton
	var shoulder := skeleton.find_bone("LeftShoulder")
	var arm := model.left_arm
	var upper := skeleton.get_bone_global_rest(skeleton.find_bone("LeftUpperArm")).origin
	# Overhead: the raise is near 180°.
	arm.target_position = upper + Vector3(0.0, 0.5, 0.0)
	arm.shoulder_share = 0.0
	await advance(model)
	var rest := skeleton.get_bone_global_rest(shoulder).basis.get_rotation_quaternion()
	var still := bone_pose(skeleton, "LeftShoulder").basis.get_rotation_quaternion()
	assert_quaternion_near(still, rest, 1e-4, "share 0: the clavicle stays at rest")
	arm.shoulder_share = 0.2
	await advance(model)
	var raised := bone_pose(skeleton, "LeftShoulder").basis.get_rotation_quaternion()
	var clavicle := skeleton.get_bone_global_rest(shoulder).origin
	var reach := arm.target_position - (clavicle + (upper - clavicle))
	var expected := 0.2 * Vector3.DOWN.angle_to(reach)
	assert_almost_eq(rotation_between(raised, rest), expected, 1e-3, "turned by the share")
	assert_gt(bone_pose(skeleton, "LeftUpperArm").origin.y, upper.y + 0.01, "shoulder lifted")
	assert_vector3_near(bone_pose(skeleton, "LeftHand").origin, arm.target_position, MM)


func test_the_camera_sits_between_the_eye_bones() -> void:
	var model := add_rig_model(RigBuilder.humanoid_skeleton(RigBuilder.Rest.A, true, 100.0), 100.0)
	var camera := Camera3D.new()
	model.add_child(camera)
	model.head.camera = camera
	model.head.look_angle = Vector2(0.4, 0.3)
	await advance(model)
	var skeleton := model.skeleton
	var eyes := (
		(
			skeleton.global_transform * bone_pose(skeleton, "LeftEye").origin
			+ skeleton.global_transform * bone_pose(skeleton, "RightEye").origin
		)
		/ 2.0
	)
	assert_vector3_near(camera.global_position, eyes, MM, "at the eyes")
	var forward := -camera.global_basis.z
	assert_almost_eq(atan2(-forward.x, -forward.z), 0.4, 0.05, "looks the look's yaw")
	# Control: without the eye bones it sits at the eye offset from the head.
	model.head.use_eye_bones = false
	model.head.eye_offset = Vector3(0.0, 0.3, 0.0)
	await advance(model)
	assert_gt(camera.global_position.distance_to(eyes), 0.1, "at the offset instead")


func test_proportions_are_measured_in_metres_at_any_size() -> void:
	var mannequin := add_mannequin()
	var measured := UltraRigProportions.of_model(mannequin)
	assert_eq(measured.missing, PackedStringArray(), "every bone found")
	assert_almost_eq(measured.leg_length, 0.87, 1e-3, "leg")
	assert_almost_eq(measured.arm_length, 0.54, 1e-3, "arm")
	assert_almost_eq(measured.ankle_height, 0.08, 1e-3, "ankle")
	assert_almost_eq(measured.eye_height, 1.72, 1e-3, "eyes")
	assert_almost_eq(measured.height, 1.82, 1e-3, "height")
	for size: float in [1.5, 2.0]:
		var factor := size / 1.82
		var model := add_rig_model(
			RigBuilder.humanoid_skeleton(RigBuilder.Rest.A, true, 100.0), 100.0
		)
		model.scale = Vector3.ONE * factor
		var rig := UltraRigProportions.of_model(model)
		assert_almost_eq(rig.units_per_metre, 100.0 / factor, 1e-2, "units")
		assert_almost_eq(rig.height, size, 2e-3, "%.1f m rig: height" % size)
		assert_almost_eq(rig.eye_height, 1.72 * factor, 1e-3, "eyes")
		assert_almost_eq(rig.leg_length, 0.87 * factor, 1e-3, "leg")
		assert_almost_eq(rig.arm_length, 0.54 * factor, 1e-3, "arm")
		assert_almost_eq(rig.ankle_height, 0.08 * factor, 1e-3, "ankle")
		assert_eq(rig.forward, Vector3.BACK, "faces +Z")
	var profile := add_rig_model(RigBuilder.profile_skeleton())
	var godot := UltraRigProportions.of_model(profile)
	assert_almost_eq(godot.eye_height, 1.4, 1e-3, "the profile's eye bones")
	assert_almost_eq(godot.leg_length, 0.75, 1e-3, "the profile's leg")
	assert_almost_eq(godot.ankle_height, 0.0, 1e-3, "the profile's ankle on its floor")


func test_a_shoulder_bone_that_is_not_the_arms_parent_warns() -> void:
	var model := add_rig_model(RigBuilder.humanoid_skeleton(RigBuilder.Rest.T, false))
	assert_false(
		"Shoulder Bone" in "".join(model.left_arm._get_configuration_warnings()),
		"control: the default (found) clavicle does not warn"
	)
	model.left_arm.shoulder_bone = &"LeftShoulder"
	assert_eq(model.left_arm._get_configuration_warnings().size(), 0, "the real clavicle")
	model.left_arm.shoulder_bone = &"UpperChest"
	var warnings := "".join(model.left_arm._get_configuration_warnings())
	assert_string_contains(warnings, "is not the parent of LeftUpperArm")
