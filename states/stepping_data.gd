@tool
class_name ParkourSteppingData
extends Resource
## What the step detector found for the Stepping state [3.2.3]: where the body can stand
## after the step. Shared by the ParkourDetectStep ability and the Stepping state of one player
## (keep it local to the scene: it holds that player's runtime values).

## Candidate positions for the body after the step (global; feet level).
var target_positions: PackedVector3Array = []


## The candidate nearest to [param from] ([param from] itself when there is none).
func nearest_target(from: Vector3) -> Vector3:
	var best := from
	var best_distance := INF
	for target in target_positions:
		var distance := from.distance_squared_to(target)
		if distance < best_distance:
			best_distance = distance
			best = target
	return best
