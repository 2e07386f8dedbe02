@tool
class_name ParkourClimbingUpMuscleUp
extends ParkourClimbingUp
## ClimbingUpMuscleUp [3.3] ("pulls up from hanging"; design: docs/DESIGN.md, "Ledges and
## walls"): from Hanging, the arms pull the free-hanging body up until the chest clears the
## edge, then push it forward onto the top — a long rise (see [ParkourClimbingUp] for the path
## and the ending: Crouching or Default on the top).


func _init() -> void:
	super()
	rise_share = 0.65
