extends Node3D
## The game side of the editor play check (editor_play_check.gd): a scene the editor runs. Its
## [UltraReplayRecorder] streams replay frames to the editor's Replay dock (the project's
## debugger plugin, messages [code]ultraversal:frame[/code]), and every physics frame it reports
## the smoothness of tutorial 02's driver preset (a sub-resource of the [code].tres[/code]) as
## [code]uvprobe:smoothness[/code], so the editor sees a live inspector edit arrive.

## The driver preset whose first function the editor edits.
const PRESET_PATH := "res://tutorials/02_drivers/sphere_height.tres"

var _preset: UltraFloatFunctionChainDriver


func _ready() -> void:
	_preset = load(PRESET_PATH) as UltraFloatFunctionChainDriver


func _physics_process(_delta: float) -> void:
	if not EngineDebugger.is_active() or _preset == null or _preset.functions.is_empty():
		return
	var damping := _preset.functions[0] as UltraFloatDampingFunction
	if damping != null:
		EngineDebugger.send_message("uvprobe:smoothness", [damping.smoothness])
