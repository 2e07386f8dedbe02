@tool
class_name ParkourRolling
extends ParkourState
## Rolling [3.3.2]: a forward roll, from a crouch (the Roll ability) or to take the speed
## out of a hard landing (LandRoll). Then → Crouching.
##
## On enter the body's yaw takes the look's. For the TimeDuration helper's duration the body
## moves along its direction at [code]speed_curve(progress)[/code] on the floor it finds (none →
## Falling), and the view turns with the body (the thesis):
## [codeblock]
## target = look_y_angle_curve(progress) in radians
## sync   = clamp(time_elapsed, 0, look_y_angle_sync_duration) / look_y_angle_sync_duration
## look.y = lerp(initial_look_y, target, sync)
## [/codeblock]
## so the view makes a full turn whatever the pitch was at the start. Over the last
## [member look_y_angle_sync_duration] the pitch blends on to the initial pitch plus the curve's
## whole turns (an addition to the thesis), and on exit it is set back to exactly where the
## player looked.

@export_group("Roll")
## The speed along the body's direction, m/s, over the roll's progress (x 0 → 1).
@export var speed_curve: Curve:
	set(value):
		speed_curve = value
		update_configuration_warnings()
## The view's pitch in degrees over the roll's progress (x 0 → 1); −360 at the end is a full
## forward turn.
@export var look_y_angle_curve: Curve
## How long the view takes to blend from its own pitch into the curve (and back at the end), s.
@export_range(0.0, 1.0, 0.01, "or_greater", "suffix:s") var look_y_angle_sync_duration := 0.15
@export_group("Floor")
## Height of the floor search around the body while rolling, metres above and below.
@export_range(0.0, 1.0, 0.01, "suffix:m") var floor_search := 0.4

## The look pitch when the roll started, radians.
var initial_look_y_angle := 0.0
## The roll's horizontal direction (unit length).
var direction := Vector3.FORWARD


## The lengths the body fit scales ([UltraBodyFit]), each by the measure it follows.
static func body_fit_table() -> Dictionary:
	return {
		&"floor_search": UltraBodyFit.Rule.LEG,
	}


func _enter() -> void:
	var body := player
	initial_look_y_angle = body.look_angle.y if is_finite(body.look_angle.y) else 0.0
	body.body_y_rotation = body.look_angle.x
	direction = body.direction_vector
	body.velocity_v = 0.0


func _exit() -> void:
	var body := player
	body.look_angle = Vector2(body.look_angle.x, initial_look_y_angle)


func _component_physics_process(delta: float) -> void:
	var body := player
	var t := progress
	var speed := 0.0 if speed_curve == null else speed_curve.sample(t)
	body.velocity_h = Vector2(direction.x, direction.z) * speed
	var ahead := body.global_position + UltraPlayer.to_vector3(body.velocity_h) * delta
	var floor_cast := cast_floor(ahead, floor_search, floor_search, "rolling/floor")
	if not floor_cast.hit:
		body.velocity_v = 0.0
		queue_state_switch(ParkourFalling)
		return
	body.velocity_v = velocity_to_height(floor_cast.point.y, delta)
	var elapsed := 0.0 if time == null else time.time_elapsed
	var total := 0.0 if time == null else time.duration
	body.look_angle = Vector2(body.look_angle.x, look_pitch(t, elapsed, total))
	if time == null or time.is_elapsed:
		body.velocity_v = 0.0
		queue_state_switch(ParkourCrouching)


## The view's pitch at [param t] (progress) after [param elapsed] of [param total] seconds.
func look_pitch(t: float, elapsed: float, total: float) -> float:
	if look_y_angle_curve == null:
		return initial_look_y_angle
	var target := deg_to_rad(look_y_angle_curve.sample(t))
	var sync := look_y_angle_sync_duration
	var blend_in := 1.0 if sync <= 0.0 else clampf(elapsed, 0.0, sync) / sync
	var pitch := lerpf(initial_look_y_angle, target, blend_in)
	# Back to the player's own pitch at the end, whole turns of the curve kept.
	var end := deg_to_rad(look_y_angle_curve.sample(1.0))
	var turns := roundf(end / TAU) * TAU
	var blend_out := 0.0 if sync <= 0.0 else clampf((elapsed - (total - sync)) / sync, 0.0, 1.0)
	return lerpf(pitch, initial_look_y_angle + turns, blend_out)


func get_debug_text() -> Array[String]:
	var lines := super()
	lines.append("roll %.0f%%" % (progress * 100.0))
	return lines


func _required_helpers() -> Array[Script]:
	return [UltraAnimatorHelper, UltraPhysicsHelper, UltraTimeDurationHelper]


func _get_configuration_warnings() -> PackedStringArray:
	var warnings := super()
	if speed_curve == null:
		warnings.append("Set Speed Curve: without it the roll does not move.")
	return warnings
