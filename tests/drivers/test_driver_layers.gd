extends ProjectTest
## Driver layers: damp-to-zero defaults, stacks (last override wins), binary choice, toggles,
## per-user choices and traversal.

const CH := UltraAnimationChannels.Channel


## A new kind of layer: it implements only [method UltraDriverLayerBase._get_override], one
## driver per channel of the channel's type, made on first use.
class EveryChannelLayer:
	extends UltraDriverLayerBase
	var drivers: Dictionary = {}

	func _get_override(
		channel: UltraAnimationChannels.Channel, _context: UltraDriverContext
	) -> UltraDriverResource:
		if not drivers.has(channel):
			if UltraAnimationChannels.is_vector3(channel):
				drivers[channel] = UltraVector3PassThroughDriver.new()
			else:
				drivers[channel] = UltraFloatPassThroughDriver.new()
		var driver: UltraDriverResource = drivers[channel]
		return driver


static func _constant_driver(value: float) -> UltraFloatCodeControlledDriver:
	var driver := UltraFloatCodeControlledDriver.new()
	driver.default_target = value
	return driver


static func _layer(core_y: UltraFloatDriver, tilt: UltraFloatDriver = null) -> UltraDriverLayer:
	var layer := UltraDriverLayer.new()
	layer.core_y_offset = core_y
	layer.core_tilt = tilt
	return layer


static func _toggleable(core_y: UltraFloatDriver) -> UltraToggleableDriverLayer:
	var layer := UltraToggleableDriverLayer.new()
	layer.core_y_offset = core_y
	return layer


static func _set_of(layers: Array[UltraDriverLayerBase]) -> UltraDriverLayerSet:
	var layer_set := UltraDriverLayerSet.new()
	layer_set.layers = layers
	return layer_set


func test_a_channel_without_override_damps_to_zero() -> void:
	var layer := UltraDriverLayer.new()
	layer.damp_to_zero_smoothness = 2.0
	assert_null(layer.get_channel_override(CH.CORE_X_OFFSET))
	var driver := layer.get_float_driver(CH.CORE_X_OFFSET)
	assert_not_null(driver, "the getter never returns null")
	assert_almost_eq(driver.drive(4.0, 0.5), 2.0, 1e-6, "halves towards zero every 0.5 s")
	var hand := layer.get_vector3_driver(CH.LEFT_HAND_POSITION)
	assert_eq(hand.drive(Vector3(2, 0, -2), 0.5), Vector3(1, 0, -1), "Vector3 channels too")


func test_each_channel_has_its_own_default_driver() -> void:
	var layer := UltraDriverLayer.new()
	assert_ne(layer.get_float_driver(CH.CORE_X_OFFSET), layer.get_float_driver(CH.CORE_Y_OFFSET))
	assert_eq(
		layer.get_float_driver(CH.CORE_X_OFFSET),
		layer.get_float_driver(CH.CORE_X_OFFSET),
		"made once per channel"
	)
	layer.get_float_driver(CH.CORE_X_OFFSET).set_target(1.0)
	assert_eq(
		layer.get_float_driver(CH.CORE_Y_OFFSET).get_target(),
		0.0,
		"targets do not leak between channels"
	)


func test_editing_damp_to_zero_smoothness_reaches_existing_defaults() -> void:
	var layer := UltraDriverLayer.new()
	var driver := layer.get_float_driver(CH.SPINE_CURL)
	layer.damp_to_zero_smoothness = 1.0
	assert_almost_eq(driver.drive(4.0, 1.0), 2.0, 1e-6)


func test_driver_layer_returns_its_assigned_drivers() -> void:
	var core_y := _constant_driver(-0.5)
	var foot := UltraVector3PassThroughDriver.new()
	var layer := _layer(core_y)
	layer.right_foot_position = foot
	assert_eq(layer.get_float_driver(CH.CORE_Y_OFFSET), core_y)
	assert_eq(layer.get_channel_override(CH.CORE_Y_OFFSET), core_y)
	assert_eq(layer.get_vector3_driver(CH.RIGHT_FOOT_POSITION), foot)
	assert_eq(layer.get_channel_driver(CH.CORE_Y_OFFSET), core_y, "generic access agrees")
	assert_eq(layer.get_channel_override(CH.RIGHT_FOOT_POSITION), foot)
	assert_eq(layer.get_nested().size(), 2, "only assigned channels are nested")


func test_every_channel_has_a_default_of_its_type() -> void:
	var layer := UltraDriverLayer.new()
	for channel: CH in CH.values():
		var vector := UltraAnimationChannels.is_vector3(channel)
		var driver := layer.get_channel_driver(channel)
		var label := UltraAnimationChannels.name_of(channel)
		assert_eq(driver is UltraVector3Driver, vector, "%s: a driver of its type" % label)
		assert_eq(driver, layer.get_default_driver(channel), label)
		assert_eq(layer.get_float_driver(channel) == null, vector, "%s: the float twin" % label)
		assert_eq(layer.get_vector3_driver(channel) != null, vector, "%s: the Vector3 twin" % label)


func test_every_channel_property_is_its_override_and_emits_changed() -> void:
	var layer := UltraDriverLayer.new()
	var assigned: Array[UltraDriverResource] = []
	var changes: Array[int] = [0]
	layer.changed.connect(func() -> void: changes[0] += 1)
	for channel: CH in CH.values():
		var driver: UltraDriverResource = (
			UltraVector3PassThroughDriver.new()
			if UltraAnimationChannels.is_vector3(channel)
			else _constant_driver(float(channel))
		)
		layer.set(UltraAnimationChannels.name_of(channel), driver)
		assigned.append(driver)
		assert_eq(changes[0], assigned.size(), "an edit in the inspector is noticed")
	for channel: CH in CH.values():
		var label := UltraAnimationChannels.name_of(channel)
		assert_eq(layer.get_channel_override(channel), assigned[channel], label)
		assert_eq(layer.get_channel_driver(channel), assigned[channel], label)
	assert_eq(layer.get_nested().size(), CH.size())


func test_a_new_kind_of_layer_implements_one_method_for_every_channel() -> void:
	var custom := EveryChannelLayer.new()
	var layer_set := _set_of([_layer(_constant_driver(1.0)), custom])
	for channel: CH in CH.values():
		var label := UltraAnimationChannels.name_of(channel)
		assert_eq(custom.get_channel_driver(channel), custom.drivers[channel], label)
		assert_eq(
			layer_set.get_channel_driver(channel), custom.drivers[channel], "on top: " + label
		)
	assert_not_null(layer_set.get_vector3_driver(CH.LEFT_HAND_POSITION))
	assert_not_null(layer_set.get_float_driver(CH.CORE_Y_OFFSET))


func test_layer_set_uses_the_last_non_null_override() -> void:
	var bottom_y := _constant_driver(1.0)
	var bottom_tilt := _constant_driver(2.0)
	var top_y := _constant_driver(3.0)
	var layer_set := _set_of([_layer(bottom_y, bottom_tilt), null, _layer(top_y), _layer(null)])
	assert_eq(layer_set.get_float_driver(CH.CORE_Y_OFFSET), top_y, "the later layer sits on top")
	assert_eq(
		layer_set.get_float_driver(CH.CORE_TILT), bottom_tilt, "null overrides above fall through"
	)
	assert_null(layer_set.get_channel_override(CH.CORE_LEAN), "nobody overrides the lean")
	assert_eq(
		layer_set.get_float_driver(CH.CORE_LEAN),
		layer_set.get_default_driver(CH.CORE_LEAN),
		"so it damps"
	)
	layer_set.layers = [_layer(top_y), _layer(bottom_y)] as Array[UltraDriverLayerBase]
	assert_eq(
		layer_set.get_float_driver(CH.CORE_Y_OFFSET), bottom_y, "order decides, not the driver"
	)


func test_binary_choice_uses_the_selected_layer() -> void:
	var a_y := _constant_driver(1.0)
	var b_y := _constant_driver(2.0)
	var choice := UltraBinaryChoiceDriverLayer.new()
	choice.layer_a = _layer(a_y)
	choice.layer_b = _layer(b_y)
	assert_eq(choice.get_float_driver(CH.CORE_Y_OFFSET), a_y, "off: layer A")
	choice.selected_layer = true
	assert_eq(choice.get_float_driver(CH.CORE_Y_OFFSET), b_y, "on: layer B")
	var user := UltraDriverContext.new()
	choice.select(false, user)
	assert_eq(choice.get_float_driver(CH.CORE_Y_OFFSET, user), a_y, "a user's own choice")
	assert_eq(choice.get_float_driver(CH.CORE_Y_OFFSET), b_y, "leaves the others alone")
	choice.reset(user)
	assert_eq(
		choice.get_float_driver(CH.CORE_Y_OFFSET, user),
		b_y,
		"a reset goes back to the preset's choice"
	)
	choice.layer_b = null
	assert_null(choice.get_channel_override(CH.CORE_Y_OFFSET), "an empty choice overrides nothing")


func test_toggleable_layer_overrides_nothing_when_disabled() -> void:
	var base_y := _constant_driver(1.0)
	var balance_y := _constant_driver(2.0)
	var balancing := _toggleable(balance_y)
	var layer_set := _set_of([_layer(base_y), balancing])
	assert_eq(layer_set.get_float_driver(CH.CORE_Y_OFFSET), balance_y, "enabled: on top")
	balancing.is_enabled = false
	assert_null(balancing.get_channel_override(CH.CORE_Y_OFFSET))
	assert_eq(
		layer_set.get_float_driver(CH.CORE_Y_OFFSET), base_y, "disabled: the base shows through"
	)
	var user := UltraDriverContext.new()
	balancing.set_enabled(true, user)
	assert_eq(
		layer_set.get_float_driver(CH.CORE_Y_OFFSET, user), balance_y, "enabled for one user only"
	)
	assert_eq(layer_set.get_float_driver(CH.CORE_Y_OFFSET), base_y)


func test_setting_a_layer_choice_to_what_it_is_changes_no_version() -> void:
	var balancing := _toggleable(_constant_driver(2.0))
	var user := UltraDriverContext.new()
	balancing.set_enabled(false, user)
	var version := user.choice_version
	balancing.set_enabled(false, user)
	assert_eq(user.choice_version, version, "the same again: the remembered drivers stay valid")
	balancing.set_enabled(true, user)
	assert_eq(user.choice_version, version + 1, "a real change is noted")
	assert_true(balancing.get_enabled(user))
	var choice := UltraBinaryChoiceDriverLayer.new()
	choice.select(true, user)
	version = user.choice_version
	choice.select(true, user)
	assert_eq(user.choice_version, version)
	choice.select(false, user)
	assert_eq(user.choice_version, version + 1)


func test_layer_traversal_reaches_every_nested_driver() -> void:
	var inner := _constant_driver(1.0)
	var fixed := UltraFloatFixedTimeInterpolationDriver.new()
	fixed.inner = inner
	var choice := UltraBinaryChoiceDriverLayer.new()
	choice.layer_a = _layer(fixed)
	choice.layer_b = _toggleable(_constant_driver(3.0))
	var root := _set_of([choice, _layer(null)])
	var found := UltraDriverResource.collect(root)
	assert_has(found, inner, "drivers inside drivers inside layers")
	assert_has(found, choice.layer_b.get_channel_override(CH.CORE_Y_OFFSET))
	assert_eq(UltraDriverResource.collect_of_type(root, UltraDriverLayerBase).size(), 5)


func test_reset_of_a_layer_resets_its_drivers() -> void:
	var fixed := UltraFloatFixedTimeInterpolationDriver.new()
	fixed.inner = _constant_driver(1.0)
	fixed.duration = 1.0
	var layer_set := _set_of([_layer(fixed)])
	var user := UltraDriverContext.new()
	layer_set.get_float_driver(CH.CORE_Y_OFFSET, user).drive(0.0, 0.5, user)
	layer_set.get_float_driver(CH.CORE_X_OFFSET, user).set_target(2.0, user)
	assert_almost_eq(fixed.get_time_left(user), 0.5, 1e-6)
	layer_set.reset(user)
	assert_eq(fixed.get_time_left(user), 1.0, "nested drivers start over")
	assert_eq(
		layer_set.get_float_driver(CH.CORE_X_OFFSET, user).get_target(user), 0.0, "defaults too"
	)


func test_layer_setters_emit_changed() -> void:
	var layer := UltraDriverLayer.new()
	var layer_set := UltraDriverLayerSet.new()
	var choice := UltraBinaryChoiceDriverLayer.new()
	watch_signals(layer)
	watch_signals(layer_set)
	watch_signals(choice)
	layer.left_elbow_y_rotation = _constant_driver(1.0)
	layer_set.layers = [layer] as Array[UltraDriverLayerBase]
	choice.selected_layer = true
	assert_signal_emitted(layer, "changed")
	assert_signal_emitted(layer_set, "changed")
	assert_signal_emitted(choice, "changed")
