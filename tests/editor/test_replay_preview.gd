extends AnimTest
## The editor's 3D preview, exercised without the editor: the pose goes on through a modifier
## (the bones' own poses stay untouched) and the frame's casts become lines.

const UltraReplayFrame := preload("res://addons/ultraversal/replay/ultra_replay_frame.gd")
const ReplayPreview := preload("res://addons/ultraversal/editor/replay_preview.gd")
const MANNEQUIN := preload("res://scenes/mannequin/mannequin.tscn")


func _frame(bones: int) -> UltraReplayFrame:
	var frame := UltraReplayFrame.new()
	frame.has_model = true
	frame.position = Vector3(2, 0, -3)
	frame.model_transform = Transform3D(Basis(Vector3.UP, 0.5), frame.position)
	for i in bones:
		frame.bone_poses.append(Transform3D(Basis(Vector3.RIGHT, 0.3), Vector3(0, 0.1, 0)))
	var hit := UltraCastRecord.ray("a", Vector3(0, 1, 0), Vector3(0, -1, 0), true, Vector3.ZERO)
	var miss := UltraCastRecord.ray("b", Vector3(1, 1, 0), Vector3(1, -1, 0), false)
	frame.player = {
		"casts":
		[
			UltraReplayFrame.plain(hit.to_dictionary()),
			UltraReplayFrame.plain(miss.to_dictionary()),
		]
	}
	return frame


func test_the_preview_poses_the_model_without_touching_its_bones() -> void:
	var preview := ReplayPreview.new()
	preview.model_scene = MANNEQUIN
	add_node(preview)
	var probe := MANNEQUIN.instantiate() as UltraPlayerModel
	var bones := probe.skeleton.get_bone_count()
	probe.free()
	var frame := _frame(bones)
	preview.show_frame(frame)
	var skeleton := preview.find_children("*", "Skeleton3D", true, false)[0] as Skeleton3D
	var own_pose := skeleton.get_bone_pose(3)
	watch_skeleton(skeleton)
	await advance_skeleton(skeleton)
	var head := skeleton.get_bone_name(3)
	var shown := bone_pose(skeleton, head)
	assert_ne(shown, skeleton.get_bone_global_rest(3), "the recorded pose is shown")
	assert_eq(skeleton.get_bone_pose(3), own_pose, "the bone's own pose is unchanged afterwards")
	assert_vector3_near(
		preview.get_child(1).get("global_position") as Vector3, frame.position, 1e-5
	)
	assert_eq(preview.segment_count(), 2, "one line per ray")


func test_a_frame_without_casts_clears_the_lines() -> void:
	var preview := ReplayPreview.new()
	add_node(preview)
	preview.show_frame(_frame(0))
	assert_eq(preview.segment_count(), 2)
	preview.show_frame(UltraReplayFrame.new())
	assert_eq(preview.segment_count(), 0)


func test_the_second_run_shows_as_a_translucent_ghost_beside_the_first() -> void:
	var preview := ReplayPreview.new()
	preview.model_scene = MANNEQUIN
	add_node(preview)
	var probe := MANNEQUIN.instantiate() as UltraPlayerModel
	var bones := probe.skeleton.get_bone_count()
	probe.free()
	preview.show_frame(_frame(bones))
	assert_false(preview.ghost_shown(), "no second run: no ghost")
	var second := _frame(bones)
	second.model_transform.origin = Vector3(4, 1, -3)
	preview.show_ghost(second)
	assert_true(preview.ghost_shown())
	var ghost := preview.get_node("SecondRunGhost") as Node3D
	var skeleton := ghost.find_children("*", "Skeleton3D", true, false)[0] as Skeleton3D
	assert_vector3_near(skeleton.global_position, Vector3(4, 1, -3), 1e-5)
	var meshes := ghost.find_children("*", "GeometryInstance3D", true, false)
	assert_gt(meshes.size(), 0)
	for mesh: Node in meshes:
		var material := (mesh as GeometryInstance3D).material_override as StandardMaterial3D
		assert_not_null(material, "%s is tinted" % mesh.name)
		assert_eq(material.transparency, BaseMaterial3D.TRANSPARENCY_ALPHA)
		assert_lt(material.albedo_color.a, 1.0)
	var first := preview.get_child(1) as Node3D
	var first_meshes := first.find_children("*", "GeometryInstance3D", true, false)
	var tinted := (meshes[0] as GeometryInstance3D).material_override
	for mesh: Node in first_meshes:
		assert_ne((mesh as GeometryInstance3D).material_override, tinted, "the first is not tinted")
	preview.show_ghost(null)
	assert_false(preview.ghost_shown(), "hidden when the second run has no such frame")
