@tool
class_name UltraNaturalBodyRotationConfig
extends Resource
## How the body turns after the look (NaturalBodyRotation [3.1.5]): the head turns freely
## within a soft angle, past it the body follows, and it never lags more than a hard angle.
##
## [method follow] is the whole rule, pure: tested directly and shared by every state.

const UltraDamping := preload("res://addons/ultraversal/drivers/interpolation/ultra_damping.gd")

## Past this angle between the look and the body, the body starts turning towards the look.
@export_range(0.0, 180.0, 0.1, "radians_as_degrees")
var head_follow_angle_soft_threshold := deg_to_rad(30.0):
	set(value):
		head_follow_angle_soft_threshold = value
		emit_changed()
## The body is never further than this from the look (it is clamped there at once).
@export_range(0.0, 180.0, 0.1, "radians_as_degrees")
var head_follow_angle_hard_threshold := deg_to_rad(80.0):
	set(value):
		head_follow_angle_hard_threshold = value
		emit_changed()
## λ of the turn's angle damping: how many times a second the body halves its remaining turn
## (0: at once). See UltraDamping.
@export_range(0.0, 60.0, 0.1, "or_greater", "suffix:1/s") var rotation_smoothness := 10.0:
	set(value):
		rotation_smoothness = value
		emit_changed()


## Frame-rate independent angle damping the short way: UltraDamping.damp_angle().
static func damp_angle(from: float, to: float, smoothness: float, delta: float) -> float:
	return UltraDamping.damp_angle(from, to, smoothness, delta)


## One frame of the rule: returns [code]Vector2(new body yaw, new target yaw)[/code].
## [br]1. past the soft threshold the target becomes the look; 2. the body damps towards the
## target; 3. it is clamped to within the hard threshold of the look.
static func follow(
	body_yaw: float,
	target_yaw: float,
	look_yaw: float,
	soft: float,
	hard: float,
	smoothness: float,
	delta: float
) -> Vector2:
	var target := target_yaw
	if absf(angle_difference(body_yaw, look_yaw)) > soft:
		target = look_yaw
	var body := damp_angle(body_yaw, target, smoothness, delta)
	var lag := angle_difference(look_yaw, body)
	if absf(lag) > hard:
		body = look_yaw + signf(lag) * hard
	return Vector2(wrapf(body, -PI, PI), target)


## [method follow] with this configuration's numbers.
func step(body_yaw: float, target_yaw: float, look_yaw: float, delta: float) -> Vector2:
	return follow(
		body_yaw,
		target_yaw,
		look_yaw,
		head_follow_angle_soft_threshold,
		head_follow_angle_hard_threshold,
		rotation_smoothness,
		delta
	)
