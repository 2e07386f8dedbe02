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
## Where the eyes are relative to the head bone, in the model's space at rest (metres whatever
## the skeleton's scale, −Z forward: turned with the rig's facing).
@export var eye_offset := Vector3(0.0, 0.1, -0.09)
## Whether the camera sits between the rig's eye bones where the head has them (children named
## like eyes: [method UltraRigProportions.eye_bones]) rather than at [member eye_offset].
@export var use_eye_bones := true:
	set(value):
		use_eye_bones = value
		invalidate_bones()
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
## From the head bone to the middle of its eye bones at rest, in the skeleton's space and
## units; used when [member use_eye_bones] found eye bones.
var _eye_bones_offset := Vector3.ZERO
var _has_eye_bones := false
## The model's UP and RIGHT in the neck's and the head's rest frames ([code]C⁻¹·UP[/code], C the
## bone's global rest rotation in the model's space): a rotation about them on top of the rest
## is the same rotation about the model's axes ([code]rest · C⁻¹ · R · C[/code]).
var _neck_up := Vector3.UP
var _neck_right := Vector3.RIGHT
var _head_right := Vector3.RIGHT


## The lengths the body fit scales ([UltraBodyFit]), each by the measure it follows.
static func body_fit_table() -> Dictionary:
	return {
		&"eye_offset": UltraBodyFit.Rule.HEIGHT,
	}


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
	var neck_rest_global := skeleton.get_bone_global_rest(_neck).basis.get_rotation_quaternion()
	var to_neck := (_facing_turn.inverse() * neck_rest_global).inverse()
	_neck_up = to_neck * Vector3.UP
	_neck_right = to_neck * Vector3.RIGHT
	_head_right = (_facing_turn.inverse() * head_rest_global).inverse() * Vector3.RIGHT
	var eyes := PackedInt32Array()
	if use_eye_bones:
		eyes = UltraRigProportions.eye_bones(skeleton, _head)
	_has_eye_bones = not eyes.is_empty()
	_eye_bones_offset = Vector3.ZERO
	for eye in eyes:
		_eye_bones_offset += skeleton.get_bone_global_rest(eye).origin / eyes.size()
	if _has_eye_bones:
		_eye_bones_offset -= skeleton.get_bone_global_rest(_head).origin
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
	# UP and RIGHT are the model's, seen in each bone's rest frame (_neck_up, …).
	## neck = Quaternion(UP, look.x) * Quaternion(RIGHT, neck pitch): pitch first, then yaw
	var neck := Quaternion(_neck_up, look.x) * Quaternion(_neck_right, neck_pitch)
	## head = Quaternion(RIGHT, head pitch): no yaw
	var head := Quaternion(_head_right, head_pitch)
	# No NaN reaches a bone (a NaN curve value would give a NaN quaternion).
	if neck.is_finite() and head.is_finite():
		skeleton.set_bone_pose_rotation(_neck, (_neck_rest_rotation * neck).normalized())
		skeleton.set_bone_pose_rotation(_head, (_head_rest_rotation * head).normalized())
	if camera != null and is_instance_valid(camera):
		var eyes := eyes_transform(skeleton)
		if eyes.is_finite():
			camera.global_transform = (skeleton.global_transform * eyes).orthonormalized()


## Also publishes [constant UltraModelAnimator.Slot.EYES] ([method eyes_transform]).
func publish_slots() -> void:
	super()
	if _bones_valid and _resolved_skeleton != null and is_instance_valid(_resolved_skeleton):
		slot_transforms[Slot.EYES] = eyes_transform(_resolved_skeleton)


## The eyes' transform in the skeleton's space: the head's rotation since rest applied to a view
## that looks along the rig's forward at rest, placed between the eye bones or at
## [member eye_offset] (metres, in the model's space) from the head bone.
func eyes_transform(skeleton: Skeleton3D) -> Transform3D:
	if _head < 0:
		return Transform3D.IDENTITY
	var head := skeleton.get_bone_global_pose(_head)
	## turn = the head's rotation since rest; view = turn · facing
	var turn := head.basis.get_rotation_quaternion() * _head_rest_global_rotation_inverse
	var view := turn * _facing_turn
	if _has_eye_bones:
		## eyes = head + turn · (eye bones − head at rest)
		return Transform3D(Basis(view), head.origin + turn * _eye_bones_offset)
	## eyes = head + view · eye_offset (metres → the skeleton's units)
	var offset := view * eye_offset
	# units_per_metre(), inlined (1 unless the skeleton is scaled).
	var scale_squared := skeleton.global_basis.x.length_squared()
	if scale_squared != 1.0 and scale_squared > 1e-18 and is_finite(scale_squared):
		offset /= sqrt(scale_squared)
	return Transform3D(Basis(view), head.origin + offset)


func _bone_names() -> Array[StringName]:
	return [neck_bone, head_bone]
