@tool
extends EditorPlugin
## Registers Ultraversal in the editor: the [code]StateMachine[/code] autoload (when the plugin
## is enabled) and, as later subsystems arrive, their docks, debugger and gizmo plugins.
## [method _exit_tree] removes what [method _enter_tree] added, in reverse order.

const AUTOLOAD_NAME := "StateMachine"
const AUTOLOAD_PATH := "res://addons/ultraversal/state_machine/state_machine.gd"


func _enable_plugin() -> void:
	if not ProjectSettings.has_setting("autoload/" + AUTOLOAD_NAME):
		add_autoload_singleton(AUTOLOAD_NAME, AUTOLOAD_PATH)


func _disable_plugin() -> void:
	if ProjectSettings.has_setting("autoload/" + AUTOLOAD_NAME):
		remove_autoload_singleton(AUTOLOAD_NAME)
