@tool
@icon("res://addons/ultraversal/icons/driver_float.svg")
class_name UltraFloatFunctionChainDriver
extends UltraFloatDriver
## A float driver that runs a chain of functions: the usual way to animate a channel.
##
## The first function gets the driver's target ([member UltraFloatDriver.default_target] or the
## one set from code), each next one the result of the one before; the last result is returned.
## With no functions the target itself is returned.
## [codeblock]
## [Constant 0.5, Damping 0.1]   # move to 0.5, halving the distance every 0.1 s
## [/codeblock]

## The functions, run top to bottom.
@export var functions: Array[UltraFloatDriverFunction] = []:
	set(value):
		functions = value
		emit_changed()


## The lengths the body fit scales ([UltraBodyFit]), each by the measure it follows.
static func body_fit_table() -> Dictionary:
	return {
		&"functions": UltraBodyFit.Rule.INHERIT,
	}


## The functions of the chain, without empty slots.
func get_nested() -> Array[UltraDriverResource]:
	var nested: Array[UltraDriverResource] = []
	for function in functions:
		append_if_set(nested, function)
	return nested


func _drive(current: float, delta: float, context: UltraDriverContext) -> float:
	# get_target(context), inlined (this runs for every channel every frame): a chain owns its
	# target, and its values are only read here.
	var target := default_target
	var values: Variant = context.values_by_id.get(get_instance_id())
	if values != null:
		target = (values as Dictionary).get(&"target", default_target)
	for function in functions:
		if function != null:
			target = function.execute(target, current, delta, context)
	return target
