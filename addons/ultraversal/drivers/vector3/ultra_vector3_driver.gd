@tool
@icon("res://addons/ultraversal/icons/driver_vector3.svg")
class_name UltraVector3Driver
extends UltraDriverResource
## Base of the drivers of one Vector3 channel: [code]new = drive(current, delta)[/code].
##
## Every physics frame the animator gives a channel's driver the channel's current value and the
## step, and writes back what it returns. A driver's [i]target[/i] starts at
## [member default_target] (set in the inspector) and can be changed per user from code with
## [method set_target] (a state steering a channel). Wrapping drivers (fixed-time, transformers)
## pass targets on to their inner driver.
## [br][br]Extend it and override [method _drive]; keep per-frame values in
## [code]resolve_context(context).data_for(self)[/code], never in member variables.

## The target this driver starts from, before code sets one with [method set_target].
@export var default_target := Vector3.ZERO:
	set(value):
		default_target = value
		emit_changed()


## The channel's next value, from its [param current] value after [param delta] seconds.
## [br][param context] holds this user's runtime values ([code]null[/code]: the driver's own).
func drive(current: Vector3, delta: float, context: UltraDriverContext = null) -> Vector3:
	return _drive(current, delta, context if context != null else UltraDriverContext.get_default())


## Sets the target used by this user from now on (until [method UltraDriverResource.reset]).
func set_target(value: Vector3, context: UltraDriverContext = null) -> void:
	resolve_context(context).data_for(_target_driver())[&"target"] = value


## The target in [param context]: the one set from code, else [member default_target].
func get_target(context: UltraDriverContext = null) -> Vector3:
	var owner_driver := _target_driver()
	var data := resolve_context(context).data_for(owner_driver)
	var target: Vector3 = data.get(&"target", owner_driver.default_target)
	return target


## What the driver computes; [param context] is never [code]null[/code] here.
func _drive(current: Vector3, _delta: float, _context: UltraDriverContext) -> Vector3:
	return current


## The driver whose target [method set_target] sets: this one, or a wrapper's inner driver.
func _target_driver() -> UltraVector3Driver:
	return self
