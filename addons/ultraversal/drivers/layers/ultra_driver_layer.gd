@tool
@icon("res://addons/ultraversal/icons/driver_layer.svg")
class_name UltraDriverLayer
extends UltraDriverLayerBase
## A driver layer whose every channel is assigned in the inspector; empty channels are left to the
## layers below it (in an [UltraDriverLayerSet]) or damp to zero.

@export_group("Core")
## Core offset to the side (metres).
@export var core_x_offset: UltraFloatDriver:
	set(value):
		core_x_offset = value
		emit_changed()
## Core offset up (metres).
@export var core_y_offset: UltraFloatDriver:
	set(value):
		core_y_offset = value
		emit_changed()
## Core offset backwards (metres).
@export var core_z_offset: UltraFloatDriver:
	set(value):
		core_z_offset = value
		emit_changed()
## Core tilt forward/back (radians).
@export var core_tilt: UltraFloatDriver:
	set(value):
		core_tilt = value
		emit_changed()
## Core lean sideways (radians).
@export var core_lean: UltraFloatDriver:
	set(value):
		core_lean = value
		emit_changed()
@export_group("Spine")
## Spine twist about Y (radians).
@export var spine_twist: UltraFloatDriver:
	set(value):
		spine_twist = value
		emit_changed()
## Spine curl about X (radians).
@export var spine_curl: UltraFloatDriver:
	set(value):
		spine_curl = value
		emit_changed()
@export_group("Legs")
## Left foot target (global position.
@export var left_foot_position: UltraVector3Driver:
	set(value):
		left_foot_position = value
		emit_changed()
## Right foot target (global position.
@export var right_foot_position: UltraVector3Driver:
	set(value):
		right_foot_position = value
		emit_changed()
## Left knee spin about the hip → foot line (radians).
@export var left_knee_y_rotation: UltraFloatDriver:
	set(value):
		left_knee_y_rotation = value
		emit_changed()
## Right knee spin about the hip → foot line (radians).
@export var right_knee_y_rotation: UltraFloatDriver:
	set(value):
		right_knee_y_rotation = value
		emit_changed()
@export_group("Arms")
## Left hand target (global position.
@export var left_hand_position: UltraVector3Driver:
	set(value):
		left_hand_position = value
		emit_changed()
## Right hand target (global position.
@export var right_hand_position: UltraVector3Driver:
	set(value):
		right_hand_position = value
		emit_changed()
## Left elbow spin about the shoulder → hand line (radians).
@export var left_elbow_y_rotation: UltraFloatDriver:
	set(value):
		left_elbow_y_rotation = value
		emit_changed()
## Right elbow spin about the shoulder → hand line (radians).
@export var right_elbow_y_rotation: UltraFloatDriver:
	set(value):
		right_elbow_y_rotation = value
		emit_changed()
@export_group("")


## The lengths the body fit scales ([UltraBodyFit]), each by the measure it follows.
static func body_fit_table() -> Dictionary:
	return {
		&"core_x_offset": UltraBodyFit.Rule.HEIGHT,
		&"core_y_offset": UltraBodyFit.Rule.HIP,
		&"core_z_offset": UltraBodyFit.Rule.HEIGHT,
		&"left_foot_position": UltraBodyFit.Rule.HEIGHT,
		&"right_foot_position": UltraBodyFit.Rule.HEIGHT,
		&"left_hand_position": UltraBodyFit.Rule.HEIGHT,
		&"right_hand_position": UltraBodyFit.Rule.HEIGHT,
	}


## The drivers assigned to the channels.
func get_nested() -> Array[UltraDriverResource]:
	var nested: Array[UltraDriverResource] = []
	for channel_name in UltraAnimationChannels.NAMES:
		append_if_set(nested, get(channel_name) as UltraDriverResource)
	return nested


func _get_override(
	channel: UltraAnimationChannels.Channel, _context: UltraDriverContext
) -> UltraDriverResource:
	return get(UltraAnimationChannels.NAMES[channel]) as UltraDriverResource
