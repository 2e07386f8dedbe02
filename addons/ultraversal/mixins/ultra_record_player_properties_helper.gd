@tool
@icon("res://addons/ultraversal/icons/helper.svg")
class_name UltraRecordPlayerPropertiesHelper
extends UltraPlayerHelper
## The RecordPlayerProperties mixin [3.1.8]: after each physics frame, stores the player's
## global position and velocity as [member UltraPlayer.previous_position] and
## [member UltraPlayer.previous_velocity], which the next frame's logic reads.
##
## Runs in the post physics slot: put it after the Physics helper so it records where the body
## ended up.


func _post_physics_process(_delta: float) -> void:
	var found := _require_player()
	if found != null:
		found.previous_position = found.global_position
		found.previous_velocity = found.velocity
