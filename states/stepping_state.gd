@tool
class_name ParkourStepping
extends ParkourState
## Stepping [3.2.3]: a step up onto (or over) a small obstacle without breaking the gait.
##
## On enter the body's path runs from where it is to the detector's nearest target
## ([member stepping_data]); the duration is
## [code]lerp(t_min, t_max, invlerp(run_top, walk_top, v))[/code] (faster steps at a run). The
## stepping foot is the gait's swing foot (forward) or the other one (backward). Every frame the
## gait goes on and the body follows [member step_curve] from start to target (placed directly:
## no Physics). Then → Moving with input, or Default with the speed clamped to
## [member exit_speed_limit_when_movement_is_zero]. Helpers: TimeDuration, UsesGaitState, Gait,
## Animator.

@export_group("Step")
## The target positions the detector found (shared with the ParkourDetectStep ability).
@export var stepping_data: ParkourSteppingData:
	set(value):
		stepping_data = value
		update_configuration_warnings()
## The walk configuration (its top speed sets the slowest step).
@export var walk_configuration: ParkourMovementConfiguration:
	set(value):
		walk_configuration = value
		update_configuration_warnings()
## The run configuration (its top speed sets the fastest step).
@export var run_configuration: ParkourMovementConfiguration:
	set(value):
		run_configuration = value
		update_configuration_warnings()
## The step's duration at run speed (x) and at walk speed (y), seconds.
@export var duration_range := Vector2(0.18, 0.32)
## The body's progress along the path over the step's progress (both 0 → 1).
@export var step_curve: Curve
## Without input at the end, the horizontal speed is clamped to this, m/s.
@export_range(0.0, 10.0, 0.05, "or_greater", "suffix:m/s")
var exit_speed_limit_when_movement_is_zero := 0.5

## Where the step started (global).
var start_position := Vector3.ZERO
## Where the step ends (global).
var target_position := Vector3.ZERO
## Whether the left foot makes the step.
var stepping_foot_is_left := false
## The horizontal velocity carried through the step.
var carried_velocity_h := Vector2.ZERO

var _gait: UltraGaitHelper
var _planted := Vector3.ZERO


## The lengths the body fit scales ([UltraBodyFit]), each by the measure it follows.
static func body_fit_table() -> Dictionary:
	return {
		&"walk_configuration": UltraBodyFit.Rule.OWN,
		&"run_configuration": UltraBodyFit.Rule.OWN,
		&"stepping_data": UltraBodyFit.Rule.OWN,
	}


func _component_ready() -> void:
	super()
	_gait = UltraGaitHelper.find_on(self)


func _enter() -> void:
	var body := player
	start_position = body.global_position
	target_position = (
		start_position if stepping_data == null else stepping_data.nearest_target(start_position)
	)
	carried_velocity_h = body.velocity_h
	var v := carried_velocity_h.length()
	var walk_top := walk_configuration.top_speed if walk_configuration != null else 1.0
	var run_top := run_configuration.top_speed if run_configuration != null else walk_top + 1.0
	var duration := lerpf(
		duration_range.x, duration_range.y, clampf(inverse_lerp(run_top, walk_top, v), 0.0, 1.0)
	)
	if time != null:
		time.restart(duration)
	var gait := _gait.get_gait_state() if _gait != null else UltraGaitState.new()
	var forward := UltraPlayer.to_vector3(carried_velocity_h).dot(body.direction_vector) >= 0.0
	# phase true: the left foot stands and the right one swings.
	stepping_foot_is_left = not gait.phase if forward else gait.phase
	var channels := UltraAnimationChannels.for_node(body)
	_planted = (
		channels.right_foot_position if stepping_foot_is_left else channels.left_foot_position
	)
	body.velocity = Vector3.ZERO


func _component_physics_process(delta: float) -> void:
	var body := player
	var t := progress
	var along := t if step_curve == null else step_curve.sample(t)
	body.global_position = start_position.lerp(target_position, along)
	body.velocity = Vector3.ZERO
	if _gait != null and animator != null:
		var gait := _gait.get_gait_state()
		gait.advance_by_movement(carried_velocity_h.length(), 1.0, delta)
		_gait.sample()
		var side := -1.0 if stepping_foot_is_left else 1.0
		var lift := sin(t * PI) * 0.12
		var foot := (
			target_position
			+ body.rotate_vector_with_body(Vector3(side * 0.1, _gait.ankle_height + lift, 0.0))
		)
		var left := foot if stepping_foot_is_left else _planted
		var right := _planted if stepping_foot_is_left else foot
		animator.set_target(UltraAnimationChannels.Channel.LEFT_FOOT_POSITION, left)
		animator.set_target(UltraAnimationChannels.Channel.RIGHT_FOOT_POSITION, right)
	if time == null or time.is_elapsed:
		var has_input := body.movement.length() > 0.1
		if has_input:
			body.velocity_h = carried_velocity_h
			queue_state_switch(ParkourMoving)
		else:
			body.velocity_h = carried_velocity_h.limit_length(
				exit_speed_limit_when_movement_is_zero
			)
			queue_state_switch(ParkourDefault)


func get_debug_text() -> Array[String]:
	return [
		(
			"step %s → %s (%s foot)"
			% [start_position, target_position, "left" if stepping_foot_is_left else "right"]
		)
	]


func _required_helpers() -> Array[Script]:
	return [UltraAnimatorHelper, UltraTimeDurationHelper, UltraUsesGaitStateHelper, UltraGaitHelper]


func _get_configuration_warnings() -> PackedStringArray:
	var warnings := super()
	if stepping_data == null:
		warnings.append(
			"Set Stepping Data: the same resource as the DetectStep ability's (the step's target)."
		)
	if walk_configuration == null or run_configuration == null:
		warnings.append(
			"Set Walk and Run Configuration: their top speeds set the slowest and fastest step."
		)
	return warnings
