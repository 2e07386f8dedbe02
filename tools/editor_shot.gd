extends SceneTree
## Photographs the editor with Ultraversal's Replay dock open, then quits (`make editor-shot`).
##
## A development tool, not part of the shipped plugin: Godot runs the editor inside this
## [SceneTree] ([code]--editor --script res://tools/editor_shot.gd[/code]); once the editor
## and the Ultraversal plugin are up it finds the plugin's dock in the editor's tree, opens a
## scene and a replay, selects a frame and saves a picture of the whole editor.
## [br]Environment: [code]ULTRAVERSAL_EDITOR_SHOT[/code]=<png or jpg> (required),
## [code]_SCENE[/code]=<res path>, [code]_REPLAY[/code]=<file>, [code]_COMPARE[/code]=<a second
## replay, compared with the first>, [code]_FRAME[/code]=<index>. With a frame, the 3D viewport
## is focused on the frame's pose (the preview selected, then the editor's Focus Selection).
## A [code].jpg[/code] picture is at most [constant JPG_WIDTH] pixels wide.

const TimelineDock := preload("res://addons/ultraversal/editor/timeline_dock.gd")
## Frames to let the editor load and restore its last session before the shot starts.
const SETTLE_FRAMES := 90
## Width of a JPEG picture, in pixels (height keeps the aspect).
const JPG_WIDTH := 1280
## JPEG quality.
const JPG_QUALITY := 0.8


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
	var second := OS.get_environment("ULTRAVERSAL_EDITOR_SHOT_COMPARE")
	if not second.is_empty():
		var problem := timeline.compare_file(second)
		if not problem.is_empty():
			printerr("[ultraversal] editor shot: ", problem)
	var dock := timeline.get_parent() as EditorDock
	if dock != null:
		dock.make_visible()
	var frame := OS.get_environment("ULTRAVERSAL_EDITOR_SHOT_FRAME")
	if frame.is_valid_int():
		timeline.select_frame(frame.to_int())
		await _focus_preview()
	for i in 30:
		await process_frame
	await RenderingServer.frame_post_draw
	var image := EditorInterface.get_base_control().get_viewport().get_texture().get_image()
	var error := OK
	if path.get_extension().to_lower() == "jpg":
		if image.get_width() > JPG_WIDTH:
			var height := roundi(image.get_height() * float(JPG_WIDTH) / image.get_width())
			image.resize(JPG_WIDTH, height, Image.INTERPOLATE_LANCZOS)
		error = image.save_jpg(path, JPG_QUALITY)
	else:
		error = image.save_png(path)
	print("[ultraversal] editor shot %s: %s" % [path, error_string(error)])
	quit()


## Selects the replay preview's model in the edited scene and asks the 3D viewport to focus on
## it (the editor's Focus Selection shortcut, F), so the picture shows the pose.
func _focus_preview() -> void:
	var root := EditorInterface.get_edited_scene_root()
	if root == null:
		return
	var preview := root.get_node_or_null(^"UltraversalReplayPreview")
	if preview == null or preview.get_child_count() < 2:
		return
	EditorInterface.set_main_screen_editor("3D")
	var selection := EditorInterface.get_selection()
	selection.clear()
	selection.add_node(preview.get_child(1))
	for i in 5:
		await process_frame
	var viewport := EditorInterface.get_editor_viewport_3d(0)
	var control := viewport.get_parent().get_parent() as Control
	if control != null:
		control.grab_focus()
	var key := InputEventKey.new()
	key.keycode = KEY_F
	key.physical_keycode = KEY_F
	key.pressed = true
	Input.parse_input_event(key)
	await process_frame
	key = key.duplicate() as InputEventKey
	key.pressed = false
	Input.parse_input_event(key)
	for i in 20:
		await process_frame


## The Replay dock's timeline under [param node], or null.
func _find_timeline(node: Node) -> TimelineDock:
	if node is TimelineDock:
		return node as TimelineDock
	for child in node.get_children():
		var found := _find_timeline(child)
		if found != null:
			return found
	return null
