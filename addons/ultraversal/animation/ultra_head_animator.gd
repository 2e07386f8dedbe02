@tool
@icon("res://addons/ultraversal/icons/animator.svg")
class_name UltraHeadAnimator
extends UltraModelAnimator
## Turns the neck and head toward [member look_angle], sharing the pitch out by two curves
## [2.4.2]; optionally carries a [Camera3D] at the eyes.
##
## Both curves are sampled at the difference between the look pitch and the torso's bend (how
## far the head must pitch beyond the chest), in degrees. Pitch is applied before yaw (no roll),
## and the yaw goes to the neck only:
## [codeblock]
## diff  = look pitch − torso bend
## neck  = Quaternion(UP, look.x) * Quaternion(RIGHT, wrap(look.y) * neck_curve(diff))
## head  = Quaternion(RIGHT, wrap(look.y) * head_curve(diff))
## [/codeblock]

const _DEGREES := "-180,180,0.1,radians_as_degrees"

#region Look
@export_group("Look")
## Where the player looks: x = yaw (positive turns left, about UP), y = pitch (positive up).
@export_custom(PROPERTY_HINT_RANGE, _DEGREES) var look_angle := Vector2.ZERO
## The torso animator whose [method UltraTorsoAnimator.torso_bend] is subtracted from the look
## pitch; when empty, [member torso_bend] is used.
@export var torso: UltraTorsoAnimator
## The torso's bend (radians, positive up) when no [member torso] is set.
@export_range(-90.0, 90.0, 0.1, "radians_as_degrees") var torso_bend := 0.0
#endregion

#region Influence
@export_group("Influence")
## Share of the look pitch the neck takes, by |look pitch − torso bend| in degrees (0..180).
@export var look_y_angle_neck_influence_curve: Curve = default_neck_curve()
## Share of the look pitch the head takes, by |look pitch − torso bend| in degrees (0..180).
@export var look_y_angle_head_influence_curve: Curve = default_head_curve()
#endregion

#region Camera
@export_group("Camera")
## A camera that follows the eyes (first person sees from the real head); optional.
@export var camera: Camera3D
## Where the eyes are relative to the head bone, in the model's space at rest (metres).
@export var eye_offset := Vector3(0.0, 0.1, -0.09)
#endregion

#region Bones
@export_group("Bones")
## The neck bone: takes the yaw and its share of the pitch.
@export var neck_bone: StringName = &"Neck":
	set(value):
		neck_bone = value
		invalidate_bones()
## The head bone: takes its share of the pitch.
@export var head_bone: StringName = &"Head":
	set(value):
		head_bone = value
		invalidate_bones()
#endregion

var _neck := -1
var _head := -1
var _neck_rest_rotation := Quaternion.IDENTITY
var _head_rest_rotation := Quaternion.IDENTITY
var _head_rest_global_rotation_inverse := Quaternion.IDENTITY


## The thesis' neck curve: 100 % of the pitch at 0°, 50 % looking straight up (90°).
static func default_neck_curve() -> Curve:
	var curve := Curve.new()
	curve.max_domain = 180.0
	curve.add_point(Vector2(0.0, 1.0))
	curve.add_point(Vector2(90.0, 0.5))
	curve.add_point(Vector2(180.0, 0.5))
	return curve


## The thesis' head curve: 0 % of the pitch at 0°, 30 % looking straight up (90°).
static func default_head_curve() -> Curve:
	var curve := Curve.new()
	curve.max_domain = 180.0
	curve.add_point(Vector2(0.0, 0.0))
	curve.add_point(Vector2(90.0, 0.3))
	curve.add_point(Vector2(180.0, 0.3))
	return curve


## The pitch (radians) of the neck (x) and of the head (y) for [param look_pitch] and
## [param bend]. A missing curve counts as 100 % for the neck and 0 % for the head.
static func pitch_split(
	look_pitch: float, bend: float, neck_curve: Curve, head_curve: Curve
) -> Vector2:
	## diff = look pitch − torso bend (sampled in degrees, by its size)
	var diff := absf(rad_to_deg(look_pitch - bend))
	## pitch = wrap(look.y, −180°..180°) × curve(diff)
	var pitch := wrapf(look_pitch, -PI, PI)
	var neck_share := 1.0 if neck_curve == null else neck_curve.sample(diff)
	var head_share := 0.0 if head_curve == null else head_curve.sample(diff)
	return Vector2(pitch * neck_share, pitch * head_share)


## The neck's rotation on top of its rest: [code]Quaternion(UP, yaw) * Quaternion(RIGHT,
## pitch)[/code] (pitch first, then yaw).
static func neck_rotation(yaw: float, pitch: float) -> Quaternion:
	return Quaternion(Vector3.UP, yaw) * Quaternion(Vector3.RIGHT, pitch)


## The bend in use: the torso's when [member torso] is set, else [member torso_bend].
func current_torso_bend() -> float:
	return finite_or(torso.torso_bend() if torso != null else torso_bend)


func _resolve_bones(skeleton: Skeleton3D) -> bool:
	_neck = find_mapped_bone(skeleton, neck_bone)
	_head = find_mapped_bone(skeleton, head_bone)
	if _neck < 0 or _head < 0:
		return false
	_neck_rest_rotation = skeleton.get_bone_rest(_neck).basis.get_rotation_quaternion()
	_head_rest_rotation = skeleton.get_bone_rest(_head).basis.get_rotation_quaternion()
	var head_rest_global := skeleton.get_bone_global_rest(_head).basis.get_rotation_quaternion()
	_head_rest_global_rotation_inverse = head_rest_global.inverse()
	_slot_bones[Slot.NECK] = _neck
	_slot_bones[Slot.HEAD] = _head
	return true


func _animate(skeleton: Skeleton3D, _delta: float) -> void:
	var look := look_angle if look_angle.is_finite() else Vector2.ZERO
	var bend := torso.torso_bend() if torso != null else torso_bend
	## diff = look pitch − torso bend (sampled in degrees, by its size)
	var diff := absf(rad_to_deg(look.y - bend)) if is_finite(bend) else absf(rad_to_deg(look.y))
	## pitch = wrap(look.y, −180°..180°) × curve(diff)
	var pitch := wrapf(look.y, -PI, PI)
	var neck_curve := look_y_angle_neck_influence_curve
	var head_curve := look_y_angle_head_influence_curve
	var neck_pitch := pitch * (1.0 if neck_curve == null else neck_curve.sample(diff))
	var head_pitch := pitch * (0.0 if head_curve == null else head_curve.sample(diff))
	## neck = Quaternion(UP, look.x) * Quaternion(RIGHT, neck pitch): pitch first, then yaw
	var neck := Quaternion(Vector3.UP, look.x) * Quaternion(Vector3.RIGHT, neck_pitch)
	## head = Quaternion(RIGHT, head pitch): no yaw
	var head := Quaternion(Vector3.RIGHT, head_pitch)
	# No NaN reaches a bone (a NaN curve value would give a NaN quaternion).
	if neck.is_finite() and head.is_finite():
		skeleton.set_bone_pose_rotation(_neck, (_neck_rest_rotation * neck).normalized())
		skeleton.set_bone_pose_rotation(_head, (_head_rest_rotation * head).normalized())
	if camera != null and is_instance_valid(camera):
		var eyes := eyes_transform(skeleton)
		if eyes.is_finite():
			camera.global_transform = skeleton.global_transform * eyes


## Also publishes [constant UltraModelAnimator.Slot.EYES] ([method eyes_transform]).
func publish_slots() -> void:
	super()
	if _bones_valid and _resolved_skeleton != null and is_instance_valid(_resolved_skeleton):
		slot_transforms[Slot.EYES] = eyes_transform(_resolved_skeleton)


## The eyes' transform in the skeleton's space: the head's rotation since rest applied to a view
## that looks down −Z at rest, placed at [member eye_offset] from the head bone.
func eyes_transform(skeleton: Skeleton3D) -> Transform3D:
	if _head < 0:
		return Transform3D.IDENTITY
	var head := skeleton.get_bone_global_pose(_head)
	var turn := head.basis.get_rotation_quaternion() * _head_rest_global_rotation_inverse
	return Transform3D(Basis(turn), head.origin + turn * eye_offset)


func _bone_names() -> Array[StringName]:
	return [neck_bone, head_bone]
