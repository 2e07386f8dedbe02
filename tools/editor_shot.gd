extends SceneTree
## Photographs the editor with Ultraversal's Replay dock open, then quits (`make editor-shot`).
##
## A development tool, not part of the shipped plugin: Godot runs the editor inside this
## [SceneTree] ([code]--editor --script res://tools/editor_shot.gd[/code]); once the editor
## and the Ultraversal plugin are up it finds the plugin's dock in the editor's tree, opens a
## scene and a replay, selects a frame and saves a picture of the whole editor.
## [br]Environment: [code]ULTRAVERSAL_EDITOR_SHOT[/code]=<png> (required),
## [code]_SCENE[/code]=<res path>, [code]_REPLAY[/code]=<file>, [code]_FRAME[/code]=<index>.

const TimelineDock := preload("res://addons/ultraversal/editor/timeline_dock.gd")
## Frames to let the editor load and restore its last session before the shot starts.
const SETTLE_FRAMES := 90


func _initialize() -> void:
	var shot := OS.get_environment("ULTRAVERSAL_EDITOR_SHOT")
	if shot.is_empty() or not Engine.is_editor_hint():
		printerr("[ultraversal] editor shot: run with --editor and ULTRAVERSAL_EDITOR_SHOT=<png>")
		quit(2)
		return
	_take_editor_shot.call_deferred(shot)


## Opens a scene and a replay, shows the dock at a frame, saves a picture of the editor and quits.
func _take_editor_shot(path: String) -> void:
	for i in SETTLE_FRAMES:
		await process_frame
	# After the editor restored its last session, which may switch to another scene tab.
	var scene := OS.get_environment("ULTRAVERSAL_EDITOR_SHOT_SCENE")
	if not scene.is_empty():
		EditorInterface.open_scene_from_path(scene)
	for i in 30:
		await process_frame
	var timeline := _find_timeline(EditorInterface.get_base_control())
	if timeline == null:
		printerr("[ultraversal] editor shot: no Replay dock (is the Ultraversal plugin enabled?)")
		quit(1)
		return
	print("[ultraversal] editor shot: the Replay dock is up")
	var replay := OS.get_environment("ULTRAVERSAL_EDITOR_SHOT_REPLAY")
	if not replay.is_empty():
		var problem := timeline.open_file(replay)
		if not problem.is_empty():
			printerr("[ultraversal] editor shot: ", problem)
	var dock := timeline.get_parent() as EditorDock
	if dock != null:
		dock.make_visible()
	var frame := OS.get_environment("ULTRAVERSAL_EDITOR_SHOT_FRAME")
	if frame.is_valid_int():
		timeline.select_frame(frame.to_int())
	for i in 30:
		await process_frame
	await RenderingServer.frame_post_draw
	var image := EditorInterface.get_base_control().get_viewport().get_texture().get_image()
	var error := image.save_png(path)
	print("[ultraversal] editor shot %s: %s" % [path, error_string(error)])
	quit()


## The Replay dock's timeline under [param node], or null.
func _find_timeline(node: Node) -> TimelineDock:
	if node is TimelineDock:
		return node as TimelineDock
	for child in node.get_children():
		var found := _find_timeline(child)
		if found != null:
			return found
	return null
