@tool
@icon("res://addons/ultraversal/icons/animator_helper.svg")
class_name UltraAnimatorHelper
extends UltraComponentHelper
## Animates the model while its state is active: every channel, every physics frame, through the
## state's [member driver_layer] (the thesis' Animator mixin).
##
## Add it as a child of a state and give it a driver layer. In the state's [i]post[/i] physics
## process (after all the state's logic) it:
## [codeblock]
## 1. gives every UltraVector3LocalSpaceTransformer in the layer tree the body transform,
## 2. gives every time-curve function the state's progress (if the state has `progress`),
## 3. for every channel: new = driver.drive(current, delta), written to the channels,
## 4. emits channels_driven (and the channels' `updated`).
## [/codeblock]
## and before the state's enter it resets every driver, so fixed-time blends start over.
## [br][br]The values go to an [UltraAnimationChannels] object that the model's animators read.
## It is shared by all the helpers of one entity (each state's helper continues from the pose the
## last one left): by default the entity's own ([method UltraAnimationChannels.for_node]); set
## [member channels_node] to take another node's [code]animation_channels[/code], or
## [member channels_provider] from code.
## [br][br]The runtime values of the drivers (targets set from code, time left, previous
## transforms) live in this helper's [member context], so one preset can serve many players.

## Emitted after every channel was driven this frame.
signal channels_driven(channels: UltraAnimationChannels)

@export_group("Animation")
## The layer (often a set of layers) that animates the model while this state is active.
@export var driver_layer: UltraDriverLayerBase:
	set(value):
		driver_layer = value
		update_configuration_warnings()
## A node whose [code]animation_channels[/code] the helper writes (empty: the entity's channels).
@export_node_path("Node") var channels_node: NodePath
@export_group("")

## Returns the [UltraAnimationChannels] to write, when set (takes precedence over
## [member channels_node]); for tests and debug scenes that animate a model directly.
var channels_provider: Callable
## Returns the body transform (yaw and position) for the local-space transformers, when set.
## Otherwise: the entity's [code]body_transform[/code] property, else its global transform
## reduced to yaw and position when it is a [Node3D].
var body_transform_provider: Callable
## This helper's runtime values of every driver of [member driver_layer].
var context := UltraDriverContext.new()
## The frames driven since the state last entered (0 on enter).
var frames_driven := 0


#region Public API
## The channels this helper writes (see the class description).
func get_channels() -> UltraAnimationChannels:
	if channels_provider.is_valid():
		return channels_provider.call() as UltraAnimationChannels
	if not channels_node.is_empty():
		var node := get_node_or_null(channels_node)
		if node != null:
			return UltraAnimationChannels.for_node(node)
	var owner_entity: Node = host.entity if host != null else UltraEntity.find_above(self)
	return UltraAnimationChannels.for_node(owner_entity if owner_entity != null else self)


## Runs one animation step of [param delta] seconds now (what the post physics slot does).
## [br]Public so debug scenes can animate a model without running the state.
func animate(delta: float) -> void:
	var channels := get_channels()
	if driver_layer == null or channels == null:
		return
	var body := get_body_transform()
	for piece in UltraDriverResource.collect(driver_layer):
		if piece is UltraVector3LocalSpaceTransformer:
			(piece as UltraVector3LocalSpaceTransformer).set_body_transform(body, context)
	var progress := _host_progress()
	if not is_nan(progress):
		set_progress(progress)
	for channel: UltraAnimationChannels.Channel in UltraAnimationChannels.Channel.values():
		var channel_name := UltraAnimationChannels.NAMES[channel]
		if UltraAnimationChannels.is_vector3(channel):
			var vector_driver := driver_layer.get_vector3_driver(channel, context)
			var vector_value: Vector3 = channels.get(channel_name)
			channels.set(channel_name, vector_driver.drive(vector_value, delta, context))
		else:
			var float_driver := driver_layer.get_float_driver(channel, context)
			var float_value: float = channels.get(channel_name)
			channels.set(channel_name, float_driver.drive(float_value, delta, context))
	frames_driven += 1
	channels.updated.emit()
	channels_driven.emit(channels)


## Resets every driver of the layer tree (and the channels' default drivers) for this helper.
func reset_drivers() -> void:
	if driver_layer != null:
		driver_layer.reset(context)
	context.clear()
	frames_driven = 0


## The body transform given to the local-space transformers this frame.
func get_body_transform() -> Transform3D:
	if body_transform_provider.is_valid():
		var provided: Transform3D = body_transform_provider.call()
		return provided
	var owner_entity: Node = host.entity if host != null else null
	if owner_entity == null:
		return Transform3D()
	if &"body_transform" in owner_entity:
		var own: Variant = owner_entity.get(&"body_transform")
		if own is Transform3D:
			return own
	var node_3d := owner_entity as Node3D
	if node_3d == null:
		return Transform3D()
	return Transform3D(Basis(Vector3.UP, node_3d.global_rotation.y), node_3d.global_position)


## The driver animating [param channel] now (the layer's override or the damp-to-zero default).
func get_driver(channel: UltraAnimationChannels.Channel) -> UltraDriverResource:
	return null if driver_layer == null else driver_layer.get_channel_driver(channel, context)


## Sets the target of [param channel]'s driver for this helper ([code]default_target[/code] from
## code): a float, or a [Vector3] for the position channels.
func set_target(channel: UltraAnimationChannels.Channel, value: Variant) -> void:
	var driver := get_driver(channel)
	if driver is UltraFloatDriver and (value is float or value is int):
		var number: float = value
		(driver as UltraFloatDriver).set_target(number, context)
	elif driver is UltraVector3Driver and value is Vector3:
		(driver as UltraVector3Driver).set_target(value as Vector3, context)


## The pieces of the layer tree whose script is or extends [param type].
func get_drivers_of_type(type: Script) -> Array[UltraDriverResource]:
	return UltraDriverResource.collect_of_type(driver_layer, type)


## Gives every time-curve function of the layer tree [param progress] (0 → 1). Done every frame
## from the state's [code]progress[/code] when it has one.
func set_progress(progress: float) -> void:
	for piece in UltraDriverResource.collect(driver_layer):
		if piece is UltraFloatTimeCurveFunction:
			(piece as UltraFloatTimeCurveFunction).set_progress(progress, context)
		elif piece is UltraVector3TimeCurveFunction:
			(piece as UltraVector3TimeCurveFunction).set_progress(progress, context)


## Gives every uneven-ground transformer of the layer tree the state's ground adjustment.
func set_ground_adjustment(adjustment: float) -> void:
	for piece in get_drivers_of_type(UltraFloatUnevenGroundTransformer):
		(piece as UltraFloatUnevenGroundTransformer).set_ground_adjustment(adjustment, context)


## Gives every slope-angle transformer (float and Vector3) of the layer tree the slope angle.
func set_slope_angle(angle: float) -> void:
	for piece in UltraDriverResource.collect(driver_layer):
		if piece is UltraFloatSlopeAngleTransformer:
			(piece as UltraFloatSlopeAngleTransformer).set_slope_angle(angle, context)
		elif piece is UltraVector3SlopeAngleTransformer:
			(piece as UltraVector3SlopeAngleTransformer).set_slope_angle(angle, context)


## Enables or disables [param layer] (a toggleable layer of the tree) for this helper.
func set_layer_enabled(layer: UltraToggleableDriverLayer, enabled: bool) -> void:
	layer.set_enabled(enabled, context)


## Chooses layer B ([code]true[/code]) or A of [param layer] for this helper.
func select_layer(layer: UltraBinaryChoiceDriverLayer, use_layer_b: bool) -> void:
	layer.select(use_layer_b, context)


#endregion


#region Slots
func _pre_enter() -> void:
	reset_drivers()


func _post_physics_process(delta: float) -> void:
	animate(delta)


#endregion


## The host state's [code]progress[/code], or NAN when it has none.
func _host_progress() -> float:
	if host == null or not &"progress" in host:
		return NAN
	var progress: Variant = host.get(&"progress")
	if progress is float or progress is int:
		var number: float = progress
		return number
	return NAN


func _get_helper_warnings(_candidate_host: UltraComponent) -> PackedStringArray:
	var warnings := PackedStringArray()
	if driver_layer == null:
		warnings.append("No driver layer: assign one (a DriverLayer, a DriverLayerSet, ...).")
	return warnings
