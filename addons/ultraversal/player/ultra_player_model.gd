@tool
@icon("res://addons/ultraversal/icons/player_model.svg")
class_name UltraPlayerModel
extends Node3D
## The player's body: a humanoid [Skeleton3D] posed by procedural animators, publishing the
## transform of every body part once per skeleton update.
##
## Owns the animators (children of the skeleton, run in tree order: torso, head, then the four
## limbs) and gathers their [member UltraModelAnimator.slot_transforms] on the skeleton's
## [signal Skeleton3D.skeleton_updated], when the final pose is known. Slots are
## [enum UltraModelAnimator.Slot] values; colliders and the replay read them from here.
## [codeblock]
## var head := model.get_slot_global_transform(UltraModelAnimator.Slot.HEAD)
## [/codeblock]
## [br]Every frame, before the skeleton's modification, it applies the entity's
## [UltraAnimationChannels] (what the states' [UltraAnimatorHelper]s drive) to the animators
## ([method apply_channels_now]): core offsets, tilt, lean, spine twist and curl to the torso, the
## global hand and foot positions to the limbs' targets, the knee and elbow spins to the limbs'
## [member UltraLimbAnimator.joint_spin_angle]; the torso's yaw comes from [member body_yaw] and
## the head's look from [member look_angle], both read from the owner body when it has them.
## A model with no channels (no entity above it, none assigned) leaves its animators alone, so
## they can be posed by hand or from the inspector.

## Emitted after every skeleton update, once [member slot_transforms] holds the new pose.
signal slots_updated

const UltraEntity := preload("res://addons/ultraversal/state_machine/ultra_entity.gd")

## The skeleton the animators pose.
@export var skeleton: Skeleton3D:
	set(value):
		_disconnect_skeleton()
		skeleton = value
		if is_inside_tree():
			_connect_skeleton()

@export_group("Animators")
## Poses the pelvis and spine.
@export var torso: UltraTorsoAnimator
## Turns the neck and head (and carries the first-person camera).
@export var head: UltraHeadAnimator
## The left arm's IK.
@export var left_arm: UltraLimbAnimator
## The right arm's IK.
@export var right_arm: UltraLimbAnimator
## The left leg's IK.
@export var left_leg: UltraLimbAnimator
## The right leg's IK.
@export var right_leg: UltraLimbAnimator
## Maps Godot's humanoid bone names (what the animators' bone exports name) to this skeleton's
## own: set on every animator above when it changes and when the model enters the tree (none:
## each animator keeps its own). [UltraBoneGuesser] makes one from a skeleton's names.
@export var bone_map: BoneMap:
	set(value):
		bone_map = value
		_share_bone_map(true)
		update_configuration_warnings()

@export_group("Animation Channels")
## Whether the channels are applied to the animators every frame (off: the animators keep what
## code or the inspector sets).
@export var apply_channels := true
## The node whose channels ([method UltraAnimationChannels.for_node]) are applied and whose
## body yaw and look angle are read; empty: the entity above the model (the nearest ancestor in
## the group [code]ultra_entity[/code]).
@export_node_path("Node") var channels_node: NodePath:
	set(value):
		channels_node = value
		_source_resolved = false
## Whether [member body_yaw] and [member look_angle] are read from the owner body every frame
## (its [code]body_y_rotation[/code] or else its global yaw; its [code]look_angle[/code] when it
## has one). Off: set them from code.
@export var read_owner_body := true
@export_group("")

## The channels to apply, set from code; takes precedence over [member channels_node] and the
## entity.
var channels: UltraAnimationChannels
## The body's yaw (radians, world). The torso turns by its difference to the model's own yaw,
## so a model that is a child of a turning body gets no extra yaw.
var body_yaw := 0.0
## Where the model looks relative to its body (x = yaw, y = pitch, radians): the head animator's
## [member UltraHeadAnimator.look_angle]. Read from the owner, it is the owner's look angle
## minus [member body_yaw].
var look_angle := Vector2.ZERO

## Every slot's transform in the skeleton's space, as of the last skeleton update
## (keys are [enum UltraModelAnimator.Slot] values).
var slot_transforms: Dictionary[int, Transform3D] = {}

var _connected_skeleton: Skeleton3D = null
var _source: Node = null
var _source_resolved := false
## The entity's channels the model listens to, and whether a helper drove them yet.
var _watched: UltraAnimationChannels = null
var _watched_driven := false


func _enter_tree() -> void:
	_source_resolved = false
	_connect_skeleton()
	_share_bone_map(false)


func _exit_tree() -> void:
	_source_resolved = false
	_source = null
	_disconnect_skeleton()


func _process(_delta: float) -> void:
	if (
		skeleton != null
		and (
			skeleton.modifier_callback_mode_process
			!= Skeleton3D.MODIFIER_CALLBACK_MODE_PROCESS_PHYSICS
		)
	):
		apply_channels_now()


func _physics_process(_delta: float) -> void:
	if (
		skeleton != null
		and (
			skeleton.modifier_callback_mode_process
			== Skeleton3D.MODIFIER_CALLBACK_MODE_PROCESS_PHYSICS
		)
	):
		apply_channels_now()


## The channels the model applies: [member channels] when set, else those of
## [member channels_node] or of the entity above the model; [code]null[/code] when there are
## none (a model on its own).
func get_channels() -> UltraAnimationChannels:
	if channels != null:
		return channels
	var source := _channels_source()
	return null if source == null else UltraAnimationChannels.for_node(source)


## Applies the channels, [member body_yaw] and [member look_angle] to the animators now (done
## every frame before the skeleton's modification: in [code]_process[/code], or in
## [code]_physics_process[/code] when the skeleton updates in physics). Does nothing in the
## editor, when [member apply_channels] is off or when there are no channels; the entity's
## channels count only once an animator helper drove them (before that they are all zeros,
## which would pull the hands and feet to the world's origin). Non-finite values
## never reach an animator: a NaN angle or offset counts as zero, a NaN position keeps the
## limb's previous target.
func apply_channels_now() -> void:
	if not apply_channels or Engine.is_editor_hint() or skeleton == null:
		return
	var values := get_channels()
	if values == null or (values != channels and not _is_driven(values)):
		return
	if read_owner_body:
		_read_owner_body()
	var model_yaw := yaw_of(skeleton.global_transform.basis)
	var core_yaw := UltraModelAnimator.finite_or(wrapf(body_yaw - model_yaw, -PI, PI))
	if torso != null:
		torso.core_x_offset = UltraModelAnimator.finite_or(values.core_x_offset)
		torso.core_y_offset = UltraModelAnimator.finite_or(values.core_y_offset)
		torso.core_z_offset = UltraModelAnimator.finite_or(values.core_z_offset)
		torso.core_yaw = core_yaw
		torso.core_tilt = UltraModelAnimator.finite_or(values.core_tilt)
		torso.core_lean = UltraModelAnimator.finite_or(values.core_lean)
		torso.spine_twist = UltraModelAnimator.finite_or(values.spine_twist)
		torso.spine_curl = UltraModelAnimator.finite_or(values.spine_curl)
	if head != null:
		head.look_angle = look_angle if look_angle.is_finite() else Vector2.ZERO
	# World → the skeleton's space in metres (the limbs' targets), whatever its scale.
	var to_skeleton := skeleton.global_transform.affine_inverse()
	var units := UltraModelAnimator.units_per_metre(skeleton)
	if units != 1.0:
		to_skeleton = to_skeleton.scaled(Vector3.ONE / units)
	if not to_skeleton.is_finite():
		return
	_apply_limb(left_arm, to_skeleton, values.left_hand_position, values.left_elbow_y_rotation)
	_apply_limb(right_arm, to_skeleton, values.right_hand_position, values.right_elbow_y_rotation)
	_apply_limb(left_leg, to_skeleton, values.left_foot_position, values.left_knee_y_rotation)
	_apply_limb(right_leg, to_skeleton, values.right_foot_position, values.right_knee_y_rotation)


## The yaw (radians, about UP) of [param basis]: the angle that turns −Z onto its forward.
static func yaw_of(basis: Basis) -> float:
	return atan2(basis.z.x, basis.z.z)


## Every animator of the model that is set, in update order.
func animators() -> Array[UltraModelAnimator]:
	var found: Array[UltraModelAnimator] = []
	for animator: UltraModelAnimator in [torso, head, left_arm, right_arm, left_leg, right_leg]:
		if animator != null:
			found.append(animator)
	return found


## The four limb animators that are set (left arm, right arm, left leg, right leg).
func limbs() -> Array[UltraLimbAnimator]:
	var found: Array[UltraLimbAnimator] = []
	for limb: UltraLimbAnimator in [left_arm, right_arm, left_leg, right_leg]:
		if limb != null:
			found.append(limb)
	return found


## [param slot]'s transform in world space (identity until the first update publishes it).
func get_slot_global_transform(slot: UltraModelAnimator.Slot) -> Transform3D:
	if skeleton == null or not slot_transforms.has(slot):
		return Transform3D.IDENTITY
	return skeleton.global_transform * slot_transforms[slot]


## Every published slot's transform relative to [param node] ([code]node.global_transform
## .affine_inverse() * get_slot_global_transform(slot)[/code]), written into [param into] (cleared
## first) and returned. Pass the same dictionary every frame to allocate nothing; the
## player publishes its body slots with it.
func get_slot_transforms_relative_to(node: Node3D, into: Dictionary = {}) -> Dictionary:
	into.clear()
	if skeleton == null:
		return into
	var to_node := node.global_transform.affine_inverse() * skeleton.global_transform
	for slot: int in slot_transforms:
		into[slot] = to_node * slot_transforms[slot]
	return into


## Gathers every animator's slots into [member slot_transforms] and emits
## [signal slots_updated]. Called on each skeleton update.
func publish_slots() -> void:
	_publish_from(torso)
	_publish_from(head)
	_publish_from(left_arm)
	_publish_from(right_arm)
	_publish_from(left_leg)
	_publish_from(right_leg)
	slots_updated.emit()


func _publish_from(animator: UltraModelAnimator) -> void:
	if animator != null:
		animator.publish_slots()
		slot_transforms.merge(animator.slot_transforms, true)


## Whether [param values] (the entity's channels) were driven since the model found them.
func _is_driven(values: UltraAnimationChannels) -> bool:
	if values != _watched:
		if _watched != null and _watched.updated.is_connected(_on_channels_updated):
			_watched.updated.disconnect(_on_channels_updated)
		_watched = values
		_watched_driven = false
		_watched.updated.connect(_on_channels_updated, CONNECT_ONE_SHOT)
	return _watched_driven


func _on_channels_updated() -> void:
	_watched_driven = true


func _apply_limb(
	limb: UltraLimbAnimator, to_skeleton: Transform3D, target: Vector3, spin: float
) -> void:
	if limb == null:
		return
	if target.is_finite():
		limb.target_position = to_skeleton * target
	limb.joint_spin_angle = UltraModelAnimator.finite_or(spin)


## The node whose channels and body the model reads (cached until the tree or the path changes).
func _channels_source() -> Node:
	if not _source_resolved or (_source != null and not is_instance_valid(_source)):
		_source_resolved = is_inside_tree()
		_source = null
		if not channels_node.is_empty():
			_source = get_node_or_null(channels_node)
		elif is_inside_tree():
			_source = UltraEntity.find_above(self)
	return _source


func _read_owner_body() -> void:
	var source := _channels_source()
	if source == null:
		return
	var player := source as UltraPlayer
	if player != null:
		# The same as below, typed (the usual owner).
		var player_yaw := player.body_y_rotation
		if not is_finite(player_yaw):
			player_yaw = yaw_of(player.global_transform.basis)
		if is_finite(player_yaw):
			body_yaw = player_yaw
		var player_look := player.look_angle
		look_angle = Vector2(wrapf(player_look.x - body_yaw, -PI, PI), player_look.y)
		return
	var yaw := NAN
	if &"body_y_rotation" in source:
		var own: Variant = source.get(&"body_y_rotation")
		if own is float:
			yaw = own
	if is_nan(yaw) and source is Node3D:
		yaw = yaw_of((source as Node3D).global_transform.basis)
	if is_finite(yaw):
		body_yaw = yaw
	if &"look_angle" in source:
		var look: Variant = source.get(&"look_angle")
		if look is Vector2:
			var world_look: Vector2 = look
			look_angle = Vector2(wrapf(world_look.x - body_yaw, -PI, PI), world_look.y)


## Gives [member bone_map] to every animator; [param even_none]: also when it is none.
func _share_bone_map(even_none: bool) -> void:
	if bone_map == null and not even_none:
		return
	for animator in animators():
		if animator.bone_map != bone_map:
			animator.bone_map = bone_map


func _connect_skeleton() -> void:
	if skeleton == null or _connected_skeleton == skeleton:
		return
	_disconnect_skeleton()
	skeleton.skeleton_updated.connect(publish_slots)
	_connected_skeleton = skeleton


func _disconnect_skeleton() -> void:
	if _connected_skeleton != null and is_instance_valid(_connected_skeleton):
		if _connected_skeleton.skeleton_updated.is_connected(publish_slots):
			_connected_skeleton.skeleton_updated.disconnect(publish_slots)
	_connected_skeleton = null


func _get_configuration_warnings() -> PackedStringArray:
	var warnings := PackedStringArray()
	if skeleton == null:
		warnings.append("Set Skeleton to the Skeleton3D the animators pose.")
	if animators().is_empty():
		warnings.append("No animator is set: the model will stay in its rest pose.")
	if bone_map != null and not bone_map.profile is SkeletonProfileHumanoid:
		warnings.append(
			"Bone Map: give it a SkeletonProfileHumanoid profile (the animators name its bones)."
		)
	return warnings
