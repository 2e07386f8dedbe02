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
## [br][br]The helper remembers its layer tree between frames: the pieces by kind and each
## channel's driver. It forgets them when they may have changed: when any piece of the tree emits
## [signal Resource.changed] (an edit in the inspector reaches the next frame), when a layer is
## toggled or chosen in [member context] ([method set_layer_enabled], [method select_layer], or
## the layer's own [code]set_enabled[/code] / [code]select[/code] with this context), when
## [member driver_layer] is replaced and when the drivers are reset (state enter).

## Emitted after every channel was driven this frame.
signal channels_driven(channels: UltraAnimationChannels)

@export_group("Animation")
## The layer (often a set of layers) that animates the model while this state is active.
@export var driver_layer: UltraDriverLayerBase:
	set(value):
		driver_layer = value
		_forget_pieces()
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

# The layer tree, remembered by kind (see the class description).
var _cached_layer: UltraDriverLayerBase
var _pieces: Array[UltraDriverResource] = []
var _local_space: Array[UltraVector3LocalSpaceTransformer] = []
var _float_curves: Array[UltraFloatTimeCurveFunction] = []
var _vector_curves: Array[UltraVector3TimeCurveFunction] = []
var _uneven: Array[UltraFloatUnevenGroundTransformer] = []
var _float_slopes: Array[UltraFloatSlopeAngleTransformer] = []
var _vector_slopes: Array[UltraVector3SlopeAngleTransformer] = []
var _pieces_valid := false
# Each channel's driver, by channel (null where the channel is of the other type).
var _float_drivers: Array[UltraFloatDriver] = []
var _vector_drivers: Array[UltraVector3Driver] = []
# Each channel's target driver's values in the context (null without a driver).
var _target_data: Array = []
var _drivers_valid := false
# The context's choice version the drivers were looked up at.
var _drivers_choices := -1
# Whether the host has a `progress` property (looked up once per host).
var _progress_host: Node
var _host_has_progress := false


#region Public API
## The lengths the body fit scales ([UltraBodyFit]), each by the measure it follows.
static func body_fit_table() -> Dictionary:
	return {
		&"driver_layer": UltraBodyFit.Rule.OWN,
	}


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
	_ensure_drivers()
	if not _local_space.is_empty():
		var body := get_body_transform()
		for transformer in _local_space:
			transformer.set_body_transform(body, context)
	if not (_float_curves.is_empty() and _vector_curves.is_empty()):
		var progress := _host_progress()
		if not is_nan(progress):
			set_progress(progress)
	_drive_channels(channels, delta)
	frames_driven += 1
	channels.updated.emit()
	channels_driven.emit(channels)


## Resets every driver of the layer tree (and the channels' default drivers) for this helper.
func reset_drivers() -> void:
	if driver_layer != null:
		driver_layer.reset(context)
	context.clear()
	frames_driven = 0
	_drivers_valid = false


## The body transform given to the local-space transformers this frame.
func get_body_transform() -> Transform3D:
	if body_transform_provider.is_valid():
		var provided: Transform3D = body_transform_provider.call()
		return provided
	var owner_entity: Node = host.entity if host != null else null
	if owner_entity == null:
		return Transform3D()
	var player := owner_entity as UltraPlayer
	if player != null:
		return player.body_transform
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
	if driver_layer == null:
		return null
	_ensure_drivers()
	if UltraAnimationChannels.is_vector3(channel):
		return _vector_drivers[channel]
	return _float_drivers[channel]


## Sets the target of [param channel]'s driver for this helper ([code]default_target[/code] from
## code): a float, or a [Vector3] for the position channels.
func set_target(channel: UltraAnimationChannels.Channel, value: Variant) -> void:
	if not (_drivers_valid and _pieces_valid and _drivers_choices == context.choice_version):
		if driver_layer == null:
			return
		_ensure_drivers()
	# The target driver's values in the context, remembered with the drivers (see _ensure_drivers).
	var data: Variant = _target_data[channel]
	if data == null:
		return
	var values: Dictionary = data
	if value is Vector3:
		if _vector_drivers[channel] != null:
			values[&"target"] = value
	elif value is float or value is int:
		if _float_drivers[channel] != null:
			var number: float = value
			values[&"target"] = number


## The pieces of the layer tree whose script is or extends [param type].
func get_drivers_of_type(type: Script) -> Array[UltraDriverResource]:
	_ensure_pieces()
	var found: Array[UltraDriverResource] = []
	for piece in _pieces:
		if is_instance_of(piece, type):
			found.append(piece)
	return found


## Gives every time-curve function of the layer tree [param progress] (0 → 1). Done every frame
## from the state's [code]progress[/code] when it has one.
func set_progress(progress: float) -> void:
	_ensure_pieces()
	for curve in _float_curves:
		curve.set_progress(progress, context)
	for vector_curve in _vector_curves:
		vector_curve.set_progress(progress, context)


## Gives every uneven-ground transformer of the layer tree the state's ground adjustment.
func set_ground_adjustment(adjustment: float) -> void:
	_ensure_pieces()
	for transformer in _uneven:
		transformer.set_ground_adjustment(adjustment, context)


## Gives every slope-angle transformer (float and Vector3) of the layer tree the slope angle.
func set_slope_angle(angle: float) -> void:
	_ensure_pieces()
	for transformer in _float_slopes:
		transformer.set_slope_angle(angle, context)
	for vector_transformer in _vector_slopes:
		vector_transformer.set_slope_angle(angle, context)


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
	if host != _progress_host:
		_progress_host = host
		_host_has_progress = host != null and &"progress" in host
	if not _host_has_progress:
		return NAN
	var progress: Variant = host.get(&"progress")
	if progress is float or progress is int:
		var number: float = progress
		return number
	return NAN


#region The remembered layer tree
func _ensure_pieces() -> void:
	if _pieces_valid and _cached_layer == driver_layer:
		return
	_forget_pieces()
	_cached_layer = driver_layer
	_pieces = UltraDriverResource.collect(driver_layer)
	for piece in _pieces:
		piece.changed.connect(_on_piece_changed)
		if piece is UltraVector3LocalSpaceTransformer:
			_local_space.append(piece as UltraVector3LocalSpaceTransformer)
		elif piece is UltraFloatUnevenGroundTransformer:
			_uneven.append(piece as UltraFloatUnevenGroundTransformer)
		elif piece is UltraFloatTimeCurveFunction:
			_float_curves.append(piece as UltraFloatTimeCurveFunction)
		elif piece is UltraVector3TimeCurveFunction:
			_vector_curves.append(piece as UltraVector3TimeCurveFunction)
		if piece is UltraFloatSlopeAngleTransformer:
			_float_slopes.append(piece as UltraFloatSlopeAngleTransformer)
		elif piece is UltraVector3SlopeAngleTransformer:
			_vector_slopes.append(piece as UltraVector3SlopeAngleTransformer)
	_pieces_valid = true
	_drivers_valid = false


func _ensure_drivers() -> void:
	_ensure_pieces()
	if _drivers_valid and _drivers_choices == context.choice_version:
		return
	_float_drivers.resize(UltraAnimationChannels.NAMES.size())
	_vector_drivers.resize(UltraAnimationChannels.NAMES.size())
	_target_data.resize(UltraAnimationChannels.NAMES.size())
	for channel: UltraAnimationChannels.Channel in UltraAnimationChannels.Channel.values():
		var driver := driver_layer.get_channel_driver(channel, context)
		var float_driver := driver as UltraFloatDriver
		var vector_driver := driver as UltraVector3Driver
		_float_drivers[channel] = float_driver
		_vector_drivers[channel] = vector_driver
		# What set_target writes: the values of the driver that owns the target. They stay the
		# same dictionary until the context forgets a piece, which bumps its choice version.
		if float_driver != null:
			_target_data[channel] = context.data_for(float_driver._target_driver())
		elif vector_driver != null:
			_target_data[channel] = context.data_for(vector_driver._target_driver())
		else:
			_target_data[channel] = null
	_drivers_valid = true
	_drivers_choices = context.choice_version


func _forget_pieces() -> void:
	for piece in _pieces:
		if is_instance_valid(piece) and piece.changed.is_connected(_on_piece_changed):
			piece.changed.disconnect(_on_piece_changed)
	_pieces.clear()
	_local_space.clear()
	_float_curves.clear()
	_vector_curves.clear()
	_uneven.clear()
	_float_slopes.clear()
	_vector_slopes.clear()
	_cached_layer = null
	_pieces_valid = false
	_drivers_valid = false


func _on_piece_changed() -> void:
	_pieces_valid = false
	_drivers_valid = false


## Drives every channel once, with typed reads and writes (the drivers are remembered; the
## context is never null here, so the drivers' own [code]_drive[/code] is called directly).
func _drive_channels(c: UltraAnimationChannels, delta: float) -> void:
	var f := _float_drivers
	var v := _vector_drivers
	var ctx := context
	c.core_x_offset = f[0]._drive(c.core_x_offset, delta, ctx)
	c.core_y_offset = f[1]._drive(c.core_y_offset, delta, ctx)
	c.core_z_offset = f[2]._drive(c.core_z_offset, delta, ctx)
	c.core_tilt = f[3]._drive(c.core_tilt, delta, ctx)
	c.core_lean = f[4]._drive(c.core_lean, delta, ctx)
	c.spine_twist = f[5]._drive(c.spine_twist, delta, ctx)
	c.spine_curl = f[6]._drive(c.spine_curl, delta, ctx)
	c.left_foot_position = v[7]._drive(c.left_foot_position, delta, ctx)
	c.right_foot_position = v[8]._drive(c.right_foot_position, delta, ctx)
	c.left_knee_y_rotation = f[9]._drive(c.left_knee_y_rotation, delta, ctx)
	c.right_knee_y_rotation = f[10]._drive(c.right_knee_y_rotation, delta, ctx)
	c.left_hand_position = v[11]._drive(c.left_hand_position, delta, ctx)
	c.right_hand_position = v[12]._drive(c.right_hand_position, delta, ctx)
	c.left_elbow_y_rotation = f[13]._drive(c.left_elbow_y_rotation, delta, ctx)
	c.right_elbow_y_rotation = f[14]._drive(c.right_elbow_y_rotation, delta, ctx)


func _exit_tree() -> void:
	_forget_pieces()
	super()


#endregion


func _get_helper_warnings(_candidate_host: UltraComponent) -> PackedStringArray:
	var warnings := PackedStringArray()
	if driver_layer == null:
		warnings.append("No driver layer: assign one (a DriverLayer, a DriverLayerSet, ...).")
	return warnings
