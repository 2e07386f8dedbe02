@tool
@icon("res://addons/ultraversal/icons/replay.svg")
class_name UltraReplayPlayer
extends Node3D
## The model alone, posed from replay frames: what playback shows instead of the live player.
##
## Put a copy of the player's model under it (the mannequin scene, say) and point
## [member skeleton] at its [Skeleton3D]. [method show_frame] places this node so the skeleton
## stands and faces as the recorded one did, and writes every recorded bone pose; the skeleton's
## own modifiers (the
## procedural animators) are switched off so the recorded pose is what you see.

const UltraReplayBoneNames := preload("res://addons/ultraversal/replay/ultra_replay_bone_names.gd")
const UltraReplayFrame := preload("res://addons/ultraversal/replay/ultra_replay_frame.gd")

## The skeleton the recorded poses are written to.
@export var skeleton: Skeleton3D:
	set(value):
		skeleton = value
		update_configuration_warnings()

## The last frame shown ([code]null[/code] before the first).
var frame: UltraReplayFrame
## The recorded skeleton's bone names (the replay's): each recorded pose goes to the bone of
## that name. Empty: by bone index, when the counts match.
var bone_names := PackedStringArray()


func _ready() -> void:
	if not Engine.is_editor_hint():
		silence_modifiers()


## Switches off every [SkeletonModifier3D] under [member skeleton].
func silence_modifiers() -> void:
	if skeleton == null:
		return
	for child in skeleton.get_children():
		var modifier := child as SkeletonModifier3D
		if modifier != null:
			modifier.active = false


## Poses the model as [param shown]: body position and every bone's local pose (by
## [member bone_names]). Frames without model data, with a bone count that does not match the
## names (or the skeleton, without names), or with a number that is not finite (a bone never
## gets a NaN), move nothing.
func show_frame(shown: UltraReplayFrame) -> bool:
	if shown == null or not shown.has_model or skeleton == null:
		return false
	var bones := UltraReplayBoneNames.skeleton_bones(bone_names, skeleton)
	if not UltraReplayBoneNames.fits(shown, bones) or not shown.model_transform.is_finite():
		return false
	frame = shown
	# Place this node so that the skeleton stands (and faces) where the recorded one did.
	var skeleton_in_player := global_transform.affine_inverse() * skeleton.global_transform
	global_transform = shown.model_transform * skeleton_in_player.affine_inverse()
	return UltraReplayBoneNames.apply(shown, skeleton, bones)


func _get_configuration_warnings() -> PackedStringArray:
	if skeleton == null:
		return PackedStringArray(["Set Skeleton: the model's skeleton the recorded poses go to."])
	return PackedStringArray()
