extends AnimTest
## UltraTorsoAnimator: the formulas of [2.4.1], and the mannequin's bones posed by them.

const EPS := 1e-5

var model: UltraPlayerModel
var skeleton: Skeleton3D


func before_each() -> void:
	super()
	model = add_mannequin()
	skeleton = model.skeleton


func _rest(bone_name: String) -> Transform3D:
	return skeleton.get_bone_rest(skeleton.find_bone(bone_name))


func test_offsets_rotate_with_the_yaw() -> void:
	var yaw := deg_to_rad(90.0)
	# +X (right) turned 90° left about UP is −Z (forward); −Z turned the same way is −X.
	assert_vector3_near(
		UltraTorsoAnimator.core_offset(0.1, 0.0, 0.0, 0.0, yaw), Vector3(0, 0, -0.1), EPS
	)
	assert_vector3_near(
		UltraTorsoAnimator.core_offset(0.0, 0.0, -0.2, 0.0, yaw), Vector3(-0.2, 0, 0), EPS
	)
	var yaw_45 := deg_to_rad(45.0)
	var offset := UltraTorsoAnimator.core_offset(0.1, -0.05, -0.15, 0.0, yaw_45)
	assert_vector3_near(offset, Quaternion(Vector3.UP, yaw_45) * Vector3(0.1, -0.05, -0.15), EPS)
	assert_almost_eq(offset.y, -0.05, EPS, "yaw leaves the height alone")


func test_default_y_offset_is_added_to_every_y_offset() -> void:
	var offset := UltraTorsoAnimator.core_offset(0.0, -0.1, 0.0, -0.2, 1.0)
	assert_almost_eq(offset.y, -0.3, EPS)


func test_core_rotation_is_lean_then_tilt_then_yaw() -> void:
	var yaw := 0.7
	var tilt := -0.4
	var lean := 0.3
	var q := UltraTorsoAnimator.core_rotation(yaw, tilt, lean)
	var v := Vector3(0.2, 1.0, -0.3)
	var by_steps := (
		Quaternion(Vector3.UP, yaw)
		* (Quaternion(Vector3.RIGHT, tilt) * (Quaternion(Vector3.BACK, lean) * v))
	)
	assert_vector3_near(q * v, by_steps, EPS)
	var other_order := Quaternion(Vector3.BACK, lean) * Quaternion(Vector3.RIGHT, tilt)
	assert_gt(ProjectTest.rotation_between(q, Quaternion(Vector3.UP, yaw) * other_order), 0.01)


func test_spine_rotation_is_twist_times_curl() -> void:
	var q := UltraTorsoAnimator.spine_rotation(0.5, -0.8)
	var expected := Quaternion(Vector3.UP, 0.5) * Quaternion(Vector3.RIGHT, -0.8)
	assert_quaternion_near(q, expected, 1e-6)


func test_torso_bend_is_tilt_plus_the_curl_the_spine_takes() -> void:
	model.torso.core_tilt = 0.2
	model.torso.spine_curl = -0.5
	var share := (
		model.torso.lower_spine_curl_influence
		+ model.torso.middle_spine_curl_influence
		+ model.torso.upper_spine_curl_influence
	)
	assert_almost_eq(model.torso.torso_bend(), 0.2 - 0.5 * share, EPS)


## Fig. 2.5's three example poses, each compared bone by bone against the formula.
func test_mannequin_core_and_spine_follow_the_formula() -> void:
	var poses: Array[Dictionary] = [
		{"y": -0.1, "yaw": 45.0, "lean": -20.0},
		{"y": -0.05, "z": -0.15, "twist": 45.0, "curl": -60.0},
		{"y": -0.3, "tilt": 30.0, "twist": -45.0},
	]
	var torso := model.torso
	for p in poses:
		torso.core_x_offset = p.get("x", 0.0)
		torso.core_y_offset = p.get("y", 0.0)
		torso.core_z_offset = p.get("z", 0.0)
		torso.core_yaw = deg_to_rad(p.get("yaw", 0.0) as float)
		torso.core_tilt = deg_to_rad(p.get("tilt", 0.0) as float)
		torso.core_lean = deg_to_rad(p.get("lean", 0.0) as float)
		torso.spine_twist = deg_to_rad(p.get("twist", 0.0) as float)
		torso.spine_curl = deg_to_rad(p.get("curl", 0.0) as float)
		await advance(model)
		var core_rotation := UltraTorsoAnimator.core_rotation(
			torso.core_yaw, torso.core_tilt, torso.core_lean
		)
		var offset := UltraTorsoAnimator.core_offset(
			torso.core_x_offset,
			torso.core_y_offset,
			torso.core_z_offset,
			torso.default_core_y_offset,
			torso.core_yaw
		)
		var expected := Transform3D(Basis(core_rotation), _rest("Hips").origin + offset)
		assert_transform_near(bone_pose(skeleton, "Hips"), expected, EPS, 1e-4, "Core %s" % p)
		var influences: Array[Vector2] = [
			Vector2(torso.lower_spine_twist_influence, torso.lower_spine_curl_influence),
			Vector2(torso.middle_spine_twist_influence, torso.middle_spine_curl_influence),
			Vector2(torso.upper_spine_twist_influence, torso.upper_spine_curl_influence),
		]
		var names: Array[String] = ["Spine", "Chest", "UpperChest"]
		for i in 3:
			var local := UltraTorsoAnimator.spine_rotation(
				torso.spine_twist * influences[i].x, torso.spine_curl * influences[i].y
			)
			var rest := _rest(names[i])
			expected = (
				expected
				* Transform3D(Basis(rest.basis.get_rotation_quaternion() * local), rest.origin)
			)
			assert_transform_near(
				bone_pose(skeleton, names[i]), expected, EPS, 1e-4, "%s %s" % [names[i], p]
			)


func test_the_core_moves_the_whole_body() -> void:
	model.torso.core_y_offset = -0.2
	model.torso.core_z_offset = -0.1
	await advance(model)
	var head := bone_pose(skeleton, "Head").origin
	var rest := skeleton.get_bone_global_rest(skeleton.find_bone("Head")).origin
	assert_vector3_near(head, rest + Vector3(0, -0.2, -0.1), EPS)


func test_torso_slots_are_published() -> void:
	model.torso.core_y_offset = -0.12
	await advance(model)
	var pelvis := (
		model.slot_transforms.get(UltraModelAnimator.Slot.PELVIS, Transform3D()) as Transform3D
	)
	assert_vector3_near(pelvis.origin, _rest("Hips").origin + Vector3(0, -0.12, 0), EPS)
	assert_true(model.slot_transforms.has(UltraModelAnimator.Slot.CHEST))


func test_non_finite_parameters_leave_valid_bones() -> void:
	model.torso.core_yaw = NAN
	model.torso.core_y_offset = INF
	model.torso.spine_curl = -INF
	await advance(model)
	for bone_name: String in ["Hips", "Spine", "Chest", "UpperChest"]:
		assert_true(bone_pose(skeleton, bone_name).is_finite(), bone_name)
	assert_no_engine_errors()
