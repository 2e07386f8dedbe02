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
## [code]_MAKE_PLAYER[/code]=1 clicks Project → Tools → "Ultraversal: Make a player from this
## scene" on the opened scene (answering yes when it asks to overwrite, and putting the old file
## back after the picture) and photographs its report; [code]_INSPECT[/code]=1 shows the opened
## scene's [UltraPlayerModel] in the inspector (its "Make a player from this model" button).
## A [code].jpg[/code] picture is at most [constant JPG_WIDTH] pixels wide.

const TimelineDock := preload("res://addons/ultraversal/editor/timeline_dock.gd")
const PlayerMakerMenu := preload("res://addons/ultraversal/editor/player_maker_menu.gd")
## Frames to let the editor load and restore its last session before the shot starts.
const SETTLE_FRAMES := 90
## Width of a JPEG picture, in pixels (height keeps the aspect).
const JPG_WIDTH := 1280
## JPEG quality.
const JPG_QUALITY := 0.8

# The player maker whose dialogs were moved into the editor's window (null: none were).
var _maker_node: Node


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
	if OS.get_environment("ULTRAVERSAL_EDITOR_SHOT_INSPECT") == "1":
		_inspect_model()
	var restore := {}
	if OS.get_environment("ULTRAVERSAL_EDITOR_SHOT_MAKE_PLAYER") == "1":
		restore = await _make_player()
	for i in 30:
		await process_frame
	# The editor draws only when something changed (low processor mode).
	EditorInterface.get_base_control().queue_redraw()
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
	for overwritten: String in restore:
		var file := FileAccess.open(overwritten, FileAccess.WRITE)
		file.store_buffer(restore[overwritten] as PackedByteArray)
		file.close()
		print("[ultraversal] editor shot: %s put back" % overwritten)
	if root.gui_embed_subwindows:
		await _unembed_maker()
	quit()


## Clicks the player maker's tool menu item on the edited scene (yes to overwriting); returns
## the overwritten file's path → its old bytes, to put back after the picture.
func _make_player() -> Dictionary:
	var maker: PlayerMakerMenu = null
	for found in root.find_children("*", "Node", true, false):
		if found is PlayerMakerMenu:
			maker = found as PlayerMakerMenu
	var item := Vector2i(-1, -1)
	var menus := root.find_children("*", "PopupMenu", true, false)
	for m in menus.size():
		for i in (menus[m] as PopupMenu).item_count:
			if (menus[m] as PopupMenu).get_item_text(i) == PlayerMakerMenu.MENU_ITEM:
				item = Vector2i(m, i)
	if maker == null or item.x < 0:
		printerr("[ultraversal] editor shot: no player maker menu item")
		return {}
	var edited := EditorInterface.get_edited_scene_root()
	var scene := OS.get_environment("ULTRAVERSAL_EDITOR_SHOT_SCENE")
	if edited == null or edited.scene_file_path != scene:
		# The editor does not switch to a scene its last session left open in another tab.
		printerr("[ultraversal] editor shot: %s is not the edited scene (close its tab)" % scene)
		return {}
	# The editor opens dialogs as windows of their own, which a picture of the editor's window
	# does not show: the maker's dialogs go into the editor's window instead (drawn with their
	# title bars, as in single-window mode).
	_maker_node = maker
	root.gui_embed_subwindows = true
	var parent := maker.get_parent()
	parent.remove_child(maker)
	parent.add_child(maker)
	(menus[item.x] as PopupMenu).index_pressed.emit(item.y)
	for i in 5:
		await process_frame
	var restore := {}
	if maker.is_asking_to_overwrite():
		var root_node := EditorInterface.get_edited_scene_root()
		var output := PlayerMakerMenu.output_path_for(root_node.scene_file_path)
		restore[output] = FileAccess.get_file_as_bytes(output)
		maker.answer_overwrite(true)
	print("[ultraversal] editor shot: player maker: ", maker.last_report.get_slice("\n", 0))
	return restore


## Puts the editor's window and the maker's dialogs back as they were before quitting: the
## dialogs closed and out of the window's embedded ones, then native windows again.
func _unembed_maker() -> void:
	if _maker_node == null:
		return
	for window in _maker_node.find_children("*", "Window", true, false):
		(window as Window).hide()
	await process_frame
	var parent := _maker_node.get_parent()
	parent.remove_child(_maker_node)
	root.gui_embed_subwindows = false
	parent.add_child(_maker_node)
	for i in 10:
		await process_frame


## Shows the edited scene's first [UltraPlayerModel] in the inspector.
func _inspect_model() -> void:
	var root_node := EditorInterface.get_edited_scene_root()
	if root_node == null:
		return
	var models := root_node.find_children("*", "UltraPlayerModel", true, false)
	if not models.is_empty():
		EditorInterface.edit_node(models[0])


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
