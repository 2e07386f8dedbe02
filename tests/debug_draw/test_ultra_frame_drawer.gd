extends ProjectTest
## UltraFrameDrawer and UltraDebugOverlay: a frame's plain debug data becomes drawings and text.

const UltraFrameDrawer := preload("res://addons/ultraversal/debug_draw/ultra_frame_drawer.gd")
const UltraReplayFrame := preload("res://addons/ultraversal/replay/ultra_replay_frame.gd")


func after_each() -> void:
	UltraDebugDraw.enabled = true
	UltraDebugDraw.clear()
	super()


func _frame() -> UltraReplayFrame:
	var frame := UltraReplayFrame.new()
	var ray_ok := UltraCastRecord.ray("floor/0", Vector3(0, 1, 0), Vector3(0, -1, 0), true)
	ray_ok.hit = true
	ray_ok.point = Vector3.ZERO
	ray_ok.normal = Vector3.UP
	var ray_bad := UltraCastRecord.ray(
		"vault/left_hand", Vector3(1, 2, -1), Vector3(1, 0, -1), false
	)
	var shape_cast := {
		"id": "vault/body",
		"kind": 1,
		"success": false,
		"hit": true,
		"transform": UltraReplayFrame.plain(Transform3D.IDENTITY),
		"shape": {"type": "SphereShape3D", "radius": 0.3},
	}
	frame.player = {
		"state": "Jumping",
		"switch_initiator": "Jump",
		"abilities": ["Vault", "Run"],
		"position": [0.0, 0.0, 0.0],
		"velocity": [0.0, 1.0, -3.0],
		"movement": [0.0, 1.0],
		"limb_targets": {"left_hand": [-0.3, 1.0, 0.0]},
		"casts":
		[
			UltraReplayFrame.plain(ray_ok.to_dictionary()),
			UltraReplayFrame.plain(ray_bad.to_dictionary()),
			shape_cast,
		],
		"colliders":
		[
			{
				"transform":
				UltraReplayFrame.plain(Transform3D(Basis.IDENTITY, Vector3(0, 0.9, 0))),
				"shape": {"type": "CapsuleShape3D", "radius": 0.3, "height": 1.8},
			}
		],
	}
	frame.game = {
		"fps": 60.0, "physics_frame": 1200, "actions": ["jump", "move_forward"], "errors": []
	}
	return frame


func test_a_frame_draws_every_item_it_records() -> void:
	UltraFrameDrawer.draw(_frame())
	# position, direction, input, one target, ray ok (line+origin+hit), ray bad (line+origin),
	# shape cast, collider
	assert_eq(UltraDebugDraw.item_count(), 1 + 1 + 1 + 1 + 3 + 2 + 1 + 1)


func test_nothing_is_drawn_while_drawing_is_off() -> void:
	UltraDebugDraw.enabled = false
	UltraFrameDrawer.draw(_frame())
	assert_eq(UltraDebugDraw.item_count(), 0)
	assert_null(UltraDebugDraw.drawer())


func test_plain_data_parsers_fall_back_on_bad_input() -> void:
	assert_eq(UltraFrameDrawer.vector([1, 2, 3], Vector3.ZERO), Vector3(1, 2, 3))
	assert_eq(UltraFrameDrawer.vector(["a", 2, 3], Vector3.ONE), Vector3.ONE)
	assert_eq(UltraFrameDrawer.vector(null, Vector3.ONE), Vector3.ONE)
	var t := Transform3D(Basis(Vector3.UP, 0.5), Vector3(1, 2, 3))
	assert_transform_near(UltraFrameDrawer.transform(UltraReplayFrame.plain(t)), t, 1e-6, 1e-6)
	assert_eq(UltraFrameDrawer.transform([1, 2]), Transform3D.IDENTITY)
	assert_true(
		UltraFrameDrawer.shape_from({"type": "BoxShape3D", "size": [1, 2, 3]}) is BoxShape3D
	)
	assert_null(UltraFrameDrawer.shape_from({"type": "Node"}))


func test_the_ray_under_the_mouse_is_found_on_screen() -> void:
	var camera := Camera3D.new()
	add_node(camera)
	camera.look_at_from_position(Vector3(0, 1, 5), Vector3(0, 0.5, 0))
	await get_tree().process_frame
	var frame := _frame()
	var on_ray := camera.unproject_position(Vector3(0, 0.5, 0))
	var near := UltraFrameDrawer.cast_near(frame, camera, on_ray)
	assert_eq(near.get("id"), "floor/0")
	assert_true(UltraFrameDrawer.cast_near(frame, camera, Vector2(-500, -500)).is_empty())


func test_the_overlay_panels_describe_the_frame() -> void:
	var main := UltraDebugOverlay.main_text(_frame(), "debug replay: 300 frames (5.0 s)")
	for fragment: String in ["Jumping", "(by Jump)", "Vault, Run", "1200", "300 frames"]:
		assert_true(main.contains(fragment), "main panel shows %s" % fragment)
	var side := UltraDebugOverlay.side_text(_frame(), "")
	assert_true(side.contains("jump, move_forward"))
	var cast: Dictionary = (_frame().player["casts"] as Array)[1]
	var described := UltraDebugOverlay.describe_cast(cast)
	assert_true(described.contains("vault/left_hand"))
	assert_true(described.contains("failure (miss, wanted a hit)"), described)
