@tool
class_name UltraAnimationChannels
extends RefCounted
## The values of every driven animation channel of one model: what the animator helpers write
## and the model's animators (torso, limbs) read.
##
## One object per entity, shared by the animator helpers of all its states, so a state that
## enters continues from the pose the previous one left. The model that owns the animators
## declares it ([code]var animation_channels := UltraAnimationChannels.new()[/code]) or takes the
## entity's with [method for_node]; it reads the typed fields every frame or on [signal updated].
## [codeblock]
## var channels := UltraAnimationChannels.for_node(player)
## torso.core_y_offset = channels.core_y_offset
## limbs.left_foot_target = channels.left_foot_position
## [/codeblock]
## Angles are radians; positions are global (the states author them in body space through
## [UltraVector3LocalSpaceTransformer]); offsets are metres.

## Emitted once the frame's values are written (once per physics frame): an animator helper emits
## it after driving every channel; code that writes the channels itself emits it too. A model
## applies an entity's channels only after the first time (before, they are all zeros).
signal updated

## The driven channels, in the order the helper drives them.
enum Channel {
	CORE_X_OFFSET,  ## Core (pelvis) offset to the side, metres (float).
	CORE_Y_OFFSET,  ## Core offset up, metres, on top of the model's default height (float).
	CORE_Z_OFFSET,  ## Core offset backwards, metres (float).
	CORE_TILT,  ## Core rotation about X, forward/back, radians (float).
	CORE_LEAN,  ## Core rotation about Z, sideways, radians (float).
	SPINE_TWIST,  ## Spine rotation about Y, radians (float).
	SPINE_CURL,  ## Spine rotation about X, radians (float).
	LEFT_FOOT_POSITION,  ## Left foot IK target, global position (Vector3).
	RIGHT_FOOT_POSITION,  ## Right foot IK target, global position (Vector3).
	LEFT_KNEE_Y_ROTATION,  ## Left knee spin about the limb, radians (float).
	RIGHT_KNEE_Y_ROTATION,  ## Right knee spin about the limb, radians (float).
	LEFT_HAND_POSITION,  ## Left hand IK target, global position (Vector3).
	RIGHT_HAND_POSITION,  ## Right hand IK target, global position (Vector3).
	LEFT_ELBOW_Y_ROTATION,  ## Left elbow spin about the limb, radians (float).
	RIGHT_ELBOW_Y_ROTATION,  ## Right elbow spin about the limb, radians (float).
}

## The property name of every [enum Channel], in the enum's order.
const NAMES: Array[StringName] = [
	&"core_x_offset",
	&"core_y_offset",
	&"core_z_offset",
	&"core_tilt",
	&"core_lean",
	&"spine_twist",
	&"spine_curl",
	&"left_foot_position",
	&"right_foot_position",
	&"left_knee_y_rotation",
	&"right_knee_y_rotation",
	&"left_hand_position",
	&"right_hand_position",
	&"left_elbow_y_rotation",
	&"right_elbow_y_rotation",
]
## Metadata key under which [method for_node] keeps a node's channels when it has no
## [code]animation_channels[/code] property.
const META := &"ultra_animation_channels"
## The property [method for_node] looks for first.
const PROPERTY := &"animation_channels"

## Core offset to the side (metres).
var core_x_offset := 0.0
## Core offset up (metres), added to the model's default core height.
var core_y_offset := 0.0
## Core offset backwards (metres).
var core_z_offset := 0.0
## Core tilt about X, forward/back (radians).
var core_tilt := 0.0
## Core lean about Z, sideways (radians).
var core_lean := 0.0
## Spine twist about Y (radians), spread over the spine bones.
var spine_twist := 0.0
## Spine curl about X (radians), spread over the spine bones.
var spine_curl := 0.0
## Left foot IK target (global position).
var left_foot_position := Vector3.ZERO
## Right foot IK target (global position).
var right_foot_position := Vector3.ZERO
## Left knee spin about the hip → foot line (radians).
var left_knee_y_rotation := 0.0
## Right knee spin about the hip → foot line (radians).
var right_knee_y_rotation := 0.0
## Left hand IK target (global position).
var left_hand_position := Vector3.ZERO
## Right hand IK target (global position).
var right_hand_position := Vector3.ZERO
## Left elbow spin about the shoulder → hand line (radians).
var left_elbow_y_rotation := 0.0
## Right elbow spin about the shoulder → hand line (radians).
var right_elbow_y_rotation := 0.0


## Whether [param channel] holds a [Vector3] (positions) rather than a float.
static func is_vector3(channel: Channel) -> bool:
	return (
		channel == Channel.LEFT_FOOT_POSITION
		or channel == Channel.RIGHT_FOOT_POSITION
		or channel == Channel.LEFT_HAND_POSITION
		or channel == Channel.RIGHT_HAND_POSITION
	)


## The property name of [param channel].
static func name_of(channel: Channel) -> StringName:
	return NAMES[channel]


## The channels of [param node]: its [code]animation_channels[/code] property when it has one,
## else an object kept in its metadata (created on first use), so every caller shares one.
static func for_node(node: Object) -> UltraAnimationChannels:
	if node == null:
		return null
	if PROPERTY in node:
		var own := node.get(PROPERTY) as UltraAnimationChannels
		if own != null:
			return own
	if not node.has_meta(META):
		node.set_meta(META, UltraAnimationChannels.new())
	return node.get_meta(META) as UltraAnimationChannels


## The value of [param channel] (a float or a [Vector3]).
func get_value(channel: Channel) -> Variant:
	return get(NAMES[channel])


## Sets [param channel] to [param value] (a float or a [Vector3]).
func set_value(channel: Channel, value: Variant) -> void:
	set(NAMES[channel], value)


## Copies every channel of [param other].
func copy_from(other: UltraAnimationChannels) -> void:
	for channel_name in NAMES:
		set(channel_name, other.get(channel_name))


## The channels as a dictionary, name → value (for the replay and debug overlay).
func to_dictionary() -> Dictionary:
	var values := {}
	for channel_name in NAMES:
		values[channel_name] = get(channel_name)
	return values
