@tool
@icon("res://addons/ultraversal/icons/player.svg")
class_name UltraPlayer
extends CharacterBody3D
## The parkour player's body: the entity its states and abilities share (the thesis' appendix,
## Player; docs/DESIGN.md#appendix-player).
##
## It holds what every state reads and writes — velocity split into horizontal and vertical, the
## body's yaw and the look angle, the frame's movement input, the previous position — and the
## physics queries the states make, each [b]recorded[/b] for debug drawing and the replay:
## [method ray_cast], [method try_shape_cast], [method try_cast_motion], [method ray_cast_array]
## and [method floor_matrix]. The player never hits itself. It does no logic of its own: that is
## the job of its [UltraState]s, [UltraAbility]s and their helpers.
## [br][br]Directions follow Godot: forward is −Z, yaw is about +Y (positive turns left), and
## [member movement] is x = right, y = forward:
## [codeblock]
## player.movement = Input.get_vector(&"move_left", &"move_right", &"move_back", &"move_forward")
## player.velocity_h = player.movement_to_velocity() * speed   # relative to where the camera looks
## [/codeblock]
## The body (a [CharacterBody3D], usually an upright capsule) does not turn: the body's yaw is
## [member body_y_rotation], applied to [member model] when set.

## Emitted for every cast the player makes (when [member record_casts] is on).
signal cast_recorded(record: UltraCastRecord)
## Emitted late in every physics frame with the frame's casts, just before they are cleared.
signal frame_casts_finished(records: Array[UltraCastRecord])
## Emitted when the model publishes new body-part transforms ([method set_body_slots]).
signal body_slots_updated(slots: Dictionary)

const UltraEntity := preload("res://addons/ultraversal/state_machine/ultra_entity.gd")
const UltraFloorMatrix := preload("res://addons/ultraversal/casts/ultra_floor_matrix.gd")
const UltraRayArrayResult := preload("res://addons/ultraversal/casts/ultra_ray_array_result.gd")

## Physics priority of the node that closes the frame's cast list: after the StateMachine applied
## queued switches (its priority is [code]1 << 30[/code]) and after code that reads the frame late.
const CAST_CLEAR_PRIORITY := (1 << 30) + 100

@export_group("Physics")
## The layers that count as solid ground for the player's casts (world: layer 1).
@export_flags_3d_physics var solid_ground_mask := 1

@export_group("Parts")
## The visible body (the mannequin). It turns with [member body_y_rotation] when
## [member rotate_model_with_body] is on.
@export var model: Node3D:
	set(value):
		model = value
		update_configuration_warnings()
## The area that detects interactable objects (ledges, ropes …); optional.
@export var interactable_trigger: Area3D
## The first-person camera; optional.
@export var camera: Camera3D:
	set(value):
		camera = value
		update_configuration_warnings()
## Whether setting [member body_y_rotation] also sets the model's Y rotation.
@export var rotate_model_with_body := true:
	set(value):
		rotate_model_with_body = value
		update_configuration_warnings()

@export_group("Body")
## Whether the player sizes itself for its model's rig when ready ([UltraBodyFit]): capsules,
## colliders, the feet's height, strides, ray heights, the reach band, the hang — measured from
## the rig's rest pose. The mannequin fits as identity (nothing changes).
@export var fit_to_rig := true

@export_group("Debug")
## Whether casts are recorded for debug drawing and the replay ([method get_frame_casts]).
@export var record_casts := true

## The velocity's horizontal part (x, z), in m/s.
var velocity_h: Vector2:
	get:
		return Vector2(velocity.x, velocity.z)
	set(value):
		velocity.x = value.x
		velocity.z = value.y
## The velocity's vertical part, in m/s (positive: up).
var velocity_v: float:
	get:
		return velocity.y
	set(value):
		velocity.y = value
## The body's yaw in radians (0 faces −Z; positive turns left).
var body_y_rotation := 0.0:
	set(value):
		body_y_rotation = value
		if rotate_model_with_body and model != null:
			model.rotation.y = value
## The direction the body faces: forward (−Z) turned by [member body_y_rotation].
var direction_vector: Vector3:
	get:
		return Vector3.FORWARD.rotated(Vector3.UP, body_y_rotation)
## The body's yaw as a rotation.
var direction_quaternion: Quaternion:
	get:
		return Quaternion(Vector3.UP, body_y_rotation)
## The body's frame: its yaw and its global position (x right, y up, −z forward of the body).
var body_transform: Transform3D:
	get:
		return Transform3D(Basis(Vector3.UP, body_y_rotation), global_position)
## Where the player looks, in radians: x = yaw (positive: left), y = pitch (positive: up).
var look_angle := Vector2.ZERO
## This frame's movement input, x = right, y = forward, length ≤ 1. Cleared at the start of
## every process frame: the input ability sets it again.
var movement := Vector2.ZERO
## The global position at the end of the previous physics frame (see RecordPlayerProperties).
var previous_position := Vector3.ZERO
## The velocity at the end of the previous physics frame (see RecordPlayerProperties).
var previous_velocity := Vector3.ZERO
## The body parts' transforms relative to the body, by slot ([method set_body_slots]).
var body_slots: Dictionary = {}
## The fit applied when ready ([member fit_to_rig]): the rig's measures, the factors and what
## changed; [code]null[/code] when the player was not fitted (off, or no [UltraPlayerModel]).
var body_fit: UltraBodyFit

var _frame_casts: Array[UltraCastRecord] = []
var _last_frame_casts: Array[UltraCastRecord] = []
var _frame_hooks: FrameHooks
var _ray_query: PhysicsRayQueryParameters3D
var _space: PhysicsDirectSpaceState3D


## Runs the player's per-frame chores without asking subclasses to call [code]super()[/code]:
## clears the movement input first in each process frame, closes the cast list last in each
## physics frame.
class FrameHooks:
	extends Node
	var player: UltraPlayer

	func _ready() -> void:
		process_priority = -(1 << 30)
		process_physics_priority = UltraPlayer.CAST_CLEAR_PRIORITY

	func _process(_delta: float) -> void:
		player.movement = Vector2.ZERO

	func _physics_process(_delta: float) -> void:
		player.finish_frame_casts()


func _init() -> void:
	# An entity before its children enter the tree: they look for it in their _enter_tree.
	UltraEntity.mark(self)


func _notification(what: int) -> void:
	if what == NOTIFICATION_EXIT_WORLD:
		# Another world (or none) next time: look the space up again.
		_space = null
	elif what == NOTIFICATION_CHILD_ORDER_CHANGED and Engine.is_editor_hint():
		update_configuration_warnings()


func _get_configuration_warnings() -> PackedStringArray:
	var warnings := PackedStringArray()
	if model == null and rotate_model_with_body:
		warnings.append(
			"Set Model (Parts) to the visible body: with none, nothing turns with the body's yaw."
		)
	if camera == null and not find_children("*", "Camera3D", true, false).is_empty():
		warnings.append("A Camera3D is under this player but Camera (Parts) is not set to it.")
	if not UltraEntity.has_below(self, UltraState):
		warnings.append(
			"No UltraState under this player: add its states (e.g. under a plain States node)."
		)
	return warnings


func _ready() -> void:
	if Engine.is_editor_hint():
		return
	previous_position = global_position
	previous_velocity = velocity
	if fit_to_rig:
		fit_body()
	_frame_hooks = FrameHooks.new()
	_frame_hooks.name = "FrameHooks"
	_frame_hooks.player = self
	add_child(_frame_hooks, false, Node.INTERNAL_MODE_BACK)


## Measures [member model]'s rig ([method UltraRigProportions.of_model]) and fits the player to
## it ([method UltraBodyFit.apply]); runs by itself when ready with [member fit_to_rig] on, before
## the first state is entered. Bad measures are reported ([signal StateMachine.error_reported])
## and nothing is changed. Returns the fit ([member body_fit]); [code]null[/code] without an
## [UltraPlayerModel]. Call it once: a second call fits the fitted values again.
func fit_body() -> UltraBodyFit:
	var rig_model := model as UltraPlayerModel
	if rig_model == null:
		return null
	body_fit = UltraBodyFit.of_model(rig_model)
	if not body_fit.is_valid():
		var message := "%s: no body fit, %s" % [get_path(), body_fit.error]
		var server := get_node_or_null(^"/root/StateMachine") as UltraComponent.StateMachineScript
		if server != null:
			server.report_error(self, message)
		else:
			push_error("[ultraversal] " + message)
		return body_fit
	body_fit.apply(self)
	return body_fit


#region Directions
## [param m] (movement input: x right, y forward) as a horizontal velocity direction (x, z) in
## the world, relative to the look yaw: [code]m.flip_y().rotated(−look_angle.x)[/code].
## [br]Forward input with look yaw 0 gives (0, −1): towards −Z.
func movement_to_velocity(m: Vector2 = movement) -> Vector2:
	return Vector2(m.x, -m.y).rotated(-look_angle.x)


## How much the input [param m] agrees with the current horizontal velocity: the normalised
## movement direction projected on the normalised velocity, in [−1, 1] (0 without input or
## velocity).
func movement_to_velocity_scalar(m: Vector2 = movement) -> float:
	var wished := movement_to_velocity(m)
	if wished.is_zero_approx() or velocity_h.is_zero_approx():
		return 0.0
	return wished.normalized().dot(velocity_h.normalized())


## [param offset] in the body's frame (x right, y up, −z forward) as a global position.
func local_offset_to_global_position(offset: Vector3) -> Vector3:
	return global_position + direction_quaternion * offset


## [param vector] turned by the body's yaw (body space → world directions).
func rotate_vector_with_body(vector: Vector3) -> Vector3:
	return direction_quaternion * vector


## A horizontal vector (x, z) as a [Vector3] with y = 0.
static func to_vector3(horizontal: Vector2, y: float = 0.0) -> Vector3:
	return Vector3(horizontal.x, y, horizontal.y)


#endregion


#region Body slots
## Publishes the body parts' transforms relative to the body ([code]slot → Transform3D[/code]);
## the model calls it after each skeleton update, the colliders follow them.
func set_body_slots(slots: Dictionary) -> void:
	body_slots = slots
	body_slots_updated.emit(slots)


#endregion


#region Casts
## Casts a ray from [param from] to [param to] (global) against [param mask]
## ([member solid_ground_mask] when −1), never hitting the player itself, and records it.
## [br][param hit_from_inside]: a ray starting inside a solid hits at once
## ([member UltraCastRecord.inside]). [param hit_intended] only decides the record's success.
func ray_cast(
	from: Vector3,
	to: Vector3,
	hit_from_inside: bool = false,
	hit_intended: bool = true,
	id: String = "",
	mask: int = -1
) -> UltraCastRecord:
	# One query object per player, reused (it excludes the player's own body). This runs for
	# every ray of every frame, so the record is filled in here rather than through
	# UltraCastRecord.ray().
	var query := _ray_query
	if query == null:
		query = PhysicsRayQueryParameters3D.create(from, to, solid_ground_mask, [get_rid()])
		_ray_query = query
	query.from = from
	query.to = to
	query.collision_mask = solid_ground_mask if mask < 0 else mask
	query.hit_from_inside = hit_from_inside
	if _space == null:
		_space = get_world_3d().direct_space_state
	var result := _space.intersect_ray(query)
	var record := UltraCastRecord.new()
	record.id = id
	record.from = from
	record.to = to
	record.hit_intended = hit_intended
	record.physics_frame = Engine.get_physics_frames()
	if not result.is_empty():
		record.hit = true
		record.point = result["position"]
		record.normal = result["normal"]
		record.collider = result["collider"]
		record.inside = hit_from_inside and record.normal.is_zero_approx()
	if record_casts:
		_frame_casts.append(record)
		if cast_recorded.has_connections():
			cast_recorded.emit(record)
	return record


## Tests whether [param shape] at [param shape_transform] (global) overlaps solid ground, and
## records it. [member UltraCastRecord.point] and [member UltraCastRecord.normal] tell the
## deepest contact.
func try_shape_cast(
	shape_transform: Transform3D,
	shape: Shape3D,
	hit_intended: bool = true,
	id: String = "",
	mask: int = -1
) -> UltraCastRecord:
	var query := _shape_query(shape_transform, shape, mask)
	var record := _shape_record(
		UltraCastRecord.Kind.SHAPE, id, shape_transform, shape, hit_intended
	)
	record.hit = _overlaps(query)
	if record.hit:
		_read_rest_info(record, query)
	_record(record)
	return record


## Sweeps [param shape] from [param shape_transform] (global) along [param motion] and records
## it: a hit when something is in the way ([member UltraCastRecord.safe_fraction] < 1).
## [br][param intersect_first]: first test the start for overlap, so a shape that starts inside
## something counts as hit at fraction 0 (a plain motion cast may ignore what it starts in).
func try_cast_motion(
	shape_transform: Transform3D,
	motion: Vector3,
	shape: Shape3D,
	hit_intended: bool = true,
	id: String = "",
	intersect_first: bool = false,
	mask: int = -1
) -> UltraCastRecord:
	var query := _shape_query(shape_transform, shape, mask)
	var record := _shape_record(
		UltraCastRecord.Kind.MOTION, id, shape_transform, shape, hit_intended
	)
	record.motion = motion
	if intersect_first and _overlaps(query):
		record.hit = true
		record.safe_fraction = 0.0
		record.unsafe_fraction = 0.0
		_read_rest_info(record, query)
	else:
		query.motion = motion
		var fractions := get_world_3d().direct_space_state.cast_motion(query)
		if fractions.size() == 2 and fractions[1] < 1.0:
			record.hit = true
			record.safe_fraction = fractions[0]
			record.unsafe_fraction = fractions[1]
			query.motion = Vector3.ZERO
			query.transform = shape_transform.translated(motion * fractions[1])
			_read_rest_info(record, query)
	_record(record)
	return record


## Casts the grid of rays [param config] describes from the body's frame
## ([member body_transform]) and records every ray.
func ray_cast_array(config: UltraRayArrayConfig) -> UltraRayArrayResult:
	return ray_cast_array_at(config, body_transform)


## Casts the grid of rays [param config] describes from [param frame] (global) and records
## every ray.
func ray_cast_array_at(config: UltraRayArrayConfig, frame: Transform3D) -> UltraRayArrayResult:
	var result := UltraRayArrayResult.new()
	for local in config.local_rays():
		var ray := UltraRayArrayResult.Ray.new()
		ray.x_index = local.x_index
		ray.z_index = local.z_index
		ray.offset = local.offset
		ray.cast = ray_cast(
			frame * local.from,
			frame * local.to,
			config.hit_from_inside,
			config.hit_intended,
			config.ray_id(local.x_index, local.z_index)
		)
		result.rays.append(ray)
	return result


## The floor under the body's feet: 9 rays from [param from_y] to [param to_y] metres relative
## to the body, 8 of them on a circle of diameter [param stance_width] (see UltraFloorMatrix).
func floor_matrix(
	stance_width: float,
	from_y: float,
	to_y: float,
	max_floor_angle: float = UltraFloorMatrix.DEFAULT_MAX_FLOOR_ANGLE
) -> UltraFloorMatrix:
	return UltraFloorMatrix.cast(self, stance_width, from_y, to_y, max_floor_angle)


## The casts made so far in this physics frame (cleared late in the frame).
func get_frame_casts() -> Array[UltraCastRecord]:
	return _frame_casts.duplicate()


## The casts of the last finished physics frame.
func get_last_frame_casts() -> Array[UltraCastRecord]:
	return _last_frame_casts.duplicate()


## Closes the frame's cast list: emits [signal frame_casts_finished] and starts an empty one.
## Runs by itself late in every physics frame.
func finish_frame_casts() -> void:
	_last_frame_casts = _frame_casts
	_frame_casts = []
	if frame_casts_finished.has_connections():
		frame_casts_finished.emit(_last_frame_casts)


func _record(record: UltraCastRecord) -> void:
	if not record_casts:
		return
	_frame_casts.append(record)
	if cast_recorded.has_connections():
		cast_recorded.emit(record)


func _mask(mask: int) -> int:
	return solid_ground_mask if mask < 0 else mask


func _shape_query(
	shape_transform: Transform3D, shape: Shape3D, mask: int
) -> PhysicsShapeQueryParameters3D:
	var query := PhysicsShapeQueryParameters3D.new()
	query.shape = shape
	query.transform = shape_transform
	query.collision_mask = _mask(mask)
	query.exclude = [get_rid()]
	return query


func _shape_record(
	kind: UltraCastRecord.Kind,
	id: String,
	shape_transform: Transform3D,
	shape: Shape3D,
	hit_intended: bool
) -> UltraCastRecord:
	var record := UltraCastRecord.new()
	record.kind = kind
	record.id = id
	record.transform = shape_transform
	record.shape = shape
	record.hit_intended = hit_intended
	record.physics_frame = Engine.get_physics_frames()
	return record


func _overlaps(query: PhysicsShapeQueryParameters3D) -> bool:
	return not get_world_3d().direct_space_state.intersect_shape(query, 1).is_empty()


func _read_rest_info(record: UltraCastRecord, query: PhysicsShapeQueryParameters3D) -> void:
	var info := get_world_3d().direct_space_state.get_rest_info(query)
	if info.is_empty():
		return
	record.point = info["point"]
	record.normal = info["normal"]
	record.collider = instance_from_id(info["collider_id"] as int)
#endregion
