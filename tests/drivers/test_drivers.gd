extends ProjectTest
## The drivers and their functions: the damping formula, angles, chains, fixed-time blends,
## transformers, per-user runtime values and live edits of a preset.

const UltraDamping := preload("res://addons/ultraversal/drivers/interpolation/ultra_damping.gd")
const DELTAS: Array[float] = [1.0 / 240.0, 1.0 / 60.0, 1.0 / 30.0, 0.1, 0.5]
const SMOOTHNESSES: Array[float] = [0.05, 0.25, 1.0, 20.0]


#region Builders
static func _chain(functions: Array[UltraFloatDriverFunction]) -> UltraFloatFunctionChainDriver:
	var driver := UltraFloatFunctionChainDriver.new()
	driver.functions = functions
	return driver


static func _vector_chain(
	functions: Array[UltraVector3DriverFunction]
) -> UltraVector3FunctionChainDriver:
	var driver := UltraVector3FunctionChainDriver.new()
	driver.functions = functions
	return driver


static func _constant(value: float) -> UltraFloatConstantFunction:
	var function := UltraFloatConstantFunction.new()
	function.value = value
	return function


static func _vector_constant(value: Vector3) -> UltraVector3ConstantFunction:
	var function := UltraVector3ConstantFunction.new()
	function.value = value
	return function


static func _damping(smoothness: float) -> UltraFloatDampingFunction:
	var function := UltraFloatDampingFunction.new()
	function.smoothness = smoothness
	return function


static func _vector_damping(smoothness: float) -> UltraVector3DampingFunction:
	var function := UltraVector3DampingFunction.new()
	function.smoothness = smoothness
	return function


static func _code_controlled(target: float) -> UltraFloatCodeControlledDriver:
	var driver := UltraFloatCodeControlledDriver.new()
	driver.default_target = target
	return driver


static func _vector_code_controlled(target: Vector3) -> UltraVector3CodeControlledDriver:
	var driver := UltraVector3CodeControlledDriver.new()
	driver.default_target = target
	return driver


static func _fixed_time(
	inner: UltraFloatDriver, duration: float
) -> UltraFloatFixedTimeInterpolationDriver:
	var driver := UltraFloatFixedTimeInterpolationDriver.new()
	driver.inner = inner
	driver.duration = duration
	return driver


static func _local_space(
	inner: UltraVector3Driver, cancel: bool
) -> UltraVector3LocalSpaceTransformer:
	var driver := UltraVector3LocalSpaceTransformer.new()
	driver.inner = inner
	driver.cancel_out_movement = cancel
	return driver


static func _body(yaw_degrees: float, position: Vector3) -> Transform3D:
	return Transform3D(Basis(Vector3.UP, deg_to_rad(yaw_degrees)), position)


#endregion


#region Damping
func test_damping_matches_the_formula_for_several_deltas() -> void:
	for smoothness in SMOOTHNESSES:
		var function := _damping(smoothness)
		for delta in DELTAS:
			var expected := lerpf(2.0, -3.0, 1.0 - pow(2.0, -delta * smoothness))
			assert_almost_eq(
				function.execute(-3.0, 2.0, delta),
				expected,
				1e-6,
				"λ=%s Δt=%s" % [smoothness, delta]
			)


func test_damping_halves_distance_each_smoothness_interval() -> void:
	var function := _damping(4.0)
	assert_almost_eq(function.execute(10.0, 0.0, 0.25), 5.0, 1e-6, "one half-life: half way")
	assert_almost_eq(function.execute(10.0, 0.0, 0.5), 7.5, 1e-6, "two half-lives: 3/4 of the way")
	var vector := _vector_damping(4.0)
	assert_vector3_near(
		vector.execute(Vector3(4, 8, -2), Vector3.ZERO, 0.25), Vector3(2, 4, -1), 1e-6
	)


func test_damping_is_frame_rate_independent() -> void:
	for smoothness in SMOOTHNESSES:
		var function := _damping(smoothness)
		var vector := _vector_damping(smoothness)
		for delta in DELTAS:
			var once := function.execute(1.0, -1.0, 2.0 * delta)
			var twice := function.execute(1.0, function.execute(1.0, -1.0, delta), delta)
			assert_almost_eq(once, twice, 1e-6, "float λ=%s Δt=%s" % [smoothness, delta])
			var target := Vector3(1, -2, 3)
			var v_once := vector.execute(target, Vector3.ZERO, 2.0 * delta)
			var v_twice := vector.execute(
				target, vector.execute(target, Vector3.ZERO, delta), delta
			)
			assert_vector3_near(v_once, v_twice, 1e-6, "Vector3 λ=%s Δt=%s" % [smoothness, delta])


func test_zero_smoothness_snaps_to_the_target() -> void:
	assert_eq(_damping(0.0).execute(4.0, 1.0, 1.0 / 60.0), 4.0)


func test_default_smoothness_is_twenty() -> void:
	assert_eq(UltraFloatDampingFunction.new().smoothness, 20.0)
	assert_eq(UltraVector3DampingFunction.new().smoothness, 20.0)


func test_angle_damping_goes_the_short_way_across_pi() -> void:
	var function := UltraFloatAngleDampingFunction.new()
	function.smoothness = 10.0
	var current := deg_to_rad(170.0)
	var target := deg_to_rad(-170.0)
	var next := function.execute(target, current, 0.1)
	assert_almost_eq(next, deg_to_rad(180.0), 1e-5, "half of the 20° short way, past +180°")
	var plain := _damping(10.0).execute(target, current, 0.1)
	assert_almost_eq(plain, 0.0, 1e-5, "plain damping would cut through 0°")
	var vector := UltraVector3AngleDampingFunction.new()
	vector.smoothness = 10.0
	var angles := vector.execute(Vector3(target, 0, -target), Vector3(current, 0, -current), 0.1)
	assert_vector3_near(angles, Vector3(PI, 0, -PI), 1e-5, "each component the short way")


#endregion


#region Functions and simple drivers
func test_chain_runs_functions_in_order_from_the_target() -> void:
	var to_rad := UltraFloatToRadFunction.new()
	assert_almost_eq(_chain([_constant(30.0), to_rad]).drive(0.0, 0.1), deg_to_rad(30.0), 1e-6)
	assert_eq(_chain([to_rad, _constant(30.0)]).drive(0.0, 0.1), 30.0, "the last result wins")
	var empty := _chain([])
	empty.default_target = 2.5
	assert_eq(empty.drive(7.0, 0.1), 2.5, "no functions: the target")


func test_chain_starts_from_the_target_set_from_code() -> void:
	var driver := _chain([_damping(2.0)])
	driver.default_target = 10.0
	assert_almost_eq(driver.drive(0.0, 0.5), 5.0, 1e-6, "damps towards default_target")
	driver.set_target(-10.0)
	assert_almost_eq(driver.drive(0.0, 0.5), -5.0, 1e-6, "then towards the code target")
	driver.reset()
	assert_eq(driver.get_target(), 10.0, "a reset forgets the code target")


func test_code_controlled_and_pass_through() -> void:
	var code := _code_controlled(1.5)
	assert_eq(code.drive(9.0, 0.1), 1.5)
	code.set_target(-4.0)
	assert_eq(code.drive(9.0, 0.1), -4.0)
	assert_eq(UltraFloatPassThroughDriver.new().drive(9.0, 0.1), 9.0)
	var vector := _vector_code_controlled(Vector3.ONE)
	vector.set_target(Vector3(1, 2, 3))
	assert_eq(vector.drive(Vector3.ZERO, 0.1), Vector3(1, 2, 3))
	assert_eq(UltraVector3PassThroughDriver.new().drive(Vector3.UP, 0.1), Vector3.UP)


func test_angle_functions_store_radians() -> void:
	var constant := UltraFloatAngleConstantFunction.new()
	constant.angle = deg_to_rad(-30.0)
	assert_almost_eq(constant.execute(5.0, 0.0, 0.1), deg_to_rad(-30.0), 1e-6)
	var addition := UltraFloatAngleAdditionFunction.new()
	addition.angle = deg_to_rad(-80.0)
	assert_almost_eq(addition.execute(0.5, 0.0, 0.1), 0.5 - deg_to_rad(80.0), 1e-6)
	var vector := UltraVector3AngleConstantFunction.new()
	vector.angles_degrees = Vector3(90, 0, -45)
	assert_vector3_near(
		vector.execute(Vector3.ZERO, Vector3.ZERO, 0.1), Vector3(PI / 2, 0, -PI / 4), 1e-6
	)
	var vector_add := UltraVector3AngleAdditionFunction.new()
	vector_add.angles_degrees = Vector3(180, 0, 0)
	assert_vector3_near(
		vector_add.execute(Vector3.ONE, Vector3.ZERO, 0.1), Vector3(1 + PI, 1, 1), 1e-6
	)
	var to_rad := UltraVector3ToRadFunction.new()
	assert_vector3_near(
		to_rad.execute(Vector3(180, 90, 0), Vector3.ZERO, 0.1), Vector3(PI, PI / 2, 0), 1e-6
	)


func test_time_curve_samples_at_progress() -> void:
	var curve := Curve.new()
	curve.max_value = 10.0
	curve.add_point(Vector2(0, 0), 0, 0, Curve.TANGENT_LINEAR, Curve.TANGENT_LINEAR)
	curve.add_point(Vector2(1, 10), 0, 0, Curve.TANGENT_LINEAR, Curve.TANGENT_LINEAR)
	var function := UltraFloatTimeCurveFunction.new()
	function.value_over_time = curve
	var driver := _chain([function])
	assert_almost_eq(driver.drive(0.0, 0.1), 0.0, 1e-5, "progress 0 until set")
	function.set_progress(0.25)
	assert_almost_eq(driver.drive(0.0, 0.1), 2.5, 1e-5)
	var vector := UltraVector3TimeCurveFunction.new()
	vector.y_over_time = curve
	vector.set_progress(0.5)
	assert_vector3_near(
		vector.execute(Vector3(1, 1, 1), Vector3.ZERO, 0.1),
		Vector3(1, 5, 1),
		1e-5,
		"no curve keeps the target"
	)


#endregion


#region Fixed-time interpolation
func test_fixed_time_interpolation_weights_at_start_middle_end_and_after() -> void:
	var driver := _fixed_time(_code_controlled(10.0), 1.0)
	var results: Array[float] = []
	for i in 7:
		results.append(driver.drive(0.0, 0.25))
	assert_almost_eq(results[0], 0.0, 1e-6, "start: weight 0, the current value")
	assert_almost_eq(results[1], 2.5, 1e-6)
	assert_almost_eq(results[2], 5.0, 1e-6, "middle: half way")
	assert_almost_eq(results[3], 7.5, 1e-6)
	assert_almost_eq(results[4], 10.0, 1e-6, "end: the inner value")
	assert_almost_eq(results[6], 10.0, 1e-6, "after: the inner value as is")
	assert_eq(driver.get_time_left(), 0.0, "time left stops at zero")


func test_fixed_time_interpolation_starts_over_on_reset() -> void:
	var driver := _fixed_time(_code_controlled(10.0), 0.5)
	for i in 5:
		driver.drive(0.0, 0.25)
	driver.reset()
	assert_eq(driver.get_time_left(), 0.5)
	assert_almost_eq(driver.drive(0.0, 0.25), 0.0, 1e-6, "weight 0 again")


func test_fixed_time_interpolation_sends_code_targets_to_its_inner_driver() -> void:
	var inner := _code_controlled(0.0)
	var driver := _fixed_time(inner, 0.0)
	driver.set_target(3.0)
	assert_eq(driver.drive(1.0, 0.1), 3.0, "zero duration: the inner value at once")
	var vector := UltraVector3FixedTimeInterpolationDriver.new()
	vector.inner = _vector_code_controlled(Vector3(4, 0, 0))
	vector.duration = 1.0
	vector.drive(Vector3.ZERO, 0.5)
	assert_vector3_near(vector.drive(Vector3.ZERO, 0.5), Vector3(2, 0, 0), 1e-6, "Vector3 half way")


#endregion


#region Transformers
func test_local_space_round_trip_is_identity() -> void:
	var body := _body(37.0, Vector3(3, -1, 5))
	for cancel: bool in [false, true]:
		var driver := _local_space(UltraVector3PassThroughDriver.new(), cancel)
		driver.set_body_transform(body)
		var point := Vector3(0.4, 1.2, -2.0)
		assert_vector3_near(driver.drive(point, 0.1), point, 1e-5, "global→local→global")
	var offset := _local_space(_vector_code_controlled(Vector3(-0.3, 1, 0)), false)
	offset.set_body_transform(body)
	var out := offset.drive(Vector3.ZERO, 0.1)
	assert_vector3_near(out, body * Vector3(-0.3, 1, 0), 1e-5, "offsets come out global")
	assert_vector3_near(body.affine_inverse() * out, Vector3(-0.3, 1, 0), 1e-5, "and back")


func test_cancel_out_movement_keeps_limbs_with_the_body_without_lag() -> void:
	var offset := Vector3(-0.3, 1.0, 0.2)
	var before := _body(0.0, Vector3.ZERO)
	var after := _body(30.0, Vector3(1.0, 0.0, -0.5))
	var results := {}
	for cancel: bool in [true, false]:
		var driver := _local_space(
			_vector_chain([_vector_constant(offset), _vector_damping(0.5)]), cancel
		)
		driver.set_body_transform(before)
		var hand := driver.drive(before * offset, 1.0 / 60.0)
		driver.set_body_transform(after)
		results[cancel] = driver.drive(hand, 1.0 / 60.0)
	var with_cancel: Vector3 = results[true]
	var without: Vector3 = results[false]
	assert_vector3_near(with_cancel, after * offset, 1e-5, "the previous transform: no lag")
	assert_gt(without.distance_to(after * offset), 0.5, "the current transform: the hand trails")


func test_slope_angle_transformers() -> void:
	var pass_float := UltraFloatSlopeAngleTransformer.new()
	pass_float.inner = UltraFloatPassThroughDriver.new()
	pass_float.set_slope_angle(0.4)
	assert_almost_eq(pass_float.drive(0.1, 0.1), 0.1, 1e-6, "input + slope, output − slope")
	var tilt := UltraFloatSlopeAngleTransformer.new()
	tilt.inner = _code_controlled(0.5)
	tilt.set_slope_angle(0.2)
	assert_almost_eq(tilt.drive(0.0, 0.1), 0.3, 1e-6, "target − slope")
	var foot := UltraVector3SlopeAngleTransformer.new()
	foot.inner = _vector_code_controlled(Vector3(0, 0, -1))
	foot.set_slope_angle(0.3)
	var out := foot.drive(Vector3.ZERO, 0.1)
	assert_vector3_near(out, Vector3(0, 0, -1).rotated(Vector3.RIGHT, -0.3), 1e-6)
	assert_lt(out.y, 0.0, "downhill: a forward offset goes down")
	var pass_vector := UltraVector3SlopeAngleTransformer.new()
	pass_vector.inner = UltraVector3PassThroughDriver.new()
	pass_vector.set_slope_angle(0.7)
	assert_vector3_near(
		pass_vector.drive(Vector3(1, 2, 3), 0.1), Vector3(1, 2, 3), 1e-5, "round trip"
	)


func test_uneven_ground_adds_the_adjustment_unsmoothed() -> void:
	var driver := UltraFloatUnevenGroundTransformer.new()
	driver.inner = _chain([_constant(-0.65), _damping(0.5)])
	driver.set_ground_adjustment(-0.2)
	assert_almost_eq(driver.drive(-0.85, 0.1), -0.85, 1e-6, "at rest: target + adjustment")
	driver.set_ground_adjustment(-0.3)
	var expected := -0.3 + UltraDamping.damp(-0.55, -0.65, 0.5, 0.1)
	assert_almost_eq(driver.drive(-0.85, 0.1), expected, 1e-6, "a new adjustment is smoothed")
	var plain := UltraFloatUnevenGroundTransformer.new()
	plain.inner = UltraFloatPassThroughDriver.new()
	plain.set_ground_adjustment(0.4)
	assert_almost_eq(plain.drive(0.25, 0.1), 0.25, 1e-6, "input − adjustment, output + adjustment")


#endregion


#region Presets: users and live edits
func test_two_users_of_one_preset_keep_separate_runtime_values() -> void:
	var preset := _fixed_time(_code_controlled(10.0), 1.0)
	var first := UltraDriverContext.new()
	var second := UltraDriverContext.new()
	for i in 3:
		preset.drive(0.0, 0.25, first)
	assert_almost_eq(preset.get_time_left(first), 0.25, 1e-6)
	assert_eq(preset.get_time_left(second), 1.0, "the other user has not started")
	assert_almost_eq(preset.drive(0.0, 0.25, second), 0.0, 1e-6, "and starts from weight 0")
	preset.set_target(-10.0, second)
	assert_almost_eq(preset.drive(0.0, 0.25, first), 7.5, 1e-6, "targets are per user too")
	preset.reset(second)
	assert_almost_eq(preset.get_time_left(first), 0.0, 1e-6, "a reset of one user leaves the other")
	var hands := _local_space(
		_vector_chain([_vector_constant(Vector3.UP), _vector_damping(0.5)]), true
	)
	hands.set_body_transform(_body(0, Vector3(5, 0, 0)), first)
	hands.set_body_transform(_body(90, Vector3(-5, 0, 0)), second)
	hands.drive(Vector3.ZERO, 0.1, first)
	assert_true(hands.has_previous_body_transform(first))
	assert_false(hands.has_previous_body_transform(second), "previous transforms are per user")


func test_editing_a_preset_smoothness_changes_the_next_output() -> void:
	var damping := _damping(1.0)
	var driver := _chain([_constant(10.0), damping])
	var context := UltraDriverContext.new()
	assert_almost_eq(driver.drive(0.0, 1.0, context), 5.0, 1e-6)
	watch_signals(damping)
	damping.smoothness = 2.0
	assert_signal_emitted(damping, "changed")
	assert_almost_eq(driver.drive(0.0, 1.0, context), 7.5, 1e-6, "the next drive uses λ = 2")


func test_editing_a_curve_changes_the_next_output() -> void:
	var curve := Curve.new()
	curve.add_point(Vector2(0, 0.2))
	var function := UltraFloatTimeCurveFunction.new()
	function.value_over_time = curve
	var driver := _chain([function])
	assert_almost_eq(driver.drive(0.0, 0.1), 0.2, 1e-5)
	curve.set_point_value(0, 0.7)
	assert_almost_eq(driver.drive(0.0, 0.1), 0.7, 1e-5)


func test_setters_emit_changed() -> void:
	var pieces: Array[Resource] = [
		UltraFloatConstantFunction.new(),
		UltraFloatFixedTimeInterpolationDriver.new(),
		UltraVector3LocalSpaceTransformer.new(),
		UltraFloatFunctionChainDriver.new(),
	]
	var edits: Array[Array] = [
		["value", 1.0], ["duration", 2.0], ["cancel_out_movement", false], ["default_target", 3.0]
	]
	for i in pieces.size():
		watch_signals(pieces[i])
		var property: StringName = edits[i][0]
		pieces[i].set(property, edits[i][1])
		assert_signal_emitted(pieces[i], "changed", "%s.%s" % [pieces[i].get_class(), edits[i][0]])


func test_collect_finds_every_nested_piece_once() -> void:
	var damping := _vector_damping(0.1)
	var chain := _vector_chain([_vector_constant(Vector3.UP), damping, null])
	var fixed := UltraVector3FixedTimeInterpolationDriver.new()
	fixed.inner = chain
	var local := _local_space(fixed, true)
	var found := UltraDriverResource.collect(local)
	assert_eq(found.size(), 5, "local, fixed, chain, constant, damping")
	assert_has(found, damping)
	assert_eq(
		UltraDriverResource.collect_of_type(local, UltraVector3DriverFunction).size(), 2, "by type"
	)


func test_a_preset_saves_and_loads_with_its_nested_pieces() -> void:
	var path := "user://test_driver_preset.tres"
	var preset := _local_space(
		_vector_chain([_vector_constant(Vector3(1, 2, 3)), _vector_damping(0.3)]), true
	)
	assert_eq(ResourceSaver.save(preset, path), OK)
	var loaded := (
		ResourceLoader.load(path, "", ResourceLoader.CACHE_MODE_IGNORE)
		as UltraVector3LocalSpaceTransformer
	)
	assert_not_null(loaded)
	var chain := loaded.inner as UltraVector3FunctionChainDriver
	assert_not_null(chain, "the inner chain survives")
	assert_eq((chain.functions[1] as UltraVector3DampingFunction).smoothness, 0.3)
	assert_vector3_near(loaded.drive(Vector3(1, 2, 3), 0.1), Vector3(1, 2, 3), 1e-6)
	DirAccess.remove_absolute(ProjectSettings.globalize_path(path))

#endregion
