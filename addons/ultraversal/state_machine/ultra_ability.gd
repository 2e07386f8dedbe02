@tool
@icon("res://addons/ultraversal/icons/ability.svg")
class_name UltraAbility
extends UltraComponent
## An ability of an entity: enabled and disabled one by one, independent of the active state.
##
## A disabled ability does not process at all. Which abilities start enabled is set per ability
## with [member enabled_on_start]. States ask [method UltraComponent.can] before relying on one.

## Emitted after the ability was enabled (after its post-enabled hooks).
signal ability_enabled
## Emitted after the ability was disabled (after its post-disabled hooks).
signal ability_disabled

## Whether the ability is enabled when its entity starts.
@export var enabled_on_start := true


## Whether the ability is enabled.
func is_enabled() -> bool:
	return _server != null and _server.is_ability_enabled(_entity, self)


## Same as [method is_enabled].
func is_active() -> bool:
	return is_enabled()


## Called when the ability is enabled, between the enabled slots.
func _enabled() -> void:
	pass


## Called when the ability is disabled, between the disabled slots.
func _disabled() -> void:
	pass


func _handle(event: Event, delta: float) -> void:
	match event:
		Event.ENABLED:
			_enabled()
		Event.DISABLED:
			_disabled()
		_:
			super(event, delta)


func _framework_script() -> Script:
	return UltraAbility


func _kind() -> String:
	return "ability"
