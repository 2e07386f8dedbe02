@tool
@icon("res://addons/ultraversal/icons/driver_float.svg")
class_name UltraFloatSlopeAngleTransformer
extends UltraFloatTransformerDriver
## Runs its inner driver relative to the slope under the body (an angle channel such as the
## core tilt): input [code]+ slope_angle[/code], output [code]− slope_angle[/code].
##
## The state measures the slope and sets it every frame, for example through
## [method UltraAnimatorHelper.set_slope_angle] (radians, positive downhill).


## Sets the slope angle (radians) for this user.
func set_slope_angle(angle: float, context: UltraDriverContext = null) -> void:
	resolve_context(context).data_for(self)[&"slope_angle"] = angle


## The slope angle (radians) of this user; 0 until set.
func get_slope_angle(context: UltraDriverContext = null) -> float:
	var angle: float = resolve_context(context).data_for(self).get(&"slope_angle", 0.0)
	return angle


func _transform_input(value: float, context: UltraDriverContext) -> float:
	return value + get_slope_angle(context)


func _transform_output(value: float, context: UltraDriverContext) -> float:
	return value - get_slope_angle(context)
