@tool
@icon("res://addons/ultraversal/icons/driver_vector3.svg")
class_name UltraVector3PassThroughDriver
extends UltraVector3Driver
## A Vector3 driver that keeps the channel as it is: returns [code]current[/code].


func _drive(current: Vector3, _delta: float, _context: UltraDriverContext) -> Vector3:
	return current


func _validate_property(property: Dictionary) -> void:
	if property.name == "default_target":
		property.usage = PROPERTY_USAGE_NO_EDITOR
