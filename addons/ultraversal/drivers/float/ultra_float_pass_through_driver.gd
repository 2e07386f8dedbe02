@tool
@icon("res://addons/ultraversal/icons/driver_float.svg")
class_name UltraFloatPassThroughDriver
extends UltraFloatDriver
## A float driver that keeps the channel as it is: returns [code]current[/code].


func _drive(current: float, _delta: float, _context: UltraDriverContext) -> float:
	return current


func _validate_property(property: Dictionary) -> void:
	if property.name == "default_target":
		property.usage = PROPERTY_USAGE_NO_EDITOR
