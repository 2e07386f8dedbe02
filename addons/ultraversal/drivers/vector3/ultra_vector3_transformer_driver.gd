@tool
@icon("res://addons/ultraversal/icons/driver_vector3.svg")
class_name UltraVector3TransformerDriver
extends UltraVector3Driver
## Base of the Vector3 drivers that run an inner driver in another space:
## [code]transform_output(inner.drive(transform_input(current), Δt))[/code].
##
## Extend it and override [method _transform_input] and [method _transform_output]. Targets set
## from code go to the inner driver; with no inner driver the channel is kept as it is.

## The driver run in the transformed space.
@export var inner: UltraVector3Driver:
	set(value):
		inner = value
		emit_changed()


## The lengths the body fit scales ([UltraBodyFit]), each by the measure it follows.
static func body_fit_table() -> Dictionary:
	return {
		&"inner": UltraBodyFit.Rule.INHERIT,
	}


## The inner driver.
func get_nested() -> Array[UltraDriverResource]:
	var nested: Array[UltraDriverResource] = []
	append_if_set(nested, inner)
	return nested


func _drive(current: Vector3, delta: float, context: UltraDriverContext) -> Vector3:
	if inner == null:
		return current
	return _transform_output(
		inner.drive(_transform_input(current, context), delta, context), context
	)


## The channel's value as the inner driver sees it.
func _transform_input(value: Vector3, _context: UltraDriverContext) -> Vector3:
	return value


## The inner driver's result back in the channel's space.
func _transform_output(value: Vector3, _context: UltraDriverContext) -> Vector3:
	return value


func _target_driver() -> UltraVector3Driver:
	return self if inner == null else inner._target_driver()


func _validate_property(property: Dictionary) -> void:
	if property.name == "default_target":
		property.usage = PROPERTY_USAGE_NO_EDITOR
