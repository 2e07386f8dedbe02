@tool
@icon("res://addons/ultraversal/icons/replay.svg")
class_name UltraReplayRecorder
extends Node
## Records an entity every physics frame into a ring buffer — the debug replay — and saves it.
##
## Add it to a scene, point [member entity] at the body (and [member skeleton] at its model's
## skeleton for playback). From the start of the game it keeps the last [member capacity] frames
## (30 s at 60 Hz); [code]debug_replay_save[/code] (F6) writes them to
## [member replay_directory]. Each frame is taken at the very end of the physics frame, after
## every state and ability ran and the StateMachine applied its queued switch.
## [br][br]Debug data comes from what the entity offers, duck-typed: the StateMachine's state and
## abilities, [code]velocity[/code], [code]look_angle[/code], [code]movement[/code],
## [code]body_y_rotation[/code], [code]get_frame_casts()[/code] (objects with
## [code]to_plain()[/code] or [code]to_dictionary()[/code]), and the active state's
## [code]get_debug_text()[/code] and [code]get_debug_shapes()[/code].

## Emitted after each recorded frame.
signal frame_recorded(frame: UltraReplayFrame)
## Emitted after the replay was saved.
signal replay_saved(path: String)

const UltraErrorLog := preload("res://addons/ultraversal/replay/ultra_error_log.gd")
const UltraReplay := preload("res://addons/ultraversal/replay/ultra_replay.gd")
const UltraReplayData := preload("res://addons/ultraversal/replay/ultra_replay_data.gd")
const UltraReplayFile := preload("res://addons/ultraversal/replay/ultra_replay_file.gd")
const UltraReplayFrame := preload("res://addons/ultraversal/replay/ultra_replay_frame.gd")
const UltraTimelineModel := preload("res://addons/ultraversal/replay/ultra_timeline_model.gd")

## Physics priority: after every node and after the StateMachine's queued switches.
const PHYSICS_PRIORITY := (1 << 30) + 10
## The group every recorder in the tree is in (see [method add_event_for]).
const GROUP := &"ultra_replay_recorder"
## The most events kept for one frame (more in one frame are dropped).
const MAX_EVENTS := 16

# The held actions of the physics frame _held_frame (shared by every recorder; read, never changed).
static var _held: Array = []
static var _held_frame := -1
static var _held_action_count := -1

## The body recorded.
@export var entity: Node3D:
	set(value):
		entity = value
		update_configuration_warnings()
## The model's skeleton whose poses are recorded for playback (optional).
@export var skeleton: Skeleton3D
## The camera recorded for the POV playback camera (default: the viewport's camera).
@export var camera: Camera3D
## Frames kept: the last 1800 are 30 s at 60 Hz. 0 keeps everything (memory grows).
@export_range(0, 36000, 1, "or_greater") var capacity := 1800:
	set(value):
		capacity = value
		replay.capacity = value
## Whether frames are being recorded.
@export var recording := true
## Whether debug data (state, input, casts, errors) is recorded besides the model data.
@export var record_debug := true
## Where [method save_replay] writes files.
@export var replay_directory := "user://replays"

## The frames recorded (a ring buffer of [member capacity] frames).
var replay := UltraReplay.new()

## Whether frames are streamed to the editor's timeline (the editor turns it on when it runs the
## game with the dock).
var live_streaming := false

var _latest_poses: Array[Transform3D] = []
var _owns_capture := false
var _server: UltraComponent.StateMachineScript
var _errors: UltraErrorLog
var _actions: Array[StringName] = []
var _shape_descriptions: Dictionary = {}
var _abilities: Array = []
var _abilities_version := -2
var _abilities_entity: Node
var _last_switch: UltraStateSwitch
var _last_initiator := ""
var _events := PackedStringArray()


func _get_configuration_warnings() -> PackedStringArray:
	var warnings := PackedStringArray()
	if entity == null:
		warnings.append("Set Entity: the body recorded (the player).")
	return warnings


func _ready() -> void:
	if Engine.is_editor_hint():
		return
	add_to_group(GROUP)
	process_physics_priority = PHYSICS_PRIORITY
	replay.capacity = capacity
	replay.frame_rate = Engine.physics_ticks_per_second
	_server = get_node_or_null(^"/root/StateMachine") as UltraComponent.StateMachineScript
	_errors = UltraErrorLog.install()
	for action in InputMap.get_actions():
		if not String(action).begins_with("ui_"):
			_actions.append(action)
	if skeleton != null:
		for i in skeleton.get_bone_count():
			replay.bone_names.append(skeleton.get_bone_name(i))
		skeleton.skeleton_updated.connect(_on_skeleton_updated)
		_on_skeleton_updated()
	if EngineDebugger.is_active() and not EngineDebugger.has_capture("ultraversal"):
		EngineDebugger.register_message_capture("ultraversal", _on_editor_message)
		_owns_capture = true
		# The editor's first "live" may have come before this capture existed (the game connects
		# to the debugger before its scene is ready): ask for it again.
		EngineDebugger.send_message("ultraversal:hello", [])


func _exit_tree() -> void:
	if _owns_capture and EngineDebugger.has_capture("ultraversal"):
		EngineDebugger.unregister_message_capture("ultraversal")
		_owns_capture = false


func _physics_process(_delta: float) -> void:
	if Engine.is_editor_hint():
		return
	if recording and is_instance_valid(entity):
		record_frame()


func _unhandled_input(event: InputEvent) -> void:
	if Engine.is_editor_hint():
		return
	if event.is_action_pressed(UltraInputActions.DEBUG_REPLAY_SAVE):
		save_replay()


## Records one frame now (called every physics frame while [member recording]).
func record_frame() -> UltraReplayFrame:
	var frame := UltraReplayFrame.new()
	frame.position = entity.global_position
	frame.model_transform = (
		skeleton.global_transform if skeleton != null else entity.global_transform
	)
	if skeleton != null:
		frame.has_model = true
		frame.bone_poses = _latest_poses.duplicate()
	var view := camera if camera != null else get_viewport().get_camera_3d()
	if view != null:
		frame.camera_transform = view.global_transform
		frame.camera_fov = view.fov
	if record_debug:
		frame.player = _player_data()
		frame.game = _game_data()
		# The casts stay objects until the frame is read (most frames never are).
		var player := entity as UltraPlayer
		if player != null:
			frame.defer_casts(player.get_frame_casts())
	replay.push_frame(frame)
	frame_recorded.emit(frame)
	# Every other frame is enough for the timeline and keeps the debugger's queue small.
	if live_streaming and record_debug and Engine.get_physics_frames() % 2 == 0:
		if EngineDebugger.is_active():
			EngineDebugger.send_message("ultraversal:frame", live_message(frame))
	return frame


## Records [param text] as an event of the next frame recorded (the timeline marks it), e.g. a
## respawn by an [UltraKillPlane].
func add_event(text: String) -> void:
	if _events.size() < MAX_EVENTS:
		_events.append(text)


## Adds the event [param text] to every recorder in the tree that records [param recorded];
## returns how many took it.
static func add_event_for(recorded: Node, text: String) -> int:
	if recorded == null or not recorded.is_inside_tree():
		return 0
	var count := 0
	for node in recorded.get_tree().get_nodes_in_group(GROUP):
		var recorder := node as UltraReplayRecorder
		if recorder != null and recorder.entity == recorded:
			recorder.add_event(text)
			count += 1
	return count


## The compact form of [param frame] the editor's timeline receives: physics frame, position,
## state, abilities, held actions, errors, events.
static func live_message(frame: UltraReplayFrame) -> Array:
	return [
		frame.game.get("physics_frame", 0),
		UltraReplayFrame.plain(frame.position),
		frame.player_value(UltraTimelineModel.STATE_KEY, ""),
		frame.player_value(UltraTimelineModel.ABILITIES_KEY, []),
		frame.game.get(UltraTimelineModel.ACTIONS_KEY, []),
		frame.game.get(UltraTimelineModel.ERRORS_KEY, []),
		frame.game.get(UltraTimelineModel.EVENTS_KEY, []),
	]


## The frame a [method live_message] describes, or [code]null[/code] if it is malformed (its
## position not three finite numbers; a message of six values, without the events, is read
## too). Names of other types are read as text (UltraReplayData).
static func frame_from_live_message(data: Array) -> UltraReplayFrame:
	if data.size() < 6 or data.size() > 7:
		return null
	var position := UltraReplayData.vector3(data[1], Vector3.INF)
	if not position.is_finite():
		return null
	var frame := UltraReplayFrame.new()
	frame.position = position
	frame.player = {
		"position": data[1],
		UltraTimelineModel.STATE_KEY: UltraReplayData.text(data[2]),
		UltraTimelineModel.ABILITIES_KEY: Array(UltraReplayData.names(data[3])),
	}
	frame.game = {
		"physics_frame": UltraReplayData.number(data[0]) as int,
		UltraTimelineModel.ACTIONS_KEY: Array(UltraReplayData.names(data[4])),
		UltraTimelineModel.ERRORS_KEY:
		Array(UltraReplayData.names(data[5], UltraTimelineModel.MESSAGE_CHARS)),
	}
	if data.size() == 7:
		var events := Array(UltraReplayData.names(data[6], UltraTimelineModel.MESSAGE_CHARS))
		if not events.is_empty():
			frame.game[UltraTimelineModel.EVENTS_KEY] = events
	return frame


## Writes the recorded frames to [param path] (default: a timestamped file in
## [member replay_directory]); returns the path, or "" on failure (an error is logged).
func save_replay(path: String = "") -> String:
	if path.is_empty():
		var stamp := Time.get_datetime_string_from_system(false, true).replace(":", "-")
		path = replay_directory.path_join("replay_%s.%s" % [stamp, UltraReplayFile.EXTENSION])
	var snapshot := replay.snapshot()
	snapshot.metadata = {
		"scene": str(get_tree().current_scene.scene_file_path) if get_tree().current_scene else "",
		"entity": String(entity.name) if entity != null else "",
		"saved": Time.get_datetime_string_from_system(),
	}
	var error := UltraReplayFile.save(snapshot, path)
	if error != OK:
		push_error("[ultraversal] saving the replay to %s failed: %s" % [path, error_string(error)])
		return ""
	replay_saved.emit(path)
	return path


func _player_data() -> Dictionary:
	# Runs every physics frame: vectors become arrays directly (UltraReplayFrame.plain() is the
	# general converter), and the ability names are rebuilt only when the abilities change.
	var at := entity.global_position
	var data := {"position": [at.x, at.y, at.z]}
	var body := entity as CharacterBody3D
	if body != null:
		var velocity := body.velocity
		data["velocity"] = [velocity.x, velocity.y, velocity.z]
		data["on_floor"] = body.is_on_floor()
	var player := entity as UltraPlayer
	if player != null:
		data["look_angle"] = [player.look_angle.x, player.look_angle.y]
		data["movement"] = [player.movement.x, player.movement.y]
		data["body_y_rotation"] = player.body_y_rotation
	else:
		for property: String in ["look_angle", "movement", "body_y_rotation"]:
			if property in entity:
				data[property] = UltraReplayFrame.plain(entity.get(property))
	var state: UltraState = null
	if _server != null and _server.has_entity(entity):
		state = _server.get_current_state(entity)
		data[UltraTimelineModel.STATE_KEY] = "" if state == null else String(state.name)
		data[UltraTimelineModel.ABILITIES_KEY] = _ability_names()
		var last := _server.get_last_switch(entity)
		if last != _last_switch:
			_last_switch = last
			_last_initiator = "" if last == null else last.initiator_name()
		data["switch_initiator"] = _last_initiator
		if state != null and state.has_method("get_debug_text"):
			# Lines of text are plain already (a fresh array every call).
			var lines: Variant = state.call("get_debug_text")
			data["state_text"] = lines if lines is Array[String] else UltraReplayFrame.plain(lines)
	if player == null and entity.has_method("get_frame_casts"):
		var casts: Array = []
		for cast: Variant in entity.call("get_frame_casts") as Array:
			casts.append(UltraReplayFrame.plain_cast(cast))
		data["casts"] = casts
	if state != null and state.has_method("get_debug_shapes"):
		data["extra_shapes"] = UltraReplayFrame.plain(state.call("get_debug_shapes"))
	var channels := _channels()
	if channels != null:
		var left_hand := channels.left_hand_position
		var right_hand := channels.right_hand_position
		var left_foot := channels.left_foot_position
		var right_foot := channels.right_foot_position
		data["limb_targets"] = {
			"left_hand": [left_hand.x, left_hand.y, left_hand.z],
			"right_hand": [right_hand.x, right_hand.y, right_hand.z],
			"left_foot": [left_foot.x, left_foot.y, left_foot.z],
			"right_foot": [right_foot.x, right_foot.y, right_foot.z],
		}
	var body_object := entity as CollisionObject3D
	if body_object != null:
		data["colliders"] = _colliders(body_object)
	return data


## The names of the entity's enabled abilities, shared by the frames until they may have
## changed ([method UltraComponent.StateMachineScript.get_abilities_version]; a recorded frame's
## data is read, never modified).
func _ability_names() -> Array:
	var version := _server.get_abilities_version(entity)
	if version == _abilities_version and entity == _abilities_entity:
		return _abilities
	var names: Array = []
	for ability in _server.get_enabled_abilities(entity):
		names.append(String(ability.name))
	_abilities = names
	_abilities_version = version
	_abilities_entity = entity
	return names


## Every enabled shape of [param body], in global space, as plain data.
func _colliders(body: CollisionObject3D) -> Array:
	var shapes: Array = []
	var body_transform := body.global_transform
	for owner_id in body.get_shape_owners():
		if body.is_shape_owner_disabled(owner_id):
			continue
		var where := UltraReplayFrame.plain_transform(
			body_transform * body.shape_owner_get_transform(owner_id)
		)
		for i in body.shape_owner_get_shape_count(owner_id):
			var shape := body.shape_owner_get_shape(owner_id, i)
			shapes.append({"transform": where, "shape": _describe(shape)})
	return shapes


## [param shape]'s plain description, remembered between frames until the shape changes.
## Frames share it: a recorded frame's data is read, never modified.
func _describe(shape: Shape3D) -> Variant:
	if shape == null:
		return UltraReplayFrame.plain(UltraCastRecord.describe_shape(shape))
	var id := shape.get_instance_id()
	var known: Variant = _shape_descriptions.get(id)
	if known == null:
		known = UltraReplayFrame.plain(UltraCastRecord.describe_shape(shape))
		_shape_descriptions[id] = known
		shape.changed.connect(_forget_shape.bind(id), CONNECT_ONE_SHOT)
	return known


func _forget_shape(id: int) -> void:
	_shape_descriptions.erase(id)


func _channels() -> UltraAnimationChannels:
	if UltraAnimationChannels.PROPERTY in entity:
		return entity.get(UltraAnimationChannels.PROPERTY) as UltraAnimationChannels
	if entity.has_meta(UltraAnimationChannels.META):
		return entity.get_meta(UltraAnimationChannels.META) as UltraAnimationChannels
	return null


func _game_data() -> Dictionary:
	# The input is the same for every recorder of a physics frame: looked up once per frame.
	var physics_frame := Engine.get_physics_frames()
	if physics_frame != _held_frame or _actions.size() != _held_action_count:
		_held_frame = physics_frame
		_held_action_count = _actions.size()
		_held = []
		for action in _actions:
			if Input.is_action_pressed(action):
				_held.append(String(action))
	var held := _held
	var data := {
		"fps": Engine.get_frames_per_second(),
		"physics_frame": physics_frame,
		"ticks_usec": Time.get_ticks_usec(),
		UltraTimelineModel.ACTIONS_KEY: held,
		UltraTimelineModel.ERRORS_KEY: Array(_errors.drain()),
	}
	if not _events.is_empty():
		data[UltraTimelineModel.EVENTS_KEY] = Array(_events)
		_events = PackedStringArray()
	return data


func _on_editor_message(message: String, data: Array) -> bool:
	match message:
		"live":
			live_streaming = not data.is_empty() and data[0] == true
		"recording":
			recording = not data.is_empty() and data[0] == true
		"save":
			var path := save_replay()
			EngineDebugger.send_message("ultraversal:saved", [path])
		_:
			return false
	return true


func _on_skeleton_updated() -> void:
	var count := skeleton.get_bone_count()
	if _latest_poses.size() != count:
		_latest_poses.resize(count)
	for i in count:
		_latest_poses[i] = skeleton.get_bone_pose(i)
