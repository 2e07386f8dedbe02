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
	var data := resolved.data_for(self)
	var was: Variant = data.get(&"enabled")
	if was is bool and was == enabled:
		# Set again to what it is (a state may set it every frame): the drivers stay the same.
		return
	data[&"enabled"] = enabled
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
