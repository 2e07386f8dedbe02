class_name RigBuilder
extends RefCounted
## Test rigs of other conventions than the mannequin's, built in code with Godot's
## [SkeletonProfileHumanoid] bone names: the profile's own reference poses
## ([method profile_skeleton]), a mannequin-sized humanoid in a T, A or I rest, facing +Z or −Z, in
## metres or centimetres ([method humanoid_skeleton]), any rig's bones rolled about their own
## length ([method roll_rests]), and a rig swapped into a model or the real player
## ([method apply_to_model]).
## [codeblock]
## var rig := RigBuilder.humanoid_skeleton(RigBuilder.Rest.A, true, 100.0)
## var player := RigBuilder.player_with(rig, 100.0)
## [/codeblock]

## How the arms hang in a rest pose.
enum Rest {
	## Arms level, out to the sides.
	T,
	## Arms 45° below level.
	A,
	## Arms hanging straight down.
	I,
}

const UltraLimbIK := preload("res://addons/ultraversal/ik/ultra_limb_ik.gd")
const PLAYER_PATH := "res://scenes/player/player.tscn"

## The humanoid's joints (metres, facing +Z, its left at +X): name, parent, position. The sizes
## are the mannequin's (pelvis at 1 m, upper arm 0.28 m, forearm 0.26 m, thigh 0.45 m, shin
## 0.42 m), with clavicles, eye bones and toes the mannequin lacks.
const JOINTS := [
	[&"Root", &"", Vector3(0.0, 0.0, 0.0)],
	[&"Hips", &"Root", Vector3(0.0, 1.0, 0.0)],
	[&"Spine", &"Hips", Vector3(0.0, 1.1, 0.0)],
	[&"Chest", &"Spine", Vector3(0.0, 1.24, 0.0)],
	[&"UpperChest", &"Chest", Vector3(0.0, 1.38, 0.0)],
	[&"Neck", &"UpperChest", Vector3(0.0, 1.52, 0.0)],
	[&"Head", &"Neck", Vector3(0.0, 1.62, 0.0)],
	[&"LeftEye", &"Head", Vector3(0.03, 1.72, 0.09)],
	[&"RightEye", &"Head", Vector3(-0.03, 1.72, 0.09)],
	[&"LeftShoulder", &"UpperChest", Vector3(0.04, 1.44, 0.0)],
	[&"LeftUpperArm", &"LeftShoulder", Vector3(0.19, 1.46, 0.0)],
	[&"LeftLowerArm", &"LeftUpperArm", Vector3(0.47, 1.46, 0.0)],
	[&"LeftHand", &"LeftLowerArm", Vector3(0.73, 1.46, 0.0)],
	[&"RightShoulder", &"UpperChest", Vector3(-0.04, 1.44, 0.0)],
	[&"RightUpperArm", &"RightShoulder", Vector3(-0.19, 1.46, 0.0)],
	[&"RightLowerArm", &"RightUpperArm", Vector3(-0.47, 1.46, 0.0)],
	[&"RightHand", &"RightLowerArm", Vector3(-0.73, 1.46, 0.0)],
	[&"LeftUpperLeg", &"Hips", Vector3(0.1, 0.95, 0.0)],
	[&"LeftLowerLeg", &"LeftUpperLeg", Vector3(0.1, 0.5, 0.0)],
	[&"LeftFoot", &"LeftLowerLeg", Vector3(0.1, 0.08, 0.0)],
	[&"LeftToes", &"LeftFoot", Vector3(0.1, 0.02, 0.13)],
	[&"RightUpperLeg", &"Hips", Vector3(-0.1, 0.95, 0.0)],
	[&"RightLowerLeg", &"RightUpperLeg", Vector3(-0.1, 0.5, 0.0)],
	[&"RightFoot", &"RightLowerLeg", Vector3(-0.1, 0.08, 0.0)],
	[&"RightToes", &"RightFoot", Vector3(-0.1, 0.02, 0.13)],
]
## The height of the humanoid of [constant JOINTS] (the eyes at 1.72 m, as much again above
## them as they are above the head bone), metres: the mannequin's.
const HEIGHT := 1.82
## The bone a joint's bone points to (its length), where it has several children.
const MAIN_CHILD := {&"Root": &"Hips", &"Hips": &"Spine", &"UpperChest": &"Neck"}
## The animators' bone names for a rig of [SkeletonProfileHumanoid] names: export → bone.
const PROFILE_NAMES := {
	"torso": [&"Hips", &"Spine", &"Chest", &"UpperChest"],
	"head": [&"Neck", &"Head"],
	"left_arm": [&"LeftUpperArm", &"LeftLowerArm", &"LeftHand"],
	"right_arm": [&"RightUpperArm", &"RightLowerArm", &"RightHand"],
	"left_leg": [&"LeftUpperLeg", &"LeftLowerLeg", &"LeftFoot"],
	"right_leg": [&"RightUpperLeg", &"RightLowerLeg", &"RightFoot"],
}


## The [param size] of [method humanoid_skeleton] that makes a rig [param height] metres tall.
static func size_for(height: float) -> float:
	return height / HEIGHT


## A skeleton of every [SkeletonProfileHumanoid] bone at its reference pose
## ([method SkeletonProfile.get_reference_pose]): Godot's convention, facing +Z, bone frames that
## differ bone to bone, about 1.4 m.
static func profile_skeleton() -> Skeleton3D:
	var profile := SkeletonProfileHumanoid.new()
	var skeleton := Skeleton3D.new()
	for bone in profile.bone_size:
		skeleton.add_bone(profile.get_bone_name(bone))
	for bone in profile.bone_size:
		var parent := profile.get_bone_parent(bone)
		if parent != &"":
			skeleton.set_bone_parent(bone, skeleton.find_bone(parent))
		skeleton.set_bone_rest(bone, profile.get_reference_pose(bone))
	skeleton.reset_bone_poses()
	return skeleton


## The mannequin-sized humanoid of [constant JOINTS] with its arms in the [param rest] pose,
## facing +Z ([param positive_z]) or turned to face −Z, its lengths multiplied by [param units]
## (100: centimetres). Each bone's [code]+Y[/code] runs along it; its roll is the rig's own
## (its [code]−Z[/code] toward the rig's back, or down where the bone runs front to back).
## [param size] scales the whole body ([constant HEIGHT] tall at 1: [method size_for] gives the
## size of a rig of a given height).
static func humanoid_skeleton(
	rest: Rest = Rest.T, positive_z: bool = true, units: float = 1.0, size: float = 1.0
) -> Skeleton3D:
	var points := {}
	var parents := {}
	for joint: Array in JOINTS:
		points[joint[0]] = joint[2]
		parents[joint[0]] = joint[1]
	var drop := [0.0, deg_to_rad(45.0), deg_to_rad(90.0)][rest] as float
	for side: String in ["Left", "Right"]:
		var shoulder: Vector3 = points[StringName(side + "UpperArm")]
		var turn := Quaternion(Vector3.BACK, -drop if side == "Left" else drop)
		for part: String in ["LowerArm", "Hand"]:
			var bone := StringName(side + part)
			points[bone] = shoulder + turn * ((points[bone] as Vector3) - shoulder)
	var facing := Quaternion.IDENTITY if positive_z else Quaternion(Vector3.UP, PI)
	var forward := facing * Vector3.BACK
	var skeleton := Skeleton3D.new()
	var globals: Array[Transform3D] = []
	for joint: Array in JOINTS:
		var bone_name: StringName = joint[0]
		skeleton.add_bone(bone_name)
		var origin := facing * (points[bone_name] as Vector3) * size * units
		var along := _bone_direction(bone_name, points, parents)
		along = facing * along
		var back := forward if absf(along.dot(forward)) < 0.9 else Vector3.DOWN
		back = (back - along * along.dot(back)).normalized()
		globals.append(Transform3D(Basis(along.cross(back), along, back), origin))
	for bone in skeleton.get_bone_count():
		var parent_name: StringName = parents[skeleton.get_bone_name(bone)]
		var parent := skeleton.find_bone(parent_name)
		if parent >= 0:
			skeleton.set_bone_parent(bone, parent)
			skeleton.set_bone_rest(bone, globals[parent].affine_inverse() * globals[bone])
		else:
			skeleton.set_bone_rest(bone, globals[bone])
	skeleton.reset_bone_poses()
	return skeleton


## Rolls every bone's rest of [param skeleton] about its own length (toward its first child, or
## its [code]+Y[/code] where it has none) by a random angle from [param seed], keeping every
## joint where it was (the children's rests are corrected).
static func roll_rests(skeleton: Skeleton3D, seed: int) -> void:
	var rng := RandomNumberGenerator.new()
	rng.seed = seed
	var count := skeleton.get_bone_count()
	var globals: Array[Transform3D] = []
	for bone in count:
		globals.append(skeleton.get_bone_global_rest(bone))
	for bone in count:
		var along := globals[bone].basis.y.normalized()
		var children := skeleton.get_bone_children(bone)
		if not children.is_empty():
			var to_child := globals[children[0]].origin - globals[bone].origin
			if to_child.length_squared() > 1e-12:
				along = to_child.normalized()
		var roll := Basis(along, rng.randf_range(-PI, PI))
		globals[bone] = Transform3D(roll * globals[bone].basis, globals[bone].origin)
	for bone in count:
		var parent := skeleton.get_bone_parent(bone)
		var local := (
			globals[bone] if parent < 0 else globals[parent].affine_inverse() * globals[bone]
		)
		skeleton.set_bone_rest(bone, local)
	skeleton.reset_bone_poses()


## Gives [param model] the bones of [param rig] (its own bone attachments and meshes freed, the
## animators' bone names set to [SkeletonProfileHumanoid]'s), the skeleton under a node scaled
## [code]1 / units[/code] when [param units] is not 1. Call it before the model enters the tree;
## [param rig] is freed.
static func apply_to_model(model: UltraPlayerModel, rig: Skeleton3D, units: float = 1.0) -> void:
	var skeleton := model.skeleton
	for child in skeleton.get_children():
		if not child is UltraModelAnimator:
			skeleton.remove_child(child)
			child.free()
	copy_bones(rig, skeleton)
	rig.free()
	var names := PROFILE_NAMES
	_set_names(
		model.torso,
		["core_bone", "lower_spine_bone", "middle_spine_bone", "upper_spine_bone"],
		names["torso"] as Array
	)
	_set_names(model.head, ["neck_bone", "head_bone"], names["head"] as Array)
	for limb: String in ["left_arm", "right_arm", "left_leg", "right_leg"]:
		_set_names(
			model.get(limb) as Object,
			["upper_bone", "lower_bone", "end_bone"],
			names[limb] as Array
		)
	if not is_equal_approx(units, 1.0):
		var armature := Node3D.new()
		armature.name = "Armature"
		armature.scale = Vector3.ONE / units
		model.remove_child(skeleton)
		skeleton.owner = null
		armature.add_child(skeleton)
		model.add_child(armature)


## Replaces [param into]'s bones with [param from]'s (names, parents, rests; poses at rest).
static func copy_bones(from: Skeleton3D, into: Skeleton3D) -> void:
	into.clear_bones()
	for bone in from.get_bone_count():
		into.add_bone(from.get_bone_name(bone))
	for bone in from.get_bone_count():
		into.set_bone_parent(bone, from.get_bone_parent(bone))
		into.set_bone_rest(bone, from.get_bone_rest(bone))
	into.reset_bone_poses()


## The real player (not yet in the tree) with [param rig] in its model ([method apply_to_model]).
static func player_with(rig: Skeleton3D, units: float = 1.0) -> ParkourPlayer:
	var player := (load(PLAYER_PATH) as PackedScene).instantiate() as ParkourPlayer
	apply_to_model(player.player_model, rig, units)
	return player


## How far (radians) a bone is rolled about its own length against its rest: its rotation since
## rest ([code]pose · rest⁻¹[/code]) less the shortest swing taking the rest bone direction
## [param rest_along] onto the posed one [param pose_along]; all in one space.
static func roll_against_rest(
	pose: Quaternion, rest: Quaternion, rest_along: Vector3, pose_along: Vector3
) -> float:
	var swing := UltraLimbIK.shortest_arc(rest_along.normalized(), pose_along.normalized())
	var twist := swing.inverse() * (pose * rest.inverse())
	return absf(wrapf(twist.normalized().get_angle(), -PI, PI))


static func _bone_direction(bone: StringName, points: Dictionary, parents: Dictionary) -> Vector3:
	var child: StringName = MAIN_CHILD.get(bone, &"")
	if child == &"":
		for other: StringName in parents:
			if parents[other] == bone and not String(other).ends_with("Eye"):
				child = other
				break
	var origin: Vector3 = points[bone]
	if child != &"":
		return ((points[child] as Vector3) - origin).normalized()
	if String(bone).ends_with("Eye"):
		return Vector3.BACK
	var parent: StringName = parents[bone]
	return (origin - (points[parent] as Vector3)).normalized()


static func _set_names(animator: Object, exports: Array, bones: Array) -> void:
	for i in exports.size():
		animator.set(StringName(str(exports[i])), bones[i])
