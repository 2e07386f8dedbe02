@tool
@icon("res://addons/ultraversal/icons/driver_layer.svg")
class_name UltraDriverLayerBase
extends UltraDriverResource
## Base of the driver layers: for every animation channel, the driver that animates it.
##
## Each channel has a getter, [code]get_<channel>()[/code], returning the layer's override for it
## or, when the layer has none, a default driver that damps the channel to zero. The overrides
## come from [code]get_<channel>_override()[/code], which the kinds of layer implement (all of
## them through [method _get_override]; a script may override single channel methods too).
## [br][br]The [UltraAnimatorHelper] asks [method get_channel_driver] for every channel each
## frame. Layers that choose or switch at runtime ([UltraBinaryChoiceDriverLayer],
## [UltraToggleableDriverLayer]) keep the choice per user in the [UltraDriverContext] passed in.
## [codeblock]
## var hand := layer.get_left_hand_position(context)   # an UltraVector3Driver, never null
## [/codeblock]

## Getter method of every channel ([enum UltraAnimationChannels.Channel] order).
const _GETTERS: Array[StringName] = [
	&"get_core_x_offset",
	&"get_core_y_offset",
	&"get_core_z_offset",
	&"get_core_tilt",
	&"get_core_lean",
	&"get_spine_twist",
	&"get_spine_curl",
	&"get_left_foot_position",
	&"get_right_foot_position",
	&"get_left_knee_y_rotation",
	&"get_right_knee_y_rotation",
	&"get_left_hand_position",
	&"get_right_hand_position",
	&"get_left_elbow_y_rotation",
	&"get_right_elbow_y_rotation",
]
## Override method of every channel ([enum UltraAnimationChannels.Channel] order).
const _OVERRIDE_GETTERS: Array[StringName] = [
	&"get_core_x_offset_override",
	&"get_core_y_offset_override",
	&"get_core_z_offset_override",
	&"get_core_tilt_override",
	&"get_core_lean_override",
	&"get_spine_twist_override",
	&"get_spine_curl_override",
	&"get_left_foot_position_override",
	&"get_right_foot_position_override",
	&"get_left_knee_y_rotation_override",
	&"get_right_knee_y_rotation_override",
	&"get_left_hand_position_override",
	&"get_right_hand_position_override",
	&"get_left_elbow_y_rotation_override",
	&"get_right_elbow_y_rotation_override",
]

## λ of the default drivers used for channels without an override: how many times a second a
## channel's distance to zero halves.
@export_range(0.0, 30.0, 0.01, "or_greater", "suffix:1/s") var damp_to_zero_smoothness := 10.0:
	set(value):
		damp_to_zero_smoothness = value
		for driver: UltraDriverResource in _defaults.values():
			var chain := driver as UltraFloatFunctionChainDriver
			if chain != null:
				(chain.functions[0] as UltraFloatDampingFunction).smoothness = value
			else:
				var vector_chain := driver as UltraVector3FunctionChainDriver
				(vector_chain.functions[0] as UltraVector3DampingFunction).smoothness = value
		emit_changed()

## Channel → its default damp-to-zero driver (made on first use, never saved).
var _defaults: Dictionary = {}


#region Generic access
## The driver of [param channel]: its override, else the default damp-to-zero driver.
func get_channel_driver(
	channel: UltraAnimationChannels.Channel, context: UltraDriverContext = null
) -> UltraDriverResource:
	return call(_GETTERS[channel], context) as UltraDriverResource


## The override of [param channel] in this layer, or [code]null[/code].
func get_channel_override(
	channel: UltraAnimationChannels.Channel, context: UltraDriverContext = null
) -> UltraDriverResource:
	return call(_OVERRIDE_GETTERS[channel], context) as UltraDriverResource


## The driver of a float [param channel] (see [method get_channel_driver]).
func get_float_driver(
	channel: UltraAnimationChannels.Channel, context: UltraDriverContext = null
) -> UltraFloatDriver:
	return get_channel_driver(channel, context) as UltraFloatDriver


## The driver of a [Vector3] [param channel] (see [method get_channel_driver]).
func get_vector3_driver(
	channel: UltraAnimationChannels.Channel, context: UltraDriverContext = null
) -> UltraVector3Driver:
	return get_channel_driver(channel, context) as UltraVector3Driver


## The damp-to-zero driver this layer uses for [param channel] when nothing overrides it.
func get_default_driver(channel: UltraAnimationChannels.Channel) -> UltraDriverResource:
	if not _defaults.has(channel):
		_defaults[channel] = _make_default(UltraAnimationChannels.is_vector3(channel))
	var driver: UltraDriverResource = _defaults[channel]
	return driver


## Resets the nested pieces and the default drivers for this user.
func reset(context: UltraDriverContext = null) -> void:
	super(context)
	for driver: UltraDriverResource in _defaults.values():
		driver.reset(resolve_context(context))


#endregion


#region Channel getters
## The driver of the core x offset: the override, else damp to zero.
func get_core_x_offset(context: UltraDriverContext = null) -> UltraFloatDriver:
	var driver := get_core_x_offset_override(context)
	return (
		(
			driver
			if driver != null
			else get_default_driver(UltraAnimationChannels.Channel.CORE_X_OFFSET)
		)
		as UltraFloatDriver
	)


## The driver of the core y offset: the override, else damp to zero.
func get_core_y_offset(context: UltraDriverContext = null) -> UltraFloatDriver:
	var driver := get_core_y_offset_override(context)
	return (
		(
			driver
			if driver != null
			else get_default_driver(UltraAnimationChannels.Channel.CORE_Y_OFFSET)
		)
		as UltraFloatDriver
	)


## The driver of the core z offset: the override, else damp to zero.
func get_core_z_offset(context: UltraDriverContext = null) -> UltraFloatDriver:
	var driver := get_core_z_offset_override(context)
	return (
		(
			driver
			if driver != null
			else get_default_driver(UltraAnimationChannels.Channel.CORE_Z_OFFSET)
		)
		as UltraFloatDriver
	)


## The driver of the core tilt: the override, else damp to zero.
func get_core_tilt(context: UltraDriverContext = null) -> UltraFloatDriver:
	var driver := get_core_tilt_override(context)
	return (
		driver if driver != null else get_default_driver(UltraAnimationChannels.Channel.CORE_TILT)
		as UltraFloatDriver
	)


## The driver of the core lean: the override, else damp to zero.
func get_core_lean(context: UltraDriverContext = null) -> UltraFloatDriver:
	var driver := get_core_lean_override(context)
	return (
		driver if driver != null else get_default_driver(UltraAnimationChannels.Channel.CORE_LEAN)
		as UltraFloatDriver
	)


## The driver of the spine twist: the override, else damp to zero.
func get_spine_twist(context: UltraDriverContext = null) -> UltraFloatDriver:
	var driver := get_spine_twist_override(context)
	return (
		driver if driver != null else get_default_driver(UltraAnimationChannels.Channel.SPINE_TWIST)
		as UltraFloatDriver
	)


## The driver of the spine curl: the override, else damp to zero.
func get_spine_curl(context: UltraDriverContext = null) -> UltraFloatDriver:
	var driver := get_spine_curl_override(context)
	return (
		driver if driver != null else get_default_driver(UltraAnimationChannels.Channel.SPINE_CURL)
		as UltraFloatDriver
	)


## The driver of the left foot position: the override, else damp to zero.
func get_left_foot_position(context: UltraDriverContext = null) -> UltraVector3Driver:
	var driver := get_left_foot_position_override(context)
	return (
		(
			driver
			if driver != null
			else get_default_driver(UltraAnimationChannels.Channel.LEFT_FOOT_POSITION)
		)
		as UltraVector3Driver
	)


## The driver of the right foot position: the override, else damp to zero.
func get_right_foot_position(context: UltraDriverContext = null) -> UltraVector3Driver:
	var driver := get_right_foot_position_override(context)
	return (
		(
			driver
			if driver != null
			else get_default_driver(UltraAnimationChannels.Channel.RIGHT_FOOT_POSITION)
		)
		as UltraVector3Driver
	)


## The driver of the left knee y rotation: the override, else damp to zero.
func get_left_knee_y_rotation(context: UltraDriverContext = null) -> UltraFloatDriver:
	var driver := get_left_knee_y_rotation_override(context)
	return (
		(
			driver
			if driver != null
			else get_default_driver(UltraAnimationChannels.Channel.LEFT_KNEE_Y_ROTATION)
		)
		as UltraFloatDriver
	)


## The driver of the right knee y rotation: the override, else damp to zero.
func get_right_knee_y_rotation(context: UltraDriverContext = null) -> UltraFloatDriver:
	var driver := get_right_knee_y_rotation_override(context)
	return (
		(
			driver
			if driver != null
			else get_default_driver(UltraAnimationChannels.Channel.RIGHT_KNEE_Y_ROTATION)
		)
		as UltraFloatDriver
	)


## The driver of the left hand position: the override, else damp to zero.
func get_left_hand_position(context: UltraDriverContext = null) -> UltraVector3Driver:
	var driver := get_left_hand_position_override(context)
	return (
		(
			driver
			if driver != null
			else get_default_driver(UltraAnimationChannels.Channel.LEFT_HAND_POSITION)
		)
		as UltraVector3Driver
	)


## The driver of the right hand position: the override, else damp to zero.
func get_right_hand_position(context: UltraDriverContext = null) -> UltraVector3Driver:
	var driver := get_right_hand_position_override(context)
	return (
		(
			driver
			if driver != null
			else get_default_driver(UltraAnimationChannels.Channel.RIGHT_HAND_POSITION)
		)
		as UltraVector3Driver
	)


## The driver of the left elbow y rotation: the override, else damp to zero.
func get_left_elbow_y_rotation(context: UltraDriverContext = null) -> UltraFloatDriver:
	var driver := get_left_elbow_y_rotation_override(context)
	return (
		(
			driver
			if driver != null
			else get_default_driver(UltraAnimationChannels.Channel.LEFT_ELBOW_Y_ROTATION)
		)
		as UltraFloatDriver
	)


## The driver of the right elbow y rotation: the override, else damp to zero.
func get_right_elbow_y_rotation(context: UltraDriverContext = null) -> UltraFloatDriver:
	var driver := get_right_elbow_y_rotation_override(context)
	return (
		(
			driver
			if driver != null
			else get_default_driver(UltraAnimationChannels.Channel.RIGHT_ELBOW_Y_ROTATION)
		)
		as UltraFloatDriver
	)


#endregion


#region Channel overrides
## This layer's driver for the core x offset, or [code]null[/code] to leave it to others.
func get_core_x_offset_override(context: UltraDriverContext = null) -> UltraFloatDriver:
	return _get_override(UltraAnimationChannels.Channel.CORE_X_OFFSET, context) as UltraFloatDriver


## This layer's driver for the core y offset, or [code]null[/code] to leave it to others.
func get_core_y_offset_override(context: UltraDriverContext = null) -> UltraFloatDriver:
	return _get_override(UltraAnimationChannels.Channel.CORE_Y_OFFSET, context) as UltraFloatDriver


## This layer's driver for the core z offset, or [code]null[/code] to leave it to others.
func get_core_z_offset_override(context: UltraDriverContext = null) -> UltraFloatDriver:
	return _get_override(UltraAnimationChannels.Channel.CORE_Z_OFFSET, context) as UltraFloatDriver


## This layer's driver for the core tilt, or [code]null[/code] to leave it to others.
func get_core_tilt_override(context: UltraDriverContext = null) -> UltraFloatDriver:
	return _get_override(UltraAnimationChannels.Channel.CORE_TILT, context) as UltraFloatDriver


## This layer's driver for the core lean, or [code]null[/code] to leave it to others.
func get_core_lean_override(context: UltraDriverContext = null) -> UltraFloatDriver:
	return _get_override(UltraAnimationChannels.Channel.CORE_LEAN, context) as UltraFloatDriver


## This layer's driver for the spine twist, or [code]null[/code] to leave it to others.
func get_spine_twist_override(context: UltraDriverContext = null) -> UltraFloatDriver:
	return _get_override(UltraAnimationChannels.Channel.SPINE_TWIST, context) as UltraFloatDriver


## This layer's driver for the spine curl, or [code]null[/code] to leave it to others.
func get_spine_curl_override(context: UltraDriverContext = null) -> UltraFloatDriver:
	return _get_override(UltraAnimationChannels.Channel.SPINE_CURL, context) as UltraFloatDriver


## This layer's driver for the left foot position, or [code]null[/code] to leave it to others.
func get_left_foot_position_override(context: UltraDriverContext = null) -> UltraVector3Driver:
	return (
		_get_override(UltraAnimationChannels.Channel.LEFT_FOOT_POSITION, context)
		as UltraVector3Driver
	)


## This layer's driver for the right foot position, or [code]null[/code] to leave it to others.
func get_right_foot_position_override(context: UltraDriverContext = null) -> UltraVector3Driver:
	return (
		_get_override(UltraAnimationChannels.Channel.RIGHT_FOOT_POSITION, context)
		as UltraVector3Driver
	)


## This layer's driver for the left knee y rotation, or [code]null[/code] to leave it to others.
func get_left_knee_y_rotation_override(context: UltraDriverContext = null) -> UltraFloatDriver:
	return (
		_get_override(UltraAnimationChannels.Channel.LEFT_KNEE_Y_ROTATION, context)
		as UltraFloatDriver
	)


## This layer's driver for the right knee y rotation, or [code]null[/code] to leave it to others.
func get_right_knee_y_rotation_override(context: UltraDriverContext = null) -> UltraFloatDriver:
	return (
		_get_override(UltraAnimationChannels.Channel.RIGHT_KNEE_Y_ROTATION, context)
		as UltraFloatDriver
	)


## This layer's driver for the left hand position, or [code]null[/code] to leave it to others.
func get_left_hand_position_override(context: UltraDriverContext = null) -> UltraVector3Driver:
	return (
		_get_override(UltraAnimationChannels.Channel.LEFT_HAND_POSITION, context)
		as UltraVector3Driver
	)


## This layer's driver for the right hand position, or [code]null[/code] to leave it to others.
func get_right_hand_position_override(context: UltraDriverContext = null) -> UltraVector3Driver:
	return (
		_get_override(UltraAnimationChannels.Channel.RIGHT_HAND_POSITION, context)
		as UltraVector3Driver
	)


## This layer's driver for the left elbow y rotation, or [code]null[/code] to leave it to others.
func get_left_elbow_y_rotation_override(context: UltraDriverContext = null) -> UltraFloatDriver:
	return (
		_get_override(UltraAnimationChannels.Channel.LEFT_ELBOW_Y_ROTATION, context)
		as UltraFloatDriver
	)


## This layer's driver for the right elbow y rotation, or [code]null[/code] to leave it to others.
func get_right_elbow_y_rotation_override(context: UltraDriverContext = null) -> UltraFloatDriver:
	return (
		_get_override(UltraAnimationChannels.Channel.RIGHT_ELBOW_Y_ROTATION, context)
		as UltraFloatDriver
	)


#endregion


## The override of [param channel] in this kind of layer, or [code]null[/code]. Implement it in a
## new kind of layer.
func _get_override(
	_channel: UltraAnimationChannels.Channel, _context: UltraDriverContext
) -> UltraDriverResource:
	return null


func _make_default(vector: bool) -> UltraDriverResource:
	if vector:
		var damping := UltraVector3DampingFunction.new()
		damping.smoothness = damp_to_zero_smoothness
		var chain := UltraVector3FunctionChainDriver.new()
		chain.functions = [damping] as Array[UltraVector3DriverFunction]
		chain.resource_name = "Damp to zero"
		return chain
	var float_damping := UltraFloatDampingFunction.new()
	float_damping.smoothness = damp_to_zero_smoothness
	var float_chain := UltraFloatFunctionChainDriver.new()
	float_chain.functions = [float_damping] as Array[UltraFloatDriverFunction]
	float_chain.resource_name = "Damp to zero"
	return float_chain
