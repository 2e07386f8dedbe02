@tool
@icon("res://addons/ultraversal/icons/helper.svg")
class_name UltraNaturalBodyRotationHelper
extends UltraPlayerHelper
## The NaturalBodyRotation mixin [3.1.5]: the player's [member UltraPlayer.body_y_rotation]
## follows its look yaw ([code]look_angle.x[/code]) the way a person turns.
##
## On enter the target is the look yaw (the body turns to face where the player looks). Each
## physics frame (post slot) applies [method UltraNaturalBodyRotationConfig.follow]: within the
## soft threshold only the head turns, past it the body turns towards the look with
## frame-rate independent damping, and it never lags more than the hard threshold.

## The thresholds and smoothness (shared; per-player state stays on this node).
@export var config: UltraNaturalBodyRotationConfig = UltraNaturalBodyRotationConfig.new():
	set(value):
		config = value
		update_configuration_warnings()

## The yaw the body is turning towards, in radians.
var target_yaw := 0.0


func _pre_enter() -> void:
	var found := _require_player()
	if found != null:
		target_yaw = found.look_angle.x


func _post_physics_process(delta: float) -> void:
	var found := _require_player()
	if found == null or config == null:
		return
	var result := config.step(found.body_y_rotation, target_yaw, found.look_angle.x, delta)
	found.body_y_rotation = result.x
	target_yaw = result.y


func _get_helper_warnings(candidate_host: UltraComponent) -> PackedStringArray:
	var warnings := super(candidate_host)
	if config == null:
		warnings.append("Set Config: the thresholds and the smoothness.")
	return warnings
