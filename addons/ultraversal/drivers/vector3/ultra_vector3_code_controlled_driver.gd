@tool
@icon("res://addons/ultraversal/icons/driver_vector3.svg")
class_name UltraVector3CodeControlledDriver
extends UltraVector3Driver
## A Vector3 driver that returns its target as is: the state sets it with
## [method UltraVector3Driver.set_target] (until then, [member UltraVector3Driver.default_target]).


func _drive(_current: Vector3, _delta: float, context: UltraDriverContext) -> Vector3:
	return get_target(context)
