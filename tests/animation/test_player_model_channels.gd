extends ProjectTest
## UltraPlayerModel applies the entity's animation channels to its animators: an entity with a
## state whose UltraAnimatorHelper drives a preset layer, and the mannequin as the entity's
## child, run for N physics frames; poses are read during [signal Skeleton3D.skeleton_updated].

const UltraEntity := preload("res://addons/ultraversal/state_machine/ultra_entity.gd")
const MANNEQUIN_PATH := "res://scenes/mannequin/mannequin.tscn"
const MM := 0.001
## Enough frames for a damping of 20 halvings per second to close any distance to < 1 µm.
const SETTLE_FRAMES := 60
const LEFT_HAND_LOCAL := Vector3(-0.35, 1.25, -0.3)
const RIGHT_HAND_LOCAL := Vector3(0.3, 0.9, -0.1)
const LEFT_FOOT_LOCAL := Vector3(-0.12, 0.1, -0.05)
const RIGHT_FOOT_LOCAL := Vector3(0.12, 0.1, 0.05)
const CORE_Y := -0.2
const CORE_X := 0.05

var entity: Node3D
var model: UltraPlayerModel
var helper: UltraAnimatorHelper
var _poses: Array[Transform3D] = []
var _updates := 0


func before_each() -> void:
	super()
	_poses.clear()
	_updates = 0


## The entity (at [param at], turned by [param yaw]) → state → helper, and the mannequin.
func _build(layer: UltraDriverLayerBase, at: Vector3, yaw: float) -> void:
	entity = Node3D.new()
	entity.name = "Entity"
	entity.position = at
	entity.rotation.y = yaw
	UltraEntity.mark(entity)
	var state := UltraState.new()
	state.name = "Posing"
	state.initial_state = true
	helper = UltraAnimatorHelper.new()
	helper.name = "Animator"
	helper.driver_layer = layer
	state.add_child(helper)
	entity.add_child(state)
	model = (load(MANNEQUIN_PATH) as PackedScene).instantiate() as UltraPlayerModel
	entity.add_child(model)
	add_node(entity)
	model.skeleton.skeleton_updated.connect(_capture)


func _capture() -> void:
	_poses.clear()
	for bone in model.skeleton.get_bone_count():
		_poses.append(model.skeleton.get_bone_global_pose(bone))
	_updates += 1


## [param bone_name]'s final pose in world space, as of the last skeleton update.
func _world(bone_name: String) -> Vector3:
	var bone := model.skeleton.find_bone(bone_name)
	assert_true(bone >= 0 and bone < _poses.size(), "bone %s captured" % bone_name)
	if bone < 0 or bone >= _poses.size():
		return Vector3.INF
	return model.skeleton.global_transform * _poses[bone].origin


## Steps [param frames] physics frames, then one process frame so the skeleton updated after.
func _run(frames: int) -> void:
	await step_physics(frames)
	await get_tree().process_frame


static func _local_chain(value: Vector3) -> UltraVector3LocalSpaceTransformer:
	var constant := UltraVector3ConstantFunction.new()
	constant.value = value
	var damping := UltraVector3DampingFunction.new()
	damping.smoothness = 20.0
	var chain := UltraVector3FunctionChainDriver.new()
	chain.functions = [constant, damping] as Array[UltraVector3DriverFunction]
	var local := UltraVector3LocalSpaceTransformer.new()
	local.inner = chain
	return local


static func _float_chain(value: float) -> UltraFloatFunctionChainDriver:
	var constant := UltraFloatConstantFunction.new()
	constant.value = value
	var damping := UltraFloatDampingFunction.new()
	damping.smoothness = 20.0
	var chain := UltraFloatFunctionChainDriver.new()
	chain.functions = [constant, damping] as Array[UltraFloatDriverFunction]
	return chain


## A preset: hands and feet at body-space offsets, the core lowered and moved aside.
static func _pose_layer() -> UltraDriverLayer:
	var layer := UltraDriverLayer.new()
	layer.left_hand_position = _local_chain(LEFT_HAND_LOCAL)
	layer.right_hand_position = _local_chain(RIGHT_HAND_LOCAL)
	layer.left_foot_position = _local_chain(LEFT_FOOT_LOCAL)
	layer.right_foot_position = _local_chain(RIGHT_FOOT_LOCAL)
	layer.core_y_offset = _float_chain(CORE_Y)
	layer.core_x_offset = _float_chain(CORE_X)
	return layer


func test_driven_hands_reach_their_targets_within_a_millimetre() -> void:
	_build(_pose_layer(), Vector3(2.0, 0.5, -1.0), 0.6)
	await _run(SETTLE_FRAMES)
	assert_gt(_updates, 0, "the skeleton updated")
	var body := entity.global_transform
	assert_vector3_near(_world("LeftHand"), body * LEFT_HAND_LOCAL, MM, "left hand")
	assert_vector3_near(_world("RightHand"), body * RIGHT_HAND_LOCAL, MM, "right hand")
	assert_vector3_near(_world("LeftFoot"), body * LEFT_FOOT_LOCAL, MM, "left foot")
	assert_vector3_near(_world("RightFoot"), body * RIGHT_FOOT_LOCAL, MM, "right foot")
	assert_no_engine_errors()


func test_core_offset_follows_the_channel() -> void:
	_build(_pose_layer(), Vector3.ZERO, 0.0)
	await _run(3)
	var early := _world("Hips")
	assert_lt(early.y, 1.0, "on its way down")
	assert_gt(early.y, 1.0 + CORE_Y, "damped, not there yet")
	await _run(SETTLE_FRAMES)
	var channels := UltraAnimationChannels.for_node(entity)
	assert_almost_eq(channels.core_y_offset, CORE_Y, 1e-5, "the channel arrived")
	assert_vector3_near(_world("Hips"), Vector3(CORE_X, 1.0 + CORE_Y, 0.0), MM, "the core")
	assert_almost_eq(model.torso.core_y_offset, CORE_Y, 1e-5, "the torso animator got it")


func test_elbow_spin_channel_turns_the_elbow_about_the_arm() -> void:
	var layer := _pose_layer()
	_build(layer, Vector3.ZERO, 0.0)
	await _run(SETTLE_FRAMES)
	var straight := _world("LeftLowerArm")
	layer.left_elbow_y_rotation = _float_chain(deg_to_rad(90.0))
	await _run(SETTLE_FRAMES)
	assert_almost_eq(model.left_arm.joint_spin_angle, deg_to_rad(90.0), 1e-4, "spin applied")
	assert_gt(_world("LeftLowerArm").distance_to(straight), 0.05, "the elbow moved")
	assert_vector3_near(_world("LeftHand"), LEFT_HAND_LOCAL, MM, "the hand stays on its target")


func test_body_yaw_turns_the_torso_and_look_angle_turns_the_head() -> void:
	_build(_pose_layer(), Vector3.ZERO, 0.0)
	model.read_owner_body = false
	model.body_yaw = deg_to_rad(30.0)
	model.look_angle = Vector2(deg_to_rad(20.0), deg_to_rad(-10.0))
	await _run(2)
	assert_almost_eq(model.torso.core_yaw, deg_to_rad(30.0), 1e-5, "core yaw = body yaw")
	var look := model.head.look_angle
	assert_almost_eq(look.x, deg_to_rad(20.0), 1e-5, "look yaw")
	assert_almost_eq(look.y, deg_to_rad(-10.0), 1e-5, "look pitch")


func test_a_model_turning_with_its_body_gets_no_extra_core_yaw() -> void:
	_build(_pose_layer(), Vector3.ZERO, 1.2)
	await _run(2)
	assert_almost_eq(model.torso.core_yaw, 0.0, 1e-5, "the node's own turn is enough")


func test_non_finite_channels_never_reach_a_bone() -> void:
	_build(_pose_layer(), Vector3.ZERO, 0.0)
	await _run(5)
	model.channels = UltraAnimationChannels.new()
	model.channels.copy_from(UltraAnimationChannels.for_node(entity))
	model.channels.core_y_offset = NAN
	model.channels.core_tilt = INF
	model.channels.left_hand_position = Vector3(NAN, 1.0, 0.0)
	model.channels.right_elbow_y_rotation = NAN
	model.read_owner_body = false
	model.body_yaw = NAN
	model.look_angle = Vector2(INF, NAN)
	await _run(2)
	var bad: Array[String] = []
	for bone in model.skeleton.get_bone_count():
		if not _poses[bone].is_finite():
			bad.append(model.skeleton.get_bone_name(bone))
	assert_eq(bad, [] as Array[String], "bones with non-finite poses")
	assert_true(model.left_arm.target_position.is_finite(), "the hand kept its last target")
	assert_no_engine_errors()


func test_a_model_without_channels_leaves_its_animators_alone() -> void:
	model = add_scene(MANNEQUIN_PATH) as UltraPlayerModel
	model.torso.core_y_offset = -0.3
	model.left_arm.target_position = Vector3(-0.3, 1.5, -0.2)
	await get_tree().process_frame
	await get_tree().process_frame
	assert_null(model.get_channels(), "no entity, no channels")
	assert_almost_eq(model.torso.core_y_offset, -0.3, 1e-6)
	assert_vector3_near(model.left_arm.target_position, Vector3(-0.3, 1.5, -0.2), 1e-6)


func test_channels_no_helper_drove_yet_are_not_applied() -> void:
	entity = Node3D.new()
	UltraEntity.mark(entity)
	model = (load(MANNEQUIN_PATH) as PackedScene).instantiate() as UltraPlayerModel
	entity.add_child(model)
	add_node(entity)
	var before := model.left_arm.target_position
	await get_tree().process_frame
	await get_tree().process_frame
	assert_not_null(model.get_channels(), "the entity has channels")
	assert_vector3_near(model.left_arm.target_position, before, 1e-6, "zeros not applied")
	UltraAnimationChannels.for_node(entity).updated.emit()
	await get_tree().process_frame
	assert_vector3_near(model.left_arm.target_position, Vector3.ZERO, 1e-6, "applied once driven")


func test_slot_transforms_relative_to_a_node_match_the_global_slots() -> void:
	_build(_pose_layer(), Vector3(2.0, 0.5, -1.0), 0.7)
	await _run(5)
	var reused := {}
	var relative := model.get_slot_transforms_relative_to(entity, reused)
	assert_true(relative == reused, "written into the dictionary passed in")
	assert_eq(relative.size(), model.slot_transforms.size())
	var to_entity := entity.global_transform.affine_inverse()
	for slot: int in model.slot_transforms:
		var expected := to_entity * model.get_slot_global_transform(slot as UltraModelAnimator.Slot)
		var got: Transform3D = relative[slot]
		assert_vector3_near(got.origin, expected.origin, 1e-5)
		assert_vector3_near(got.basis.x, expected.basis.x, 1e-5)
		assert_vector3_near(got.basis.y, expected.basis.y, 1e-5)
	reused[999] = Transform3D.IDENTITY
	model.get_slot_transforms_relative_to(entity, reused)
	assert_false(reused.has(999), "cleared first")
