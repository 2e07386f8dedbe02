@tool
extends EditorPlugin
## Test tool of [code]make package-check[/code], not shipped: in a project that just installed
## the addon download, it enables the Ultraversal plugin the way its checkbox in Project Settings
## → Plugins does ([method EditorInterface.set_plugin_enabled]: the plugin's
## [code]_enable_plugin[/code] adds the StateMachine autoload and the editor saves
## [code]project.godot[/code]), prints the result and quits. tools/package_check.py copies it
## into the checked project and removes it afterwards.

## The addon folder's name, as the Plugins tab knows it.
const PLUGIN := "ultraversal"
## Seconds to wait for the editor's delayed save of the project settings.
const SAVE_WAIT := 4.0


func _ready() -> void:
	_enable.call_deferred()


func _enable() -> void:
	for i in 10:
		await get_tree().process_frame
	EditorInterface.set_plugin_enabled(PLUGIN, true)
	# The editor saves project.godot on a short timer after a settings change, as it does when
	# the checkbox is ticked; quitting earlier would lose the change.
	await get_tree().create_timer(SAVE_WAIT).timeout
	print("PACKAGE_CHECK plugin enabled: ", EditorInterface.is_plugin_enabled(PLUGIN))
	get_tree().quit(0 if EditorInterface.is_plugin_enabled(PLUGIN) else 1)
