@tool
class_name ParkourDefault
extends ParkourStationaryState
## Default [3.2.1]: the player stands still. The speed left from moving damps to zero, the
## feet stand on the floor the floor matrix finds, and a foot over a gap lifts (Balancing).
##
## Leaves by the abilities (Move → Moving, Jump → Jumping, Crouch → Crouching) or to Falling
## when nothing is under the feet. Helpers: Physics, NaturalBodyRotation, Animator.


func _required_helpers() -> Array[Script]:
	return [UltraAnimatorHelper, UltraPhysicsHelper, UltraNaturalBodyRotationHelper]
