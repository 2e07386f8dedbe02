@tool
@icon("res://addons/ultraversal/icons/driver_layer.svg")
class_name UltraBinaryChoiceDriverLayer
extends UltraDriverLayerBase
## Uses one of two layers: [member layer_a] or [member layer_b], chosen by
## [member selected_layer] (a leading-foot pose and its mirror, say).
##
## [member selected_layer] is the preset's starting choice; a state chooses for its own user with
## [method select]; a reset (state enter) forgets that choice.

## The layer used while [member selected_layer] is off.
@export var layer_a: UltraDriverLayerBase:
	set(value):
		layer_a = value
		emit_changed()
## The layer used while [member selected_layer] is on.
@export var layer_b: UltraDriverLayerBase:
	set(value):
		layer_b = value
		emit_changed()
## The starting choice: off uses [member layer_a], on uses [member layer_b].
@export var selected_layer := false:
	set(value):
		selected_layer = value
		emit_changed()


## The lengths the body fit scales ([UltraBodyFit]), each by the measure it follows.
static func body_fit_table() -> Dictionary:
	return {
		&"layer_a": UltraBodyFit.Rule.OWN,
		&"layer_b": UltraBodyFit.Rule.OWN,
	}


## Chooses [member layer_b] ([code]true[/code]) or [member layer_a] for this user.
func select(use_layer_b: bool, context: UltraDriverContext = null) -> void:
	var resolved := resolve_context(context)
	var data := resolved.data_for(self)
	var was: Variant = data.get(&"selected")
	if was is bool and was == use_layer_b:
		# Chosen again (a state may choose every frame): the drivers stay the same.
		return
	data[&"selected"] = use_layer_b
	resolved.note_choice_changed()


## Whether this user uses [member layer_b] ([member selected_layer] until [method select]).
func get_selected(context: UltraDriverContext = null) -> bool:
	var selected: bool = resolve_context(context).data_for(self).get(&"selected", selected_layer)
	return selected


## The layer this user uses now (may be [code]null[/code]).
func get_active_layer(context: UltraDriverContext = null) -> UltraDriverLayerBase:
	return layer_b if get_selected(context) else layer_a


## Both layers.
func get_nested() -> Array[UltraDriverResource]:
	var nested: Array[UltraDriverResource] = []
	append_if_set(nested, layer_a)
	append_if_set(nested, layer_b)
	return nested


func _get_override(
	channel: UltraAnimationChannels.Channel, context: UltraDriverContext
) -> UltraDriverResource:
	var layer := get_active_layer(context)
	return null if layer == null else layer.get_channel_override(channel, context)
