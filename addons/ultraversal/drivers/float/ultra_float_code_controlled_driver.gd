@tool
@icon("res://addons/ultraversal/icons/driver_float.svg")
class_name UltraFloatCodeControlledDriver
extends UltraFloatDriver
## A float driver that returns its target as is: the state sets it with
## [method UltraFloatDriver.set_target] (until then, [member UltraFloatDriver.default_target]).


func _drive(_current: float, _delta: float, context: UltraDriverContext) -> float:
	return get_target(context)
