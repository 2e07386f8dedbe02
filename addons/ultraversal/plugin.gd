@tool
extends EditorPlugin
## Registers Ultraversal in the editor: the [code]StateMachine[/code] autoload (when the plugin is
## enabled), the replay timeline dock in the bottom panel, the debugger plugin that streams
## the running game's frames into it, and the player maker: Project → Tools → "Ultraversal: Make
## a player from this scene" and the "Make a player from this model" button of an
## [UltraPlayerModel]'s inspector. [method _exit_tree] removes them in reverse order.

const UltraReplayFrame := preload("res://addons/ultraversal/replay/ultra_replay_frame.gd")
const AUTOLOAD_NAME := "StateMachine"
const AUTOLOAD_PATH := "res://addons/ultraversal/state_machine/state_machine.gd"
const TimelineDock := preload("editor/timeline_dock.gd")
const DebuggerPlugin := preload("editor/debugger_plugin.gd")
const ReplayPreview := preload("editor/replay_preview.gd")
const PlayerMakerMenu := preload("editor/player_maker_menu.gd")
const PlayerMakerInspector := preload("editor/player_maker_inspector.gd")
## Project setting (Project Settings → Ultraversal → Replay): the model scene the 3D preview poses.
const PREVIEW_MODEL_SETTING := "ultraversal/replay/preview_model"
## Its default: the parkour player's mannequin. The addon download carries it under
## [code]res://addons/ultraversal/parkour/[/code], and `make package` rewrites this path to
## there (docs/PACKAGING.md), so the default exists in a project that has only the addon.
const DEFAULT_PREVIEW_MODEL := "res://scenes/mannequin/mannequin.tscn"

var _dock: EditorDock
var _timeline: TimelineDock
var _debugger: DebuggerPlugin
var _preview: ReplayPreview
var _maker: PlayerMakerMenu
var _maker_inspector: PlayerMakerInspector


func _enable_plugin() -> void:
	if not ProjectSettings.has_setting("autoload/" + AUTOLOAD_NAME):
		add_autoload_singleton(AUTOLOAD_NAME, AUTOLOAD_PATH)


func _disable_plugin() -> void:
	if ProjectSettings.has_setting("autoload/" + AUTOLOAD_NAME):
		remove_autoload_singleton(AUTOLOAD_NAME)


func _enter_tree() -> void:
	_register_settings()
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
	_timeline.compare_frame_selected.connect(_show_ghost)
	scene_changed.connect(func(_root: Node) -> void: _remove_preview())
	_maker = PlayerMakerMenu.new()
	EditorInterface.get_base_control().add_child(_maker)
	add_tool_menu_item(PlayerMakerMenu.MENU_ITEM, _maker.make_from_edited_scene)
	_maker_inspector = PlayerMakerInspector.new()
	_maker_inspector.make_callback = _maker.make_from_model
	add_inspector_plugin(_maker_inspector)


func _exit_tree() -> void:
	if _maker_inspector != null:
		remove_inspector_plugin(_maker_inspector)
		_maker_inspector = null
	if _maker != null:
		remove_tool_menu_item(PlayerMakerMenu.MENU_ITEM)
		_maker.queue_free()
		_maker = null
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
		else:
			push_warning(
				(
					"[ultraversal] replay preview: no model at %s (Project Settings → %s)"
					% [path, PREVIEW_MODEL_SETTING]
				)
			)
		root.add_child(_preview)
	_preview.bone_names = (
		_timeline.replay.bone_names if _timeline.replay != null else PackedStringArray()
	)
	_preview.show_frame(frame)


## Poses the second run's ghost in the preview (hides it for [code]null[/code]).
func _show_ghost(frame: UltraReplayFrame) -> void:
	if _preview != null and is_instance_valid(_preview):
		_preview.show_ghost(frame)


func _remove_preview() -> void:
	if _preview != null and is_instance_valid(_preview):
		_preview.queue_free()
	_preview = null


## Shows the preview model's, the player maker template's and the settings file's Project
## Settings (saved only when changed).
func _register_settings() -> void:
	if not ProjectSettings.has_setting(PREVIEW_MODEL_SETTING):
		ProjectSettings.set_setting(PREVIEW_MODEL_SETTING, DEFAULT_PREVIEW_MODEL)
	ProjectSettings.set_initial_value(PREVIEW_MODEL_SETTING, DEFAULT_PREVIEW_MODEL)
	(
		ProjectSettings
		. add_property_info(
			{
				"name": PREVIEW_MODEL_SETTING,
				"type": TYPE_STRING,
				"hint": PROPERTY_HINT_FILE,
				"hint_string": "*.tscn,*.scn",
			}
		)
	)
	ProjectSettings.set_as_basic(PREVIEW_MODEL_SETTING, true)
	# The player maker's template player.
	var template_setting := PlayerMakerMenu.TEMPLATE_SETTING
	if not ProjectSettings.has_setting(template_setting):
		ProjectSettings.set_setting(template_setting, PlayerMakerMenu.DEFAULT_TEMPLATE)
	ProjectSettings.set_initial_value(template_setting, PlayerMakerMenu.DEFAULT_TEMPLATE)
	(
		ProjectSettings
		. add_property_info(
			{
				"name": template_setting,
				"type": TYPE_STRING,
				"hint": PROPERTY_HINT_FILE,
				"hint_string": "*.tscn,*.scn",
			}
		)
	)
	ProjectSettings.set_as_basic(template_setting, true)
	# The options menu's settings file (UltraSettings): a path, or empty for none.
	var file_setting := UltraSettings.FILE_SETTING
	if not ProjectSettings.has_setting(file_setting):
		ProjectSettings.set_setting(file_setting, UltraSettings.DEFAULT_FILE)
	ProjectSettings.set_initial_value(file_setting, UltraSettings.DEFAULT_FILE)
	ProjectSettings.add_property_info({"name": file_setting, "type": TYPE_STRING})
