@tool
extends EditorPlugin
## Photographs the editor with Ultraversal's Replay dock open, then quits (`make editor-shot`).
##
## A development tool, not part of the shipped plugin: the Makefile enables it for one editor
## run through an [code]override.cfg[/code] next to [code]project.godot[/code] (which it deletes
## afterwards), next to the Ultraversal plugin whose dock it finds in the editor's tree.
## [br]Environment: [code]ULTRAVERSAL_EDITOR_SHOT[/code]=<png> (required),
## [code]_SCENE[/code]=<res path>, [code]_REPLAY[/code]=<file>, [code]_FRAME[/code]=<index>.

const TimelineDock := preload("res://addons/ultraversal/editor/timeline_dock.gd")


func _ready() -> void:
	var shot := OS.get_environment("ULTRAVERSAL_EDITOR_SHOT")
	if shot.is_empty():
		printerr("[ultraversal] editor shot: ULTRAVERSAL_EDITOR_SHOT is not set")
		return
	_take_editor_shot.call_deferred(shot)


## Opens a scene and a replay, shows the dock at a frame, saves a picture of the editor and quits.
func _take_editor_shot(path: String) -> void:
	for i in 60:
		await get_tree().process_frame
	# After the editor restored its last session, which may switch to another scene tab.
	var scene := OS.get_environment("ULTRAVERSAL_EDITOR_SHOT_SCENE")
	if not scene.is_empty():
		EditorInterface.open_scene_from_path(scene)
	for i in 30:
		await get_tree().process_frame
	var timeline := _find_timeline(EditorInterface.get_base_control())
	if timeline == null:
		printerr("[ultraversal] editor shot: no Replay dock (is the Ultraversal plugin enabled?)")
		get_tree().quit(1)
		return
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
		await get_tree().process_frame
	await RenderingServer.frame_post_draw
	var image := EditorInterface.get_base_control().get_viewport().get_texture().get_image()
	var error := image.save_png(path)
	print("[ultraversal] editor shot %s: %s" % [path, error_string(error)])
	get_tree().quit()


## The Replay dock's timeline under [param node], or null.
func _find_timeline(node: Node) -> TimelineDock:
	if node is TimelineDock:
		return node as TimelineDock
	for child in node.get_children():
		var found := _find_timeline(child)
		if found != null:
			return found
	return null
