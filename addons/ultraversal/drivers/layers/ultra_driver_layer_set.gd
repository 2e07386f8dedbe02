@tool
@icon("res://addons/ultraversal/icons/driver_layer.svg")
class_name UltraDriverLayerSet
extends UltraDriverLayerBase
## A stack of layers: for each channel, the override of the [b]last[/b] layer that has one.
##
## Later layers sit on top: iterating from the last layer to the first, the first non-null
## override wins; a channel no layer overrides damps to zero. Disable a
## [UltraToggleableDriverLayer] in the stack and the layers under it show through.
## [codeblock]
## layers = [Base, Balancing]   # Balancing's feet win while it is enabled
## [/codeblock]

## The layers, bottom first: later layers override earlier ones.
@export var layers: Array[UltraDriverLayerBase] = []:
	set(value):
		layers = value
		emit_changed()


## The lengths the body fit scales ([UltraBodyFit]), each by the measure it follows.
static func body_fit_table() -> Dictionary:
	return {
		&"layers": UltraBodyFit.Rule.OWN,
	}


## The layers, without empty slots.
func get_nested() -> Array[UltraDriverResource]:
	var nested: Array[UltraDriverResource] = []
	for layer in layers:
		append_if_set(nested, layer)
	return nested


func _get_override(
	channel: UltraAnimationChannels.Channel, context: UltraDriverContext
) -> UltraDriverResource:
	for i in range(layers.size() - 1, -1, -1):
		var layer := layers[i]
		if layer == null:
			continue
		var driver := layer.get_channel_override(channel, context)
		if driver != null:
			return driver
	return null
