@tool
@icon("res://addons/ultraversal/icons/player_model.svg")
class_name UltraPlayerModel
extends Node3D
## The player's body: a humanoid [Skeleton3D] posed by procedural animators, publishing the
## transform of every body part once per skeleton update.
##
## Owns the animators (children of the skeleton, run in tree order: torso, head, then the four
## limbs) and gathers their [member UltraModelAnimator.slot_transforms] on the skeleton's
## [signal Skeleton3D.skeleton_updated], when the final pose is known. Slots are
## [enum UltraModelAnimator.Slot] values; colliders and the replay read them from here.
## [codeblock]
## var head := model.get_slot_global_transform(UltraModelAnimator.Slot.HEAD)
## [/codeblock]

## Emitted after every skeleton update, once [member slot_transforms] holds the new pose.
signal slots_updated

## The skeleton the animators pose.
@export var skeleton: Skeleton3D:
	set(value):
		_disconnect_skeleton()
		skeleton = value
		if is_inside_tree():
			_connect_skeleton()

@export_group("Animators")
## Poses the pelvis and spine.
@export var torso: UltraTorsoAnimator
## Turns the neck and head (and carries the first-person camera).
@export var head: UltraHeadAnimator
## The left arm's IK.
@export var left_arm: UltraLimbAnimator
## The right arm's IK.
@export var right_arm: UltraLimbAnimator
## The left leg's IK.
@export var left_leg: UltraLimbAnimator
## The right leg's IK.
@export var right_leg: UltraLimbAnimator

## Every slot's transform in the skeleton's space, as of the last skeleton update
## (keys are [enum UltraModelAnimator.Slot] values).
var slot_transforms: Dictionary[int, Transform3D] = {}

var _connected_skeleton: Skeleton3D = null


func _enter_tree() -> void:
	_connect_skeleton()


func _exit_tree() -> void:
	_disconnect_skeleton()


## Every animator of the model that is set, in update order.
func animators() -> Array[UltraModelAnimator]:
	var found: Array[UltraModelAnimator] = []
	for animator: UltraModelAnimator in [torso, head, left_arm, right_arm, left_leg, right_leg]:
		if animator != null:
			found.append(animator)
	return found


## The four limb animators that are set (left arm, right arm, left leg, right leg).
func limbs() -> Array[UltraLimbAnimator]:
	var found: Array[UltraLimbAnimator] = []
	for limb: UltraLimbAnimator in [left_arm, right_arm, left_leg, right_leg]:
		if limb != null:
			found.append(limb)
	return found


## [param slot]'s transform in world space (identity until the first update publishes it).
func get_slot_global_transform(slot: UltraModelAnimator.Slot) -> Transform3D:
	if skeleton == null or not slot_transforms.has(slot):
		return Transform3D.IDENTITY
	return skeleton.global_transform * slot_transforms[slot]


## Gathers every animator's slots into [member slot_transforms] and emits
## [signal slots_updated]. Called on each skeleton update.
func publish_slots() -> void:
	for animator in animators():
		animator.publish_slots()
		slot_transforms.merge(animator.slot_transforms, true)
	slots_updated.emit()


func _connect_skeleton() -> void:
	if skeleton == null or _connected_skeleton == skeleton:
		return
	_disconnect_skeleton()
	skeleton.skeleton_updated.connect(publish_slots)
	_connected_skeleton = skeleton


func _disconnect_skeleton() -> void:
	if _connected_skeleton != null and is_instance_valid(_connected_skeleton):
		if _connected_skeleton.skeleton_updated.is_connected(publish_slots):
			_connected_skeleton.skeleton_updated.disconnect(publish_slots)
	_connected_skeleton = null


func _get_configuration_warnings() -> PackedStringArray:
	var warnings := PackedStringArray()
	if skeleton == null:
		warnings.append("Set Skeleton to the Skeleton3D the animators pose.")
	if animators().is_empty():
		warnings.append("No animator is set: the model will stay in its rest pose.")
	return warnings
