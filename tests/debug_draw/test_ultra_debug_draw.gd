extends ProjectTest
## UltraDebugDraw: items queue, draw as the wireframes they should, expire, and switch off fully.


func after_each() -> void:
	UltraDebugDraw.enabled = true
	UltraDebugDraw.clear()
	super()


func _frames(count: int) -> void:
	for i in count:
		await get_tree().process_frame


func _segments_of(draw: Callable) -> int:
	UltraDebugDraw.clear()
	draw.call()
	await _frames(2)
	return UltraDebugDraw.drawer().segment_count() if UltraDebugDraw.drawer() != null else -1


func test_each_primitive_draws_its_wireframe() -> void:
	var circle := UltraDebugDraw.CIRCLE_SEGMENTS
	var at := Transform3D.IDENTITY
	var expected := {
		"line": [func() -> void: UltraDebugDraw.line(Vector3.ZERO, Vector3.UP, Color.RED, 1.0), 1],
		"arrow":
		[func() -> void: UltraDebugDraw.arrow(Vector3.ZERO, Vector3.UP, Color.RED, 1.0), 3],
		"sphere":
		[func() -> void: UltraDebugDraw.sphere(Vector3.ZERO, 0.5, Color.RED, 1.0), 3 * circle],
		"box": [func() -> void: UltraDebugDraw.box(at, Vector3.ONE, Color.RED, 1.0), 12],
		"capsule":
		[func() -> void: UltraDebugDraw.capsule(at, 0.3, 1.8, Color.RED, 1.0), 6 * circle + 4],
	}
	for what: String in expected:
		var entry: Array = expected[what]
		assert_eq(await _segments_of(entry[0] as Callable), entry[1] as int, what)


func test_shapes_draw_like_their_primitive() -> void:
	var sphere := SphereShape3D.new()
	var segments := await _segments_of(
		func() -> void: UltraDebugDraw.shape(Transform3D.IDENTITY, sphere, Color.RED, 1.0)
	)
	assert_eq(segments, 3 * UltraDebugDraw.CIRCLE_SEGMENTS)
	var convex := ConvexPolygonShape3D.new()
	convex.points = PackedVector3Array([Vector3.ZERO, Vector3.RIGHT, Vector3.UP, Vector3.BACK])
	segments = await _segments_of(
		func() -> void: UltraDebugDraw.shape(Transform3D.IDENTITY, convex, Color.RED, 1.0)
	)
	assert_gt(segments, 0, "other shapes use the engine's debug mesh")


func test_a_motion_cast_draws_start_end_the_travelling_copy_and_the_path() -> void:
	var box := BoxShape3D.new()
	var segments := await _segments_of(
		func() -> void:
			UltraDebugDraw.motion(Transform3D.IDENTITY, box, Vector3(0, 0, -2), Color.CYAN, 1.0)
	)
	assert_eq(segments, 3 * 12 + 1)


func test_a_zero_duration_item_is_drawn_for_one_frame() -> void:
	UltraDebugDraw.line(Vector3.ZERO, Vector3.UP)
	assert_eq(UltraDebugDraw.item_count(), 1)
	await _frames(3)
	assert_eq(UltraDebugDraw.item_count(), 0)


func test_an_item_stays_for_its_duration() -> void:
	UltraDebugDraw.sphere(Vector3.ZERO, 1.0, Color.RED, 0.5)
	await _frames(20)
	assert_eq(UltraDebugDraw.item_count(), 1, "still there after 1/3 s")
	await _frames(20)
	assert_eq(UltraDebugDraw.item_count(), 0, "gone after 2/3 s")


func test_switching_off_clears_everything_and_frees_the_drawer() -> void:
	UltraDebugDraw.box(Transform3D.IDENTITY, Vector3.ONE, Color.RED, 10.0)
	await _frames(1)
	var drawer := UltraDebugDraw.drawer()
	assert_not_null(drawer)
	UltraDebugDraw.enabled = false
	assert_null(UltraDebugDraw.drawer())
	assert_eq(UltraDebugDraw.item_count(), 0)
	UltraDebugDraw.line(Vector3.ZERO, Vector3.ONE, Color.RED, 5.0)
	assert_null(UltraDebugDraw.drawer(), "calls while off create nothing")
	await _frames(1)
	assert_false(is_instance_valid(drawer), "the old drawer is freed")


func test_non_finite_positions_are_ignored() -> void:
	UltraDebugDraw.sphere(Vector3(NAN, 0, 0), 1.0)
	UltraDebugDraw.box(Transform3D(Basis.IDENTITY, Vector3(INF, 0, 0)), Vector3.ONE)
	assert_eq(UltraDebugDraw.item_count(), 0)
