@tool
@icon("res://addons/ultraversal/icons/animator.svg")
class_name UltraTorsoAnimator
extends UltraModelAnimator
## Poses the pelvis (the core, bone [code]Hips[/code]) and the three spine bones from eight
## parameters [2.4.1].
##
## The core moves by an offset and rotates by yaw, tilt and lean; the spine twists and curls,
## each spine bone taking its share (influence) of the twist and the curl:
## [codeblock]
## y_rot          = Quaternion(UP, core_yaw)
## core rotation  = y_rot * (tilt_quat * lean_quat)
## core offset    = y_rot * Vector3(x, y + default_core_y_offset, z)
## spine bone i   = twist(spine_twist * twist_influence_i) * curl(spine_curl * curl_influence_i)
## [/codeblock]
## The rotations are about the model's axes (UP, RIGHT = +X, BACK = +Z of a body facing −Z),
## whatever the bones' own frames: each bone's rotation is its rest turned by them
## ([code]Q_global = R · Q_rest[/code], the spine's shares chained), so a bone rolled about its
## own length in the rest keeps that roll. The offsets are in metres (turned by the yaw), added to
## the core's rest position whatever the skeleton's scale. A rig whose rest faces [code]+Z[/code]
## ([member UltraModelAnimator.facing]) is turned by the core to face [code]−Z[/code], the
## model's forward.

#region Pose
@export_group("Pose")
## Sideways offset of the core (metres whatever the skeleton's scale, +X is the model's right),
## turned by [member core_yaw].
@export_range(-1.0, 1.0, 0.001, "or_less", "or_greater", "suffix:m") var core_x_offset := 0.0
## Vertical offset of the core (metres), added to [member default_core_y_offset].
@export_range(-1.0, 1.0, 0.001, "or_less", "or_greater", "suffix:m") var core_y_offset := 0.0
## Forward/back offset of the core (metres, −Z is forward), turned by [member core_yaw].
@export_range(-1.0, 1.0, 0.001, "or_less", "or_greater", "suffix:m") var core_z_offset := 0.0
## Yaw of the whole torso about UP; also turns the core offsets.
@export_range(-180.0, 180.0, 0.1, "radians_as_degrees") var core_yaw := 0.0
## Tilt of the core about X (positive leans back, negative bends forward).
@export_range(-90.0, 90.0, 0.1, "radians_as_degrees") var core_tilt := 0.0
## Sideways lean of the core about Z (applied under the tilt).
@export_range(-90.0, 90.0, 0.1, "radians_as_degrees") var core_lean := 0.0
## Twist of the spine about its length (Y), shared out by the twist influences.
@export_range(-180.0, 180.0, 0.1, "radians_as_degrees") var spine_twist := 0.0
## Curl of the spine about X (negative curls forward), shared out by the curl influences.
@export_range(-180.0, 180.0, 0.1, "radians_as_degrees") var spine_curl := 0.0
#endregion

#region Configuration
@export_group("Configuration")
## Added to every [member core_y_offset] (metres), e.g. to lower the whole body.
@export_range(-1.0, 1.0, 0.001, "or_greater", "suffix:m") var default_core_y_offset := 0.0
## Share of [member spine_twist] the lower spine takes.
@export_range(0.0, 1.0, 0.01, "or_greater") var lower_spine_twist_influence := 0.2
## Share of [member spine_twist] the middle spine takes.
@export_range(0.0, 1.0, 0.01, "or_greater") var middle_spine_twist_influence := 0.3
## Share of [member spine_twist] the upper spine takes.
@export_range(0.0, 1.0, 0.01, "or_greater") var upper_spine_twist_influence := 0.5
## Share of [member spine_curl] the lower spine takes.
@export_range(0.0, 1.0, 0.01, "or_greater") var lower_spine_curl_influence := 0.3
## Share of [member spine_curl] the middle spine takes.
@export_range(0.0, 1.0, 0.01, "or_greater") var middle_spine_curl_influence := 0.3
## Share of [member spine_curl] the upper spine takes.
@export_range(0.0, 1.0, 0.01, "or_greater") var upper_spine_curl_influence := 0.4
#endregion

#region Bones
@export_group("Bones")
## The pelvis, root of the torso: moved by the offsets, rotated by yaw, tilt and lean.
@export var core_bone: StringName = &"Hips":
	set(value):
		core_bone = value
		invalidate_bones()
## The lowest spine bone (the thesis' LowerSpine).
@export var lower_spine_bone: StringName = &"Spine":
	set(value):
		lower_spine_bone = value
		invalidate_bones()
## The middle spine bone (the thesis' MiddleSpine).
@export var middle_spine_bone: StringName = &"Chest":
	set(value):
		middle_spine_bone = value
		invalidate_bones()
## The top spine bone (the thesis' UpperSpine).
@export var upper_spine_bone: StringName = &"UpperChest":
	set(value):
		upper_spine_bone = value
		invalidate_bones()
#endregion

var _core := -1
var _spine: PackedInt32Array = PackedInt32Array([-1, -1, -1])
## The core's rest position in the skeleton's space, turned to face −Z.
var _core_rest_position := Vector3.ZERO
## The core's rest rotation in the model's space (the skeleton's, turned to face −Z).
var _core_rest_rotation := Quaternion.IDENTITY
## The core's parent's global rest (identity when the core is a root bone), inverted.
var _core_parent_rest_inverse := Transform3D.IDENTITY
var _core_parent_rest_rotation_inverse := Quaternion.IDENTITY
var _spine_rest_rotations: Array[Quaternion] = [
	Quaternion.IDENTITY, Quaternion.IDENTITY, Quaternion.IDENTITY
]
## The model's UP and RIGHT in each spine bone's rest frame ([code]C⁻¹·UP[/code],
## [code]C⁻¹·RIGHT[/code], C the bone's global rest rotation in the model's space): a rotation
## about them on top of the rest is the same rotation about the model's axes
## ([code]rest · C⁻¹ · R · C[/code]), whatever the bone's own frame.
var _spine_up := PackedVector3Array([Vector3.UP, Vector3.UP, Vector3.UP])
var _spine_right := PackedVector3Array([Vector3.RIGHT, Vector3.RIGHT, Vector3.RIGHT])
## The model's UP, RIGHT and BACK in the frame of the core's parent, and the core's rest
## rotation there: the core's local rotation is [code]P⁻¹ · R · C = (P⁻¹ R P) · (P⁻¹ C)[/code].
var _core_up := Vector3.UP
var _core_right := Vector3.RIGHT
var _core_back := Vector3.BACK
var _core_rest_in_parent := Quaternion.IDENTITY


## The lengths the body fit scales ([UltraBodyFit]), each by the measure it follows.
static func body_fit_table() -> Dictionary:
	return {
		&"default_core_y_offset": UltraBodyFit.Rule.HIP,
	}


## The core's rotation for [param yaw], [param tilt] and [param lean]:
## [code]y_rot * (tilt_quat * lean_quat)[/code].
static func core_rotation(yaw: float, tilt: float, lean: float) -> Quaternion:
	## y_rot = Quaternion(UP, core_yaw)
	var y_rot := Quaternion(Vector3.UP, yaw)
	## core rotation = y_rot * (tilt_quat * lean_quat): lean, then tilt, then yaw
	return y_rot * (Quaternion(Vector3.RIGHT, tilt) * Quaternion(Vector3.BACK, lean))


## The core's offset: [code]y_rot * Vector3(x, y + default_y, z)[/code].
static func core_offset(x: float, y: float, z: float, default_y: float, yaw: float) -> Vector3:
	## core offset = y_rot * Vector3(x, y + default_y, z)
	return Quaternion(Vector3.UP, yaw) * Vector3(x, y + default_y, z)


## A spine bone's rotation on top of its rest: [code]twist(twist) * curl(curl)[/code].
static func spine_rotation(twist: float, curl: float) -> Quaternion:
	## spine bone = twist(spine_twist * twist_influence) * curl(spine_curl * curl_influence)
	return Quaternion(Vector3.UP, twist) * Quaternion(Vector3.RIGHT, curl)


## How far the chest is pitched (radians, positive up) relative to the model: the core tilt
## plus the spine curl the three spine bones take. The head animator subtracts it from the
## look pitch.
func torso_bend() -> float:
	var curl_share := (
		lower_spine_curl_influence + middle_spine_curl_influence + upper_spine_curl_influence
	)
	return finite_or(core_tilt) + finite_or(spine_curl) * curl_share


func _resolve_bones(skeleton: Skeleton3D) -> bool:
	_core = find_mapped_bone(skeleton, core_bone)
	_spine[0] = find_mapped_bone(skeleton, lower_spine_bone)
	_spine[1] = find_mapped_bone(skeleton, middle_spine_bone)
	_spine[2] = find_mapped_bone(skeleton, upper_spine_bone)
	if _core < 0 or _spine.has(-1):
		return false
	var turn_back := _facing_turn.inverse()
	var core_rest := skeleton.get_bone_global_rest(_core)
	_core_rest_position = turn_back * core_rest.origin
	_core_rest_rotation = turn_back * core_rest.basis.get_rotation_quaternion()
	_core_parent_rest_inverse = Transform3D.IDENTITY
	var core_parent := skeleton.get_bone_parent(_core)
	if core_parent >= 0:
		_core_parent_rest_inverse = skeleton.get_bone_global_rest(core_parent).affine_inverse()
	_core_parent_rest_rotation_inverse = _core_parent_rest_inverse.basis.get_rotation_quaternion()
	for i in 3:
		_spine_rest_rotations[i] = skeleton.get_bone_rest(_spine[i]).basis.get_rotation_quaternion()
		var rest_global := skeleton.get_bone_global_rest(_spine[i]).basis.get_rotation_quaternion()
		var to_bone := (turn_back * rest_global).inverse()
		_spine_up[i] = to_bone * Vector3.UP
		_spine_right[i] = to_bone * Vector3.RIGHT
	var to_parent := _core_parent_rest_rotation_inverse
	_core_up = to_parent * Vector3.UP
	_core_right = to_parent * Vector3.RIGHT
	_core_back = to_parent * Vector3.BACK
	_core_rest_in_parent = to_parent * _core_rest_rotation
	_slot_bones[Slot.PELVIS] = _core
	_slot_bones[Slot.TORSO] = _spine[1]
	_slot_bones[Slot.CHEST] = _spine[2]
	return true


func _animate(skeleton: Skeleton3D, _delta: float) -> void:
	var yaw := core_yaw
	var x := core_x_offset
	var y := core_y_offset + default_core_y_offset
	var z := core_z_offset
	var tilt := core_tilt
	var lean := core_lean
	var twist := spine_twist
	var curl := spine_curl
	# One check for all eight (a sum is finite only when every term is); slow path otherwise.
	if not is_finite(yaw + x + y + z + tilt + lean + twist + curl):
		yaw = finite_or(yaw)
		x = finite_or(x)
		y = finite_or(core_y_offset) + finite_or(default_core_y_offset)
		z = finite_or(z)
		tilt = finite_or(tilt)
		lean = finite_or(lean)
		twist = finite_or(twist)
		curl = finite_or(curl)
	# The formulas of core_rotation(), core_offset() and spine_rotation(), inlined.
	## y_rot = Quaternion(UP, core_yaw)
	var y_rot := Quaternion(Vector3.UP, yaw)
	## core offset = y_rot * Vector3(x, y + default_y, z), metres → the skeleton's units
	var offset := y_rot * Vector3(x, y, z)
	# units_per_metre(), inlined (1 unless the skeleton is scaled).
	var scale_squared := skeleton.global_basis.x.length_squared()
	if scale_squared != 1.0 and scale_squared > 1e-18 and is_finite(scale_squared):
		offset /= sqrt(scale_squared)
	var position := _core_parent_rest_inverse * (_core_rest_position + offset)
	# The model's axes as seen in each bone's rest frame (_core_up, _spine_up, …): the same
	# rotations whatever the rig's bone frames.
	## core rotation = y_rot * (tilt_quat * lean_quat)
	var rotation := (
		Quaternion(_core_up, yaw) * (Quaternion(_core_right, tilt) * Quaternion(_core_back, lean))
	)
	## spine bone i = twist(spine_twist * twist_influence_i) * curl(spine_curl * curl_influence_i)
	var lower := (
		Quaternion(_spine_up[0], twist * lower_spine_twist_influence)
		* Quaternion(_spine_right[0], curl * lower_spine_curl_influence)
	)
	var middle := (
		Quaternion(_spine_up[1], twist * middle_spine_twist_influence)
		* Quaternion(_spine_right[1], curl * middle_spine_curl_influence)
	)
	var upper := (
		Quaternion(_spine_up[2], twist * upper_spine_twist_influence)
		* Quaternion(_spine_right[2], curl * upper_spine_curl_influence)
	)
	# No NaN reaches a bone: everything checked before anything is set.
	if not (position.is_finite() and (rotation * lower * middle * upper).is_finite()):
		return
	skeleton.set_bone_pose_position(_core, position)
	skeleton.set_bone_pose_rotation(_core, (rotation * _core_rest_in_parent).normalized())
	skeleton.set_bone_pose_rotation(_spine[0], (_spine_rest_rotations[0] * lower).normalized())
	skeleton.set_bone_pose_rotation(_spine[1], (_spine_rest_rotations[1] * middle).normalized())
	skeleton.set_bone_pose_rotation(_spine[2], (_spine_rest_rotations[2] * upper).normalized())


func _bone_names() -> Array[StringName]:
	return [core_bone, lower_spine_bone, middle_spine_bone, upper_spine_bone]
