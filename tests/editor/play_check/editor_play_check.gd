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
## [br]Then it undoes the edit, stops the game and quits: exit code 0 when all three held, 1
## otherwise (each failure printed). Nothing is saved.

const PROBE_SCENE := "res://tests/editor/play_check/live_probe.tscn"
const PRESET_PATH := "res://tutorials/02_drivers/sphere_height.tres"
const TimelineDock := preload("res://addons/ultraversal/editor/timeline_dock.gd")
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
	_finish()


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
