extends RefCounted
## A replay's bone names against a skeleton: old names renamed on reading, and which skeleton
## bone each recorded bone is.
##
## Replays recorded before the mannequin took Godot's humanoid names ([SkeletonProfileHumanoid])
## name its old bones ([code]Core[/code], [code]UpperArm.L[/code], …); [method upgraded] gives
## the new ones, so such a file plays on today's mannequin. Playback writes each recorded bone to
## the skeleton's bone of the same name ([method skeleton_bones]), so a model whose bones are in
## another order, or has more of them, still shows the recorded pose.

const UltraReplayFrame := preload("res://addons/ultraversal/replay/ultra_replay_frame.gd")

## The mannequin's bone names before the renaming → Godot's humanoid names.
const RENAMED := {
	"Core": "Hips",
	"LowerSpine": "Spine",
	"MiddleSpine": "Chest",
	"UpperSpine": "UpperChest",
	"UpperArm.L": "LeftUpperArm",
	"Forearm.L": "LeftLowerArm",
	"Hand.L": "LeftHand",
	"Thigh.L": "LeftUpperLeg",
	"Shin.L": "LeftLowerLeg",
	"Foot.L": "LeftFoot",
	"UpperArm.R": "RightUpperArm",
	"Forearm.R": "RightLowerArm",
	"Hand.R": "RightHand",
	"Thigh.R": "RightUpperLeg",
	"Shin.R": "RightLowerLeg",
	"Foot.R": "RightFoot",
}


## [param names] with every old mannequin name renamed; only a file that names the old bones
## (its hips are [code]Core[/code]) is renamed, so another rig's own names stay as they are.
static func upgraded(names: PackedStringArray) -> PackedStringArray:
	if not names.has("Core") or names.has("Hips"):
		return names
	var renamed := PackedStringArray()
	for bone_name in names:
		renamed.append(RENAMED.get(bone_name, bone_name) as String)
	return renamed


## For each recorded bone (by index in [param names]), the index of the bone of that name in
## [param skeleton], −1 where it has none. Empty [param names] (a replay that names no bones):
## bone i is bone i, for every bone of the skeleton.
static func skeleton_bones(names: PackedStringArray, skeleton: Skeleton3D) -> PackedInt32Array:
	var bones := PackedInt32Array()
	if names.is_empty():
		for i in skeleton.get_bone_count():
			bones.append(i)
		return bones
	for bone_name in names:
		bones.append(skeleton.find_bone(bone_name))
	return bones


## Whether [param frame] has model data with one finite pose for each of [param bones].
static func fits(frame: UltraReplayFrame, bones: PackedInt32Array) -> bool:
	if frame == null or not frame.has_model or frame.bone_poses.size() != bones.size():
		return false
	for pose in frame.bone_poses:
		if not pose.is_finite():
			return false
	return true


## Writes [param frame]'s bone poses to [param skeleton] through [param bones] (from
## [method skeleton_bones]); returns whether the frame fits (as many poses as [param bones],
## every one finite — nothing is written otherwise).
static func apply(frame: UltraReplayFrame, skeleton: Skeleton3D, bones: PackedInt32Array) -> bool:
	if not fits(frame, bones):
		return false
	for i in bones.size():
		if bones[i] >= 0:
			skeleton.set_bone_pose(bones[i], frame.bone_poses[i])
	return true
