@tool
@icon("res://addons/ultraversal/icons/driver_vector3.svg")
class_name UltraVector3SlopeAngleTransformer
extends UltraVector3TransformerDriver
## Runs its inner driver relative to the slope under the body (a limb offset, inside a
## [UltraVector3LocalSpaceTransformer]): the input is rotated by [code]+slope_angle[/code] about
## [member axis], the output by [code]−slope_angle[/code].
##
## With the default axis (the body's right, +X) and a positive angle (downhill), offsets in front
## of the body go down and those behind it go up, so the pose leans with the slope. The state
## sets the angle every frame, for example through [method UltraAnimatorHelper.set_slope_angle].

## The axis the offsets are rotated about, in the space the inner driver works in.
@export var axis := Vector3.RIGHT:
	set(value):
		axis = value
		emit_changed()


## Sets the slope angle (radians) for this user.
func set_slope_angle(angle: float, context: UltraDriverContext = null) -> void:
	resolve_context(context).data_for(self)[&"slope_angle"] = angle


## The slope angle (radians) of this user; 0 until set.
func get_slope_angle(context: UltraDriverContext = null) -> float:
	var angle: float = resolve_context(context).data_for(self).get(&"slope_angle", 0.0)
	return angle


func _transform_input(value: Vector3, context: UltraDriverContext) -> Vector3:
	return _rotated(value, get_slope_angle(context))


func _transform_output(value: Vector3, context: UltraDriverContext) -> Vector3:
	return _rotated(value, -get_slope_angle(context))


func _rotated(value: Vector3, angle: float) -> Vector3:
	if is_zero_approx(angle) or axis.is_zero_approx():
		return value
	return value.rotated(axis.normalized(), angle)
