@tool
class_name ParkourLandingHarshly
extends ParkourState
## LandingHarshly [3.2.8]: a hard landing: the body folds for a fixed time (the
## TimeDuration helper's duration), then → Crouching. The body does not move.


func _enter() -> void:
	player.velocity = Vector3.ZERO


func _component_physics_process(_delta: float) -> void:
	player.velocity = Vector3.ZERO
	if time == null or time.is_elapsed:
		queue_state_switch(ParkourCrouching)


func _required_helpers() -> Array[Script]:
	return [UltraAnimatorHelper, UltraTimeDurationHelper]
