extends ProjectTest
## The player's cast helpers against real geometry: hits, success flags, self-exclusion and the
## frame's record list.

const ProbeState := preload("res://tests/player/fixtures/probe_state.gd")

var level: LevelBuilder
var player: UltraPlayer
var state: ProbeState


func before_each() -> void:
	super()
	level = add_node(LevelBuilder.new()) as LevelBuilder
	level.add_floor()
	state = ProbeState.new()
	state.name = "Probe"
	player = level.add_player(Vector3.ZERO, [state] as Array[UltraState])
	await step_physics(2)


func _sphere(radius: float) -> SphereShape3D:
	var sphere := SphereShape3D.new()
	sphere.radius = radius
	return sphere


#region Rays
func test_ray_down_hits_the_floor_and_succeeds() -> void:
	var ray := player.ray_cast(Vector3(3.0, 1.0, 0.0), Vector3(3.0, -1.0, 0.0), false, true, "down")
	assert_true(ray.hit)
	assert_true(ray.success, "a hit was intended")
	assert_vector3_near(ray.point, Vector3(3.0, 0.0, 0.0), 1e-3)
	assert_vector3_near(ray.normal, Vector3.UP, 1e-3)
	assert_eq(ray.id, "down")
	assert_eq(ray.kind, UltraCastRecord.Kind.RAY)
	assert_eq(ray.collider, level.get_node("Floor"))


func test_success_means_what_was_intended() -> void:
	var unwanted := player.ray_cast(Vector3(3, 1, 0), Vector3(3, -1, 0), false, false, "unwanted")
	assert_true(unwanted.hit)
	assert_false(unwanted.success, "hit although a miss was intended")
	var clear := player.ray_cast(Vector3(3, 1, 0), Vector3(3, 2, 0), false, false, "clear")
	assert_false(clear.hit)
	assert_true(clear.success, "missed as intended")
	var lost := player.ray_cast(Vector3(3, 1, 0), Vector3(3, 2, 0), false, true, "lost")
	assert_false(lost.success, "missed although a hit was intended")


func test_ray_never_hits_the_player_itself() -> void:
	var through := player.ray_cast(Vector3(0.0, 3.0, 0.0), Vector3(0.0, 0.5, 0.0))
	assert_false(through.hit, "straight down through the capsule, stopping above the floor")
	var across := player.ray_cast(Vector3(-2.0, 1.0, 0.0), Vector3(2.0, 1.0, 0.0))
	assert_false(across.hit, "sideways through the capsule")
	var plain := PhysicsRayQueryParameters3D.create(Vector3(-2, 1, 0), Vector3(2, 1, 0), 2)
	var raw := player.get_world_3d().direct_space_state.intersect_ray(plain)
	assert_false(raw.is_empty(), "the capsule is there: an unfiltered ray on its layer hits it")


func test_ray_uses_the_solid_ground_mask() -> void:
	player.solid_ground_mask = 1 << 4
	assert_false(player.ray_cast(Vector3(3, 1, 0), Vector3(3, -1, 0)).hit, "floor not in the mask")
	assert_true(player.ray_cast(Vector3(3, 1, 0), Vector3(3, -1, 0), false, true, "", 1).hit)


func test_ray_from_inside_reports_inside() -> void:
	level.add_box(Vector3.ONE, Vector3(4.0, 2.0, 0.0))
	await step_physics(1)
	var inside := player.ray_cast(Vector3(4.0, 2.0, 0.0), Vector3(4.0, 0.5, 0.0), true)
	assert_true(inside.hit)
	assert_true(inside.inside, "started inside the box")
	var outside := player.ray_cast(Vector3(4.0, 2.0, 0.0), Vector3(4.0, -0.5, 0.0), false)
	assert_false(outside.inside)
	assert_true(outside.hit, "without hit-from-inside it leaves the box and finds the floor")
	assert_almost_eq(outside.point.y, 0.0, 1e-3)


#endregion


#region Shape and motion casts
func test_shape_cast_finds_overlaps_but_not_the_player() -> void:
	var on_floor := player.try_shape_cast(
		Transform3D(Basis.IDENTITY, Vector3(3, 0.1, 0)), _sphere(0.3), true, "s"
	)
	assert_true(on_floor.hit)
	assert_true(on_floor.success)
	assert_eq(on_floor.kind, UltraCastRecord.Kind.SHAPE)
	var in_player := player.try_shape_cast(
		Transform3D(Basis.IDENTITY, Vector3(0, 1, 0)), _sphere(0.2), false, "self"
	)
	assert_false(in_player.hit, "inside the player's own capsule")
	assert_true(in_player.success)


func test_motion_cast_stops_under_a_ceiling() -> void:
	level.add_ceiling(2.0, Vector3(3, 0, 0))
	await step_physics(1)
	var start := Transform3D(Basis.IDENTITY, Vector3(3, 1, 0))
	var up := player.try_cast_motion(start, Vector3.UP * 2.0, _sphere(0.25), false, "room")
	assert_true(up.hit)
	assert_false(up.success, "no room although none was wanted")
	assert_eq(up.kind, UltraCastRecord.Kind.MOTION)
	assert_almost_eq(up.safe_fraction, 0.375, 0.02, "stops 0.75 m up: the sphere touches at 2 m")
	assert_almost_eq(up.point.y, 2.0, 0.05)
	var free := player.try_cast_motion(
		Transform3D(Basis.IDENTITY, Vector3(8, 1, 0)), Vector3.UP * 2.0, _sphere(0.25), false
	)
	assert_false(free.hit)
	assert_true(free.success)
	assert_eq(free.safe_fraction, 1.0)


func test_motion_cast_intersect_first_counts_a_start_inside() -> void:
	level.add_box(Vector3(2, 2, 2), Vector3(5, 3, 0))
	await step_physics(1)
	var start := Transform3D(Basis.IDENTITY, Vector3(5, 3, 0))
	var first := player.try_cast_motion(start, Vector3.UP * 0.1, _sphere(0.2), true, "", true)
	assert_true(first.hit, "starts inside the box")
	assert_eq(first.safe_fraction, 0.0)


func test_motion_cast_passes_through_the_player() -> void:
	var start := Transform3D(Basis.IDENTITY, Vector3(-2, 1, 0))
	var sweep := player.try_cast_motion(start, Vector3(4, 0, 0), _sphere(0.2), false, "", true)
	assert_false(sweep.hit, "swept through the capsule")


#endregion


#region The frame's records
func test_casts_are_recorded_for_the_frame_and_cleared_after_it() -> void:
	var finished: Array[int] = []
	player.frame_casts_finished.connect(
		func(records: Array[UltraCastRecord]) -> void: finished.append(records.size())
	)
	state.on_physics = func(_s: ProbeState, _d: float) -> void:
		player.ray_cast(Vector3(1, 1, 0), Vector3(1, -1, 0), false, true, "a")
		player.ray_cast(Vector3(1, 1, 0), Vector3(1, 2, 0), false, true, "b")
	await step_physics(1)
	# A test resumes after the whole frame ran, so the list is closed already.
	assert_eq(player.get_frame_casts().size(), 0, "cleared at the end of the frame")
	var casts := player.get_last_frame_casts()
	assert_eq(casts.size(), 2, "both casts of the frame")
	assert_eq(casts[0].id, "a")
	assert_true(casts[0].success)
	assert_eq(casts[1].id, "b")
	assert_false(casts[1].success, "b missed although it wanted a hit")
	state.on_physics = Callable()
	await step_physics(1)
	assert_eq(player.get_last_frame_casts().size(), 0, "the next frame cast nothing")
	assert_eq(finished, [2, 0] as Array[int], "one list per finished frame")


func test_recording_can_be_turned_off() -> void:
	player.record_casts = false
	state.on_physics = func(_s: ProbeState, _d: float) -> void:
		player.ray_cast(Vector3(1, 1, 0), Vector3(1, -1, 0))
	await step_physics(1)
	assert_eq(player.get_frame_casts().size(), 0)


func test_record_converts_to_plain_data() -> void:
	var ray := player.ray_cast(Vector3(3, 1, 0), Vector3(3, -1, 0), false, true, "d")
	var data := ray.to_dictionary()
	assert_eq(data["id"] as String, "d")
	assert_eq(data["success"] as bool, true)
	var bytes := var_to_bytes(data)
	assert_gt(bytes.size(), 0, "serialisable without objects")
	var shape := player.try_shape_cast(Transform3D.IDENTITY, _sphere(0.5))
	var shape_data: Dictionary = shape.to_dictionary()["shape"]
	assert_eq(shape_data["type"] as String, "SphereShape3D")


#endregion


func test_ray_array_over_a_step_edge() -> void:
	level.add_step(0.3, Vector3(0, 0, -1.5), Vector2(2.0, 1.0))
	await step_physics(1)
	var config := UltraRayArrayConfig.new()
	config.position = Vector3(0, 1, -1.0)
	config.length = 2.0
	config.z_axis = UltraRayArrayAxis.create(3, 0.2, UltraRayArrayAxis.Offset.CENTERED)
	config.id_prefix = "edge"
	var result := player.ray_cast_array(config)
	assert_eq(result.rays.size(), 3)
	assert_true(result.all_hit())
	assert_almost_eq(result.at(0, 0).point.y, 0.3, 1e-3, "the front ray lands on the step")
	assert_almost_eq(result.at(0, 2).point.y, 0.0, 1e-3, "the back ray on the floor")
	assert_eq(result.ordered_by_y()[0], result.at(0, 0), "highest first")
	var ids: Array[String] = []
	for cast in player.get_frame_casts():
		ids.append(cast.id)
	assert_has(ids, "edge/0,1", "rays are recorded with the prefix")
