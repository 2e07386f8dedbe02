@tool
@icon("res://addons/ultraversal/icons/replay.svg")
class_name UltraDebugReplay
extends Node
## The debug replay hotkey: [code]debug_replay[/code] (F5) freezes the game and plays back the
## last seconds its [member recorder] kept; F5 again (or Exit) returns to the game.
##
## Entering playback takes the recorder's ring buffer and clears it (recording resumes from
## nothing when the game continues), pauses the scene tree, and shows the frames on a copy of
## [member model_scene] with the playback bar and a replay camera (Orbit, FreeFlight, POV).
## [codeblock]
## Player
## ├── UltraReplayRecorder   (entity = the player, skeleton = the model's)
## └── UltraDebugReplay      (recorder = ↑, model_scene = mannequin.tscn)
## [/codeblock]

## Emitted when playback starts.
signal playback_started(replay: UltraReplay)
## Emitted when the game resumes.
signal playback_ended

const UltraFrameDrawer := preload("res://addons/ultraversal/debug_draw/ultra_frame_drawer.gd")
const UltraReplay := preload("res://addons/ultraversal/replay/ultra_replay.gd")
const UltraReplayData := preload("res://addons/ultraversal/replay/ultra_replay_data.gd")
const UltraReplayFrame := preload("res://addons/ultraversal/replay/ultra_replay_frame.gd")
const UltraTimelineModel := preload("res://addons/ultraversal/replay/ultra_timeline_model.gd")

## The recorder whose frames are played.
@export var recorder: UltraReplayRecorder:
	set(value):
		recorder = value
		update_configuration_warnings()
## The model shown in playback (a scene with a [Skeleton3D], e.g. the mannequin).
@export var model_scene: PackedScene:
	set(value):
		model_scene = value
		update_configuration_warnings()

## The playback while it runs, or [code]null[/code].
var playback: UltraReplayPlayback
## The camera of the playback, or [code]null[/code].
var replay_camera: UltraReplayCamera
## The playback bar, or [code]null[/code].
var ui: UltraReplayUI
## The overlay shown over playback, or [code]null[/code].
var overlay: UltraDebugOverlay
## Whether playback draws each frame's casts, targets and colliders.
var draw_frames := false

var _player: UltraReplayPlayer
var _layer: CanvasLayer
var _previous_camera: Camera3D
var _was_paused := false
var _errors_line := ""
var _hidden_entity: Node3D
var _mouse := Vector2(-1, -1)


func _get_configuration_warnings() -> PackedStringArray:
	var warnings := PackedStringArray()
	if recorder == null:
		warnings.append("Set Recorder: the UltraReplayRecorder whose last frames the hotkey plays.")
	if model_scene == null:
		warnings.append("Set Model Scene (e.g. the mannequin): without it playback shows no body.")
	return warnings


func _ready() -> void:
	if Engine.is_editor_hint():
		return
	process_mode = Node.PROCESS_MODE_ALWAYS


func _unhandled_input(event: InputEvent) -> void:
	if Engine.is_editor_hint():
		return
	if event.is_action_pressed(UltraInputActions.DEBUG_REPLAY):
		if is_playing_back():
			stop_playback()
		else:
			start_playback()
		get_viewport().set_input_as_handled()


## Whether playback is on.
func is_playing_back() -> bool:
	return playback != null


## Plays [param replay] (default: the recorder's last frames, which are then cleared).
func start_playback(replay: UltraReplay = null) -> bool:
	if is_playing_back():
		return false
	if replay == null:
		if recorder == null or recorder.replay.frame_count() == 0:
			push_warning("[ultraversal] nothing recorded to play back")
			return false
		replay = recorder.replay.snapshot()
		recorder.replay.clear()
	if recorder != null:
		recorder.recording = false
		# The frozen live body would stand in the way of its own replay.
		if recorder.entity != null:
			_hidden_entity = recorder.entity
			_hidden_entity.visible = false
	_was_paused = get_tree().paused
	get_tree().paused = true
	_previous_camera = get_viewport().get_camera_3d()
	_player = UltraReplayPlayer.new()
	_player.name = "ReplayPlayer"
	if model_scene != null:
		var model := model_scene.instantiate()
		_player.add_child(model)
		var skeletons := model.find_children("*", "Skeleton3D", true, false)
		if model is Skeleton3D:
			skeletons.push_front(model)
		_player.skeleton = skeletons[0] as Skeleton3D if not skeletons.is_empty() else null
	add_child(_player)
	_player.silence_modifiers()
	replay_camera = UltraReplayCamera.new()
	replay_camera.target = _player
	add_child(replay_camera)
	replay_camera.make_current()
	playback = UltraReplayPlayback.new()
	playback.player = _player
	add_child(playback)
	playback.frame_shown.connect(
		func(_i: int, f: UltraReplayFrame) -> void:
			if replay_camera != null:
				replay_camera.follow_frame(f)
	)
	playback.replay = replay
	_layer = CanvasLayer.new()
	_layer.layer = 100
	add_child(_layer)
	ui = UltraReplayUI.new()
	_layer.add_child(ui)
	ui.setup(playback, replay_camera)
	ui.exit_requested.connect(stop_playback)
	overlay = UltraDebugOverlay.new()
	overlay.visible = false
	_layer.add_child(overlay)
	ui.debug_option_toggled.connect(_on_debug_option)
	playback.frame_shown.connect(_on_frame_shown)
	_errors_line = _recorded_errors(replay)
	playback.play()
	playback_started.emit(replay)
	return true


## Leaves playback and resumes the game.
func stop_playback() -> void:
	if not is_playing_back():
		return
	# Left from an input event, the playback would still play this frame (its node is only
	# freed at the frame's end) into the parts set to null below.
	playback.frame_shown.disconnect(_on_frame_shown)
	playback.process_mode = Node.PROCESS_MODE_DISABLED
	for node: Node in [_layer, playback, replay_camera, _player]:
		if is_instance_valid(node):
			node.queue_free()
	playback = null
	replay_camera = null
	ui = null
	overlay = null
	_player = null
	_layer = null
	if is_instance_valid(_previous_camera):
		_previous_camera.make_current()
	if is_instance_valid(_hidden_entity):
		_hidden_entity.visible = true
	_hidden_entity = null
	get_tree().paused = _was_paused
	if recorder != null:
		recorder.recording = true
	playback_ended.emit()


func _input(event: InputEvent) -> void:
	if Engine.is_editor_hint():
		return
	var motion := event as InputEventMouseMotion
	if motion != null and overlay != null and overlay.visible and playback != null:
		# Hovering picks the ray under the mouse; the pick stays until the mouse moves again.
		_mouse = motion.position
		overlay.set_hovered_cast(
			UltraFrameDrawer.cast_near(playback.get_current_frame(), replay_camera, _mouse)
		)


func _process(_delta: float) -> void:
	if Engine.is_editor_hint():
		return
	if overlay != null and overlay.visible and playback != null:
		if draw_frames and not playback.playing:
			UltraFrameDrawer.draw(playback.get_current_frame())


func _on_frame_shown(_index: int, frame: UltraReplayFrame) -> void:
	if draw_frames and playback.playing:
		UltraFrameDrawer.draw(frame)
	if overlay.visible:
		overlay.show_frame(frame, _errors_line)


func _on_debug_option(option: UltraReplayUI.DebugOption, enabled: bool) -> void:
	match option:
		UltraReplayUI.DebugOption.DEBUG_DRAW:
			draw_frames = enabled
		UltraReplayUI.DebugOption.OVERLAY:
			overlay.visible = enabled
			overlay.show_frame(playback.get_current_frame(), _errors_line)


static func _recorded_errors(replay: UltraReplay) -> String:
	var count := 0
	var frames := 0
	for i in replay.frame_count():
		var frame := replay.get_frame(i)
		var errors: Variant = (
			null if frame == null else frame.game.get(UltraTimelineModel.ERRORS_KEY)
		)
		var listed := UltraReplayData.array(errors).size()
		if listed > 0:
			count += listed
			frames += 1
	return "debug replay: %d errors in %d frames" % [count, frames]
