@tool
class_name ParkourCrouching
extends ParkourStationaryState
## Crouching [3.2.10]: standing still, crouched. The same floor logic as Default, a lower
## pose and shorter colliders; stands up (→ Default) once crouch is released and there is head
## room (the [UltraCrouchingHelper] checks it every frame).
##
## Helpers: Physics, NaturalBodyRotation, Crouching, Colliders (the crouched set), Animator.


## Called by the Crouching helper when there is room and crouch is not held.
func uncrouch() -> void:
	queue_state_switch(ParkourDefault)


func _required_helpers() -> Array[Script]:
	return [UltraAnimatorHelper, UltraPhysicsHelper, UltraCrouchingHelper]
