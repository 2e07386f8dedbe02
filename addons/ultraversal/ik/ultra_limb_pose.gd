extends RefCounted
## The result of one UltraLimbIK.solve(): joint positions and the two bone rotations.
##
## Positions are in the space of the solver's input (the skeleton's space for the animators).
## The rotations are the bones' rotations in that space, in the solver's canonical bone frame:
## [code]+Y[/code] runs along the bone, [code]-Z[/code] faces the side the middle joint folds
## to and the hinge is the bone's [code]X[/code] axis. Reuse one instance per limb (pass it as
## [code]out[/code]) so solving allocates nothing.

const UltraLimbPose := preload("res://addons/ultraversal/ik/ultra_limb_pose.gd")

## Where the limb starts (the shoulder or hip), after sanitising.
var root := Vector3.ZERO
## The middle joint (elbow or knee).
var elbow := Vector3.DOWN
## Where the limb ends (wrist or ankle): the target, or the closest reachable point to it.
var end := Vector3.DOWN
## The unit direction the middle joint was pushed to (perpendicular to the limb vector).
var bend_direction := Vector3.FORWARD
## The upper bone's rotation: [code]upper_rotation * Vector3.UP[/code] points from root to elbow.
var upper_rotation := Quaternion.IDENTITY
## The lower bone's rotation: [code]lower_rotation * Vector3.UP[/code] points from elbow to end.
var lower_rotation := Quaternion.IDENTITY
## Whether [member end] is the requested target (false when it was out of reach or invalid).
var reached := false
## The limb vector's length after clamping (root to [member end]).
var limb_length := 0.0


## The end position the two rotations give ([code]root + R_u·UP·a + R_l·UP·b[/code]):
## forward kinematics, to check a solve.
func forward_end(len_upper: float, len_lower: float) -> Vector3:
	return root + upper_rotation * Vector3.UP * len_upper + lower_rotation * Vector3.UP * len_lower


## A copy, for keeping a result while the original is reused.
func duplicate_pose() -> UltraLimbPose:
	var copy := UltraLimbPose.new()
	copy.root = root
	copy.elbow = elbow
	copy.end = end
	copy.bend_direction = bend_direction
	copy.upper_rotation = upper_rotation
	copy.lower_rotation = lower_rotation
	copy.reached = reached
	copy.limb_length = limb_length
	return copy
