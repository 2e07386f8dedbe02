@tool
@icon("res://addons/ultraversal/icons/gait.svg")
class_name UltraGaitHelper
extends UltraPlayerHelper
## The Gait mixin [3.1.4]: walk and run animations from curves, blended by speed, written as
## targets of the state's animator channels.
##
## It samples [member walk_animation] and [member run_animation] at the state's gait
## ([UltraUsesGaitStateHelper]) with [method UltraGaitAnimation.sample_blend] and sets the
## targets ([code]default_target[/code] from code) of the core, spine, feet and hands channels
## of the state's [UltraAnimatorHelper]. Feet and hands are body-local positions, so the layer
## wraps those channels in an [UltraVector3LocalSpaceTransformer]. Call the three methods from the
## state's physics process, before the animator runs (its post slot):
## [codeblock]
## gait.blend_weight = UltraGaitHelper.blend_for_speed(speed, walk.top_speed, run.top_speed)
## gait.animate_torso(animator)
## gait.animate_feet(animator, Vector2(left_ground_y, right_ground_y))
## gait.animate_hands(animator)
## [/codeblock]

const UltraGaitPose := preload("res://addons/ultraversal/gait/ultra_gait_pose.gd")

@export_group("Animations")
## The walk cycle (blend weight 0).
@export var walk_animation: UltraGaitAnimation:
	set(value):
		walk_animation = value
		update_configuration_warnings()
## The run cycle (blend weight 1).
@export var run_animation: UltraGaitAnimation:
	set(value):
		run_animation = value
		update_configuration_warnings()
@export_group("Feet")
## Height of the ankle (the foot bone) above the sole, in metres: added to every foot target.
@export_range(0.0, 0.3, 0.005, "suffix:m") var ankle_height := 0.08

## Walk (0) to run (1) blend of the last sample.
var blend_weight := 0.0
## The pose of the last sample (body-local).
var pose := UltraGaitPose.new()

var _gait_override: UltraGaitState
# The channels' values the damping curves are followed from (animate_torso with a delta).
var _from := UltraGaitPose.new()
var _uses_host: UltraComponent
var _uses: UltraUsesGaitStateHelper


## The lengths the body fit scales ([UltraBodyFit]), each by the measure it follows.
static func body_fit_table() -> Dictionary:
	return {
		&"ankle_height": UltraBodyFit.Rule.ANKLE,
		&"walk_animation": UltraBodyFit.Rule.OWN,
		&"run_animation": UltraBodyFit.Rule.OWN,
	}


## The thesis' blend: [code]invlerp(walk_top, run_top, clamp(|v|, walk_top, run_top))[/code].
static func blend_for_speed(speed: float, walk_top: float, run_top: float) -> float:
	if run_top <= walk_top or not is_finite(speed):
		return 0.0
	return inverse_lerp(walk_top, run_top, clampf(absf(speed), walk_top, run_top))


## The first Gait helper of [param component], or [code]null[/code].
static func find_on(component: UltraComponent) -> UltraGaitHelper:
	return null if component == null else component.find_helper(UltraGaitHelper) as UltraGaitHelper


## The gait this helper animates: the state's UsesGaitState helper's (a fresh one without it).
func get_gait_state() -> UltraGaitState:
	# The host's UsesGaitState helper, looked up once per host (asked several times a frame).
	if host != _uses_host or not is_instance_valid(_uses) or _uses.host != host:
		_uses_host = host
		_uses = UltraUsesGaitStateHelper.find_on(host)
	if _uses != null:
		return _uses.gait_state
	if _gait_override == null:
		_gait_override = UltraGaitState.new()
	return _gait_override


## Samples the blended pose at the current gait ([member pose]) and returns it.
func sample() -> UltraGaitPose:
	return UltraGaitAnimation.sample_blend(
		walk_animation, run_animation, get_gait_state(), blend_weight, pose
	)


## Sets the core X/Y offset, tilt and spine twist targets from a new sample. With [param delta]
## > 0 the walk and run damping curves are followed from the channels' current values, each with
## its own smoothness (see [method UltraGaitAnimation.sample_blend]); with 0 they are set — what a
## state whose driver layer damps those channels itself wants (Moving's does).
func animate_torso(
	animator: UltraAnimatorHelper, extra_tilt: float = 0.0, delta: float = 0.0
) -> void:
	var channels := animator.get_channels() if delta > 0.0 else null
	if channels != null:
		_from.core_x_offset = channels.core_x_offset
		_from.core_y_offset = channels.core_y_offset
		_from.spine_twist = channels.spine_twist
		UltraGaitAnimation.sample_blend(
			walk_animation, run_animation, get_gait_state(), blend_weight, pose, delta, _from
		)
	else:
		sample()
	animator.set_target(UltraAnimationChannels.Channel.CORE_X_OFFSET, pose.core_x_offset)
	animator.set_target(UltraAnimationChannels.Channel.CORE_Y_OFFSET, pose.core_y_offset)
	animator.set_target(UltraAnimationChannels.Channel.CORE_TILT, pose.core_tilt + extra_tilt)
	animator.set_target(UltraAnimationChannels.Channel.SPINE_TWIST, pose.spine_twist)


## Sets the feet targets (body-local) from the last sample, each raised by its ground height
## relative to the body ([param ground_y]: x left, y right) and [member ankle_height].
func animate_feet(animator: UltraAnimatorHelper, ground_y: Vector2 = Vector2.ZERO) -> void:
	var left := pose.left_foot + Vector3.UP * (ankle_height + ground_y.x)
	var right := pose.right_foot + Vector3.UP * (ankle_height + ground_y.y)
	animator.set_target(UltraAnimationChannels.Channel.LEFT_FOOT_POSITION, left)
	animator.set_target(UltraAnimationChannels.Channel.RIGHT_FOOT_POSITION, right)


## Sets the hands targets (body-local) from the last sample.
func animate_hands(animator: UltraAnimatorHelper) -> void:
	animator.set_target(UltraAnimationChannels.Channel.LEFT_HAND_POSITION, pose.left_hand)
	animator.set_target(UltraAnimationChannels.Channel.RIGHT_HAND_POSITION, pose.right_hand)


func _get_helper_warnings(candidate_host: UltraComponent) -> PackedStringArray:
	var warnings := super(candidate_host)
	if walk_animation == null and run_animation == null:
		warnings.append("Set Walk Animation and Run Animation (drivers/gait/*.tres).")
	return warnings
