@tool
class_name ParkourClimbingUpTopOut
extends ParkourClimbingUp
## ClimbingUpTopOut [3.3] ("climbs onto the obstacle after pulling up"; design:
## docs/DESIGN.md, "Ledges and walls"): from Clinging, quicker than the muscle-up — the feet
## push off the wall and a knee comes up onto the edge (its preset), a shorter rise and a
## longer step forward (see [ParkourClimbingUp] for the path and the ending).


func _init() -> void:
	super()
	rise_share = 0.5
