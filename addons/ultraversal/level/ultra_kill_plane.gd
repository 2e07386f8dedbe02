@tool
class_name UltraKillPlane
extends Node3D
## A height below which a body is put back on the level: at its last checkpoint, or its spawn.
##
## Place it under the level's lowest floor; its global y is the plane (its x, z and rotation do
## not matter: the plane is infinite and level). Every physics frame, after the states ran and
## the StateMachine applied its switches, each watched body that is below the plane (for longer
## than [member grace_time]) is put back:
## [br]- at [member checkpoint] if one was set ([method set_checkpoint]), else at [member spawn],
## else where the body was when the plane first saw it — facing that node's −Z;
## [br]- its velocity cleared ([code]velocity[/code] of a [CharacterBody3D],
## [code]linear_velocity[/code] of a [RigidBody3D]), an [UltraPlayer]'s look and body rotation
## turned along the spawn and its [code]previous_position[/code] moved too;
## [br]- an entity's state reset to [member reset_state] (default: the state it started in);
## [br]- an event recorded into its replay recorders (the timeline shows it as a marker);
## [br]then [signal respawned] is emitted: a level resets its run timer there.
## [codeblock]
## var plane := UltraKillPlane.new()
## plane.position.y = -10.0
## plane.spawn = $Spawn
## plane.respawned.connect(func(body, fell_at): print(body.name, " fell at ", fell_at))
## add_child(plane)
## [/codeblock]

## Emitted after [param body] was put back; [param fell_at] is where it was below the plane.
signal respawned(body: Node3D, fell_at: Vector3)

const UltraEntity := preload("res://addons/ultraversal/state_machine/ultra_entity.gd")

## The replay event's prefix (the timeline marks frames whose events start with it).
const EVENT_PREFIX := "respawn"
## Physics priority: after the StateMachine's queued switches, before the replay recorders.
const PHYSICS_PRIORITY := UltraReplayRecorder.PHYSICS_PRIORITY - 5

## The body watched; empty: every [Node3D] entity (group [code]ultra_entity[/code]) that is a
## [PhysicsBody3D].
@export var body: PhysicsBody3D:
	set(value):
		body = value
		update_configuration_warnings()
## Where a fallen body goes when no checkpoint is set (its −Z is the facing); empty: where each
## body was when the plane first saw it.
@export var spawn: Node3D:
	set(value):
		spawn = value
		update_configuration_warnings()
## The state an entity is reset to; empty: the state it started in (the StateMachine's initial
## state, e.g. the player's Default).
@export var reset_state: UltraState:
	set(value):
		reset_state = value
		update_configuration_warnings()
## How long a body may stay below the plane before it is put back, seconds (0: at once).
@export_range(0.0, 5.0, 0.05, "or_greater", "suffix:s") var grace_time := 0.0
## Whether the kill plane acts (turn off to let bodies fall freely).
@export var active := true

## The last checkpoint (overrides [member spawn]); set with [method set_checkpoint].
var checkpoint: Node3D
## How many times a body was put back since the level started.
var respawn_count := 0

## Instance id → the body's transform when the plane first saw it (for an unset spawn).
var _first_seen: Dictionary[int, Transform3D] = {}
## Instance id → seconds spent below the plane.
var _below_for: Dictionary[int, float] = {}
var _server: UltraComponent.StateMachineScript


func _ready() -> void:
	process_physics_priority = PHYSICS_PRIORITY
	if Engine.is_editor_hint():
		set_physics_process(false)
		return
	_server = get_node_or_null(^"/root/StateMachine") as UltraComponent.StateMachineScript


func _physics_process(delta: float) -> void:
	if not active:
		return
	var height := global_position.y
	for watched in watched_bodies():
		var id := watched.get_instance_id()
		if not _first_seen.has(id):
			var seen := watched.global_transform
			if watched is UltraPlayer:  # the body does not turn, its model does
				seen.basis = Basis(Vector3.UP, (watched as UltraPlayer).body_y_rotation)
			_first_seen[id] = seen
			watched.tree_exiting.connect(_forget.bind(id), CONNECT_ONE_SHOT)
		if watched.global_position.y >= height:
			_below_for.erase(id)
			continue
		var below: float = _below_for.get(id, 0.0) + delta
		if below <= grace_time:
			_below_for[id] = below
			continue
		_below_for.erase(id)
		respawn(watched)


## The bodies watched now: [member body], or every [PhysicsBody3D] entity in the tree.
func watched_bodies() -> Array[PhysicsBody3D]:
	var bodies: Array[PhysicsBody3D] = []
	if body != null:
		if body.is_inside_tree():
			bodies.append(body)
		return bodies
	for node in get_tree().get_nodes_in_group(UltraEntity.GROUP):
		var physics_body := node as PhysicsBody3D
		if physics_body != null:
			bodies.append(physics_body)
	return bodies


## Makes [param node] the checkpoint fallen bodies go back to ([code]null[/code]: back to
## [member spawn]).
func set_checkpoint(node: Node3D) -> void:
	checkpoint = node


## Where [param for_body] goes back to: the checkpoint's, the spawn's or its first transform.
func respawn_transform(for_body: Node3D) -> Transform3D:
	var target := checkpoint if is_instance_valid(checkpoint) else spawn
	if target != null and target.is_inside_tree():
		return target.global_transform
	var id := for_body.get_instance_id()
	return _first_seen.get(id, for_body.global_transform) as Transform3D


## Puts [param fallen] back now (see the class description); returns where it went.
func respawn(fallen: Node3D) -> Vector3:
	if fallen == null or not fallen.is_inside_tree():
		push_error("[ultraversal] UltraKillPlane.respawn: no body in the tree")
		return Vector3.ZERO
	var fell_at := fallen.global_position
	var where := respawn_transform(fallen)
	var yaw := where.basis.get_euler().y
	fallen.global_position = where.origin
	var character := fallen as CharacterBody3D
	if character != null:
		character.velocity = Vector3.ZERO
	var rigid := fallen as RigidBody3D
	if rigid != null:
		rigid.linear_velocity = Vector3.ZERO
		rigid.angular_velocity = Vector3.ZERO
	var player := fallen as UltraPlayer
	if player != null:
		player.previous_position = where.origin
		player.previous_velocity = Vector3.ZERO
		player.look_angle = Vector2(yaw, 0.0)
		player.body_y_rotation = yaw
		player.movement = Vector2.ZERO
	_reset_state(fallen)
	respawn_count += 1
	var event := (
		"%s: fell below y %.1f at (%.1f, %.1f, %.1f), back at %s"
		% [EVENT_PREFIX, global_position.y, fell_at.x, fell_at.y, fell_at.z, _target_name()]
	)
	UltraReplayRecorder.add_event_for(fallen, event)
	respawned.emit(fallen, fell_at)
	return where.origin


func _reset_state(entity: Node) -> void:
	if _server == null or not _server.has_entity(entity):
		return
	var target := reset_state
	if target == null:
		var states := _server.get_states(entity)
		for state in states:
			if state.initial_state:
				target = state
				break
		if target == null and not states.is_empty():
			target = states[0]
	if target != null and target != _server.get_current_state(entity):
		_server.switch_state(entity, target, self)


func _target_name() -> String:
	if is_instance_valid(checkpoint):
		return "checkpoint %s" % checkpoint.name
	if spawn != null:
		return "spawn %s" % spawn.name
	return "its start"


func _forget(id: int) -> void:
	_first_seen.erase(id)
	_below_for.erase(id)


func _get_configuration_warnings() -> PackedStringArray:
	var warnings := PackedStringArray()
	if spawn != null and spawn.is_inside_tree() and is_inside_tree():
		if spawn.global_position.y <= global_position.y:
			warnings.append(
				"The spawn is at or below the kill plane: a body put back there falls again."
			)
	if reset_state != null and body != null and UltraEntity.find_above(reset_state) != body:
		warnings.append("reset_state is not a state of the watched body.")
	if body != null and not UltraEntity.is_entity(body) and reset_state != null:
		warnings.append("The body is not an entity (group ultra_entity): its state is not reset.")
	return warnings
