@tool
@icon("res://addons/ultraversal/icons/ability.svg")
class_name UltraAbility
extends UltraComponent
## An ability of an entity: enabled and disabled one by one, independent of the active state.
##
## A disabled ability does not process at all. Which abilities start enabled is set per ability
## with [member enabled_on_start]. States ask [method UltraComponent.can] before relying on one.
## [br][br]An enabled ability that has work only in some states says which in [method _acts_in];
## outside them the engine does not call it at all ([method is_acting] is false), so a player
## with twenty abilities pays per frame only for those its current state needs. The StateMachine
## asks again after every switch; [method _acting_changed] lets the ability reset what it keeps
## between frames. A switch is applied at the end of a physics frame (or by a state, after the
## abilities ran), so every ability sees one state for the whole frame either way.

## Emitted after the ability was enabled (after its post-enabled hooks).
signal ability_enabled
## Emitted after the ability was disabled (after its post-disabled hooks).
signal ability_disabled

## Whether the ability is enabled when its entity starts.
@export var enabled_on_start := true

# Whether the current state is one the ability acts in (see _acts_in); kept by the StateMachine.
var _acting := true


## Whether the ability is enabled.
func is_enabled() -> bool:
	return _server != null and _server.is_ability_enabled(_entity, self)


## Same as [method is_enabled].
func is_active() -> bool:
	return is_enabled()


## Whether the ability is enabled and its entity's state is one it acts in ([method _acts_in]):
## then the engine calls its process virtuals and hooks.
func is_acting() -> bool:
	return _acting and is_enabled()


## Whether the ability has work to do while [param state] is its entity's state; override to
## name the states (default: every state). Outside them the ability is not processed. Keep it a
## pure test of [param state]: it runs after every switch.
## [codeblock]
## func _acts_in(state: UltraState) -> bool:
##     return state is MyHanging or state is MyClinging
## [/codeblock]
func _acts_in(_state: UltraState) -> bool:
	return true


## Called when the ability starts ([param _now_acting] true) or stops acting, after a switch or
## when it is enabled ([method _acts_in]); reset here what the ability keeps between frames.
func _acting_changed(_now_acting: bool) -> void:
	pass


# Sets whether the ability acts in the current state (called by the StateMachine).
func _set_acting(acting: bool) -> void:
	if acting == _acting:
		return
	_acting = acting
	_update_processing()
	_acting_changed(acting)


func _wants_processing() -> bool:
	return _acting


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
