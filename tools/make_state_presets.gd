extends SceneTree
## Writes the driver-layer preset of every basic movement state (drivers/states/*.tres, [3.2]
## with the thesis' numbers) and the walk and run movement configurations
## (drivers/movement/*.tres).
##
## Run once to (re)create them:
## [code]tools/godot.sh --headless -s tools/make_state_presets.gd[/code].
## After that the .tres files are the source: tweak them in the inspector, live. Numbers in
## [code]{}[/code] in the comments are the thesis'; "{damp}" without a number is the damping
## function's default smoothness (20 halvings per second).

const STATES := "res://drivers/states/"
const MOVEMENT := "res://drivers/movement/"
## Ankle (foot bone) height above the sole: a foot "on the ground" in body space.
const ANKLE := 0.08


func _init() -> void:
	DirAccess.make_dir_recursive_absolute(ProjectSettings.globalize_path(STATES))
	DirAccess.make_dir_recursive_absolute(ProjectSettings.globalize_path(MOVEMENT))
	var failed := 0
	failed += _save(_default(), STATES + "default.tres")
	failed += _save(_moving(), STATES + "moving.tres")
	failed += _save(_stepping(), STATES + "stepping.tres")
	failed += _save(_grinding(), STATES + "grinding.tres")
	failed += _save(_jumping(), STATES + "jumping.tres")
	failed += _save(_falling(), STATES + "falling.tres")
	failed += _save(_landing_contact(), STATES + "landing_contact.tres")
	failed += _save(_landing_harshly(), STATES + "landing_harshly.tres")
	failed += _save(_landing_softly(), STATES + "landing_softly.tres")
	failed += _save(_crouching(), STATES + "crouching.tres")
	failed += _save_vault_and_roll()
	failed += _save_slide_crawl()
	failed += _save(_walk(), MOVEMENT + "walk_configuration.tres")
	failed += _save(_run(), MOVEMENT + "run_configuration.tres")
	quit(failed)


#region States
func _default() -> UltraDriverLayerSet:
	var base := _layer("Base")
	base.core_y_offset = _uneven(_f([_const(-0.05), _damp()]))
	base.core_tilt = _f([_angle_damp(10)])
	base.left_foot_position = _v([_damp_v()])
	base.right_foot_position = _v([_damp_v()])
	base.left_hand_position = _ls(_v([_const_v(Vector3(-0.225, 0.95, 0)), _damp_v(10)]))
	base.right_hand_position = _ls(_v([_const_v(Vector3(0.25, 0.95, -0.055)), _damp_v(10)]))
	var balancing := _toggleable("Balancing")
	balancing.left_foot_position = _ls(_v([_const_v(Vector3(0, 0.2, 0.1)), _damp_v()]))
	balancing.right_foot_position = _ls(_v([_const_v(Vector3(0, ANKLE, 0)), _damp_v()]))
	balancing.left_knee_y_rotation = _f([_angle(-30), _angle_damp()])
	balancing.left_hand_position = _ls(_v([_const_v(Vector3(-0.4, 1.2, 0)), _damp_v(10)]))
	balancing.right_hand_position = _ls(_v([_const_v(Vector3(0.4, 1.2, 0)), _damp_v(10)]))
	return _layer_set("Default", [base, balancing])


func _moving() -> UltraDriverLayer:
	# Not in the thesis: the Gait helper sets every target from the walk and run curves.
	var base := _layer("Moving")
	base.core_x_offset = _f([_damp(20)])
	base.core_y_offset = _f([_damp(20)])
	base.core_tilt = _f([_angle_damp(10)])
	base.core_lean = _f([_angle_damp(10)])
	base.spine_twist = _f([_angle_damp(20)])
	base.left_foot_position = _ls(_v([_damp_v(30)]))
	base.right_foot_position = _ls(_v([_damp_v(30)]))
	base.left_hand_position = _ls(_v([_damp_v(20)]))
	base.right_hand_position = _ls(_v([_damp_v(20)]))
	return base


func _stepping() -> UltraDriverLayer:
	var base := _layer("Stepping")
	base.left_foot_position = _v([_damp_v()])
	base.right_foot_position = _v([_damp_v()])
	base.left_hand_position = _ls(UltraVector3PassThroughDriver.new())
	base.right_hand_position = _ls(UltraVector3PassThroughDriver.new())
	return base


func _grinding() -> UltraDriverLayer:
	var base := _layer("Grinding")
	base.core_x_offset = _f([_damp(10)])
	base.core_z_offset = _f([_damp(10)])
	base.core_tilt = _f([_const(-0.2), _angle_damp(10)])
	base.left_foot_position = _fti(UltraVector3CodeControlledDriver.new())
	base.right_foot_position = _fti(UltraVector3CodeControlledDriver.new())
	base.left_knee_y_rotation = _f([_angle_damp()])
	base.right_knee_y_rotation = _f([_angle_damp()])
	base.left_hand_position = _fti(UltraVector3CodeControlledDriver.new())
	base.right_hand_position = _fti(UltraVector3CodeControlledDriver.new())
	return base


func _jumping() -> UltraDriverLayer:
	var base := _layer("Jumping")
	base.core_y_offset = _f([_damp(30)])
	base.core_tilt = _f([_angle_damp(10)])
	base.spine_curl = _f([_angle(-40), _angle_damp(5)])
	base.left_foot_position = _ls(_v([_const_v(Vector3(-0.1, 0.3, 0)), _damp_v()]))
	base.right_foot_position = _ls(_v([_const_v(Vector3(0.1, 0.2, 0)), _damp_v()]))
	base.left_knee_y_rotation = _f([_angle(-15), _angle_damp()])
	base.right_knee_y_rotation = _f([_angle(15), _angle_damp()])
	base.left_hand_position = _ls(_v([_const_v(Vector3(-0.3, 1.4, -0.3)), _damp_v(30)]))
	base.right_hand_position = _ls(_v([_const_v(Vector3(0.3, 1.4, -0.3)), _damp_v(30)]))
	base.left_elbow_y_rotation = _f([_angle(60), _angle_damp()])
	base.right_elbow_y_rotation = _f([_angle(-60), _angle_damp()])
	return base


func _falling() -> UltraDriverLayer:
	var base := _layer("Falling")
	base.core_y_offset = _f([_damp(5)])
	base.core_tilt = _f([_angle(-20), _angle_damp(3)])
	base.spine_curl = _f([_angle_damp(6)])
	base.left_foot_position = _ls(_v([_const_v(Vector3(-0.1, 0, 0)), _damp_v()]))
	base.right_foot_position = _ls(_v([_const_v(Vector3(0.1, 0, -0.2)), _damp_v()]))
	base.left_hand_position = _ls(_v([_const_v(Vector3(-0.3, 1, 0.1)), _damp_v(30)]))
	base.right_hand_position = _ls(_v([_const_v(Vector3(0.3, 1, 0.1)), _damp_v(2)]))
	base.left_elbow_y_rotation = _f([_angle(40), _angle_damp(7)])
	base.right_elbow_y_rotation = _f([_angle(-40), _angle_damp(7)])
	return base


func _landing_contact() -> UltraDriverLayer:
	# Not in the thesis (a state of a few frames): the knees give, the feet plant.
	var base := _layer("LandingContact")
	base.core_y_offset = _f([_const(-0.2), _damp(20)])
	base.core_tilt = _f([_angle(-10), _angle_damp(10)])
	base.left_foot_position = _ls(_v([_const_v(Vector3(-0.1, ANKLE, 0)), _damp_v(30)]))
	base.right_foot_position = _ls(_v([_const_v(Vector3(0.1, ANKLE, 0)), _damp_v(30)]))
	base.left_hand_position = _ls(UltraVector3PassThroughDriver.new())
	base.right_hand_position = _ls(UltraVector3PassThroughDriver.new())
	return base


func _landing_harshly() -> UltraDriverLayer:
	var base := _layer("LandingHarshly")
	base.core_y_offset = _f([_const(-0.65), _damp(5)])
	base.core_tilt = _f([_angle(-20), _angle_damp()])
	base.spine_curl = _f([_angle(-90), _angle_damp()])
	base.left_foot_position = _fti(_ls(_v([_const_v(Vector3(0.0, 0.1, 0.25))])))
	base.right_foot_position = _fti(_ls(_v([_const_v(Vector3(0.1, 0.0, -0.1))])))
	base.left_knee_y_rotation = _f([_angle(-25), _angle_damp()])
	base.left_hand_position = _fti(_ls(_v([_const_v(Vector3(-0.1, 0.0, -0.2))])))
	base.right_hand_position = _fti(_ls(_v([_const_v(Vector3(0.1, 0.45, -0.2))])))
	base.right_elbow_y_rotation = _f([_angle(-40), _angle_damp()])
	return base


func _landing_softly() -> UltraDriverLayerSet:
	var base := _layer("Base")
	base.core_y_offset = _f([_tc(_curve([[0.0, -0.1], [0.35, -0.45], [1.0, -0.08]]))])
	base.core_z_offset = _f([_tc(_curve([[0.0, 0.0], [0.35, 0.12], [1.0, 0.0]]))])
	base.core_tilt = _f([_tc(_curve([[0.0, -10.0], [0.35, -30.0], [1.0, -5.0]])), _to_rad()])
	base.spine_curl = _f([_tc(_curve([[0.0, -10.0], [0.4, -35.0], [1.0, -5.0]])), _to_rad()])
	base.left_foot_position = _ls(_v([_const_v(Vector3(-0.1, 0.05, -0.1)), _damp_v()]))
	base.right_foot_position = _ls(_v([_const_v(Vector3(0.1, 0.05, -0.1)), _damp_v()]))
	base.left_hand_position = _ls(_v([_const_v(Vector3(-0.1, 0, -0.5)), _damp_v()]))
	base.right_hand_position = _ls(_v([_const_v(Vector3(0.1, 0, -0.5)), _damp_v()]))
	return _layer_set("LandingSoftly", [base])


func _crouching() -> UltraDriverLayerSet:
	var base := _layer("Base")
	base.core_y_offset = _uneven(_f([_const(-0.65), _damp(9)]))
	base.core_z_offset = _f([_const(0.1), _damp(8)])
	base.core_tilt = _f([_angle_damp(9)])
	base.spine_curl = _f([_angle(-45), _angle_damp(5)])
	base.left_foot_position = _v([_damp_v()])
	base.right_foot_position = _v([_damp_v()])
	base.left_knee_y_rotation = _f([_angle(-15), _angle_damp()])
	base.right_knee_y_rotation = _f([_angle(15), _angle_damp()])
	base.left_hand_position = _ls(_v([_const_v(Vector3(-0.225, 0.95, 0)), _damp_v(10)]))
	base.right_hand_position = _ls(_v([_const_v(Vector3(0.3, 0.3, -0.055)), _damp_v(10)]))
	var balancing := _toggleable("Balancing")
	balancing.left_foot_position = _ls(_v([_const_v(Vector3(-0.1, 0.1, 0)), _damp_v()]))
	balancing.right_foot_position = _ls(_v([_const_v(Vector3(0.1, 0.1, 0)), _damp_v()]))
	balancing.left_hand_position = _ls(_v([_const_v(Vector3(-0.4, 0.5, 0)), _damp_v(10)]))
	balancing.right_hand_position = _ls(_v([_const_v(Vector3(0.4, 0.5, 0)), _damp_v(10)]))
	return _layer_set("Crouching", [base, balancing])


#endregion


#region Vaulting and Rolling [3.3.1], [3.3.2]
# The thesis gives the drivers' structure; the curves' numbers are this port's (the thesis
# shows the poses only as pictures).
func _save_vault_and_roll() -> int:
	var failed := 0
	failed += _save(_vaulting(), STATES + "vaulting.tres")
	failed += _save(_rolling(), STATES + "rolling.tres")
	return failed


func _vaulting() -> UltraDriverLayer:
	var base := _layer("Vaulting")
	# The state lifts the body over the hands' plane early (its path rises, then glides): the core
	# sinks and the torso leans over the hands to keep them within reach; the feet tuck, the legs
	# clear the top.
	var core_y := [[0.0, -0.1], [0.3, -0.5], [0.6, -0.6], [1.0, -0.6]]
	base.core_y_offset = _f([_tc(_curve(core_y))])
	base.core_z_offset = _fti_f(_f([_tc(_curve([[0.0, 0.0], [0.5, -0.15], [1.0, 0.05]]))]))
	base.core_tilt = _f([_tc(_curve([[0.0, -15.0], [0.45, -70.0], [1.0, -15.0]])), _to_rad()])
	base.spine_curl = _f([_tc(_curve([[0.0, -20.0], [0.5, -45.0], [1.0, -30.0]])), _to_rad()])
	var feet_y := [[0.0, 0.15], [0.5, 0.3], [1.0, 0.05]]
	var feet_z := [[0.0, 0.15], [0.5, 0.0], [1.0, -0.2]]
	base.left_foot_position = _fti(_ls(_v([_tc_v(-0.12, feet_y, feet_z)])), 0.05)
	base.right_foot_position = _fti(_ls(_v([_tc_v(0.12, feet_y, feet_z)])), 0.05)
	# The state aims the hands at the places the Vault ability found (global positions).
	base.left_hand_position = _v([_damp_v()])
	base.right_hand_position = _v([_damp_v()])
	return base


func _rolling() -> UltraDriverLayer:
	var base := _layer("Rolling")
	var down := [[0.0, -0.4], [0.25, -0.9], [0.5, -1.05], [0.75, -0.9], [1.0, -0.6]]
	base.core_y_offset = _f([_tc(_curve(down))])
	base.core_z_offset = _fti_f(_f([_tc(_curve([[0.0, 0.1], [0.5, 0.0], [1.0, 0.1]]))]), 0.05)
	var turn := [[0.0, -20.0], [0.5, -200.0], [0.85, -340.0], [1.0, -360.0]]
	base.core_tilt = _f([_tc(_curve(turn)), _to_rad()])
	base.core_lean = _f([_tc(_curve([[0.0, 0.0], [0.5, 5.0], [1.0, 0.0]])), _to_rad()])
	base.spine_twist = _f([_tc(_curve([[0.0, 0.0], [0.5, -5.0], [1.0, 0.0]])), _to_rad()])
	base.spine_curl = _f([_tc(_curve([[0.0, -40.0], [0.5, -80.0], [1.0, -45.0]])), _to_rad()])
	var feet_y := [[0.0, 0.1], [0.5, 0.6], [1.0, 0.1]]
	var feet_z := [[0.0, 0.0], [0.5, 0.1], [1.0, -0.1]]
	base.left_foot_position = _fti(_ls(_v([_tc_v(-0.12, feet_y, feet_z)])))
	base.right_foot_position = _fti(_ls(_v([_tc_v(0.12, feet_y, feet_z)])))
	var hands_y := [[0.0, 0.4], [0.3, 0.3], [0.6, 0.9], [1.0, 0.6]]
	var hands_z := [[0.0, -0.5], [0.3, -0.3], [1.0, -0.2]]
	base.left_hand_position = _fti(_ls(_v([_tc_v(-0.25, hands_y, hands_z)])), 0.05)
	base.right_hand_position = _fti(_ls(_v([_tc_v(0.25, hands_y, hands_z)])), 0.05)
	return base


## A Vector3 time curve: x constant at [param x], y and z through the [x, value] pairs.
func _tc_v(x: float, y_pairs: Array, z_pairs: Array) -> UltraVector3TimeCurveFunction:
	var function := UltraVector3TimeCurveFunction.new()
	function.x_over_time = _curve([[0.0, x], [1.0, x]])
	function.y_over_time = _curve(y_pairs)
	function.z_over_time = _curve(z_pairs)
	return function


func _fti_f(
	inner: UltraFloatDriver, duration: float = 0.25
) -> UltraFloatFixedTimeInterpolationDriver:
	var driver := UltraFloatFixedTimeInterpolationDriver.new()
	driver.inner = inner
	driver.duration = duration
	return driver


#endregion


#region Slide and Crawl (issue 5)
## Sliding and Crawling [3.3.3], [3.3.4]: their presets, kept apart so the block merges on
## its own.
func _save_slide_crawl() -> int:
	var failed := 0
	failed += _save(_sliding(), STATES + "sliding.tres")
	failed += _save(_crawling(), STATES + "crawling.tres")
	return failed


func _sliding() -> UltraDriverLayer:
	var base := _layer("Sliding")
	base.core_y_offset = _f([_const(-0.8), _damp(30)])
	base.core_z_offset = _f([_const(0.4), _damp()])
	base.core_tilt = _slope_f(_f([_angle(45), _angle_damp()]))
	base.left_foot_position = _ls(_slope_v(_v([_const_v(Vector3(0.2, 0, 0)), _damp_v()])))
	base.right_foot_position = _ls(_slope_v(_v([_const_v(Vector3(0.05, 0, -0.4)), _damp_v()])))
	base.left_knee_y_rotation = _f([_angle(-20), _angle_damp()])
	base.left_hand_position = _ls(_slope_v(_v([_const_v(Vector3(-0.3, 0, 0.7)), _damp_v()])))
	base.right_hand_position = _ls(_slope_v(_v([_const_v(Vector3(0.4, 0.4, 0.35)), _damp_v()])))
	base.right_elbow_y_rotation = _f([_angle(-75), _angle_damp()])
	return base


func _crawling() -> UltraDriverLayerSet:
	# Core Y and Z: damping towards the targets the state sets (the crawl's low hips).
	var base := _layer("Base")
	base.core_y_offset = _f([_damp(5)])
	base.core_z_offset = _f([_damp()])
	base.core_tilt = _f([_angle_add(-80), _angle_damp(12)])
	base.spine_curl = _f([_angle(-20), _angle_damp()])
	base.left_foot_position = _fti(UltraVector3CodeControlledDriver.new())
	base.right_foot_position = _fti(UltraVector3CodeControlledDriver.new())
	base.left_knee_y_rotation = _f([_angle(-30), _angle_damp()])
	base.right_knee_y_rotation = _f([_angle(30), _angle_damp()])
	# The hands, like the feet, go where the state puts them (planted on the floor or mid-step),
	# blended in from the entry pose over the fixed time.
	base.left_hand_position = _fti(UltraVector3CodeControlledDriver.new())
	base.right_hand_position = _fti(UltraVector3CodeControlledDriver.new())
	base.left_elbow_y_rotation = _f([_angle(5), _angle_damp()])
	base.right_elbow_y_rotation = _f([_angle(-5), _angle_damp()])
	return _layer_set("Crawling", [base])


func _slope_f(inner: UltraFloatDriver) -> UltraFloatSlopeAngleTransformer:
	var driver := UltraFloatSlopeAngleTransformer.new()
	driver.inner = inner
	return driver


func _slope_v(inner: UltraVector3Driver) -> UltraVector3SlopeAngleTransformer:
	var driver := UltraVector3SlopeAngleTransformer.new()
	driver.inner = inner
	return driver


func _angle_add(degrees: float) -> UltraFloatAngleAdditionFunction:
	var function := UltraFloatAngleAdditionFunction.new()
	function.angle = deg_to_rad(degrees)
	return function


#endregion


#region Movement configurations
func _walk() -> ParkourMovementConfiguration:
	var c := ParkourMovementConfiguration.new()
	c.resource_name = "Walk"
	c.top_speed = 1.8
	c.speed_over_slope_angle = _curve([[-50.0, 1.1], [0.0, 1.0], [50.0, 0.65]], -90.0, 90.0)
	c.step_length_range = Vector2(0.45, 0.75)
	c.acceleration_speed = 4.0
	c.acceleration_factor = 2.0
	c.velocity_vector_smoothness = 6.0
	c.lean_factor = 0.04
	c.turn_around_enter_speed_threshold = 2.5
	c.turn_around_duration = 0.25
	c.turn_around_exit_speed = 1.0
	c.deceleration_factor = 0.8
	c.deceleration_smoothness = 6.0
	return c


func _run() -> ParkourMovementConfiguration:
	var c := ParkourMovementConfiguration.new()
	c.resource_name = "Run"
	c.top_speed = 5.5
	c.speed_over_slope_angle = _curve([[-50.0, 1.05], [0.0, 1.0], [50.0, 0.5]], -90.0, 90.0)
	c.step_length_range = Vector2(0.8, 1.5)
	c.acceleration_speed = 6.0
	c.acceleration_factor = 1.5
	c.velocity_vector_smoothness = 4.0
	c.lean_factor = 0.08
	c.turn_around_enter_speed_threshold = 3.0
	c.turn_around_duration = 0.35
	c.turn_around_exit_speed = 1.5
	c.deceleration_factor = 0.9
	c.deceleration_smoothness = 3.0
	return c


#endregion


#region Builders
func _layer(layer_name: String) -> UltraDriverLayer:
	var layer := UltraDriverLayer.new()
	layer.resource_name = layer_name
	return layer


func _toggleable(layer_name: String) -> UltraToggleableDriverLayer:
	var layer := UltraToggleableDriverLayer.new()
	layer.resource_name = layer_name
	layer.is_enabled = false
	return layer


func _layer_set(set_name: String, layers: Array[UltraDriverLayerBase]) -> UltraDriverLayerSet:
	var layer_set := UltraDriverLayerSet.new()
	layer_set.resource_name = set_name
	layer_set.layers = layers
	return layer_set


func _f(functions: Array[UltraFloatDriverFunction]) -> UltraFloatFunctionChainDriver:
	var driver := UltraFloatFunctionChainDriver.new()
	driver.functions = functions
	return driver


func _v(functions: Array[UltraVector3DriverFunction]) -> UltraVector3FunctionChainDriver:
	var driver := UltraVector3FunctionChainDriver.new()
	driver.functions = functions
	return driver


func _const(value: float) -> UltraFloatConstantFunction:
	var function := UltraFloatConstantFunction.new()
	function.value = value
	return function


func _damp(smoothness: float = 20.0) -> UltraFloatDampingFunction:
	var function := UltraFloatDampingFunction.new()
	function.smoothness = smoothness
	return function


func _angle(degrees: float) -> UltraFloatAngleConstantFunction:
	var function := UltraFloatAngleConstantFunction.new()
	function.angle = deg_to_rad(degrees)
	return function


func _angle_damp(smoothness: float = 20.0) -> UltraFloatAngleDampingFunction:
	var function := UltraFloatAngleDampingFunction.new()
	function.smoothness = smoothness
	return function


func _tc(curve: Curve) -> UltraFloatTimeCurveFunction:
	var function := UltraFloatTimeCurveFunction.new()
	function.value_over_time = curve
	return function


func _to_rad() -> UltraFloatToRadFunction:
	return UltraFloatToRadFunction.new()


func _const_v(value: Vector3) -> UltraVector3ConstantFunction:
	var function := UltraVector3ConstantFunction.new()
	function.value = value
	return function


func _damp_v(smoothness: float = 20.0) -> UltraVector3DampingFunction:
	var function := UltraVector3DampingFunction.new()
	function.smoothness = smoothness
	return function


func _uneven(inner: UltraFloatDriver) -> UltraFloatUnevenGroundTransformer:
	var driver := UltraFloatUnevenGroundTransformer.new()
	driver.inner = inner
	return driver


func _ls(inner: UltraVector3Driver) -> UltraVector3LocalSpaceTransformer:
	var driver := UltraVector3LocalSpaceTransformer.new()
	driver.inner = inner
	return driver


func _fti(
	inner: UltraVector3Driver, duration: float = 0.25
) -> UltraVector3FixedTimeInterpolationDriver:
	var driver := UltraVector3FixedTimeInterpolationDriver.new()
	driver.inner = inner
	driver.duration = duration
	return driver


## A curve through [param pairs] ([x, y]) on [param x0, x1], smooth between the points.
func _curve(pairs: Array, x0: float = 0.0, x1: float = 1.0) -> Curve:
	var curve := Curve.new()
	curve.min_domain = x0
	curve.max_domain = x1
	var low := 0.0
	var high := 0.0
	for pair: Array in pairs:
		low = minf(low, pair[1] as float)
		high = maxf(high, pair[1] as float)
	curve.min_value = low - 0.05
	curve.max_value = high + 0.05
	for pair: Array in pairs:
		curve.add_point(Vector2(pair[0] as float, pair[1] as float))
	curve.bake()
	return curve


func _save(resource: Resource, path: String) -> int:
	var error := ResourceSaver.save(resource, path)
	if error != OK:
		printerr("make_state_presets: cannot save %s (%s)" % [path, error_string(error)])
		return 1
	print("wrote ", path)
	return 0
#endregion
