extends ProjectTest
## Tutorials 02 (drivers) and 03 (driver layers): the scenes load, react to their keys and give
## the screenshot tool a valid tour.

const DRIVERS_SCENE := "res://tutorials/02_drivers/drivers_tutorial.tscn"
const LAYERS_SCENE := "res://tutorials/03_driver_layers/driver_layers_tutorial.tscn"


func test_drivers_tutorial_toggles_the_sphere_height() -> void:
	var tutorial := add_scene(DRIVERS_SCENE)
	var sphere := tutorial.get_node("%Sphere") as Node3D
	await step_physics(5)
	assert_almost_eq(sphere.position.y, 0.5, 1e-3, "rests at the low target")
	await tap(&"drivers_toggle_target")
	await step_physics(10)
	var rising := sphere.position.y
	assert_between(rising, 0.6, 2.4, "on its way, damped")
	await step_physics(120)
	assert_almost_eq(sphere.position.y, 2.5, 1e-2, "arrives at the high target")
	assert_no_engine_errors()


func test_drivers_tutorial_edits_the_preset_smoothness_live() -> void:
	var tutorial := add_scene(DRIVERS_SCENE)
	var driver := tutorial.get("height_driver") as UltraFloatFunctionChainDriver
	var damping := driver.functions[0] as UltraFloatDampingFunction
	var before := damping.smoothness
	await tap(&"drivers_cycle_smoothness")
	assert_ne(damping.smoothness, before, "S changed the preset's smoothness")
	damping.smoothness = before


func test_driver_layers_tutorial_stacks_toggles_and_chooses() -> void:
	var tutorial := add_scene(LAYERS_SCENE)
	var animator := tutorial.get_node("%Animator") as UltraAnimatorHelper
	var mannequin := tutorial.get_node("%Mannequin") as Node3D
	await step_physics(90)
	var channels := animator.get_channels()
	var local_hand := animator.get_body_transform().affine_inverse() * channels.left_hand_position
	assert_vector3_near(local_hand, Vector3(-0.3, 1.9, 0), 0.05, "Pose A (arms up) over Base")
	await tap(&"layers_toggle_balancing")
	await step_physics(90)
	var balancing: bool = tutorial.call(&"is_balancing")
	assert_true(balancing, "Balancing on")
	local_hand = animator.get_body_transform().affine_inverse() * channels.left_hand_position
	assert_vector3_near(local_hand, Vector3(-0.8, 1.25, 0), 0.05, "Balancing on top")
	await tap(&"layers_choose_pose")
	await step_physics(90)
	assert_almost_eq(channels.core_y_offset, -0.4, 0.01, "Pose B (crouch) lowers the core")
	local_hand = animator.get_body_transform().affine_inverse() * channels.left_hand_position
	assert_vector3_near(local_hand, Vector3(-0.8, 1.25, 0), 0.05, "Balancing still wins the hands")
	await tap(&"layers_toggle_balancing")
	await step_physics(90)
	local_hand = animator.get_body_transform().affine_inverse() * channels.left_hand_position
	assert_vector3_near(local_hand, Vector3(-0.3, 0.7, -0.45), 0.05, "Pose B's hands show through")
	assert_gt(absf(mannequin.rotation.y), 0.1, "the mannequin turned meanwhile")
	assert_no_engine_errors()


func test_tours_use_known_steps_and_registered_actions() -> void:
	for path: String in [DRIVERS_SCENE, LAYERS_SCENE]:
		var tutorial := add_scene(path)
		var steps: Array[Dictionary] = tutorial.call(&"tour_steps")
		assert_gt(steps.size(), 2, path)
		var shots := 0
		for step in steps:
			assert_true(
				step.has("wait") or step.has("press") or step.has("shot"), "%s: %s" % [path, step]
			)
			if step.has("press"):
				assert_true(InputMap.has_action(StringName(str(step["press"]))), str(step))
			if step.has("shot"):
				shots += 1
		assert_gt(shots, 0, "%s takes pictures" % path)
