extends AnimTest
## UltraHeadAnimator: the pitch split by the two curves, pitch before yaw, yaw to the neck only,
## and the camera at the eyes [2.4.2].

const EPS := 1e-5

var model: UltraPlayerModel
var skeleton: Skeleton3D


func before_each() -> void:
	super()
	model = add_mannequin()
	skeleton = model.skeleton


func _rotation(bone_name: String) -> Quaternion:
	return bone_pose(skeleton, bone_name).basis.get_rotation_quaternion()


func test_at_zero_difference_the_neck_takes_all_the_pitch() -> void:
	var neck := UltraHeadAnimator.default_neck_curve()
	var head := UltraHeadAnimator.default_head_curve()
	var pitch := deg_to_rad(30.0)
	var split := UltraHeadAnimator.pitch_split(pitch, pitch, neck, head)
	assert_almost_eq(split.x, pitch, EPS, "100 % to the neck")
	assert_almost_eq(split.y, 0.0, EPS, "0 % to the head")


func test_looking_straight_up_splits_half_to_the_neck_and_thirty_percent_to_the_head() -> void:
	var neck := UltraHeadAnimator.default_neck_curve()
	var head := UltraHeadAnimator.default_head_curve()
	var split := UltraHeadAnimator.pitch_split(deg_to_rad(90.0), 0.0, neck, head)
	assert_almost_eq(rad_to_deg(split.x), 45.0, 1e-3, "50 % (45°) to the neck")
	assert_almost_eq(rad_to_deg(split.y), 27.0, 1e-3, "30 % to the head")


func test_split_samples_whatever_curves_are_set() -> void:
	var neck := Curve.new()
	neck.max_domain = 180.0
	neck.add_point(Vector2(0, 0.2))
	neck.add_point(Vector2(180, 0.2))
	var head := Curve.new()
	head.max_domain = 180.0
	head.add_point(Vector2(0, 0.7))
	head.add_point(Vector2(180, 0.7))
	var split := UltraHeadAnimator.pitch_split(1.0, 0.0, neck, head)
	assert_almost_eq(split.x, 0.2, EPS)
	assert_almost_eq(split.y, 0.7, EPS)


func test_pitch_is_wrapped_to_plus_minus_180() -> void:
	var split := UltraHeadAnimator.pitch_split(deg_to_rad(370.0), deg_to_rad(370.0), null, null)
	assert_almost_eq(rad_to_deg(split.x), 10.0, 1e-3)


func test_neck_applies_pitch_before_yaw() -> void:
	var q := UltraHeadAnimator.neck_rotation(0.5, 0.3)
	var v := Vector3.FORWARD
	var expected := Quaternion(Vector3.UP, 0.5) * (Quaternion(Vector3.RIGHT, 0.3) * v)
	assert_vector3_near(q * v, expected, EPS)
	# Pitch first keeps the view level sideways: no roll of the right axis out of the XZ plane.
	assert_almost_eq((q * Vector3.RIGHT).y, 0.0, EPS)


## Fig. 2.7's fourth example: look (30°, 45°) with the torso tilted 15°.
func test_mannequin_neck_and_head_follow_the_formula() -> void:
	model.torso.core_tilt = deg_to_rad(15.0)
	model.head.look_angle = Vector2(deg_to_rad(30.0), deg_to_rad(45.0))
	await advance(model)
	var split := UltraHeadAnimator.pitch_split(
		model.head.look_angle.y,
		model.torso.torso_bend(),
		model.head.look_y_angle_neck_influence_curve,
		model.head.look_y_angle_head_influence_curve
	)
	var neck := UltraHeadAnimator.neck_rotation(model.head.look_angle.x, split.x)
	var expected_neck := _rotation("UpperChest") * neck
	assert_quaternion_near(_rotation("Neck"), expected_neck, 1e-4, "neck")
	var expected_head := expected_neck * Quaternion(Vector3.RIGHT, split.y)
	assert_quaternion_near(_rotation("Head"), expected_head, 1e-4, "head")


func test_yaw_goes_to_the_neck_only() -> void:
	model.head.look_angle = Vector2(deg_to_rad(60.0), 0.0)
	await advance(model)
	var neck_local := _rotation("UpperChest").inverse() * _rotation("Neck")
	var head_local := _rotation("Neck").inverse() * _rotation("Head")
	assert_quaternion_near(neck_local, Quaternion(Vector3.UP, deg_to_rad(60.0)), 1e-4)
	assert_quaternion_near(head_local, Quaternion.IDENTITY, 1e-4)


func test_camera_follows_the_eyes() -> void:
	var camera := Camera3D.new()
	model.add_child(camera)
	model.position = Vector3(1, 0, -2)
	model.head.camera = camera
	model.head.look_angle = Vector2(0.0, deg_to_rad(90.0))
	await advance(model)
	var head := bone_pose(skeleton, "Head")
	var rest := skeleton.get_bone_global_rest(skeleton.find_bone("Head")).basis
	var turn := head.basis.get_rotation_quaternion() * rest.get_rotation_quaternion().inverse()
	var eyes := skeleton.global_transform * (head.origin + turn * model.head.eye_offset)
	assert_vector3_near(camera.global_position, eyes, 1e-4, "camera at the eyes")
	var forward := -camera.global_basis.z
	var expected_pitch := deg_to_rad(45.0 + 27.0)
	var pitch := asin(clampf(forward.y, -1.0, 1.0))
	assert_almost_eq(pitch, expected_pitch, 1e-3, "camera pitched up with neck + head")


func test_eyes_slot_is_published() -> void:
	await advance(model)
	assert_true(model.slot_transforms.has(UltraModelAnimator.Slot.EYES))
	assert_true(model.slot_transforms.has(UltraModelAnimator.Slot.HEAD))
