@tool
extends EditorInspectorPlugin
## Puts a "Make a player from this model" button at the top of an [UltraPlayerModel]'s
## inspector: it makes a player from the scene the model's skeleton comes from (the plugin's
## player maker, editor/player_maker_menu.gd, does the work and shows its report).

## The button's text.
const BUTTON_TEXT := "Make a player from this model"

## Called with the model when its button is pressed (set by the plugin).
var make_callback: Callable


func _can_handle(object: Object) -> bool:
	return handles(object)


func _parse_begin(object: Object) -> void:
	add_custom_control(make_button(object as UltraPlayerModel, make_callback))


## Whether the button goes into [param object]'s inspector: an [UltraPlayerModel]'s.
static func handles(object: Object) -> bool:
	return object is UltraPlayerModel


## The button for [param model]: pressed, it calls [param callback] with the model.
static func make_button(model: UltraPlayerModel, callback: Callable) -> Button:
	var button := Button.new()
	button.text = BUTTON_TEXT
	button.tooltip_text = (
		"Guesses the bones of the scene this model's skeleton comes from, adds the six animators"
		+ " and writes <name>_player.tscn beside it (Ultraversal's player maker)."
	)
	button.icon = preload("../icons/player.svg")
	button.pressed.connect(
		func() -> void:
			if callback.is_valid() and is_instance_valid(model):
				callback.call(model)
	)
	return button
