extends PlayerStatesTest
## Sliding: under a low bar, friction, downhill, a ledge, an edge.

## The underside of the bar to slide under, metres.
const BAR_CLEARANCE := 0.9


func _sliding() -> ParkourSliding:
	return player.get_node("States/Sliding") as ParkourSliding


## Runs forward from the spawn until [param z] is passed, then presses slide.
func _run_and_slide(z: float) -> void:
	hold(&"move_forward")
	hold(&"run")
	var there := await step_until(func() -> bool: return player.global_position.z < z, 240)
	assert_true(there, "ran to z %.1f" % z)
	await tap(&"slide")
	assert_eq(state(), "Sliding", "slide pressed at a run")


## A bar across the lane with its underside [constant BAR_CLEARANCE] above the floor at [param z].
func _bar(z: float) -> void:
	level.add_box(Vector3(4.0, 0.3, 0.4), Vector3(0.0, BAR_CLEARANCE + 0.15, z))


## A floor strip along Z at [param x] with a PhysicsMaterial of [param friction].
func _strip(x: float, friction: float) -> void:
	var strip := level.add_box(Vector3(2.0, 0.5, 60.0), Vector3(x, -0.25, -20.0))
	var material := PhysicsMaterial.new()
	material.friction = friction
	strip.physics_material_override = material


## How far a slide started at z −2 on the strip at [param x] goes, metres.
func _slide_distance(x: float) -> float:
	await spawn(Vector3(x, 0.0, 8.0))
	await _run_and_slide(-2.0)
	var start := player.global_position
	var ended := await step_until(func() -> bool: return state() != "Sliding", 600)
	assert_true(ended, "the slide ends")
	assert_eq(state(), "Crouching", "a slide that runs out of speed crouches")
	assert_all_finite("after the slide")
	var distance := (player.global_position - start).length()
	release_all()
	player.get_parent().remove_child(player)
	player.free()
	return distance


func test_running_into_the_bar_without_sliding_is_stopped() -> void:
	level.add_floor(Vector2(20, 40))
	_bar(-6.0)
	await spawn(Vector3(0.0, 0.0, 4.0))
	hold(&"move_forward")
	hold(&"run")
	await step_physics(240)
	assert_gt(player.global_position.z, -6.0, "the standing body stays in front of the bar")


func test_a_slide_passes_under_a_bar_standing_would_hit() -> void:
	level.add_floor(Vector2(20, 40))
	_bar(-6.0)
	await spawn(Vector3(0.0, 0.0, 4.0))
	await _run_and_slide(-3.0)
	var passed := await step_until(
		func() -> bool: return state() != "Sliding" or player.global_position.z < -6.5, 120
	)
	assert_true(passed and state() == "Sliding", "still sliding past the bar (%s)" % state())
	assert_lt(player.global_position.z, -6.5, "beyond the bar")
	assert_all_finite()
	assert_no_engine_errors()


func test_a_slide_stops_sooner_on_rough_ground_than_on_ice() -> void:
	_strip(-3.0, 1.0)
	_strip(3.0, 0.2)
	var rough := await _slide_distance(-3.0)
	var icy := await _slide_distance(3.0)
	assert_gt(rough, 1.0, "a slide on rough ground goes somewhere")
	assert_gt(icy, rough * 2.0, "on ice it goes much farther (rough %.2f, icy %.2f)" % [rough, icy])
	assert_no_engine_errors()


func test_a_slide_keeps_its_speed_downhill() -> void:
	# A platform at 4 m, a 20° ramp down towards −Z from z 0, the ground below.
	level.add_floor(Vector2(20, 80), 0.0)
	level.add_box(Vector3(4.0, 4.0, 14.0), Vector3(0.0, 2.0, 7.0))
	level.add_slope(-20.0, Vector3(0.0, 4.0, 0.0), 11.7, 4.0)
	await spawn(Vector3(0.0, 4.0, 12.0))
	await _run_and_slide(0.3)
	var entry := player.velocity_h.length()
	await step_physics(45)
	assert_eq(state(), "Sliding", "still sliding down the ramp")
	assert_gt(_sliding().slope_angle, deg_to_rad(15.0), "the slope is seen as downhill")
	assert_gt(player.velocity_h.length(), entry, "faster than when the slide began")
	assert_lt(player.global_position.y, 3.0, "went down the ramp")
	assert_all_finite()
	assert_no_engine_errors()


## A frictionless (PhysicsMaterial friction 0) slope of [param angle] degrees down towards −Z
## from a platform [param height] high (z 0 → 14), down to the ground; returns the slope's body.
func _frictionless_slope(angle: float, height: float) -> StaticBody3D:
	var material := PhysicsMaterial.new()
	material.friction = 0.0
	level.add_floor(Vector2(20, 200), 0.0)
	var top := level.add_box(Vector3(4.0, height, 14.0), Vector3(0.0, height * 0.5, 7.0))
	top.physics_material_override = material
	var length := height / sin(deg_to_rad(angle))
	var slope := level.add_slope(-angle, Vector3(0.0, height, 0.0), length, 4.0)
	slope.physics_material_override = material
	return slope


## Runs to z 0.3 (a slope's top edge) and slides down; steps until the slide ends or the feet
## are below [param bottom_y]; returns [max horizontal speed, max speed along the motion,
## horizontal speed at the entry, horizontal speed at the end, frames on the slope].
func _slide_down(bottom_y: float, max_frames: int) -> Array[float]:
	await _run_and_slide(0.3)
	var entry := player.velocity_h.length()
	var fastest := 0.0
	var fastest_motion := 0.0
	var last := player.global_position
	var frames := 0
	for i in max_frames:
		await step_physics()
		if state() != "Sliding" or player.global_position.y < bottom_y:
			break
		frames += 1
		fastest = maxf(fastest, player.velocity_h.length())
		fastest_motion = maxf(fastest_motion, (player.global_position - last).length() * 60.0)
		last = player.global_position
	return [fastest, fastest_motion, entry, player.velocity_h.length(), float(frames)]


func test_a_slide_down_a_steep_frictionless_slope_keeps_speed_but_never_exceeds_max_speed() -> void:
	_frictionless_slope(30.0, 20.0)
	await spawn(Vector3(0.0, 20.0, 12.0))
	var cap := _sliding().max_speed
	var run := await _slide_down(0.5, 600)
	assert_gt(run[4], 120.0, "slid down the slope for two seconds and more")
	assert_lt(run[1], cap + 0.1, "the speed along the motion stays within max_speed: %s" % [run])
	assert_lt(run[0], cap * cos(deg_to_rad(30.0)) + 0.05, "so does the horizontal speed")
	assert_gt(run[3], run[2] + 3.0, "faster at the bottom than at the entry")
	assert_gt(run[1], cap * 0.95, "it reaches the cap: the ice asks for more")
	assert_all_finite()
	assert_no_engine_errors()


func test_a_slide_down_the_course_ice_ramp_never_exceeds_max_speed() -> void:
	var section := add_scene("res://scenes/levels/parkour_slide_crawl.tscn") as Node3D
	section.set(&"with_floor", true)
	var at: Vector3 = section.call(&"spawn_point", "IceRamp")
	await spawn(at)
	var cap := _sliding().max_speed
	var run := await _slide_down(0.2, 300)
	assert_gt(run[4], 30.0, "slid down the ramp")
	assert_lt(run[1], cap + 0.1, "the speed along the motion stays within max_speed: %s" % [run])
	assert_gt(run[3], run[2] + 1.0, "faster at the bottom than at the entry")
	assert_all_finite()
	assert_no_engine_errors()


func test_a_slide_into_a_ledge_ends_crouched_in_front_of_it() -> void:
	level.add_floor(Vector2(20, 40))
	level.add_step(0.3, Vector3(0.0, 0.0, -4.0), Vector2(4.0, 2.0))
	await spawn(Vector3(0.0, 0.0, 6.0))
	await _run_and_slide(-1.0)
	release_all()
	var ended := await step_until(func() -> bool: return state() != "Sliding", 120)
	assert_true(ended, "the slide ends")
	assert_true(went_through(["Sliding", "Crouching"]), "a ledge: Crouching (%s)" % [states])
	assert_lt(player.global_position.y, 0.1, "did not climb the ledge")
	assert_gt(player.global_position.z, -3.2, "stopped in front of it")
	assert_all_finite()


func test_a_slide_off_an_edge_falls() -> void:
	level.add_floor(Vector2(20, 40), -2.0)
	level.add_box(Vector3(4.0, 1.0, 10.0), Vector3(0.0, -0.5, 5.0))
	await spawn(Vector3(0.0, 0.0, 8.0))
	await _run_and_slide(2.0)
	var fell := await until_state("Falling", 120)
	assert_true(fell, "no floor under the row of rays: Falling")
	assert_true(went_through(["Sliding", "Falling"]), "straight from Sliding (%s)" % [states])
	assert_all_finite()


func test_the_slope_is_positive_downhill_and_zero_on_the_flat() -> void:
	var down := ParkourSliding.motion_slope(Vector3.ZERO, Vector3(0.0, -1.0, -1.0))
	assert_almost_eq(down, PI / 4.0, 0.0001, "45° down")
	var up := ParkourSliding.motion_slope(Vector3.ZERO, Vector3(1.0, 1.0, 0.0))
	assert_almost_eq(up, -PI / 4.0, 0.0001, "45° up")
	assert_almost_eq(ParkourSliding.motion_slope(Vector3.ZERO, Vector3(0, 0, -1)), 0.0, 0.0001)
	assert_eq(ParkourSliding.motion_slope(Vector3.ONE, Vector3.ONE), 0.0, "no motion: flat")


func test_the_friction_comes_from_the_physics_material() -> void:
	var body := StaticBody3D.new()
	assert_eq(ParkourSliding.surface_friction(body), 1.0, "no material: Godot's default 1")
	body.physics_material_override = PhysicsMaterial.new()
	body.physics_material_override.friction = 0.25
	assert_eq(ParkourSliding.surface_friction(body), 0.25)
	body.free()


func test_the_course_section_bar_is_passed_by_a_slide() -> void:
	var section := add_scene("res://scenes/levels/parkour_slide_crawl.tscn") as Node3D
	section.set(&"with_floor", true)
	var at: Vector3 = section.call(&"spawn_point", "SlideBar")
	assert_has(section.call(&"spawn_names") as PackedStringArray, "IceRamp")
	await spawn(at)
	await _run_and_slide(at.z - 5.0)
	var passed := await step_until(
		func() -> bool: return state() != "Sliding" or player.global_position.z < at.z - 8.5, 120
	)
	assert_true(passed and state() == "Sliding", "slid under the section's bar (%s)" % state())
	assert_no_engine_errors()
