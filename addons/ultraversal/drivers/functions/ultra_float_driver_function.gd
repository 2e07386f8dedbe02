@tool
@icon("res://addons/ultraversal/icons/driver_function.svg")
class_name UltraFloatDriverFunction
extends UltraDriverResource
## One step of a float function chain: [code]execute(target, current, delta) -> target[/code].
##
## An [UltraFloatFunctionChainDriver] runs its functions in order: the first gets the driver's
## target, each next one gets the result of the one before; the last result is the channel's new
## value. [param current] is the channel's value before this frame.


## This function's new target, from the chain's [param target] so far and the channel's
## [param current] value, after [param delta] seconds.
func execute(
	target: float, _current: float, _delta: float, _context: UltraDriverContext = null
) -> float:
	return target
