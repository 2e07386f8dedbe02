@tool
@icon("res://addons/ultraversal/icons/animator_helper.svg")
class_name UltraCachedAnimatorHelper
extends UltraAnimatorHelper
## An [UltraAnimatorHelper] that remembers its layer tree between frames: the same animation,
## a fraction of the cost (the player's states use it).
##
## The base helper walks the whole layer tree and looks every channel's driver up again each
## frame. This one keeps the pieces of the tree (by kind) and each channel's driver, and forgets
## them when they may have changed: when any piece of the tree emits [signal Resource.changed]
## (an edit in the inspector, live), when a layer is toggled or chosen
## ([method set_layer_enabled], [method select_layer]) and when the drivers are reset (state
## enter). Behaviour is the base helper's, frame for frame.

var _pieces: Array[UltraDriverResource] = []
var _local_space: Array[UltraVector3LocalSpaceTransformer] = []
var _time_curves: Array[UltraDriverResource] = []
var _uneven: Array[UltraFloatUnevenGroundTransformer] = []
var _slopes: Array[UltraDriverResource] = []
var _drivers: Array[UltraDriverResource] = []
var _cached_layer: UltraDriverLayerBase
var _pieces_valid := false
var _drivers_valid := false


func animate(delta: float) -> void:
	var channels := get_channels()
	if driver_layer == null or channels == null:
		return
	_ensure_pieces()
	var body := get_body_transform()
	for transformer in _local_space:
		transformer.set_body_transform(body, context)
	var state_progress := _host_progress()
	if not is_nan(state_progress):
		set_progress(state_progress)
	_ensure_drivers()
	for channel: int in _drivers.size():
		var channel_name := UltraAnimationChannels.NAMES[channel]
		var driver := _drivers[channel]
		if driver is UltraVector3Driver:
			var vector_value: Vector3 = channels.get(channel_name)
			channels.set(
				channel_name, (driver as UltraVector3Driver).drive(vector_value, delta, context)
			)
		else:
			var float_value: float = channels.get(channel_name)
			channels.set(
				channel_name, (driver as UltraFloatDriver).drive(float_value, delta, context)
			)
	frames_driven += 1
	channels.updated.emit()
	channels_driven.emit(channels)


func reset_drivers() -> void:
	super()
	_drivers_valid = false


func get_driver(channel: UltraAnimationChannels.Channel) -> UltraDriverResource:
	if driver_layer == null:
		return null
	_ensure_drivers()
	return _drivers[channel]


func get_drivers_of_type(type: Script) -> Array[UltraDriverResource]:
	_ensure_pieces()
	return _pieces.filter(
		func(piece: UltraDriverResource) -> bool: return is_instance_of(piece, type)
	)


func set_progress(state_progress: float) -> void:
	_ensure_pieces()
	for piece in _time_curves:
		if piece is UltraFloatTimeCurveFunction:
			(piece as UltraFloatTimeCurveFunction).set_progress(state_progress, context)
		else:
			(piece as UltraVector3TimeCurveFunction).set_progress(state_progress, context)


func set_ground_adjustment(adjustment: float) -> void:
	_ensure_pieces()
	for piece in _uneven:
		piece.set_ground_adjustment(adjustment, context)


func set_slope_angle(angle: float) -> void:
	_ensure_pieces()
	for piece in _slopes:
		if piece is UltraFloatSlopeAngleTransformer:
			(piece as UltraFloatSlopeAngleTransformer).set_slope_angle(angle, context)
		else:
			(piece as UltraVector3SlopeAngleTransformer).set_slope_angle(angle, context)


func set_layer_enabled(layer: UltraToggleableDriverLayer, enabled: bool) -> void:
	if layer.get_enabled(context) != enabled:
		super(layer, enabled)
		_drivers_valid = false


func select_layer(layer: UltraBinaryChoiceDriverLayer, use_layer_b: bool) -> void:
	super(layer, use_layer_b)
	_drivers_valid = false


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
		if piece is UltraFloatTimeCurveFunction or piece is UltraVector3TimeCurveFunction:
			_time_curves.append(piece)
		if piece is UltraFloatSlopeAngleTransformer or piece is UltraVector3SlopeAngleTransformer:
			_slopes.append(piece)
	_pieces_valid = true
	_drivers_valid = false


func _ensure_drivers() -> void:
	_ensure_pieces()
	if _drivers_valid:
		return
	_drivers.clear()
	for channel: UltraAnimationChannels.Channel in UltraAnimationChannels.Channel.values():
		_drivers.append(driver_layer.get_channel_driver(channel, context))
	_drivers_valid = true


func _forget_pieces() -> void:
	for piece in _pieces:
		if is_instance_valid(piece) and piece.changed.is_connected(_on_piece_changed):
			piece.changed.disconnect(_on_piece_changed)
	_pieces.clear()
	_local_space.clear()
	_time_curves.clear()
	_uneven.clear()
	_slopes.clear()
	_pieces_valid = false
	_drivers_valid = false


func _on_piece_changed() -> void:
	_pieces_valid = false
	_drivers_valid = false


func _exit_tree() -> void:
	_forget_pieces()
	super()
