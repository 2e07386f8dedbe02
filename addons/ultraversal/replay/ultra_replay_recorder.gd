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
## [br][br]With [member record_rerun] it also keeps what a re-run needs (UltraRerunTrack): from
## the first physics frame of its scene, the entity's start and every frame's held actions, look
## turn and fingerprint (position, velocity, state), beyond the ring buffer up to
## [member rerun_capacity] frames. A re-run ([code]make rerun[/code], the dock) needs a recording
## from the scene's start: pausing [member recording] or recording longer than the capacity ends
## the track, and the replay then says why it cannot be re-run. The recorder gives the global
## random numbers [member random_seed] when it enters the tree, so a re-run draws the same ones.

## Emitted after each recorded frame.
signal frame_recorded(frame: UltraReplayFrame)
## Emitted after the replay was saved.
signal replay_saved(path: String)

const UltraErrorLog := preload("res://addons/ultraversal/replay/ultra_error_log.gd")
const UltraReplay := preload("res://addons/ultraversal/replay/ultra_replay.gd")
const UltraReplayData := preload("res://addons/ultraversal/replay/ultra_replay_data.gd")
const UltraReplayFile := preload("res://addons/ultraversal/replay/ultra_replay_file.gd")
const UltraReplayFrame := preload("res://addons/ultraversal/replay/ultra_replay_frame.gd")
const UltraRerunTrack := preload("res://addons/ultraversal/replay/ultra_rerun_track.gd")
const UltraTimelineModel := preload("res://addons/ultraversal/replay/ultra_timeline_model.gd")

## Physics priority: after every node and after the StateMachine's queued switches.
const PHYSICS_PRIORITY := (1 << 30) + 10
## The group every recorder in the tree is in (see [method add_event_for]).
const GROUP := &"ultra_replay_recorder"
## The most events kept for one frame (more in one frame are dropped).
const MAX_EVENTS := 16

## A seed every recorder entering the tree takes as its [member random_seed] while it is not 0
## (a re-run sets it to the recorded one while it adds the scene).
static var rerun_seed := 0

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
## Whether the recording keeps what a re-run needs from the scene's start (about 44 bytes a frame).
@export var record_rerun := true
## Most frames the re-run track keeps from the scene's start (36000: 10 min at 60 Hz); a longer
## session cannot be re-run.
@export_range(0, 216000, 1, "or_greater") var rerun_capacity := 36000

## The seed the recorder gives the global random numbers ([method @GlobalScope.seed]) when it
## enters the tree (0: a new one each time); a re-run sets the recorded one before.
var random_seed := 0
## The changes the scene was run with (a re-run sets them; the track keeps them).
var rerun_changes := PackedStringArray()
## Why the recording cannot be re-run ("" while its track is sound).
var rerun_unavailable := ""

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
var _track: UltraRerunTrack
var _track_frame := -1
var _look_at_start := Vector2.ZERO
var _look_at_end := Vector2.ZERO


func _get_configuration_warnings() -> PackedStringArray:
	var warnings := PackedStringArray()
	if entity == null:
		warnings.append("Set Entity: the body recorded (the player).")
	return warnings


func _enter_tree() -> void:
	if Engine.is_editor_hint():
		return
	if rerun_seed != 0:
		random_seed = rerun_seed
	elif random_seed == 0:
		random_seed = randi_range(1, 999999999)
	seed(random_seed)


func _ready() -> void:
	if Engine.is_editor_hint():
		return
	get_tree().physics_frame.connect(_on_physics_frame_started)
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
	if get_tree().physics_frame.is_connected(_on_physics_frame_started):
		get_tree().physics_frame.disconnect(_on_physics_frame_started)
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
	if _track != null:
		_track_frame_recorded()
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


## The first recorder below [param scene] (in or out of the tree) that records [param recorded],
## or [code]null[/code].
static func find_below(scene: Node, recorded: Node) -> UltraReplayRecorder:
	for node in scene.find_children("*", "UltraReplayRecorder", true, false):
		var recorder := node as UltraReplayRecorder
		if recorder.entity == recorded:
			return recorder
	return null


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
	if _track != null:
		snapshot.rerun = _track.duplicate_track()
		snapshot.rerun.replay_offset = _track.frame_count() - snapshot.frame_count()
		snapshot.rerun_unavailable = ""
	else:
		snapshot.rerun_unavailable = (
			rerun_unavailable if not rerun_unavailable.is_empty() else UltraReplay.NO_RERUN
		)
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


## The re-run track this recorder keeps ([code]null[/code] when the recording cannot be re-run:
## [member rerun_unavailable] says why), shared: read it, do not change it.
func get_rerun_track() -> UltraRerunTrack:
	return _track


## The non-UI actions held in this physics frame (shared by every recorder of the frame).
func _held_actions() -> Array:
	var physics_frame := Engine.get_physics_frames()
	if physics_frame != _held_frame or _actions.size() != _held_action_count:
		_held_frame = physics_frame
		_held_action_count = _actions.size()
		_held = []
		for action in _actions:
			if Input.is_action_pressed(action):
				_held.append(String(action))
	return _held


## At the start of each physics frame, after the input events: the look they turned; at the
## first, the track's start.
func _on_physics_frame_started() -> void:
	if not is_instance_valid(entity) or (_track == null and not rerun_unavailable.is_empty()):
		return
	if not record_rerun:
		_end_track("it was recorded with Record Rerun off")
		return
	if not recording:
		if _track != null:
			_end_track("recording was paused at frame %d" % _track.frame_count())
		else:
			_end_track("recording did not begin at the scene's start")
		return
	if _track == null:
		_begin_track()
		if _track == null:
			return
	elif _track_frame != Engine.get_physics_frames() - 1:
		_end_track("a physics frame was not recorded after frame %d" % _track.frame_count())
		return
	_track_frame = Engine.get_physics_frames()
	_look_at_start = _look_of(entity)


# The track begins at the first physics frame: the scene is the entity's top node under its
# viewport (the running scene, one added beside it, or a re-run's), loaded from a file.
func _begin_track() -> void:
	var top := entity as Node
	while top.get_parent() != null and not top.get_parent() is Viewport:
		top = top.get_parent()
	if top.scene_file_path.is_empty():
		_end_track("its scene was built in code (no scene file to load again)")
		return
	var track := UltraRerunTrack.new()
	track.scene = top.scene_file_path
	track.entity = top.get_path_to(entity)
	track.changes = rerun_changes.duplicate()
	track.random_seed = random_seed
	var names := PackedStringArray()
	for action in _actions:
		names.append(String(action))
	# The project's own actions come first; a game with more than the masks hold can still be
	# re-run while none of the others is held (checked every frame).
	track.set_actions(names)
	track.start = start_of(entity, _server)
	_track = track
	_look_at_end = _look_of(entity)


## The body's start as a track keeps it (plain data): transform, velocity, look, yaw, state.
static func start_of(body: Node3D, server: UltraComponent.StateMachineScript) -> Dictionary:
	var character := body as CharacterBody3D
	var state: UltraState = null
	if server != null and server.has_entity(body):
		state = server.get_current_state(body)
	return {
		"transform": UltraReplayFrame.plain_transform(body.global_transform),
		"velocity": UltraReplayFrame.plain(character.velocity if character != null else Vector3()),
		"look_angle": UltraReplayFrame.plain(_look_of(body)),
		"body_y_rotation": UltraReplayData.number(body.get(&"body_y_rotation"), 0.0),
		"state": "" if state == null else String(state.name),
	}


func _track_frame_recorded() -> void:
	if _track_frame != Engine.get_physics_frames():
		_end_track(
			"a frame was recorded outside the physics step at frame %d" % _track.frame_count()
		)
		return
	if rerun_capacity > 0 and _track.frame_count() >= rerun_capacity:
		_end_track("it is longer than the re-run capacity (%d frames)" % rerun_capacity)
		return
	var held := _held_actions()
	var beyond := _track.untracked(held)
	if not beyond.is_empty():
		_end_track(
			(
				"the action %s, held at frame %d, is beyond the %d input actions a re-run tells apart"
				% [beyond, _track.frame_count(), UltraRerunTrack.MAX_ACTIONS]
			)
		)
		return
	var turn := _look_at_start - _look_at_end
	turn.x = wrapf(turn.x, -PI, PI)
	_look_at_end = _look_of(entity)
	var body := entity as CharacterBody3D
	var state: UltraState = null
	if _server != null and _server.has_entity(entity):
		state = _server.get_current_state(entity)
	_track.push(
		_track.mask_of(held),
		turn,
		entity.global_position,
		body.velocity if body != null else Vector3.ZERO,
		"" if state == null else String(state.name)
	)


func _end_track(reason: String) -> void:
	_track = null
	rerun_unavailable = reason


static func _look_of(body: Node) -> Vector2:
	var player := body as UltraPlayer
	if player != null:
		return player.look_angle
	var look: Variant = body.get(&"look_angle")
	return look as Vector2 if look is Vector2 else Vector2.ZERO


func _game_data() -> Dictionary:
	# The input is the same for every recorder of a physics frame: looked up once per frame.
	var physics_frame := Engine.get_physics_frames()
	var held := _held_actions()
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
