extends ProjectTest
## The animator helper on a real entity and state: drives after the state's physics step, resets
## on enter, feeds progress and the body transform, keeps users of one preset apart.

const UltraEntity := preload("res://addons/ultraversal/state_machine/ultra_entity.gd")
const AnimatedState := preload("fixtures/animated_state.gd")
const ModelStub := preload("fixtures/model_stub.gd")
const CH := UltraAnimationChannels.Channel

var entity: Node3D


## An entity with the given states (first one initial); returns nothing, sets [member entity].
func _build(states: Array[UltraState], position := Vector3.ZERO, rotation := Vector3.ZERO) -> void:
	entity = Node3D.new()
	entity.name = "Entity"
	entity.position = position
	entity.rotation = rotation
	UltraEntity.mark(entity)
	for i in states.size():
		states[i].name = "State%d" % i
		states[i].initial_state = i == 0
		entity.add_child(states[i])
	add_node(entity)


func _state_with_helper(layer: UltraDriverLayerBase) -> AnimatedState:
	var state := AnimatedState.new()
	var helper := UltraAnimatorHelper.new()
	helper.name = "Animator"
	helper.driver_layer = layer
	state.add_child(helper)
	return state


static func _helper_of(state: Node) -> UltraAnimatorHelper:
	return state.get_node("Animator") as UltraAnimatorHelper


static func _layer_with(channel_name: StringName, driver: UltraDriverResource) -> UltraDriverLayer:
	var layer := UltraDriverLayer.new()
	layer.set(channel_name, driver)
	return layer


func _channels() -> UltraAnimationChannels:
	return UltraAnimationChannels.for_node(entity)


func test_helper_drives_the_channels_after_the_state_physics_step() -> void:
	var state := _state_with_helper(
		_layer_with(&"core_y_offset", UltraFloatCodeControlledDriver.new())
	)
	state.helper = _helper_of(state)
	_build([state])
	watch_signals(state.helper)
	await step_physics(3)
	assert_eq(
		state.core_y_seen, [0.0, 1.0, 2.0] as Array[float], "the state saw last frame's value"
	)
	assert_eq(_channels().core_y_offset, 3.0, "the target the state set this frame is driven")
	assert_eq(state.helper.frames_driven, 3)
	assert_signal_emit_count(state.helper, "channels_driven", 3)


func test_helper_resets_every_driver_on_enter() -> void:
	var fixed := UltraFloatFixedTimeInterpolationDriver.new()
	fixed.duration = 1.0
	fixed.inner = UltraFloatCodeControlledDriver.new()
	var first := _state_with_helper(_layer_with(&"core_y_offset", fixed))
	first.helper = _helper_of(first)
	first.target_on_enter = 6.0
	var second := AnimatedState.new()
	_build([first, second])
	await step_physics(30)
	var helper := first.helper
	assert_almost_eq(fixed.get_time_left(helper.context), 0.5, 1e-4, "half the blend done")
	assert_true(first.switch_state(second))
	await step_physics(2)
	assert_true(second.switch_state(first))
	assert_eq(fixed.get_time_left(helper.context), 1.0, "the blend starts over on enter")
	assert_eq(fixed.get_target(helper.context), 6.0, "after the reset, the state's enter set it")
	var before := _channels().core_y_offset
	await step_physics(1)
	assert_almost_eq(_channels().core_y_offset, before, 1e-6, "weight 0 on the first frame")


func test_helper_feeds_the_state_progress_to_time_curves() -> void:
	var curve := Curve.new()
	curve.max_value = 10.0
	curve.add_point(Vector2(0, 0), 0, 0, Curve.TANGENT_LINEAR, Curve.TANGENT_LINEAR)
	curve.add_point(Vector2(1, 10), 0, 0, Curve.TANGENT_LINEAR, Curve.TANGENT_LINEAR)
	var function := UltraFloatTimeCurveFunction.new()
	function.value_over_time = curve
	var chain := UltraFloatFunctionChainDriver.new()
	chain.functions = [function] as Array[UltraFloatDriverFunction]
	var fixed := UltraFloatFixedTimeInterpolationDriver.new()
	fixed.duration = 0.0
	fixed.inner = chain
	var state := _state_with_helper(_layer_with(&"core_tilt", fixed))
	state.progress = 0.5
	_build([state])
	await step_physics(1)
	assert_almost_eq(_channels().core_tilt, 5.0, 1e-4, "sampled at the state's progress")
	state.progress = 0.9
	await step_physics(1)
	assert_almost_eq(_channels().core_tilt, 9.0, 1e-4, "every frame")


func test_helper_gives_local_space_transformers_the_yaw_only_body_transform() -> void:
	var offset := Vector3(-0.3, 1.0, 0.1)
	var hand := UltraVector3LocalSpaceTransformer.new()
	var constant := UltraVector3CodeControlledDriver.new()
	constant.default_target = offset
	hand.inner = constant
	var state := _state_with_helper(_layer_with(&"left_hand_position", hand))
	_build([state], Vector3(2, 0.5, 3), Vector3(0.4, PI / 2, 0))
	await step_physics(1)
	var body := Transform3D(Basis(Vector3.UP, PI / 2), Vector3(2, 0.5, 3))
	assert_vector3_near(_channels().left_hand_position, body * offset, 1e-4, "pitch ignored")
	entity.position += Vector3(0, 0, -1)
	await step_physics(1)
	assert_vector3_near(
		_channels().left_hand_position, body.translated(Vector3(0, 0, -1)) * offset, 1e-4
	)


func test_two_entities_sharing_a_preset_keep_their_own_runtime_values() -> void:
	var offset := Vector3(0.25, 0.95, -0.05)
	var damping := UltraVector3DampingFunction.new()
	damping.smoothness = 10.0
	var constant := UltraVector3ConstantFunction.new()
	constant.value = offset
	var chain := UltraVector3FunctionChainDriver.new()
	chain.functions = [constant, damping] as Array[UltraVector3DriverFunction]
	var hand := UltraVector3LocalSpaceTransformer.new()
	hand.inner = chain
	var preset := _layer_with(&"right_hand_position", hand)
	_build([_state_with_helper(preset)], Vector3(-4, 0, 0))
	var first := entity
	_build([_state_with_helper(preset)], Vector3(4, 0, 0), Vector3(0, PI, 0))
	var second := entity
	await step_physics(120)
	for body: Node3D in [first, second]:
		var channels := UltraAnimationChannels.for_node(body)
		var expected := Transform3D(Basis(Vector3.UP, body.rotation.y), body.position) * offset
		assert_vector3_near(channels.right_hand_position, expected, 1e-3, "%s's hand" % body.name)
	first.position.z += 0.5
	second.position.z -= 0.5
	await step_physics(1)
	for body: Node3D in [first, second]:
		var channels := UltraAnimationChannels.for_node(body)
		var expected := Transform3D(Basis(Vector3.UP, body.rotation.y), body.position) * offset
		assert_vector3_near(
			channels.right_hand_position, expected, 1e-3, "moved with %s" % body.name
		)


func test_states_share_the_entity_channels() -> void:
	var first := _state_with_helper(
		_layer_with(&"core_y_offset", UltraFloatCodeControlledDriver.new())
	)
	first.helper = _helper_of(first)
	first.target_on_enter = 2.0
	var second := _state_with_helper(
		_layer_with(&"core_y_offset", UltraFloatPassThroughDriver.new())
	)
	_build([first, second])
	await step_physics(1)
	assert_eq(_channels().core_y_offset, 2.0)
	assert_true(first.switch_state(second))
	await step_physics(3)
	assert_eq(_channels().core_y_offset, 2.0, "the next state continues from the pose")


func test_helper_writes_to_the_channels_node() -> void:
	var state := _state_with_helper(
		_layer_with(&"spine_twist", UltraFloatCodeControlledDriver.new())
	)
	var helper := _helper_of(state)
	var model := ModelStub.new()
	model.name = "Model"
	_build([state])
	entity.add_child(model)
	helper.channels_node = helper.get_path_to(model)
	helper.set_target(CH.SPINE_TWIST, 0.75)
	await step_physics(1)
	assert_eq(model.animation_channels.spine_twist, 0.75, "the model's channels")
	assert_eq(_channels().spine_twist, 0.0, "not the entity's")


func test_helper_passes_slope_and_ground_values_to_its_transformers() -> void:
	var slope := UltraFloatSlopeAngleTransformer.new()
	slope.inner = UltraFloatCodeControlledDriver.new()
	var ground := UltraFloatUnevenGroundTransformer.new()
	ground.inner = UltraFloatCodeControlledDriver.new()
	var layer := UltraDriverLayer.new()
	layer.core_tilt = slope
	layer.core_y_offset = ground
	var state := _state_with_helper(layer)
	var helper := _helper_of(state)
	_build([state])
	helper.set_slope_angle(0.3)
	helper.set_ground_adjustment(-0.1)
	await step_physics(1)
	assert_almost_eq(_channels().core_tilt, -0.3, 1e-6)
	assert_almost_eq(_channels().core_y_offset, -0.1, 1e-6)


#region The remembered layer tree
## A helper outside any state that writes [param channels] (driven by calling animate()).
static func _bare_helper(
	layer: UltraDriverLayerBase, channels: UltraAnimationChannels
) -> UltraAnimatorHelper:
	var helper := UltraAnimatorHelper.new()
	helper.driver_layer = layer
	helper.channels_provider = func() -> UltraAnimationChannels: return channels
	return helper


static func _constant(value: float) -> UltraFloatFunctionChainDriver:
	var chain := UltraFloatFunctionChainDriver.new()
	var constant := UltraFloatConstantFunction.new()
	constant.value = value
	chain.functions = [constant] as Array[UltraFloatDriverFunction]
	return chain


func test_the_helper_notices_a_driver_replaced_in_the_preset() -> void:
	var layer := _layer_with(&"core_tilt", _constant(1.0))
	var channels := UltraAnimationChannels.new()
	var helper := _bare_helper(layer, channels)
	helper.animate(1.0 / 60.0)
	assert_eq(channels.core_tilt, 1.0)
	layer.core_tilt = _constant(2.0)
	helper.animate(1.0 / 60.0)
	assert_eq(channels.core_tilt, 2.0, "the next frame uses the new driver")
	helper.free()


func test_the_helper_notices_an_edit_deep_in_the_tree() -> void:
	var chain := _constant(1.0)
	var channels := UltraAnimationChannels.new()
	var helper := _bare_helper(_layer_with(&"core_tilt", chain), channels)
	helper.animate(1.0 / 60.0)
	(chain.functions[0] as UltraFloatConstantFunction).value = 3.0
	helper.animate(1.0 / 60.0)
	assert_eq(channels.core_tilt, 3.0, "a parameter edit reaches the next frame")
	var stack := UltraDriverLayerSet.new()
	stack.layers = [_layer_with(&"core_tilt", _constant(4.0))] as Array[UltraDriverLayerBase]
	helper.driver_layer = stack
	helper.animate(1.0 / 60.0)
	assert_eq(channels.core_tilt, 4.0, "a new layer tree is used at once")
	stack.layers = (
		[stack.layers[0], _layer_with(&"core_tilt", _constant(5.0))] as Array[UltraDriverLayerBase]
	)
	helper.animate(1.0 / 60.0)
	assert_eq(channels.core_tilt, 5.0, "a layer added to the set is found")
	helper.free()


func test_the_helper_notices_a_layer_toggled_or_chosen_in_its_context() -> void:
	var top := UltraToggleableDriverLayer.new()
	top.core_tilt = _constant(2.0)
	var stack := UltraDriverLayerSet.new()
	stack.layers = [_layer_with(&"core_tilt", _constant(1.0)), top] as Array[UltraDriverLayerBase]
	var choice := UltraBinaryChoiceDriverLayer.new()
	choice.layer_a = stack
	choice.layer_b = _layer_with(&"core_tilt", _constant(7.0))
	var channels := UltraAnimationChannels.new()
	var helper := _bare_helper(choice, channels)
	helper.animate(1.0 / 60.0)
	assert_eq(channels.core_tilt, 2.0)
	helper.set_layer_enabled(top, false)
	helper.animate(1.0 / 60.0)
	assert_eq(channels.core_tilt, 1.0, "toggled through the helper")
	top.set_enabled(true, helper.context)
	helper.animate(1.0 / 60.0)
	assert_eq(channels.core_tilt, 2.0, "toggled on the layer with the helper's context")
	choice.select(true, helper.context)
	helper.animate(1.0 / 60.0)
	assert_eq(channels.core_tilt, 7.0, "chosen on the layer with the helper's context")
	helper.reset_drivers()
	helper.animate(1.0 / 60.0)
	assert_eq(channels.core_tilt, 2.0, "a reset forgets the choices")
	helper.free()


func test_the_former_cached_helper_is_the_same_helper() -> void:
	var helper := UltraCachedAnimatorHelper.new()
	assert_true(helper is UltraAnimatorHelper)
	helper.free()

#endregion
