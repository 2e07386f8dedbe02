extends ProjectTest
## Tutorial 04 (torso and head) and its pose gallery: presets and sliders pose the real
## mannequin, the gallery shows the seven thesis poses, the tours name their pictures.

const SCENE := "res://tutorials/04_torso_and_head/torso_and_head_tutorial.tscn"
const GALLERY := "res://tutorials/04_torso_and_head/pose_gallery.tscn"
const ThesisPoses := preload("res://tutorials/04_torso_and_head/thesis_poses.gd")


func test_preset_key_poses_torso_and_head() -> void:
	var tutorial := add_scene(SCENE)
	var model := tutorial.get_node("%Mannequin") as UltraPlayerModel
	await tap(&"torso_head_pose_2")
	await step_physics(90)
	assert_almost_eq(model.torso.spine_curl, deg_to_rad(-60.0), 0.01, "fig 2.5 b curl")
	assert_almost_eq(model.torso.spine_twist, deg_to_rad(45.0), 0.01, "fig 2.5 b twist")
	assert_almost_eq(model.torso.core_z_offset, -0.15, 0.002, "fig 2.5 b z")
	await tap(&"torso_head_pose_7")
	await step_physics(90)
	var look := model.head.look_angle
	assert_almost_eq(look.x, deg_to_rad(30.0), 0.01, "fig 2.7 d look yaw")
	assert_almost_eq(look.y, deg_to_rad(45.0), 0.01, "fig 2.7 d look pitch")
	assert_almost_eq(model.torso.core_tilt, deg_to_rad(15.0), 0.01, "fig 2.7 d tilt")
	assert_almost_eq(model.torso.spine_curl, 0.0, 0.01, "the previous pose's curl is gone")
	assert_no_engine_errors()


func test_a_slider_drives_its_parameter() -> void:
	var tutorial := add_scene(SCENE)
	var model := tutorial.get_node("%Mannequin") as UltraPlayerModel
	var slider := tutorial.get_node("%Sliders/core_lean/Slider") as HSlider
	slider.value = 20.0
	await step_physics(90)
	assert_almost_eq(model.torso.core_lean, deg_to_rad(20.0), 0.01, "core lean in degrees")
	var offset := tutorial.get_node("%Sliders/core_y_offset/Slider") as HSlider
	offset.value = -0.25
	await step_physics(90)
	assert_almost_eq(model.torso.core_y_offset, -0.25, 0.002, "core y offset in metres")


func test_every_parameter_has_a_slider_and_every_pose_a_button() -> void:
	var tutorial := add_scene(SCENE)
	for parameter in ThesisPoses.PARAMETERS:
		var path := NodePath("%%Sliders/%s/Slider" % parameter)
		assert_not_null(tutorial.get_node_or_null(path), "slider for %s" % parameter)
	var buttons := tutorial.get_node("%Presets").get_child_count()
	assert_eq(buttons, ThesisPoses.all_poses().size() + 1, "seven poses and rest")


func test_the_hands_hang_below_the_shoulders() -> void:
	var tutorial := add_scene(SCENE)
	var model := tutorial.get_node("%Mannequin") as UltraPlayerModel
	await tap(&"torso_head_pose_3")
	await step_physics(90)
	var hand := (
		model.slot_transforms.get(UltraModelAnimator.Slot.HAND_L, Transform3D()) as Transform3D
	)
	var chest := (
		model.slot_transforms.get(UltraModelAnimator.Slot.CHEST, Transform3D()) as Transform3D
	)
	assert_lt(hand.origin.y, chest.origin.y - 0.2, "the left hand hangs under the chest")
	assert_true(hand.origin.is_finite())


func test_gallery_shows_the_seven_poses() -> void:
	var gallery := add_scene(GALLERY)
	await step_physics(3)
	var models: Array[UltraPlayerModel] = gallery.call(&"models")
	var poses := ThesisPoses.all_poses()
	assert_eq(models.size(), 7, "seven mannequins")
	assert_eq(poses.size(), 7, "seven poses")
	for i in mini(models.size(), poses.size()):
		var torso := models[i].torso
		var look := models[i].head.look_angle
		var pose := poses[i]
		assert_almost_eq(torso.core_y_offset, pose.value(&"core_y_offset"), 1e-6, pose.title)
		assert_almost_eq(torso.core_tilt, pose.value(&"core_tilt"), 1e-6, pose.title)
		assert_almost_eq(torso.spine_twist, pose.value(&"spine_twist"), 1e-6, pose.title)
		assert_almost_eq(look.y, pose.value(&"look_pitch"), 1e-6, pose.title)
	assert_no_engine_errors()


func test_tours_take_pictures_into_the_images_folder() -> void:
	for path: String in [SCENE, GALLERY]:
		var scene := add_scene(path)
		var steps: Array[Dictionary] = scene.call(&"tour_steps")
		var pictures := 0
		for step in steps:
			if step.has("hold"):
				for action: Variant in step["hold"] as Array:
					assert_true(InputMap.has_action(StringName(str(action))), str(step))
			if step.has("picture"):
				var picture := str(step["picture"])
				assert_true(picture.begins_with("res://tutorials/04_torso_and_head/images/"))
				pictures += 1
		assert_gt(pictures, 0, "%s names pictures" % path)
