extends RefCounted
## The body targets a gait animation gives at one moment of the cycle, in body-local space
## (metres; x right, y up, −z forward) and radians.

## Sideways sway of the core (towards the stance foot).
var core_x_offset := 0.0
## Bob of the core.
var core_y_offset := 0.0
## Forward lean of the core, in radians.
var core_tilt := 0.0
## Counter-rotation of the spine against the legs, in radians.
var spine_twist := 0.0
## Left foot position relative to the body.
var left_foot := Vector3.ZERO
## Right foot position relative to the body.
var right_foot := Vector3.ZERO
## Left hand position relative to the body.
var left_hand := Vector3.ZERO
## Right hand position relative to the body.
var right_hand := Vector3.ZERO
