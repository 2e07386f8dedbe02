@tool
@icon("res://addons/ultraversal/icons/animator.svg")
class_name UltraLimbAnimator
extends UltraModelAnimator
## Puts the end of a three-bone limb (hand or foot) on a target with UltraLimbIK [2.4.3].
##
## The limb is its upper bone (upper arm, thigh), lower bone (forearm, shin) and end bone
## (hand, foot). The middle joint bends toward [member bend_vector], spun about the limb by
## [member joint_spin_angle] and turned with the torso's yaw. The end bone turns by
## [member end_rotation] in UltraLimbIK.EndMode global mode (a rotation in the model's
## space from the end bone's rest orientation) or local mode (on top of the lower bone).
## [br][br]Bone frames: each bone's [code]+Y[/code] points to its child (Godot's convention;
## other directions are corrected from the rest pose) and the middle joint folds about the
## bones' [code]X[/code] axis, the lower bone swinging toward the upper bone's [code]−Z[/code].

## Which limb this is: sets the default bone names and the published slots.
enum Limb {
	## Upper arm, forearm, hand on the model's left.
	LEFT_ARM,
	## Upper arm, forearm, hand on the model's right.
	RIGHT_ARM,
	## Thigh, shin, foot on the model's left.
	LEFT_LEG,
	## Thigh, shin, foot on the model's right.
	RIGHT_LEG,
}

const UltraLimbIK := preload("res://addons/ultraversal/ik/ultra_limb_ik.gd")
const UltraLimbPose := preload("res://addons/ultraversal/ik/ultra_limb_pose.gd")
const _DEFAULT_BONES := [
	[&"LeftUpperArm", &"LeftLowerArm", &"LeftHand"],
	[&"RightUpperArm", &"RightLowerArm", &"RightHand"],
	[&"LeftUpperLeg", &"LeftLowerLeg", &"LeftFoot"],
	[&"RightUpperLeg", &"RightLowerLeg", &"RightFoot"],
]
const _SLOTS := [
	[Slot.UPPER_ARM_L, Slot.FOREARM_L, Slot.HAND_L],
	[Slot.UPPER_ARM_R, Slot.FOREARM_R, Slot.HAND_R],
	[Slot.THIGH_L, Slot.SHIN_L, Slot.FOOT_L],
	[Slot.THIGH_R, Slot.SHIN_R, Slot.FOOT_R],
]

## Which limb this is. Setting it sets the three bone names to Godot's humanoid ones
## ([SkeletonProfileHumanoid]: [code]LeftUpperArm[/code], [code]LeftLowerArm[/code], …).
@export var limb := Limb.LEFT_ARM:
	set(value):
		limb = value
		var names: Array = _DEFAULT_BONES[value]
		upper_bone = names[0]
		lower_bone = names[1]
		end_bone = names[2]

#region Target
@export_group("Target")
## Where the end bone should be, in the skeleton's space (used when [member target_node] is
## empty).
@export var target_position := Vector3(-0.3, 0.95, 0.0)
## A node whose global position is the target (overrides [member target_position]); optional.
@export var target_node: Node3D
## Where the middle joint points, for a limb hanging down from an unturned torso (e.g. forward
## for knees, back for elbows).
@export var bend_vector := Vector3(0.0, 0.0, 1.0)
## Extra rotation of the middle joint about the limb vector ("Knee/Elbow Y Rotation").
@export_range(-180.0, 180.0, 0.1, "radians_as_degrees") var joint_spin_angle := 0.0
#endregion

#region End bone
@export_group("End Bone")
## How [member end_rotation] is read: global (model space, from the rest orientation) or local
## (on top of the lower bone).
@export var end_rotation_mode := UltraLimbIK.EndMode.LOCAL
## The end bone's rotation (Euler angles, YXZ order).
@export_custom(PROPERTY_HINT_RANGE, "-180,180,0.1,radians_as_degrees")
var end_rotation := Vector3.ZERO:
	set(value):
		end_rotation = value
		_end_value = Quaternion.from_euler(value) if value.is_finite() else Quaternion.IDENTITY
#endregion

#region Torso
@export_group("Torso")
## The torso animator whose [member UltraTorsoAnimator.core_yaw] turns the bend vector; when
## empty, [member core_yaw] is used.
@export var torso: UltraTorsoAnimator
## The torso's yaw when no [member torso] is set.
@export_range(-180.0, 180.0, 0.1, "radians_as_degrees") var core_yaw := 0.0
#endregion

#region Bones
@export_group("Bones")
## The first bone of the limb (upper arm, thigh).
@export var upper_bone: StringName = &"LeftUpperArm":
	set(value):
		upper_bone = value
		invalidate_bones()
## The middle bone (forearm, shin).
@export var lower_bone: StringName = &"LeftLowerArm":
	set(value):
		lower_bone = value
		invalidate_bones()
## The end bone (hand, foot).
@export var end_bone: StringName = &"LeftHand":
	set(value):
		end_bone = value
		invalidate_bones()
#endregion

## The last solve (skeleton space, canonical bone frames); reused every update.
var pose := UltraLimbPose.new()

var _upper := -1
var _lower := -1
var _end := -1
var _parent := -1
var _len_upper := 0.0
var _len_lower := 0.0
## Rotations, in bone space, turning each bone's child direction onto +Y: solver frame →
## bone frame ([code]Q_bone = Q_solver · align[/code]).
var _upper_align := Quaternion.IDENTITY
var _lower_align := Quaternion.IDENTITY
var _end_rest_rotation := Quaternion.IDENTITY
## [member end_rotation] as a quaternion (kept by its setter).
var _end_value := Quaternion.IDENTITY
var _end_rest_global_rotation := Quaternion.IDENTITY


## The length of the upper and lower bones (x, y), from the rest pose (zero until resolved).
func bone_lengths() -> Vector2:
	return Vector2(_len_upper, _len_lower)


## The target in the skeleton's space.
func current_target(skeleton: Skeleton3D) -> Vector3:
	if target_node != null and is_instance_valid(target_node):
		return skeleton.global_transform.affine_inverse() * target_node.global_position
	return target_position


func _resolve_bones(skeleton: Skeleton3D) -> bool:
	_upper = find_mapped_bone(skeleton, upper_bone)
	_lower = find_mapped_bone(skeleton, lower_bone)
	_end = find_mapped_bone(skeleton, end_bone)
	if _upper < 0 or _lower < 0 or _end < 0:
		return false
	if skeleton.get_bone_parent(_lower) != _upper or skeleton.get_bone_parent(_end) != _lower:
		return false
	_parent = skeleton.get_bone_parent(_upper)
	var to_lower := skeleton.get_bone_rest(_lower).origin
	var to_end := skeleton.get_bone_rest(_end).origin
	_len_upper = to_lower.length()
	_len_lower = to_end.length()
	if _len_upper < UltraLimbIK.MIN_BONE_LENGTH or _len_lower < UltraLimbIK.MIN_BONE_LENGTH:
		return false
	_upper_align = UltraLimbIK.shortest_arc(to_lower / _len_upper, Vector3.UP)
	_lower_align = UltraLimbIK.shortest_arc(to_end / _len_lower, Vector3.UP)
	_end_rest_rotation = skeleton.get_bone_rest(_end).basis.get_rotation_quaternion()
	_end_rest_global_rotation = skeleton.get_bone_global_rest(_end).basis.get_rotation_quaternion()
	var slots: Array = _SLOTS[limb]
	_slot_bones[slots[0] as int] = _upper
	_slot_bones[slots[1] as int] = _lower
	_slot_bones[slots[2] as int] = _end
	return true


func _animate(skeleton: Skeleton3D, _delta: float) -> void:
	var parent_global := Transform3D.IDENTITY
	if _parent >= 0:
		parent_global = skeleton.get_bone_global_pose(_parent)
	var root := parent_global * skeleton.get_bone_pose_position(_upper)
	var target := target_position
	if target_node != null:
		target = current_target(skeleton)
	var yaw := torso.core_yaw if torso != null else core_yaw
	UltraLimbIK.solve(
		root, target, _len_upper, _len_lower, bend_vector, joint_spin_angle, yaw, pose
	)
	# Solver frames → bone frames (identity when the bones' +Y points to their child).
	var upper_global := pose.upper_rotation * _upper_align
	var lower_global := pose.lower_rotation * _lower_align
	var upper_local := parent_global.basis.get_rotation_quaternion().inverse() * upper_global
	var lower_local := upper_global.inverse() * lower_global
	var end_local := _end_rest_rotation * _end_value
	if end_rotation_mode == UltraLimbIK.EndMode.GLOBAL:
		end_local = lower_global.inverse() * (_end_value * _end_rest_global_rotation)
	# No NaN reaches a bone: all three checked before any is set (inlined set_bone_rotation).
	if upper_local.is_finite() and lower_local.is_finite() and end_local.is_finite():
		skeleton.set_bone_pose_rotation(_upper, upper_local.normalized())
		skeleton.set_bone_pose_rotation(_lower, lower_local.normalized())
		skeleton.set_bone_pose_rotation(_end, end_local.normalized())


func _bone_names() -> Array[StringName]:
	return [upper_bone, lower_bone, end_bone]
