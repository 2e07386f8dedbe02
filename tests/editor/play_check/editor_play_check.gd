extends SceneTree
## End-to-end check that the editor runs the game and talks to it over the debugger. Started as
## the editor's main loop by `tools/editor_play_check.sh` (part of `make test`, or
## `make play-check`), it waits for the editor, opens live_probe.tscn and plays it the way F6 does
## ([method EditorInterface.play_current_scene]) and checks, within a time limit:
## [br]1. the game runs: its probe reports tutorial 02's preset over the debugger;
## [br]2. the live stream: the project's debugger plugin fed the Replay dock frames from the game
## ([code]ultraversal:frame[/code] messages);
## [br]3. the live inspector edit: an undo-redo property change of the preset's damping function
## (a sub-resource of the [code].tres[/code], what the inspector does) reaches the running game.
## [br]Then it undoes the edit, stops the game and checks:
## [br]4. the player maker is registered: Project → Tools holds "Ultraversal: Make a player from
## this scene", and with the second character open it makes (the scene beside it exists, so it
## asks to overwrite it, and is answered no);
## [br]5. the inspector plugin is registered: the second character's player's model shows the
## "Make a player from this model" button, and pressing it asks the same (answered no).
## [br]It quits: exit code 0 when all held, 1 otherwise (each failure printed). Nothing is saved
## (the second character's player file is checked unchanged).

const PROBE_SCENE := "res://tests/editor/play_check/live_probe.tscn"
const PRESET_PATH := "res://tutorials/02_drivers/sphere_height.tres"
const TimelineDock := preload("res://addons/ultraversal/editor/timeline_dock.gd")
const PlayerMakerMenu := preload("res://addons/ultraversal/editor/player_maker_menu.gd")
const PlayerMakerInspector := preload("res://addons/ultraversal/editor/player_maker_inspector.gd")
const CHARACTER_SCENE := "res://scenes/second_character/second_character.tscn"
const CHARACTER_PLAYER := "res://scenes/second_character/second_character_player.tscn"
## The whole check's limit, and the limit of each wait in it.
const TOTAL_LIMIT_MSEC := 150000
const WAIT_LIMIT_MSEC := 60000
## The smoothness the edit sets (tutorial 02's preset has 4).
const EDITED_SMOOTHNESS := 0.5


## Takes the probe's messages ([code]uvprobe:smoothness[/code] [value]).
class ProbeCapture:
	extends EditorDebuggerPlugin
	## The last smoothness the game reported (NAN before the first report).
	var smoothness := NAN
	## How many reports arrived.
	var reports := 0

	func _has_capture(prefix: String) -> bool:
		return prefix == "uvprobe"

	func _capture(message: String, data: Array, _session_id: int) -> bool:
		if message == "uvprobe:smoothness" and not data.is_empty():
			if data[0] is float:
				smoothness = data[0]
				reports += 1
		return true


var _start_msec := 0
var _failures: PackedStringArray = []


func _initialize() -> void:
	_start_msec = Time.get_ticks_msec()
	_run.call_deferred()


func _run() -> void:
	var dock := await _wait_for_dock()
	if dock == null:
		_finish()
		return
	var capture := ProbeCapture.new()
	var host := EditorPlugin.new()
	root.add_child(host)
	host.add_debugger_plugin(capture)
	# A port of its own: other editors on the machine may hold the default one.
	var port := 20000 + randi() % 20000
	EditorInterface.get_editor_settings().set_setting("network/debug/remote_port", port)
	# The game has no display either: "--headless" goes into the main run arguments, which the
	# editor reads from its Customize Run Instances dialog when it starts a game (the text is set
	# without the edit signal, so it is not saved into the project).
	var run_arguments := _run_arguments_edit()
	if run_arguments == null:
		_failures.append("no run arguments field in the editor's RunInstancesDialog")
		_finish()
		return
	run_arguments.text = "--headless"
	# Opened first, as a user would: the editor sends live edits only while a scene is edited.
	EditorInterface.open_scene_from_path(PROBE_SCENE)
	EditorInterface.play_current_scene()
	_log("playing %s" % PROBE_SCENE)
	var ran := await _wait_until(func() -> bool: return capture.reports > 0)
	if not ran:
		_failures.append("the game did not run: no report from %s over the debugger" % PROBE_SCENE)
	else:
		_log("the game runs; smoothness reported: %s" % capture.smoothness)
		var streamed := await _wait_until(
			func() -> bool: return dock.replay != null and dock.replay.frame_count() > 0
		)
		if streamed:
			_log("the Replay dock received %d live frames" % dock.replay.frame_count())
		else:
			_failures.append("no ultraversal:frame reached the Replay dock")
		await _check_live_edit(capture)
	EditorInterface.stop_playing_scene()
	for i in 5:
		await process_frame
	host.remove_debugger_plugin(capture)
	host.queue_free()
	await _check_player_maker()
	_finish()


## The tool menu item and the model inspector's button are there and start the player maker on
## the right scene: both find the second character's player file and ask before overwriting it.
func _check_player_maker() -> void:
	var maker := _find_maker(root)
	if maker == null:
		_failures.append("the plugin added no player maker to the editor")
		return
	var before := FileAccess.get_file_as_bytes(CHARACTER_PLAYER)
	# The editor does not switch to a scene it already has open (its last session's tabs may hold
	# these): every scene is closed first (nothing of them was changed), so each opens anew.
	for i in 20:
		if EditorInterface.get_open_scenes().is_empty():
			break
		EditorInterface.close_scene()
		await _frames(2)
	var menu := _tool_menu_with(PlayerMakerMenu.MENU_ITEM)
	if menu == null:
		_failures.append('Project → Tools has no "%s"' % PlayerMakerMenu.MENU_ITEM)
	else:
		if not await _open(CHARACTER_SCENE):
			return
		var index := _item_index(menu, PlayerMakerMenu.MENU_ITEM)
		# What clicking it does: the editor's tool menu acts on the item's index.
		menu.index_pressed.emit(index)
		await _frames(5)
		if maker.is_asking_to_overwrite():
			_log(
				(
					"Project → Tools → %s asks to overwrite %s"
					% [menu.get_item_text(index), CHARACTER_PLAYER]
				)
			)
		else:
			_failures.append(
				(
					"the tool menu item did not ask to overwrite %s (report: %s)"
					% [CHARACTER_PLAYER, maker.last_report]
				)
			)
		maker.answer_overwrite(false)
	if not await _open(CHARACTER_PLAYER):
		return
	var models := EditorInterface.get_edited_scene_root().find_children(
		"*", "UltraPlayerModel", true, false
	)
	if models.is_empty():
		_failures.append("%s has no UltraPlayerModel" % CHARACTER_PLAYER)
	else:
		EditorInterface.edit_node(models[0])
		var shown := await _wait_until(
			func() -> bool:
				return (
					_button_with(EditorInterface.get_inspector(), PlayerMakerInspector.BUTTON_TEXT)
					!= null
				)
		)
		var button := _button_with(
			EditorInterface.get_inspector(), PlayerMakerInspector.BUTTON_TEXT
		)
		if not shown:
			_failures.append(
				'the model\'s inspector has no "%s" button' % PlayerMakerInspector.BUTTON_TEXT
			)
		else:
			button.pressed.emit()
			await _frames(5)
			if maker.is_asking_to_overwrite():
				_log(
					(
						'the model\'s "%s" button asks to overwrite %s'
						% [button.text, CHARACTER_PLAYER]
					)
				)
			else:
				_failures.append(
					(
						"the inspector button did not ask to overwrite %s (report: %s)"
						% [CHARACTER_PLAYER, maker.last_report]
					)
				)
			maker.answer_overwrite(false)
	if FileAccess.get_file_as_bytes(CHARACTER_PLAYER) != before:
		_failures.append("%s changed" % CHARACTER_PLAYER)


## Opens [param path] in the editor and waits until it is the edited scene (false after the
## wait's limit, with the failure recorded).
func _open(path: String) -> bool:
	EditorInterface.open_scene_from_path(path)
	var opened := await _wait_until(
		func() -> bool:
			var edited := EditorInterface.get_edited_scene_root()
			return edited != null and edited.scene_file_path == path
	)
	if not opened:
		var edited := EditorInterface.get_edited_scene_root()
		_failures.append(
			(
				"the editor did not open %s (edited: %s; open: %s)"
				% [
					path,
					edited.scene_file_path if edited != null else "none",
					EditorInterface.get_open_scenes()
				]
			)
		)
	else:
		await _frames(5)
	return opened


func _find_maker(node: Node) -> PlayerMakerMenu:
	for found in node.find_children("*", "Node", true, false):
		if found is PlayerMakerMenu:
			return found as PlayerMakerMenu
	return null


## The editor's popup menu (Project → Tools) holding an item [param text], or null.
func _tool_menu_with(text: String) -> PopupMenu:
	for found in root.find_children("*", "PopupMenu", true, false):
		if _item_index(found as PopupMenu, text) >= 0:
			return found as PopupMenu
	return null


func _item_index(menu: PopupMenu, text: String) -> int:
	for i in menu.item_count:
		if menu.get_item_text(i) == text:
			return i
	return -1


func _button_with(node: Node, text: String) -> Button:
	for found in node.find_children("*", "Button", true, false):
		if (found as Button).text == text:
			return found as Button
	return null


func _frames(count: int) -> void:
	for i in count:
		await process_frame


## Edits the preset's damping function as the inspector does and waits for the game to report it.
func _check_live_edit(capture: ProbeCapture) -> void:
	var preset := load(PRESET_PATH) as UltraFloatFunctionChainDriver
	var damping: UltraFloatDampingFunction = null
	if preset != null and not preset.functions.is_empty():
		damping = preset.functions[0] as UltraFloatDampingFunction
	if damping == null:
		_failures.append("%s has no damping function to edit" % PRESET_PATH)
		return
	var before := damping.smoothness
	var undo_redo := EditorInterface.get_editor_undo_redo()
	undo_redo.create_action("Play check: smoothness")
	undo_redo.add_do_property(damping, &"smoothness", EDITED_SMOOTHNESS)
	undo_redo.add_undo_property(damping, &"smoothness", before)
	undo_redo.commit_action()
	var arrived := await _wait_until(
		func() -> bool: return is_equal_approx(capture.smoothness, EDITED_SMOOTHNESS)
	)
	if arrived:
		_log("the live edit arrived: smoothness %s -> %s in the game" % [before, EDITED_SMOOTHNESS])
	else:
		_failures.append(
			(
				"the live edit did not reach the game (it reports %s, not %s)"
				% [capture.smoothness, EDITED_SMOOTHNESS]
			)
		)
	undo_redo.get_history_undo_redo(undo_redo.get_object_history_id(damping)).undo()


## The project's Replay dock, once the editor loaded its plugins (null after the time limit).
func _wait_for_dock() -> TimelineDock:
	var found := await _wait_until(func() -> bool: return _find_dock(root) != null)
	if not found:
		_failures.append("the editor did not load the Ultraversal plugin's Replay dock")
		return null
	return _find_dock(root)


func _find_dock(node: Node) -> TimelineDock:
	if node is TimelineDock:
		return node as TimelineDock
	for child in node.get_children():
		var found := _find_dock(child)
		if found != null:
			return found
	return null


## The main run arguments' field of the editor's Customize Run Instances dialog.
func _run_arguments_edit() -> LineEdit:
	var dialogs := root.find_children("*", "RunInstancesDialog", true, false)
	if dialogs.is_empty():
		return null
	var edits := dialogs[0].find_children("*", "LineEdit", true, false)
	return null if edits.is_empty() else edits[0] as LineEdit


## Waits frame by frame until [param condition] holds; false after the wait's or the check's limit.
func _wait_until(condition: Callable) -> bool:
	var begin := Time.get_ticks_msec()
	while not condition.call():
		var now := Time.get_ticks_msec()
		if now - begin > WAIT_LIMIT_MSEC or now - _start_msec > TOTAL_LIMIT_MSEC:
			return false
		await process_frame
	return true


func _finish() -> void:
	for failure in _failures:
		printerr("[play check] FAILED: ", failure)
	var seconds := (Time.get_ticks_msec() - _start_msec) / 1000.0
	_log("%s in %.1f s" % ["passed" if _failures.is_empty() else "failed", seconds])
	quit(0 if _failures.is_empty() else 1)


func _log(text: String) -> void:
	print("[play check] ", text)
