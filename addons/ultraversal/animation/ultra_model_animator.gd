@tool
@icon("res://addons/ultraversal/icons/animator.svg")
class_name UltraModelAnimator
extends SkeletonModifier3D
## Base of the player model's procedural animators: a [SkeletonModifier3D] that publishes the
## transforms of the body parts it moves ([member slot_transforms]).
##
## Subclasses override [method _resolve_bones] (look up bone indices, cache rest data) and
## [method _animate] (pose the bones, once per skeleton update); [method publish_slots] reads
## the final pose into [member slot_transforms]. Bone indices are looked up
## again whenever a bone name export or the skeleton's bone list changes (rests changed at
## run time are read after [method invalidate_bones]). Poses go through
## [method set_bone_rotation] and [method set_bone_position], which refuse non-finite values,
## so no NaN ever reaches a bone.
## [br][br]Rigs: the animators read every bone frame from the rest pose, never assume one. Offsets
## they take are in metres whatever the skeleton's scale ([method units_per_metre]), and the
## model's space faces [code]−Z[/code] (a [Node3D]'s forward, [code]+X[/code] its right): a rig
## whose rest faces [code]+Z[/code] ([constant Vector3.MODEL_FRONT]; [member facing], found from
## the rest pose by [method UltraRigProportions.rest_forward]) is turned to face [code]−Z[/code]
## by the torso animator, and every model-space rotation and offset is turned with it.

## A body part whose transform the animators publish (for colliders and the replay).
enum Slot {
	PELVIS,
	TORSO,
	CHEST,
	NECK,
	HEAD,
	EYES,
	UPPER_ARM_L,
	FOREARM_L,
	HAND_L,
	UPPER_ARM_R,
	FOREARM_R,
	HAND_R,
	THIGH_L,
	SHIN_L,
	FOOT_L,
	THIGH_R,
	SHIN_R,
	FOOT_R,
}

## Which way a rig's rest pose faces, in the skeleton's space.
enum Facing {
	## Found from the rest pose ([method UltraRigProportions.rest_forward]).
	AUTO,
	## Faces [code]−Z[/code], a [Node3D]'s forward (the mannequin).
	NEGATIVE_Z,
	## Faces [code]+Z[/code], [constant Vector3.MODEL_FRONT] (Godot's humanoid profile, most glTF
	## imports).
	POSITIVE_Z,
}

@export_group("Rig")
## Which way the rig faces at rest; AUTO reads it from the rest pose (toes ahead of the ankles).
@export var facing := Facing.AUTO:
	set(value):
		facing = value
		invalidate_bones()
## Maps the bone name exports (Godot's humanoid names, [SkeletonProfileHumanoid]) to the
## skeleton's own names; none: the exports are the skeleton's names. A name the map leaves empty
## or its profile lacks is looked up as it is. [UltraPlayerModel] sets it on all its animators.
@export var bone_map: BoneMap:
	set(value):
		if bone_map != null and bone_map.bone_map_updated.is_connected(invalidate_bones):
			bone_map.bone_map_updated.disconnect(invalidate_bones)
		bone_map = value
		if bone_map != null:
			bone_map.bone_map_updated.connect(invalidate_bones)
		invalidate_bones()
@export_group("")

## The transform of every slot this animator moves, in the skeleton's space, as of the last
## [method publish_slots]. Keys are [enum Slot] values.
var slot_transforms: Dictionary[int, Transform3D] = {}

var _resolved_skeleton: Skeleton3D = null
var _resolved_version := -1
var _bones_valid := false
## Slot → bone index, filled by subclasses in [method _resolve_bones].
var _slot_bones: Dictionary[int, int] = {}
## The rig's facing as a rotation in the skeleton's space: the model's space (−Z forward) turned
## onto the rig's rest (identity, or a half turn about UP for a rig facing +Z). Set before
## [method _resolve_bones].
var _facing_turn := Quaternion.IDENTITY


func _process_modification_with_delta(delta: float) -> void:
	var skeleton := get_skeleton()
	if skeleton == null:
		return
	if skeleton != _resolved_skeleton or skeleton.get_version() != _resolved_version:
		_resolved_skeleton = skeleton
		_resolved_version = skeleton.get_version()
		_slot_bones.clear()
		_facing_turn = facing_turn(skeleton, facing)
		_bones_valid = _resolve_bones(skeleton)
	if _bones_valid:
		_animate(skeleton, delta)


## Fills [member slot_transforms] from the skeleton's current pose. [UltraPlayerModel] calls it
## on every [signal Skeleton3D.skeleton_updated], when the pose is final (modified poses are
## only readable during that signal and [signal SkeletonModifier3D.modification_processed]).
func publish_slots() -> void:
	var skeleton := _resolved_skeleton
	if not _bones_valid or skeleton == null or not is_instance_valid(skeleton):
		return
	for slot: int in _slot_bones:
		slot_transforms[slot] = skeleton.get_bone_global_pose(_slot_bones[slot])


## Looks up this animator's bones in [param skeleton]; returns whether all were found.
## Override it (register published slots in [code]_slot_bones[/code]).
func _resolve_bones(_skeleton: Skeleton3D) -> bool:
	return false


## Poses the bones for one skeleton update of [param _delta] seconds. Override it.
func _animate(_skeleton: Skeleton3D, _delta: float) -> void:
	pass


## Forces the bone indices to be looked up again at the next update (call it from the setters
## of bone name exports).
func invalidate_bones() -> void:
	_resolved_skeleton = null
	_resolved_version = -1
	_bones_valid = false
	update_configuration_warnings()


## The rotation, in [param skeleton]'s space, that turns the model's space (−Z forward) onto the
## rig's rest facing [param which]: identity for a rig facing −Z, a half turn about UP for one
## facing +Z.
static func facing_turn(skeleton: Skeleton3D, which: Facing = Facing.AUTO) -> Quaternion:
	var positive := which == Facing.POSITIVE_Z
	if which == Facing.AUTO:
		positive = UltraRigProportions.rest_forward(skeleton).z > 0.0
	return Quaternion(Vector3.UP, PI) if positive else Quaternion.IDENTITY


## How many of [param skeleton]'s units make a metre in the world (100 for bones in centimetres
## under a node scaled 0.01; the scale is taken as uniform): offsets given in metres are
## multiplied by it.
static func units_per_metre(skeleton: Node3D) -> float:
	var scale_squared := skeleton.global_basis.x.length_squared()
	if scale_squared == 1.0:
		return 1.0
	return 1.0 / sqrt(scale_squared) if scale_squared > 1e-18 and is_finite(scale_squared) else 1.0


## Sets [param bone]'s pose rotation to [param rotation] (normalised) unless it is not finite or
## near zero; returns whether it was set.
static func set_bone_rotation(skeleton: Skeleton3D, bone: int, rotation: Quaternion) -> bool:
	var length_squared := rotation.length_squared()
	if not rotation.is_finite() or length_squared < 1e-8:
		return false
	skeleton.set_bone_pose_rotation(bone, rotation / sqrt(length_squared))
	return true


## Sets [param bone]'s pose position unless it is not finite; returns whether it was set.
static func set_bone_position(skeleton: Skeleton3D, bone: int, position: Vector3) -> bool:
	if not position.is_finite():
		return false
	skeleton.set_bone_pose_position(bone, position)
	return true


## [param value], or [param fallback] when it is NaN or infinite.
static func finite_or(value: float, fallback: float = 0.0) -> float:
	return value if is_finite(value) else fallback


## The skeleton's name for [param bone_name]: what [member bone_map] maps it to, or the name
## itself when there is no map, the map's profile has no such bone or leaves it unmapped.
func mapped_bone_name(bone_name: StringName) -> StringName:
	if bone_map == null or bone_map.profile == null or bone_map.profile.find_bone(bone_name) < 0:
		return bone_name
	var mapped := bone_map.get_skeleton_bone_name(bone_name)
	return bone_name if mapped.is_empty() else mapped


## The index in [param skeleton] of the bone [param bone_name] names (through
## [member bone_map]); −1 when the skeleton has none.
func find_mapped_bone(skeleton: Skeleton3D, bone_name: StringName) -> int:
	return skeleton.find_bone(mapped_bone_name(bone_name))


## The names of the bones this animator needs that [param skeleton] lacks.
func _missing_bones(skeleton: Skeleton3D, names: Array[StringName]) -> PackedStringArray:
	var missing := PackedStringArray()
	for bone_name in names:
		var mapped := mapped_bone_name(bone_name)
		if skeleton.find_bone(mapped) < 0:
			missing.append(
				str(bone_name) if mapped == bone_name else "%s (→ %s)" % [bone_name, mapped]
			)
	return missing


## The bone name exports, for the configuration warning. Override it.
func _bone_names() -> Array[StringName]:
	return []


func _get_configuration_warnings() -> PackedStringArray:
	var warnings := PackedStringArray()
	var skeleton := get_skeleton()
	if skeleton == null:
		warnings.append("This animator must be a child of a Skeleton3D.")
		return warnings
	var missing := _missing_bones(skeleton, _bone_names())
	if not missing.is_empty():
		warnings.append("The skeleton has no bone named: %s." % ", ".join(missing))
	return warnings
