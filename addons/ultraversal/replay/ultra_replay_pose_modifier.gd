@tool
class_name UltraReplayPoseModifier
extends SkeletonModifier3D
## Shows a replay frame's pose on its skeleton as a modification: nothing is written into the
## bones' own poses, so a preview in the editor leaves the scene unchanged.

const UltraReplayBoneNames := preload("res://addons/ultraversal/replay/ultra_replay_bone_names.gd")
const UltraReplayFrame := preload("res://addons/ultraversal/replay/ultra_replay_frame.gd")

## The frame whose bone poses are applied ([code]null[/code]: the skeleton's own pose).
var frame: UltraReplayFrame
## The recorded skeleton's bone names: each pose goes to the bone of that name (empty: by index).
var bone_names := PackedStringArray()


func _process_modification_with_delta(_delta: float) -> void:
	var skeleton := get_skeleton()
	if skeleton == null or frame == null or not frame.has_model:
		return
	if bone_names.is_empty():
		var count := mini(frame.bone_poses.size(), skeleton.get_bone_count())
		for i in count:
			var pose := frame.bone_poses[i]
			if pose.is_finite():
				skeleton.set_bone_pose(i, pose)
		return
	UltraReplayBoneNames.apply(
		frame, skeleton, UltraReplayBoneNames.skeleton_bones(bone_names, skeleton)
	)
