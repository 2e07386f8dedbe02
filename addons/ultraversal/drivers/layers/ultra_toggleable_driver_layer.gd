@tool
@icon("res://addons/ultraversal/icons/driver_layer.svg")
class_name UltraToggleableDriverLayer
extends UltraDriverLayer
## A [UltraDriverLayer] that can be switched off: disabled, it overrides nothing, so the layers
## below it show through (the Default state's Balancing layer).
##
## [member is_enabled] is the preset's starting value; a state switches it for its own user with
## [method set_enabled] (or [method UltraAnimatorHelper.set_layer_enabled]); a reset (state
## enter) forgets that choice.

## Whether the layer starts enabled.
@export var is_enabled := true:
	set(value):
		is_enabled = value
		emit_changed()


## Enables or disables the layer for this user.
func set_enabled(enabled: bool, context: UltraDriverContext = null) -> void:
	var resolved := resolve_context(context)
	resolved.data_for(self)[&"enabled"] = enabled
	resolved.note_choice_changed()


## Whether the layer is enabled for this user ([member is_enabled] until set).
func get_enabled(context: UltraDriverContext = null) -> bool:
	var enabled: bool = resolve_context(context).data_for(self).get(&"enabled", is_enabled)
	return enabled


func _get_override(
	channel: UltraAnimationChannels.Channel, context: UltraDriverContext
) -> UltraDriverResource:
	if not get_enabled(context):
		return null
	return super(channel, context)
