@tool
class_name ParkourMoving
extends ParkourState
## Moving [3.2.2]: walking and running on flat and sloped ground, animated by the gait.
##
## [member walk_configuration] or, when [member allow_running] and the input points forward or
## sideways, [member run_configuration] sets the speeds. The logic runs in phases:
## [codeblock]
## STARTING        speed += (acceleration_speed + speed × acceleration_factor) × Δt
## MOVING          velocity damps towards the input's (velocity_vector_smoothness); lean by the turn
## TURNING_AROUND  input reversed at speed: brake to 0 over turn_around_duration, set off again
## STOPPING        no input at a middling speed: decelerate, one step, then Default
## [/codeblock]
## Without input: faster than [member grind_speed_threshold] → Grinding, slower than
## [member step_stop_threshold] → Default. No floor under the body → Falling. The walk and run
## animations blend by speed: [code]invlerp(walk_top, run_top, clamp(|v|, walk_top,
## run_top))[/code]. Helpers: Physics, UsesGaitState, Gait, Animator.

## The phases of Moving.
enum Phase { STARTING, MOVING, TURNING_AROUND, STOPPING }

## The phases' names, by phase (for the debug text; Phase.keys() builds an array every call).
const PHASE_NAMES: PackedStringArray = ["STARTING", "MOVING", "TURNING_AROUND", "STOPPING"]

@export_group("Configurations")
## The walk: speeds and steps.
@export var walk_configuration: ParkourMovementConfiguration:
	set(value):
		walk_configuration = value
		update_configuration_warnings()
## The run: speeds and steps.
@export var run_configuration: ParkourMovementConfiguration:
	set(value):
		run_configuration = value
		update_configuration_warnings()
## Whether the run configuration may be used (the Run ability sets it while run is held).
@export var allow_running := false
@export_group("Stopping")
## Faster than this (m/s) when the input stops → Grinding.
@export_range(0.0, 20.0, 0.05, "or_greater", "suffix:m/s") var grind_speed_threshold := 3.5
## Slower than this (m/s) when the input stops → Default at once.
@export_range(0.0, 5.0, 0.01, "or_greater", "suffix:m/s") var step_stop_threshold := 0.5
## The gait's least pace while stopping, m/s: the last step is finished at least this fast.
@export_range(0.0, 5.0, 0.01, "or_greater", "suffix:m/s") var stopping_step_speed := 1.2
@export_group("Floor")
## Floor rays start this far above the body's origin, metres.
@export_range(0.0, 1.0, 0.01, "suffix:m") var floor_ray_up := 0.5
## The farthest the body follows the floor down in one frame, metres (more: Falling).
@export_range(0.0, 1.0, 0.01, "suffix:m") var snap_down := 0.3
## The steepest floor to walk on.
@export_range(0.0, 89.0, 0.1, "radians_as_degrees") var max_floor_angle := deg_to_rad(50.0)
@export_group("Body")
## λ of the body's turn towards the direction of motion.
@export_range(0.0, 30.0, 0.1, "or_greater", "suffix:1/s") var body_turn_smoothness := 8.0
## Input below this length counts as none.
@export_range(0.0, 1.0, 0.01) var input_dead_zone := 0.1

## The phase now.
var phase := Phase.STARTING
## The configuration in use this frame.
var configuration: ParkourMovementConfiguration
## The speed of the STARTING phase, m/s.
var phase_speed := 0.0
## The velocity the MOVING phase damps towards (or STOPPING: zero).
var target_velocity := Vector2.ZERO
## The velocity when TURNING_AROUND began.
var turn_initial_velocity := Vector2.ZERO
## Seconds since TURNING_AROUND began.
var turn_time_elapsed := 0.0
## The slope under the body along the motion, radians (positive uphill).
var slope_angle := 0.0
## The walk (0) to run (1) blend of the animation.
var blend_weight := 0.0
## The body's lean into the turn, radians.
var lean := 0.0

var _stop_steps := 0
var _gait: UltraGaitHelper
var _uses_gait: UltraUsesGaitStateHelper


## The lengths the body fit scales ([UltraBodyFit]), each by the measure it follows.
static func body_fit_table() -> Dictionary:
	return {
		&"floor_ray_up": UltraBodyFit.Rule.LEG,
		&"snap_down": UltraBodyFit.Rule.LEG,
		&"walk_configuration": UltraBodyFit.Rule.OWN,
		&"run_configuration": UltraBodyFit.Rule.OWN,
	}


func _component_ready() -> void:
	super()
	_gait = UltraGaitHelper.find_on(self)
	_uses_gait = UltraUsesGaitStateHelper.find_on(self)


## The gait the state walks (shared across the walking states).
func get_gait_state() -> UltraGaitState:
	return _gait.get_gait_state() if _gait != null else UltraGaitState.new()


## Whether the input counts as movement.
func has_input() -> bool:
	return player.movement.length() > input_dead_zone


func _enter() -> void:
	phase = Phase.STARTING
	phase_speed = player.velocity_h.length()
	lean = 0.0
	player.velocity_v = 0.0


func _component_physics_process(delta: float) -> void:
	var body := player
	configuration = _choose_configuration()
	if configuration == null:
		return
	var wished := body.movement_to_velocity()
	var top := configuration.top_speed_on_slope(slope_angle) * clampf(wished.length(), 0.0, 1.0)
	var speed := body.velocity_h.length()
	if not has_input():
		if phase != Phase.STOPPING:
			if speed > grind_speed_threshold:
				queue_state_switch(ParkourGrinding)
			elif speed < step_stop_threshold:
				queue_state_switch(ParkourDefault)
			else:
				phase = Phase.STOPPING
				body.velocity_h *= configuration.deceleration_factor
				_stop_steps = get_gait_state().stance_switch_count
	elif phase == Phase.STOPPING:
		phase = Phase.MOVING
	match phase:
		Phase.STARTING:
			phase_speed += (
				(configuration.acceleration_speed + phase_speed * configuration.acceleration_factor)
				* delta
			)
			if phase_speed >= top:
				phase_speed = top
				phase = Phase.MOVING
			body.velocity_h = wished.normalized() * phase_speed
		Phase.MOVING:
			target_velocity = wished * configuration.top_speed_on_slope(slope_angle)
			if (
				speed > configuration.turn_around_enter_speed_threshold
				and body.velocity_h.normalized().dot(target_velocity.normalized()) < -0.5
			):
				phase = Phase.TURNING_AROUND
				turn_initial_velocity = body.velocity_h
				turn_time_elapsed = 0.0
			else:
				var before := body.velocity_h
				body.velocity_h = damp_vector2(
					before, target_velocity, configuration.velocity_vector_smoothness, delta
				)
				var turn := before.cross(body.velocity_h) / maxf(delta, 0.0001)
				lean = UltraDamping.damp(
					lean, clampf(-turn * configuration.lean_factor * 0.1, -0.4, 0.4), 8.0, delta
				)
		Phase.TURNING_AROUND:
			turn_time_elapsed += delta
			var t := (
				1.0
				if configuration.turn_around_duration <= 0.0
				else turn_time_elapsed / configuration.turn_around_duration
			)
			body.velocity_h = turn_initial_velocity.lerp(Vector2.ZERO, clampf(t, 0.0, 1.0))
			if t >= 1.0:
				phase = Phase.STARTING
				phase_speed = configuration.turn_around_exit_speed
		Phase.STOPPING:
			target_velocity = Vector2.ZERO
			body.velocity_h = damp_vector2(
				body.velocity_h, Vector2.ZERO, configuration.deceleration_smoothness, delta
			)
			if get_gait_state().stance_switch_count > _stop_steps:
				queue_state_switch(ParkourDefault)
	if phase != Phase.MOVING:
		lean = UltraDamping.damp(lean, 0.0, 8.0, delta)
	_follow_floor(delta)
	_turn_body(delta)
	_animate(delta)


func _choose_configuration() -> ParkourMovementConfiguration:
	var m := player.movement
	if allow_running and run_configuration != null and m.y > -0.3 and has_input():
		return run_configuration
	return walk_configuration if walk_configuration != null else run_configuration


func _follow_floor(delta: float) -> void:
	var body := player
	var next := body.global_position + UltraPlayer.to_vector3(body.velocity_h) * delta
	var floor_cast := cast_floor(next, floor_ray_up, snap_down, "moving/floor", max_floor_angle)
	if not floor_cast.hit:
		body.velocity_v = 0.0
		queue_state_switch(ParkourFalling)
		return
	body.velocity_v = velocity_to_height(floor_cast.point.y, delta)
	var normal := floor_cast.normal
	var along := body.velocity_h.normalized()
	var downhill := Vector2(normal.x, normal.z)
	slope_angle = asin(clampf(-downhill.dot(along), -1.0, 1.0)) if along != Vector2.ZERO else 0.0


func _turn_body(delta: float) -> void:
	var body := player
	var v := body.velocity_h
	if v.length() < 0.2:
		return
	var yaw := atan2(-v.x, -v.y)
	if body.movement.y < -0.3:
		yaw += PI
	body.body_y_rotation = wrapf(
		UltraDamping.damp_angle(body.body_y_rotation, yaw, body_turn_smoothness, delta), -PI, PI
	)


func _animate(delta: float) -> void:
	if _gait == null or animator == null:
		return
	var body := player
	var speed := body.velocity_h.length()
	var gait := get_gait_state()
	var walk_top := walk_configuration.top_speed if walk_configuration != null else 0.0
	var run_top := run_configuration.top_speed if run_configuration != null else walk_top
	blend_weight = UltraGaitHelper.blend_for_speed(speed, walk_top, run_top)
	_gait.blend_weight = blend_weight
	gait.queued_step_length = configuration.step_length_at(speed)
	var forward := UltraPlayer.to_vector3(body.velocity_h).dot(body.direction_vector)
	# While stopping the step in progress is finished at no less than the stopping step's pace.
	var pace := maxf(speed, stopping_step_speed) if phase == Phase.STOPPING else speed
	gait.advance_by_movement(pace, 1.0 if forward >= 0.0 else -1.0, delta)
	# The curves' values are set, not followed: this state's layer damps the core and spine
	# channels already, and damping twice flattened the walk's bob from 2.7 cm to 0.8 cm.
	_gait.animate_torso(animator)
	animator.set_target(UltraAnimationChannels.Channel.CORE_LEAN, lean)
	var body_y := body.global_position.y + body.velocity_v * delta
	var frame := Transform3D(
		body.body_transform.basis, body.global_position + body.velocity * delta
	)
	var pose := _gait.pose
	var left := cast_floor(
		frame * Vector3(pose.left_foot.x, 0.0, pose.left_foot.z),
		floor_ray_up,
		snap_down,
		"moving/left_foot",
		max_floor_angle
	)
	var right := cast_floor(
		frame * Vector3(pose.right_foot.x, 0.0, pose.right_foot.z),
		floor_ray_up,
		snap_down,
		"moving/right_foot",
		max_floor_angle
	)
	var ground := Vector2(
		left.point.y - body_y if left.hit else 0.0, right.point.y - body_y if right.hit else 0.0
	)
	_gait.animate_feet(animator, ground)
	_gait.animate_hands(animator)


func get_debug_text() -> Array[String]:
	var lines := super()
	lines.append(
		(
			"phase %s, blend %.2f, slope %.1f°"
			% [PHASE_NAMES[phase], blend_weight, rad_to_deg(slope_angle)]
		)
	)
	return lines


func _required_helpers() -> Array[Script]:
	return [UltraAnimatorHelper, UltraPhysicsHelper, UltraUsesGaitStateHelper, UltraGaitHelper]


func _get_configuration_warnings() -> PackedStringArray:
	var warnings := super()
	if walk_configuration == null and run_configuration == null:
		warnings.append("Set Walk Configuration: without a movement configuration it cannot move.")
	var entity_node := UltraEntity.find_above(self)
	if (
		run_configuration == null
		and entity_node != null
		and UltraEntity.has_below(entity_node, ParkourRun)
	):
		warnings.append("The player has a Run ability: set Run Configuration (else running walks).")
	return warnings
