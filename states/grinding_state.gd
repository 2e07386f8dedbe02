@tool
class_name ParkourGrinding
extends ParkourState
## Grinding [3.2.4]: skidding to a stop from a run, one foot leading.
##
## On enter it notes the direction of motion and the body's yaw; the leading foot and whether
## the player looks back (four poses) follow from them and the look. Every frame: input →
## Moving; the speed damps to zero ([member velocity_smoothness], scaled by
## [member slope_speed_adjustment_curve]); two rays within [member foot_ray_cast_v_range] place
## the feet on the floor; the core shifts back by [member body_z_offset_range] with speed. Slow
## enough → Default; no floor → Falling. Helpers: Physics, Animator.

@export_group("Skid")
## λ of the speed's damping to zero.
@export_range(0.0, 30.0, 0.1, "or_greater", "suffix:1/s") var velocity_smoothness := 3.0
## The foot rays start at x metres above the foot and end at y (negative: below).
@export var foot_ray_cast_v_range := Vector2(0.5, -0.4)
## The steepest floor to skid on.
@export_range(0.0, 89.0, 0.1, "radians_as_degrees") var max_slope_angle := deg_to_rad(45.0)
## The damping's factor over the slope (x: degrees, positive uphill). Empty: 1.
@export var slope_speed_adjustment_curve: Curve
## The core's Z offset at a stop (x) and at full skid (y), metres (positive: back).
@export var body_z_offset_range := Vector2(0.0, 0.15)
## The speed (m/s) at which the core is at [code]body_z_offset_range.y[/code].
@export_range(0.1, 20.0, 0.1, "or_greater", "suffix:m/s") var body_z_offset_speed := 5.0
## Below this speed (m/s) the skid is over → Default.
@export_range(0.0, 5.0, 0.01, "or_greater", "suffix:m/s") var stop_speed := 0.3
## How far apart the feet are along the motion, metres (leading, trailing).
@export var foot_spread := Vector2(0.35, 0.25)
## Height of the ankle above the sole, metres.
@export_range(0.0, 0.3, 0.005, "suffix:m") var ankle_height := 0.08

## The horizontal direction of motion when the skid began.
var move_direction := Vector2(0.0, -1.0)
## The body's yaw when the skid began.
var enter_body_yaw := 0.0
## Whether the right foot leads.
var right_foot_leads := true
## Whether the player looks against the motion.
var looking_back := false


## The lengths the body fit scales ([UltraBodyFit]), each by the measure it follows.
static func body_fit_table() -> Dictionary:
	return {
		&"foot_ray_cast_v_range": UltraBodyFit.Rule.LEG,
		&"body_z_offset_range": UltraBodyFit.Rule.HEIGHT,
		&"foot_spread": UltraBodyFit.Rule.HEIGHT,
		&"ankle_height": UltraBodyFit.Rule.ANKLE,
	}


func _enter() -> void:
	var body := player
	move_direction = (
		body.velocity_h.normalized() if body.velocity_h.length() > 0.01 else Vector2(0.0, -1.0)
	)
	enter_body_yaw = body.body_y_rotation
	var move_yaw := atan2(-move_direction.x, -move_direction.y)
	var look_offset := angle_difference(move_yaw, body.look_angle.x)
	looking_back = absf(look_offset) > PI * 0.5
	right_foot_leads = angle_difference(move_yaw, enter_body_yaw) >= 0.0
	body.velocity_v = 0.0


func _component_physics_process(delta: float) -> void:
	var body := player
	if body.movement.length() > 0.1:
		queue_state_switch(ParkourMoving)
	var centre := cast_floor(
		body.global_position + UltraPlayer.to_vector3(body.velocity_h) * delta,
		foot_ray_cast_v_range.x,
		-foot_ray_cast_v_range.y,
		"grinding/floor",
		max_slope_angle
	)
	if not centre.hit:
		body.velocity_v = 0.0
		queue_state_switch(ParkourFalling)
		return
	var along := UltraPlayer.to_vector3(move_direction)
	var slope := asin(
		clampf(-Vector2(centre.normal.x, centre.normal.z).dot(move_direction), -1.0, 1.0)
	)
	var factor := (
		1.0
		if slope_speed_adjustment_curve == null
		else maxf(slope_speed_adjustment_curve.sample(rad_to_deg(slope)), 0.0)
	)
	body.velocity_h = damp_vector2(
		body.velocity_h, Vector2.ZERO, velocity_smoothness * factor, delta
	)
	body.velocity_v = velocity_to_height(centre.point.y, delta)
	var speed := body.velocity_h.length()
	if speed < stop_speed:
		queue_state_switch(ParkourDefault)
	# The body turns side-on to the motion, towards the leading foot.
	var side_sign := 1.0 if right_foot_leads else -1.0
	var move_yaw := atan2(-move_direction.x, -move_direction.y)
	var skid_yaw := move_yaw + side_sign * deg_to_rad(50.0) + (PI if looking_back else 0.0)
	body.body_y_rotation = wrapf(
		UltraDamping.damp_angle(body.body_y_rotation, skid_yaw, 10.0, delta), -PI, PI
	)
	if animator == null:
		return
	var right := Vector3(-along.z, 0.0, along.x)
	var origin := body.global_position + body.velocity * delta
	var lead := origin + along * foot_spread.x + right * 0.12 * side_sign
	var trail := origin - along * foot_spread.y - right * 0.12 * side_sign
	var lead_cast := cast_floor(
		lead,
		foot_ray_cast_v_range.x,
		-foot_ray_cast_v_range.y,
		"grinding/lead_foot",
		max_slope_angle
	)
	var trail_cast := cast_floor(
		trail,
		foot_ray_cast_v_range.x,
		-foot_ray_cast_v_range.y,
		"grinding/trail_foot",
		max_slope_angle
	)
	lead.y = (lead_cast.point.y if lead_cast.hit else centre.point.y) + ankle_height
	trail.y = (trail_cast.point.y if trail_cast.hit else centre.point.y) + ankle_height
	var channel := UltraAnimationChannels.Channel
	animator.set_target(
		channel.RIGHT_FOOT_POSITION if right_foot_leads else channel.LEFT_FOOT_POSITION, lead
	)
	animator.set_target(
		channel.LEFT_FOOT_POSITION if right_foot_leads else channel.RIGHT_FOOT_POSITION, trail
	)
	var frame := Transform3D(Basis(Vector3.UP, body.body_y_rotation), origin)
	animator.set_target(channel.LEFT_HAND_POSITION, frame * Vector3(-0.45, 1.1, -0.05))
	animator.set_target(channel.RIGHT_HAND_POSITION, frame * Vector3(0.45, 1.1, -0.05))
	var z_offset := lerpf(
		body_z_offset_range.x, body_z_offset_range.y, clampf(speed / body_z_offset_speed, 0.0, 1.0)
	)
	animator.set_target(channel.CORE_Z_OFFSET, z_offset)


func get_debug_text() -> Array[String]:
	var lines := super()
	lines.append(
		(
			"%s foot leads%s"
			% ["right" if right_foot_leads else "left", ", looking back" if looking_back else ""]
		)
	)
	return lines


func _required_helpers() -> Array[Script]:
	return [UltraAnimatorHelper, UltraPhysicsHelper]
