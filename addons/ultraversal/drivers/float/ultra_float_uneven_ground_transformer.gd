@tool
@icon("res://addons/ultraversal/icons/driver_float.svg")
class_name UltraFloatUnevenGroundTransformer
extends UltraFloatTransformerDriver
## Adds the state's ground adjustment to its inner driver's result (the core Y offset on uneven
## ground): input [code]− adjustment[/code], output [code]+ adjustment[/code].
##
## The adjustment (for the Default state: the lower foot's floor height minus the body's) is
## taken out before the inner driver runs and added back after, so the inner driver animates the
## pose as if on even ground, and a change of the adjustment is smoothed like any other motion of
## the channel. Set it every frame, for example through
## [method UltraAnimatorHelper.set_ground_adjustment].


## Sets the ground adjustment (metres) for this user.
func set_ground_adjustment(adjustment: float, context: UltraDriverContext = null) -> void:
	resolve_context(context).data_for(self)[&"ground_adjustment"] = adjustment


## The ground adjustment (metres) of this user; 0 until set.
func get_ground_adjustment(context: UltraDriverContext = null) -> float:
	var adjustment: float = resolve_context(context).data_for(self).get(&"ground_adjustment", 0.0)
	return adjustment


func _transform_input(value: float, context: UltraDriverContext) -> float:
	return value - get_ground_adjustment(context)


func _transform_output(value: float, context: UltraDriverContext) -> float:
	return value + get_ground_adjustment(context)
