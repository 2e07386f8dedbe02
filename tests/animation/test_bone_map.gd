extends AnimTest
## The animators on a skeleton whose bones have other names: a BoneMap (made by UltraBoneGuesser)
## on UltraPlayerModel maps Godot's humanoid names to them, and the pose is the mannequin's.

## The mannequin's bones named as Mixamo names them, in bone order.
const MIXAMO_NAMES := preload("res://tests/framework/made_player.gd").MIXAMO_NAMES
const MM := 0.001

var plain: UltraPlayerModel
var other: UltraPlayerModel


func before_each() -> void:
	super()
	plain = add_mannequin()
	other = _renamed_mannequin()


## The mannequin with Mixamo's bone names (its bone attachments, which name bones, removed).
func _renamed_mannequin() -> UltraPlayerModel:
	var model := (load(MANNEQUIN_PATH) as PackedScene).instantiate() as UltraPlayerModel
	for child in model.skeleton.get_children():
		if child is BoneAttachment3D:
			model.skeleton.remove_child(child)
			child.free()
	for bone in model.skeleton.get_bone_count():
		model.skeleton.set_bone_name(bone, MIXAMO_NAMES[bone])
	model.position = Vector3(3, 0, 0)
	add_node(model)
	watch_skeleton(model.skeleton)
	return model


## The same targets and torso pose for both models (in each one's skeleton space).
func _pose(model: UltraPlayerModel) -> void:
	model.torso.core_y_offset = -0.1
	model.torso.core_yaw = 0.4
	model.torso.spine_curl = 0.3
	model.head.look_angle = Vector2(0.3, -0.2)
	model.left_arm.target_position = Vector3(-0.35, 1.2, -0.3)
	model.right_arm.target_position = Vector3(0.3, 1.0, -0.2)
	model.left_leg.target_position = Vector3(-0.12, 0.15, -0.1)
	model.right_leg.target_position = Vector3(0.1, 0.3, 0.05)


func test_a_guessed_bone_map_poses_the_renamed_skeleton_as_the_mannequin() -> void:
	other.bone_map = UltraBoneGuesser.guess(other.skeleton).to_bone_map()
	for animator in other.animators():
		assert_eq(animator.bone_map, other.bone_map, "every animator takes the model's map")
		assert_eq(Array(animator._get_configuration_warnings()), [], "no bone is missing")
	_pose(plain)
	_pose(other)
	await advance(plain)
	await advance(other)
	for bone in plain.skeleton.get_bone_count():
		var expected := bone_pose(plain.skeleton, plain.skeleton.get_bone_name(bone))
		var got := bone_pose(other.skeleton, MIXAMO_NAMES[bone])
		assert_transform_near(got, expected, 1e-5, 1e-4, MIXAMO_NAMES[bone])
	assert_vector3_near(
		bone_pose(other.skeleton, "mixamorig_LeftHand").origin, Vector3(-0.35, 1.2, -0.3), MM
	)


func test_an_animator_without_a_map_leaves_its_bones_alone_and_warns() -> void:
	# Only the head animator has a map of its own: it turns the head, the left arm stays.
	var bone_map := UltraBoneGuesser.guess(other.skeleton).to_bone_map()
	other.head.bone_map = bone_map
	_pose(other)
	await advance(other)
	var hand := other.skeleton.find_bone("mixamorig_LeftHand")
	var rest := other.skeleton.get_bone_global_rest(hand).origin
	assert_vector3_near(bone_pose(other.skeleton, "mixamorig_LeftHand").origin, rest, 1e-5)
	var head := other.skeleton.find_bone("mixamorig_Head")
	assert_ne(
		bone_pose(other.skeleton, "mixamorig_Head").basis,
		other.skeleton.get_bone_global_rest(head).basis,
		"the head animator found its bones through its own map"
	)
	var warnings := other.left_arm._get_configuration_warnings()
	assert_eq(warnings.size(), 1)
	assert_string_contains(warnings[0], "LeftUpperArm")
	# Control: the model's map reaches the arm, and the hand its target.
	other.bone_map = bone_map
	await advance(other)
	assert_vector3_near(
		bone_pose(other.skeleton, "mixamorig_LeftHand").origin, Vector3(-0.35, 1.2, -0.3), MM
	)


func test_a_map_naming_a_bone_the_skeleton_lacks_is_named_in_the_warning() -> void:
	var bone_map := UltraBoneGuesser.guess(other.skeleton).to_bone_map()
	bone_map.set_skeleton_bone_name(&"LeftHand", &"mixamorig_LeftWrist")
	other.bone_map = bone_map
	var warnings := other.left_arm._get_configuration_warnings()
	assert_eq(warnings.size(), 1)
	assert_string_contains(warnings[0], "LeftHand (→ mixamorig_LeftWrist)")
	assert_eq(Array(other.right_arm._get_configuration_warnings()), [], "control: right arm")


func test_editing_the_map_is_seen_at_the_next_update() -> void:
	var bone_map := UltraBoneGuesser.guess(other.skeleton).to_bone_map()
	other.bone_map = bone_map
	var target := Vector3(0.0, 1.25, -0.35)
	other.left_arm.target_position = target
	await advance(other)
	assert_vector3_near(bone_pose(other.skeleton, "mixamorig_LeftHand").origin, target, MM)
	# The left arm's chain now names the right arm's bones: the right hand goes to the target.
	bone_map.set_skeleton_bone_name(&"LeftUpperArm", &"mixamorig_RightArm")
	bone_map.set_skeleton_bone_name(&"LeftLowerArm", &"mixamorig_RightForeArm")
	bone_map.set_skeleton_bone_name(&"LeftHand", &"mixamorig_RightHand")
	other.right_arm.active = false
	await advance(other)
	assert_vector3_near(bone_pose(other.skeleton, "mixamorig_RightHand").origin, target, MM)


func test_a_map_without_the_humanoid_profile_warns_on_the_model() -> void:
	other.bone_map = BoneMap.new()
	assert_eq(other._get_configuration_warnings().size(), 1)
	assert_string_contains(other._get_configuration_warnings()[0], "SkeletonProfileHumanoid")
	other.bone_map = UltraBoneGuesser.guess(other.skeleton).to_bone_map()
	assert_eq(Array(other._get_configuration_warnings()), [], "control: the guessed map")
