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
## [br][br]Bone frames come from the rig's rest pose, never from a fixed local axis. The solver
## works in its own frame (UltraLimbIK.bone_frame: [code]+Y[/code] along the bone, [code]X[/code]
## the hinge); each bone's frame is that frame times a rotation read from the rest
## ([code]Q_bone = Q_solver · align[/code], [code]align = F_rest⁻¹ · Q_rest[/code]), where
## [code]F_rest[/code] is the solver's frame of the rest limb: its hinge is the normal of the
## plane of the upper and lower bone where the rest limb is bent (more than
## [constant BENT_REST_ANGLE]), else the one [member bend_vector] gives the rest limb (the body's
## axes turned by the rig's facing). So a bone rolled about its own length in the rest keeps
## that roll, and T-, A- and I-pose rests move alike.
## [br][br]Arms: where the upper arm hangs from a clavicle ([member shoulder_bone]), the clavicle
## turns toward the hand by [member shoulder_share] of the arm's raise before the arm is solved.
## [br][br]Units and facing: [member target_position] is in metres whatever the skeleton's scale;
## [member bend_vector] is in the model's space (−Z forward), turned with the rig's
## [member UltraModelAnimator.facing] when no [member torso] turns the body.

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
## The least angle between the upper and lower bone for a rest limb to count as bent (its plane
## then gives the hinge).
const BENT_REST_ANGLE := deg_to_rad(3.0)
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
## Where the end bone should be, in the skeleton's space in metres (the skeleton's origin and
## axes, lengths in metres whatever its scale); used when [member target_node] is empty.
@export var target_position := Vector3(-0.3, 0.95, 0.0)
## A node whose global position is the target (overrides [member target_position]); optional.
@export var target_node: Node3D
## Where the middle joint points, for a limb hanging down from an unturned torso, in the
## model's space (−Z forward: e.g. forward for knees, back for elbows).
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

#region Shoulder
@export_group("Shoulder")
## The clavicle the arm hangs from (the upper bone's parent); empty: found, for an arm, as the
## upper bone's parent when the arm is its only child bone (none on the mannequin).
@export var shoulder_bone: StringName = &"":
	set(value):
		shoulder_bone = value
		invalidate_bones()
## Share of the arm's raise (the angle from hanging down to the hand target: 0° down, 180°
## overhead) the clavicle turns toward the hand, so hands overhead do not pull the shoulder apart.
@export_range(0.0, 1.0, 0.01) var shoulder_share := 0.2
#endregion

## The last solve (skeleton space, canonical bone frames); reused every update.
var pose := UltraLimbPose.new()

var _upper := -1
var _lower := -1
var _end := -1
var _parent := -1
var _len_upper := 0.0
var _len_lower := 0.0
## Solver frame → bone frame, read from the rest ([code]Q_bone = Q_solver · align[/code]).
var _upper_align := Quaternion.IDENTITY
var _lower_align := Quaternion.IDENTITY
## The bend vector the aligns were read with (they depend on it where the rest limb is straight).
var _align_bend := Vector3.ZERO
var _rest_pose := UltraLimbPose.new()
var _rest_root := Vector3.ZERO
var _rest_elbow := Vector3.ZERO
var _rest_end := Vector3.ZERO
var _upper_rest_rotation := Quaternion.IDENTITY
var _lower_rest_rotation := Quaternion.IDENTITY
var _end_rest_rotation := Quaternion.IDENTITY
## [member end_rotation] as a quaternion (kept by its setter).
var _end_value := Quaternion.IDENTITY
## The end bone's global rest rotation in the model's space (facing −Z).
var _end_rest_global_rotation := Quaternion.IDENTITY
var _shoulder := -1
var _shoulder_parent := -1
var _shoulder_rest_rotation := Quaternion.IDENTITY
var _shoulder_parent_rest_inverse := Quaternion.IDENTITY


## The length of the upper and lower bones (x, y), from the rest pose (zero until resolved).
func bone_lengths() -> Vector2:
	return Vector2(_len_upper, _len_lower)


## The target in the skeleton's space, in the skeleton's own units.
func current_target(skeleton: Skeleton3D) -> Vector3:
	if target_node != null and is_instance_valid(target_node):
		return skeleton.global_transform.affine_inverse() * target_node.global_position
	return target_position * units_per_metre(skeleton)


func _resolve_bones(skeleton: Skeleton3D) -> bool:
	_upper = find_mapped_bone(skeleton, upper_bone)
	_lower = find_mapped_bone(skeleton, lower_bone)
	_end = find_mapped_bone(skeleton, end_bone)
	if _upper < 0 or _lower < 0 or _end < 0:
		return false
	if skeleton.get_bone_parent(_lower) != _upper or skeleton.get_bone_parent(_end) != _lower:
		return false
	_parent = skeleton.get_bone_parent(_upper)
	var upper_rest := skeleton.get_bone_global_rest(_upper)
	var lower_rest := skeleton.get_bone_global_rest(_lower)
	var end_rest := skeleton.get_bone_global_rest(_end)
	_rest_root = upper_rest.origin
	_rest_elbow = lower_rest.origin
	_rest_end = end_rest.origin
	_len_upper = _rest_root.distance_to(_rest_elbow)
	_len_lower = _rest_elbow.distance_to(_rest_end)
	if _len_upper < UltraLimbIK.MIN_BONE_LENGTH or _len_lower < UltraLimbIK.MIN_BONE_LENGTH:
		return false
	_upper_rest_rotation = upper_rest.basis.get_rotation_quaternion()
	_lower_rest_rotation = lower_rest.basis.get_rotation_quaternion()
	_end_rest_rotation = skeleton.get_bone_rest(_end).basis.get_rotation_quaternion()
	_end_rest_global_rotation = _facing_turn.inverse() * end_rest.basis.get_rotation_quaternion()
	_resolve_shoulder(skeleton)
	_read_rest_frames()
	var slots: Array = _SLOTS[limb]
	_slot_bones[slots[0] as int] = _upper
	_slot_bones[slots[1] as int] = _lower
	_slot_bones[slots[2] as int] = _end
	return true


## The clavicle: [member shoulder_bone] when it is the upper bone's parent; when empty, for an
## arm, the upper bone's parent if the arm is its only child.
func _resolve_shoulder(skeleton: Skeleton3D) -> void:
	_shoulder = -1
	if _parent < 0:
		return
	if shoulder_bone != &"":
		if skeleton.find_bone(shoulder_bone) == _parent:
			_shoulder = _parent
	elif limb == Limb.LEFT_ARM or limb == Limb.RIGHT_ARM:
		if skeleton.get_bone_children(_parent).size() == 1:
			_shoulder = _parent
	if _shoulder < 0:
		return
	_shoulder_parent = skeleton.get_bone_parent(_shoulder)
	_shoulder_rest_rotation = skeleton.get_bone_rest(_shoulder).basis.get_rotation_quaternion()
	_shoulder_parent_rest_inverse = Quaternion.IDENTITY
	if _shoulder_parent >= 0:
		var parent_rest := skeleton.get_bone_global_rest(_shoulder_parent)
		_shoulder_parent_rest_inverse = parent_rest.basis.get_rotation_quaternion().inverse()


## Reads the solver frames of the rest limb and the aligns from them (again whenever
## [member bend_vector] changes). Straight rest: the frames the solver gives for the rest target
## with the bend vector (in the rig's facing). Bent rest: the plane of the two bones gives the
## hinge, on the side the bend vector folds to.
func _read_rest_frames() -> void:
	_align_bend = bend_vector
	UltraLimbIK.solve(
		_rest_root,
		_rest_end,
		_len_upper,
		_len_lower,
		_facing_turn * bend_vector,
		0.0,
		0.0,
		_rest_pose
	)
	var upper_frame := _rest_pose.upper_rotation
	var lower_frame := _rest_pose.lower_rotation
	var along_upper := (_rest_elbow - _rest_root) / _len_upper
	var along_lower := (_rest_end - _rest_elbow) / _len_lower
	if along_upper.angle_to(along_lower) > BENT_REST_ANGLE:
		## fold side = the lower bone's part ⟂ the upper bone, away from the bend direction
		var fold := along_lower - along_upper * along_upper.dot(along_lower)
		if fold.dot(_rest_pose.bend_direction) > 0.0:
			fold = -fold
		upper_frame = UltraLimbIK.bone_frame(along_upper, fold)
		var hinge := upper_frame * Vector3.RIGHT
		lower_frame = Basis(hinge, along_lower, hinge.cross(along_lower)).get_rotation_quaternion()
	## align = F_rest⁻¹ · Q_rest
	_upper_align = upper_frame.inverse() * _upper_rest_rotation
	_lower_align = lower_frame.inverse() * _lower_rest_rotation


func _animate(skeleton: Skeleton3D, _delta: float) -> void:
	if bend_vector != _align_bend:
		_read_rest_frames()
	var target := target_position
	if target_node != null:
		target = current_target(skeleton)
	else:
		# units_per_metre(), inlined (metres → the skeleton's units; 1 unless it is scaled).
		var scale_squared := skeleton.global_basis.x.length_squared()
		if scale_squared != 1.0 and scale_squared > 1e-18 and is_finite(scale_squared):
			target /= sqrt(scale_squared)
	var parent_global := Transform3D.IDENTITY
	if _shoulder >= 0:
		parent_global = _raise_shoulder(skeleton, target)
	elif _parent >= 0:
		parent_global = skeleton.get_bone_global_pose(_parent)
	var root := parent_global * skeleton.get_bone_pose_position(_upper)
	var yaw := torso.core_yaw if torso != null else core_yaw
	# The torso turns a rig facing +Z to face −Z; without it the bend turns with the rig.
	var bend := bend_vector if torso != null else _facing_turn * bend_vector
	UltraLimbIK.solve(root, target, _len_upper, _len_lower, bend, joint_spin_angle, yaw, pose)
	## Q_bone = Q_solver · align (solver frames → the rig's bone frames)
	var upper_global := pose.upper_rotation * _upper_align
	var lower_global := pose.lower_rotation * _lower_align
	var upper_local := parent_global.basis.get_rotation_quaternion().inverse() * upper_global
	var lower_local := upper_global.inverse() * lower_global
	var end_local := _end_rest_rotation * _end_value
	if end_rotation_mode == UltraLimbIK.EndMode.GLOBAL:
		var end_global := _end_value * _end_rest_global_rotation
		if torso == null:
			end_global = _facing_turn * end_global
		end_local = lower_global.inverse() * end_global
	# No NaN reaches a bone: all three checked before any is set (inlined set_bone_rotation).
	if upper_local.is_finite() and lower_local.is_finite() and end_local.is_finite():
		skeleton.set_bone_pose_rotation(_upper, upper_local.normalized())
		skeleton.set_bone_pose_rotation(_lower, lower_local.normalized())
		skeleton.set_bone_pose_rotation(_end, end_local.normalized())


## Turns the clavicle toward [param target] by [member shoulder_share] of the arm's raise (the
## angle from the chest's down to the shoulder–target line) and returns its new global pose.
func _raise_shoulder(skeleton: Skeleton3D, target: Vector3) -> Transform3D:
	var chest := Transform3D.IDENTITY
	if _shoulder_parent >= 0:
		chest = skeleton.get_bone_global_pose(_shoulder_parent)
	var chest_rotation := chest.basis.get_rotation_quaternion()
	var rest_rotation := chest_rotation * _shoulder_rest_rotation
	var origin := chest * skeleton.get_bone_pose_position(_shoulder)
	var shoulder := origin + rest_rotation * skeleton.get_bone_pose_position(_upper)
	var reach := target - shoulder
	## down = the chest's turn since rest · DOWN; raise = ∠(down, target − shoulder)
	var down := chest_rotation * _shoulder_parent_rest_inverse * Vector3.DOWN
	var axis := down.cross(reach)
	if axis.length_squared() < 1e-10:
		# Straight overhead (or down): turn the clavicle's own line toward the hand.
		axis = (shoulder - origin).cross(reach)
	var rotation := rest_rotation
	var share := finite_or(shoulder_share)
	if axis.length_squared() > 1e-10 and reach.is_finite():
		## clavicle = Quaternion(down × reach, share · raise) · rest
		rotation = Quaternion(axis.normalized(), down.angle_to(reach) * share) * rest_rotation
	set_bone_rotation(skeleton, _shoulder, chest_rotation.inverse() * rotation)
	return Transform3D(Basis(rotation), origin)


func _get_configuration_warnings() -> PackedStringArray:
	var warnings := super()
	var skeleton := get_skeleton()
	if skeleton != null and shoulder_bone != &"":
		var shoulder := skeleton.find_bone(shoulder_bone)
		var upper := skeleton.find_bone(upper_bone)
		if shoulder < 0 or upper < 0 or skeleton.get_bone_parent(upper) != shoulder:
			warnings.append(
				(
					"Shoulder Bone %s is not the parent of %s: the clavicle is left alone."
					% [shoulder_bone, upper_bone]
				)
			)
	return warnings


func _bone_names() -> Array[StringName]:
	return [upper_bone, lower_bone, end_bone]
