@tool
extends EditorPlugin
## Registers Ultraversal in the editor: the [code]StateMachine[/code] autoload (when the plugin is
## enabled), the replay timeline dock in the bottom panel, and the debugger plugin that streams
## the running game's frames into it. [method _exit_tree] removes them in reverse order.

const AUTOLOAD_NAME := "StateMachine"
const AUTOLOAD_PATH := "res://addons/ultraversal/state_machine/state_machine.gd"
const TimelineDock := preload("editor/timeline_dock.gd")
const DebuggerPlugin := preload("editor/debugger_plugin.gd")

var _dock: EditorDock
var _timeline: TimelineDock
var _debugger: DebuggerPlugin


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


func _exit_tree() -> void:
	if _debugger != null:
		remove_debugger_plugin(_debugger)
		_debugger = null
	if _dock != null:
		remove_dock(_dock)
		_dock.queue_free()
		_dock = null
		_timeline = null
