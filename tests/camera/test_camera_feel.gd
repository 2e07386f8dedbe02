extends PlayerStatesTest
## The first-person camera's feel on the real player: the view widens with speed by the preset's
## amount, a slide rolls it, a landing dips it by its impact, and the comfort setting
## (camera_motion 0) keeps the field of view and the roll constant.

## Every frame's field of view and roll (radians) while a test watches.
var fovs: Array[float] = []
var rolls: Array[float] = []


func before_each() -> void:
	super()
	full_jumps = false
	fovs.clear()
	rolls.clear()


func _camera() -> Camera3D:
	return player.first_person_camera


## Steps [param frames] frames, collecting the camera's field of view and roll after each.
func _watch(frames: int) -> void:
	for i in frames:
		await step_physics(1)
		fovs.append(_camera().fov)
		rolls.append(UltraCameraFeel.roll_of(_camera().global_transform.basis))


## Runs forward on a long floor, then slides: the frames of both are watched.
func _run_then_slide() -> void:
	level.add_floor(Vector2(20, 80))
	await spawn(Vector3(0, 0, 30))
	hold(&"move_forward")
	hold(&"run")
	await _watch(90)
	tap(&"slide")
	await _watch(30)
	assert_true(states.has("Sliding"), "slides: %s" % [states])
	release_all()


func _spread(values: Array[float]) -> float:
	var low := INF
	var high := -INF
	for value in values:
		low = minf(low, value)
		high = maxf(high, value)
	return high - low


func test_running_widens_the_view_by_the_presets_amount() -> void:
	level.add_floor(Vector2(20, 80))
	await spawn(Vector3(0, 0, 30), 30)
	var standing := _camera().fov
	assert_almost_eq(standing, player.view_fov, 0.05, "standing: the base view")
	hold(&"move_forward")
	hold(&"run")
	await step_physics(150)
	var speed := player.velocity_h.length()
	assert_gt(speed, 5.0, "runs (%.2f m/s)" % speed)
	var preset := player.camera_feel.preset_for(&"Moving")
	var widen := preset.fov_widening(speed, 0.0)
	assert_gt(widen, 4.0, "the preset widens a run's view")
	assert_almost_eq(_camera().fov - standing, widen, 0.3, "running widens it by the preset")
	assert_no_engine_errors()


func test_the_base_view_follows_the_view_fov_setting() -> void:
	level.add_floor()
	await spawn(Vector3.ZERO, 5)
	player.view_fov = 95.0
	await step_physics(2)
	assert_almost_eq(_camera().fov, 95.0, 0.05, "standing at the new base view")


func test_camera_motion_zero_keeps_the_view_and_roll_constant() -> void:
	player = null
	await _run_then_slide()
	# Control: with the feel on, the run widens the view and the slide rolls it.
	assert_gt(_spread(fovs), 4.0, "control: the view widens (%.2f°)" % _spread(fovs))
	var most_roll := 0.0
	for roll in rolls:
		most_roll = maxf(most_roll, absf(roll))
	assert_gt(most_roll, deg_to_rad(2.0), "control: the slide rolls it")
	player.free()
	fovs.clear()
	rolls.clear()
	states.clear()
	level.free()
	level = add_node(LevelBuilder.new()) as LevelBuilder
	# camera_motion 0 from the start: the whole run and slide.
	var set_motion := func(node: Node) -> void:
		if node is ParkourPlayer:
			(node as ParkourPlayer).camera_motion = 0.0
	get_tree().node_added.connect(set_motion)
	await _run_then_slide()
	get_tree().node_added.disconnect(set_motion)
	assert_eq(player.camera_motion, 0.0)
	assert_almost_eq(_spread(fovs), 0.0, 1e-4, "the view stays at the base")
	assert_almost_eq(fovs[0], player.view_fov, 1e-4, "the base view")
	for roll in rolls:
		assert_almost_eq(roll, 0.0, 1e-4, "no roll")
	assert_no_engine_errors()


## The deepest dip of the view after walking off a [param height] tower, metres.
func _landing_dip(height: float) -> float:
	level.add_floor(Vector2(40, 40))
	level.add_box(Vector3(3, height, 3), Vector3(0, height * 0.5, 0))
	await spawn(Vector3(0, height, 0.9), 10)
	hold(&"move_forward")
	await until_state("Falling", 120)
	release_all()
	var deepest := 0.0
	for i in 150:
		await step_physics(1)
		deepest = maxf(deepest, player.camera_feel.dip)
	return deepest


func test_a_harder_landing_dips_the_view_more() -> void:
	var soft := await _landing_dip(1.0)
	player.free()
	level.free()
	level = add_node(LevelBuilder.new()) as LevelBuilder
	var hard := await _landing_dip(3.0)
	assert_gt(soft, 0.02, "a 1 m drop dips the view (%.3f m)" % soft)
	assert_gt(hard, soft * 1.4, "a 3 m drop more (%.3f m vs %.3f m)" % [hard, soft])
	assert_lt(hard, 0.26, "never deeper than the preset's deepest")
	assert_no_engine_errors()


func test_the_preset_formulas() -> void:
	var preset := UltraCameraFeelPreset.new()
	preset.fov_speed_start = 3.0
	preset.fov_per_speed = 2.0
	preset.fov_per_fall_speed = 1.0
	preset.fov_max_widen = 10.0
	assert_almost_eq(preset.fov_widening(2.0, 0.0), 0.0, 1e-6, "slower than the start")
	assert_almost_eq(preset.fov_widening(5.5, 0.0), 5.0, 1e-6, "(5.5 − 3) · 2")
	assert_almost_eq(preset.fov_widening(5.5, 3.0), 8.0, 1e-6, "plus the fall")
	assert_almost_eq(preset.fov_widening(20.0, 0.0), 10.0, 1e-6, "at most the widest")
	preset.dip_per_speed = 0.02
	preset.max_dip = 0.15
	assert_almost_eq(preset.dip_for(5.0), 0.1, 1e-6)
	assert_almost_eq(preset.dip_for(50.0), 0.15, 1e-6, "at most the deepest")
	assert_almost_eq(preset.dip_for(-3.0), 0.0, 1e-6, "no impact, no dip")


func test_roll_of_a_leveled_view_is_zero() -> void:
	var rolled := Basis(Vector3.UP, 0.7) * Basis(Vector3.RIGHT, -0.3) * Basis(Vector3.BACK, 0.2)
	assert_almost_eq(UltraCameraFeel.roll_of(rolled), -0.2, 1e-4, "right side up: negative")
	var level_view := UltraCameraFeel.leveled(rolled)
	assert_almost_eq(UltraCameraFeel.roll_of(level_view), 0.0, 1e-5, "levelled: none")
	assert_vector3_near(-level_view.z, -rolled.z, 1e-5, "looking the same way")


## How far the camera's height above the feet swings while walking, metres (highest − lowest).
func _walking_bob(bob: float) -> float:
	level.add_floor(Vector2(20, 80))
	await spawn(Vector3(0, 0, 30), 10)
	player.head_bob = bob
	hold(&"move_forward")
	await step_physics(60)
	var heights: Array[float] = []
	for i in 90:
		await step_physics(1)
		heights.append(_camera().global_position.y - player.global_position.y)
	release_all()
	return _spread(heights)


func test_head_bob_zero_steadies_the_walking_view() -> void:
	var bobbing := await _walking_bob(1.0)
	player.free()
	level.free()
	level = add_node(LevelBuilder.new()) as LevelBuilder
	var steady := await _walking_bob(0.0)
	assert_gt(bobbing, 0.005, "control: the head bone bobs the view (%.4f m)" % bobbing)
	assert_lt(steady, bobbing * 0.5, "head_bob 0: %.4f m vs %.4f m" % [steady, bobbing])
	assert_no_engine_errors()
