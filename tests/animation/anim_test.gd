class_name AnimTest
extends ProjectTest
## Base of the IK and animation suites: builds mannequins whose skeleton is updated by hand
## ([method add_mannequin]) and captures the poses the modifiers produce.

## The mannequin scene the animation suites pose.
const MANNEQUIN_PATH := "res://scenes/mannequin/mannequin.tscn"

## Skeleton instance id → the bones' global poses at its last update.
var _captured: Dictionary[int, Array] = {}
var _updates := 0


## Call [code]super()[/code] first when a suite overrides it.
func before_each() -> void:
	super()
	_captured.clear()
	_updates = 0


## Instances the mannequin, with its skeleton updated only by [method advance]; returns it.
func add_mannequin() -> UltraPlayerModel:
	var model := add_scene(MANNEQUIN_PATH) as UltraPlayerModel
	assert_not_null(model, "the mannequin's root is an UltraPlayerModel")
	if model != null:
		watch_skeleton(model.skeleton)
	return model


## Makes [param skeleton] update only on [method advance_skeleton] and captures its final pose
## on every update (modified poses exist only during [signal Skeleton3D.skeleton_updated]).
func watch_skeleton(skeleton: Skeleton3D) -> void:
	skeleton.modifier_callback_mode_process = Skeleton3D.MODIFIER_CALLBACK_MODE_PROCESS_MANUAL
	skeleton.skeleton_updated.connect(_capture.bind(skeleton))
	_capture(skeleton)


## Runs the model's animators once (one skeleton update of [param delta] seconds) and returns
## after it; read the pose with [method bone_pose].
func advance(model: UltraPlayerModel, delta: float = PHYSICS_DELTA) -> void:
	await advance_skeleton(model.skeleton, delta)


## Runs [param skeleton]'s modifiers once and returns after the update (the update itself is
## deferred to the end of the frame; this waits for the next frame rather than resuming inside
## [signal Skeleton3D.skeleton_updated], where a new advance would be ignored).
func advance_skeleton(skeleton: Skeleton3D, delta: float = PHYSICS_DELTA) -> void:
	var before := _updates
	skeleton.advance(delta)
	for i in 3:
		await get_tree().process_frame
		if _updates > before:
			return
	assert_true(false, "the skeleton did not update after advance()")


## [param bone_name]'s final (modified) pose in the skeleton's space at the last update of a
## watched skeleton.
func bone_pose(skeleton: Skeleton3D, bone_name: String) -> Transform3D:
	var poses: Array[Transform3D] = _captured.get(
		skeleton.get_instance_id(), [] as Array[Transform3D]
	)
	var bone := skeleton.find_bone(bone_name)
	assert_true(bone >= 0 and bone < poses.size(), "bone %s captured" % bone_name)
	return poses[bone] if bone >= 0 and bone < poses.size() else Transform3D()


func _capture(skeleton: Skeleton3D) -> void:
	var poses: Array[Transform3D] = []
	for bone in skeleton.get_bone_count():
		poses.append(skeleton.get_bone_global_pose(bone))
	_captured[skeleton.get_instance_id()] = poses
	_updates += 1
