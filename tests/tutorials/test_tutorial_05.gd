extends ProjectTest
## Tutorial 05 (limb IK): the mannequin's left arm reaches the draggable target, the keys move
## it and spin the elbow, the debug lines draw the solve, the tour names its pictures.

const SCENE := "res://tutorials/05_limb_ik/limb_ik_tutorial.tscn"
const MM := 0.001

var tutorial: Node3D
var model: UltraPlayerModel
var target: Node3D


func before_each() -> void:
	super()
	tutorial = add_scene(SCENE) as Node3D
	model = tutorial.get_node("%Mannequin") as UltraPlayerModel
	target = tutorial.get_node("%Target") as Node3D
	await step_physics(2)


## Waits for the skeleton update after the last physics step (the pose follows in process).
func _settle() -> void:
	await get_tree().process_frame
	await get_tree().process_frame


func _hand() -> Vector3:
	var hand := model.get_slot_global_transform(UltraModelAnimator.Slot.HAND_L)
	return hand.origin


func test_the_target_marker_becomes_the_arms_target_node() -> void:
	assert_eq(model.left_arm.target_node, target)
	assert_vector3_near(_hand(), target.global_position, MM, "the hand is on the target")


func test_keys_move_the_target_and_the_hand_follows() -> void:
	var start := target.global_position
	await hold_for(&"limb_ik_up", 20)
	await _settle()
	assert_gt(target.global_position.y, start.y + 0.1, "the target went up")
	assert_vector3_near(_hand(), target.global_position, MM, "the hand followed")


func test_spin_keys_turn_the_elbow_about_the_limb() -> void:
	var elbow := model.left_arm.pose.elbow
	await hold_for(&"limb_ik_spin_right", 30)
	await _settle()
	assert_gt(model.left_arm.joint_spin_angle, 0.5, "spun")
	assert_gt(model.left_arm.pose.elbow.distance_to(elbow), 0.03, "the elbow moved")
	assert_vector3_near(_hand(), target.global_position, MM, "the hand stayed")
	await tap(&"limb_ik_reset")
	assert_almost_eq(model.left_arm.joint_spin_angle, 0.0, 1e-6, "R resets the spin")


func test_a_far_target_stretches_the_arm() -> void:
	target.global_position = model.global_position + Vector3(-1.5, 1.5, -1.0)
	await step_physics(2)
	assert_false(model.left_arm.pose.reached, "out of reach")
	var lengths := model.left_arm.bone_lengths()
	assert_almost_eq(model.left_arm.pose.limb_length, lengths.x + lengths.y, 1e-4, "straight")


func test_the_lines_draw_the_triangle_and_the_bend_vector() -> void:
	var lines := tutorial.get_node("%SolveLines") as MeshInstance3D
	var mesh := lines.mesh as ImmediateMesh
	assert_not_null(mesh)
	assert_eq(mesh.get_surface_count(), 1, "one surface of lines")
	var segments: int = lines.get(&"drawn_segments")
	assert_eq(segments, 4 + 6, "4 lines and 2 crosses of 3 lines")
	var base := (lines.get_script() as GDScript).call(&"elbow_base", model.left_arm.pose) as Vector3
	var pose := model.left_arm.pose
	var along := (pose.end - pose.root).normalized()
	assert_almost_eq((pose.elbow - base).dot(along), 0.0, 1e-4, "bend vector ⟂ limb vector")


func test_the_tour_names_its_pictures() -> void:
	var steps: Array[Dictionary] = tutorial.call(&"tour_steps")
	var pictures := 0
	for step in steps:
		if step.has("hold"):
			for action: Variant in step["hold"] as Array:
				assert_true(InputMap.has_action(StringName(str(action))), str(step))
		if step.has("picture"):
			assert_true(str(step["picture"]).begins_with("res://tutorials/05_limb_ik/images/"))
			pictures += 1
	assert_eq(pictures, 3)
