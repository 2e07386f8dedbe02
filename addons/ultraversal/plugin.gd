@tool
extends EditorPlugin
## Registers Ultraversal in the editor: the [code]StateMachine[/code] autoload (when the plugin is
## enabled), the replay timeline dock in the bottom panel, and the debugger plugin that streams
## the running game's frames into it. [method _exit_tree] removes them in reverse order.

const AUTOLOAD_NAME := "StateMachine"
const AUTOLOAD_PATH := "res://addons/ultraversal/state_machine/state_machine.gd"
const TimelineDock := preload("editor/timeline_dock.gd")
const DebuggerPlugin := preload("editor/debugger_plugin.gd")
const ReplayPreview := preload("editor/replay_preview.gd")
## Project setting: the model scene the 3D preview poses (default: the project's mannequin).
const PREVIEW_MODEL_SETTING := "ultraversal/replay/preview_model"
const DEFAULT_PREVIEW_MODEL := "res://scenes/mannequin/mannequin.tscn"

var _dock: EditorDock
var _timeline: TimelineDock
var _debugger: DebuggerPlugin
var _preview: ReplayPreview


func _enable_plugin() -> void:
	if not ProjectSettings.has_setting("autoload/" + AUTOLOAD_NAME):
		add_autoload_singleton(AUTOLOAD_NAME, AUTOLOAD_PATH)


func _disable_plugin() -> void:
	if ProjectSettings.has_setting("autoload/" + AUTOLOAD_NAME):
		remove_autoload_singleton(AUTOLOAD_NAME)


func _enter_tree() -> void:
	_timeline = TimelineDock.new()
	_dock = EditorDock.new()
	_dock.title = "Replay"
	_dock.default_slot = EditorDock.DOCK_SLOT_BOTTOM
	_dock.available_layouts = EditorDock.DOCK_LAYOUT_HORIZONTAL | EditorDock.DOCK_LAYOUT_FLOATING
	_dock.dock_icon = preload("icons/replay.svg")
	_dock.add_child(_timeline)
	add_dock(_dock)
	_debugger = DebuggerPlugin.new()
	_debugger.dock = _timeline
	_debugger.saved_callback = func(path: String) -> void:
		print("[ultraversal] replay saved: ", path)
	add_debugger_plugin(_debugger)
	_timeline.live_recording_toggled.connect(
		func(on: bool) -> void: _debugger.broadcast("ultraversal:recording", [on])
	)
	_timeline.live_save_requested.connect(func() -> void: _debugger.broadcast("ultraversal:save"))
	_timeline.frame_selected.connect(_show_preview)
	scene_changed.connect(func(_root: Node) -> void: _remove_preview())


func _ready() -> void:
	# `make editor-shot` starts the editor with these set to photograph the dock.
	var shot := OS.get_environment("ULTRAVERSAL_EDITOR_SHOT")
	if not shot.is_empty():
		_take_editor_shot.call_deferred(shot)


func _exit_tree() -> void:
	_remove_preview()
	if _debugger != null:
		remove_debugger_plugin(_debugger)
		_debugger = null
	if _dock != null:
		remove_dock(_dock)
		_dock.queue_free()
		_dock = null
		_timeline = null


## Poses the preview in the edited 3D scene (added without an owner: never saved).
func _show_preview(frame: UltraReplayFrame) -> void:
	var root := EditorInterface.get_edited_scene_root() as Node3D
	if root == null:
		return
	if _preview == null or not is_instance_valid(_preview) or _preview.get_parent() != root:
		_remove_preview()
		_preview = ReplayPreview.new()
		var path := str(ProjectSettings.get_setting(PREVIEW_MODEL_SETTING, DEFAULT_PREVIEW_MODEL))
		if ResourceLoader.exists(path):
			_preview.model_scene = load(path) as PackedScene
		root.add_child(_preview)
	_preview.show_frame(frame)


func _remove_preview() -> void:
	if _preview != null and is_instance_valid(_preview):
		_preview.queue_free()
	_preview = null


## Opens a scene and a replay, shows the dock at a frame, saves a picture of the editor and quits
## (ULTRAVERSAL_EDITOR_SHOT=<png>, _SCENE=<res path>, _REPLAY=<file>, _FRAME=<index>).
func _take_editor_shot(path: String) -> void:
	for i in 60:
		await get_tree().process_frame
	# After the editor restored its last session, which may switch to another scene tab.
	var scene := OS.get_environment("ULTRAVERSAL_EDITOR_SHOT_SCENE")
	if not scene.is_empty():
		EditorInterface.open_scene_from_path(scene)
	for i in 30:
		await get_tree().process_frame
	var replay := OS.get_environment("ULTRAVERSAL_EDITOR_SHOT_REPLAY")
	if not replay.is_empty():
		var problem := _timeline.open_file(replay)
		if not problem.is_empty():
			printerr("[ultraversal] editor shot: ", problem)
	_dock.make_visible()
	var frame := OS.get_environment("ULTRAVERSAL_EDITOR_SHOT_FRAME")
	if frame.is_valid_int():
		_timeline.select_frame(frame.to_int())
	for i in 30:
		await get_tree().process_frame
	await RenderingServer.frame_post_draw
	var image := EditorInterface.get_base_control().get_viewport().get_texture().get_image()
	var error := image.save_png(path)
	print("[ultraversal] editor shot %s: %s" % [path, error_string(error)])
	get_tree().quit()
