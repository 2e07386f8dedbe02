@tool
@icon("res://addons/ultraversal/icons/driver_layer.svg")
class_name UltraDriverLayerBase
extends UltraDriverResource
## Base of the driver layers: for every animation channel, the driver that animates it.
##
## Every channel is handled alike, by its [enum UltraAnimationChannels.Channel]:
## [method get_channel_driver] returns the layer's override of the channel or, when the layer
## has none, a default driver that damps the channel to zero (the per-channel getter of [2.5.2],
## [code]override ?? damp to zero[/code]). The overrides come from [method _get_override], the one
## method a kind of layer implements.
## [br][br]The [UltraAnimatorHelper] asks [method get_channel_driver] for every channel when its
## layer tree or a choice in it changed. Layers that choose or switch at runtime
## ([UltraBinaryChoiceDriverLayer], [UltraToggleableDriverLayer]) keep the choice per user in the
## [UltraDriverContext] passed in.
## [codeblock]
## var hand := layer.get_vector3_driver(UltraAnimationChannels.Channel.LEFT_HAND_POSITION, context)
## # an UltraVector3Driver, never null
## [/codeblock]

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


## The driver of [param channel]: its override, else the default damp-to-zero driver; never
## [code]null[/code]. An override of the wrong type (a float driver on a position channel, or the
## other way round) is reported and replaced by the default.
func get_channel_driver(
	channel: UltraAnimationChannels.Channel, context: UltraDriverContext = null
) -> UltraDriverResource:
	var driver := _get_override(channel, context)
	if driver == null:
		return get_default_driver(channel)
	var vector := UltraAnimationChannels.is_vector3(channel)
	if vector:
		if driver is UltraVector3Driver:
			return driver
	elif driver is UltraFloatDriver:
		return driver
	push_error(
		(
			"[ultraversal] driver layer %s: the override of %s is not an %s; it damps to zero."
			% [
				resource_path if not resource_path.is_empty() else str(self),
				UltraAnimationChannels.NAMES[channel],
				"UltraVector3Driver" if vector else "UltraFloatDriver",
			]
		)
	)
	return get_default_driver(channel)


## The override of [param channel] in this layer, or [code]null[/code] to leave the channel to
## the layers below (or to damp to zero).
func get_channel_override(
	channel: UltraAnimationChannels.Channel, context: UltraDriverContext = null
) -> UltraDriverResource:
	return _get_override(channel, context)


## The driver of a float [param channel] (see [method get_channel_driver]); [code]null[/code] for
## a position channel.
func get_float_driver(
	channel: UltraAnimationChannels.Channel, context: UltraDriverContext = null
) -> UltraFloatDriver:
	return get_channel_driver(channel, context) as UltraFloatDriver


## The driver of a [Vector3] [param channel] (see [method get_channel_driver]); [code]null[/code]
## for a float channel.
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


## The override of [param channel] in this kind of layer, or [code]null[/code]: an
## [UltraFloatDriver] for a float channel, an [UltraVector3Driver] for a position channel
## ([method UltraAnimationChannels.is_vector3]). Implement it in a new kind of layer; it is the
## only per-channel method.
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
