@tool
@icon("res://addons/ultraversal/icons/gait.svg")
class_name UltraGaitAnimation
extends Resource
## A walk or run cycle described by curves: where the core, the feet and the hands are over the
## cycle. Two of them (walk and run) are blended by speed.
##
## Curves named "…over cycle" are sampled at [member UltraGaitState.cycle] (−1 … 1, shared by
## both steps, mirrored for the other side); "…over step" at
## [member UltraGaitState.step_progress] (0 … 1 within each step). Edit them live: the next frame
## uses them.

const UltraGaitPose := preload("res://addons/ultraversal/gait/ultra_gait_pose.gd")

#region Torso
@export_group("Torso")
## Core bob over the step (m).
@export var core_y_offset_curve: UltraDampingCurve:
	set(value):
		_rewire(core_y_offset_curve, value)
		core_y_offset_curve = value
## Core sway over the cycle (m; positive towards the right).
@export var core_x_offset_curve: UltraDampingCurve:
	set(value):
		_rewire(core_x_offset_curve, value)
		core_x_offset_curve = value
## Spine twist over the cycle (radians).
@export var spine_twist_curve: UltraDampingCurve:
	set(value):
		_rewire(spine_twist_curve, value)
		spine_twist_curve = value
## Constant forward lean of the core while in this gait (radians; negative leans forward).
@export_range(-45.0, 45.0, 0.5, "radians_as_degrees") var core_tilt := 0.0:
	set(value):
		core_tilt = value
		emit_changed()
#endregion

#region Feet
@export_group("Feet")
## Half the distance between the feet, sideways (m).
@export_range(0.0, 0.5, 0.005, "suffix:m") var stance_half_width := 0.11:
	set(value):
		stance_half_width = value
		emit_changed()
## Height of the stance foot over the step (m), usually flat.
@export var stance_foot_y_offset_curve: Curve:
	set(value):
		_rewire(stance_foot_y_offset_curve, value)
		stance_foot_y_offset_curve = value
## Lift of the swinging foot over the step (m).
@export var swing_foot_y_offset_curve: Curve:
	set(value):
		_rewire(swing_foot_y_offset_curve, value)
		swing_foot_y_offset_curve = value
## Fore-aft position of the left foot over the cycle, as a fraction of half the step length
## (−1 in front … 1 behind); the right foot mirrors it.
@export var foot_z_curve: Curve:
	set(value):
		_rewire(foot_z_curve, value)
		foot_z_curve = value
#endregion

#region Hands
@export_group("Hands")
## Rest position of the left hand relative to the body (the right hand mirrors x).
@export var hand_rest := Vector3(-0.22, 0.95, 0.0):
	set(value):
		hand_rest = value
		emit_changed()
## Sideways offset of the hands over the cycle (m, outwards).
@export var hand_x_offset_curve: Curve:
	set(value):
		_rewire(hand_x_offset_curve, value)
		hand_x_offset_curve = value
## Height offset of the hands over the step (m).
@export var hand_y_offset_curve: Curve:
	set(value):
		_rewire(hand_y_offset_curve, value)
		hand_y_offset_curve = value
## Swing of the left hand over the cycle (m; negative forward); the right hand swings opposite.
@export var hand_z_offset_curve: Curve:
	set(value):
		_rewire(hand_z_offset_curve, value)
		hand_z_offset_curve = value
#endregion


## The lengths the body fit scales ([UltraBodyFit]), each by the measure it follows.
static func body_fit_table() -> Dictionary:
	return {
		&"core_y_offset_curve": UltraBodyFit.Rule.HIP,
		&"core_x_offset_curve": UltraBodyFit.Rule.HEIGHT,
		&"stance_foot_y_offset_curve": UltraBodyFit.Rule.LEG,
		&"swing_foot_y_offset_curve": UltraBodyFit.Rule.LEG,
		&"hand_x_offset_curve": UltraBodyFit.Rule.ARM,
		&"hand_y_offset_curve": UltraBodyFit.Rule.ARM,
		&"hand_z_offset_curve": UltraBodyFit.Rule.ARM,
		&"stance_half_width": UltraBodyFit.Rule.HEIGHT,
		&"hand_rest": UltraBodyFit.Rule.HEIGHT,
	}


## The pose of this animation at [param gait] (feet spaced by its current step length).
func sample_pose(gait: UltraGaitState, into: UltraGaitPose = null) -> UltraGaitPose:
	return sample_blend(self, self, gait, 0.0, into)


## The pose blended between [param walk] (weight 0) and [param run] (weight 1) at [param gait].
## [br]Either may be [code]null[/code] (the other is used alone). Reuses [param into] if given.
## [br]With [param delta] > 0 and a [param from] pose (the channels' values now), the damping
## curves (core offsets, spine twist) are followed rather than set, as the thesis' gait does: each
## animation's value is [code]lerp(from, curve(offset), 1 − 2^(−Δt·λ))[/code] with its curve's
## smoothness λ ([method UltraDampingCurve.sample_damped]), then walk and run are blended.
static func sample_blend(
	walk: UltraGaitAnimation,
	run: UltraGaitAnimation,
	gait: UltraGaitState,
	weight: float,
	into: UltraGaitPose = null,
	delta: float = 0.0,
	from: UltraGaitPose = null
) -> UltraGaitPose:
	var pose := into if into != null else UltraGaitPose.new()
	if walk == null:
		walk = run
	if run == null:
		run = walk
	if walk == null:
		return pose
	var w := clampf(weight, 0.0, 1.0) if is_finite(weight) else 0.0
	var c := gait.cycle
	var p := gait.step_progress
	if delta > 0.0 and from != null:
		pose.core_y_offset = _blend_damped(
			walk.core_y_offset_curve, run.core_y_offset_curve, p, w, from.core_y_offset, delta
		)
		pose.core_x_offset = _blend_damped(
			walk.core_x_offset_curve, run.core_x_offset_curve, c, w, from.core_x_offset, delta
		)
		pose.spine_twist = _blend_damped(
			walk.spine_twist_curve, run.spine_twist_curve, c, w, from.spine_twist, delta
		)
	else:
		pose.core_y_offset = _blend_damping(walk.core_y_offset_curve, run.core_y_offset_curve, p, w)
		pose.core_x_offset = _blend_damping(walk.core_x_offset_curve, run.core_x_offset_curve, c, w)
		pose.spine_twist = _blend_damping(walk.spine_twist_curve, run.spine_twist_curve, c, w)
	pose.core_tilt = lerpf(walk.core_tilt, run.core_tilt, w)
	# Feet: the left foot's fore-aft place follows the cycle, the right mirrors it.
	var half_step := gait.current_step_length * 0.5
	var left_z := sample_curve_blend(walk.foot_z_curve, run.foot_z_curve, c, w) * half_step
	var stance_y := sample_curve_blend(
		walk.stance_foot_y_offset_curve, run.stance_foot_y_offset_curve, p, w
	)
	var swing_y := sample_curve_blend(
		walk.swing_foot_y_offset_curve, run.swing_foot_y_offset_curve, p, w
	)
	var width := lerpf(walk.stance_half_width, run.stance_half_width, w)
	var left_y := stance_y if gait.phase else swing_y
	var right_y := swing_y if gait.phase else stance_y
	pose.left_foot = Vector3(-width, left_y, left_z)
	pose.right_foot = Vector3(width, right_y, -left_z)
	# Hands swing against the feet on the same side.
	var rest := walk.hand_rest.lerp(run.hand_rest, w)
	var hand_x := sample_curve_blend(walk.hand_x_offset_curve, run.hand_x_offset_curve, c, w)
	var hand_y := sample_curve_blend(walk.hand_y_offset_curve, run.hand_y_offset_curve, p, w)
	var hand_z := sample_curve_blend(walk.hand_z_offset_curve, run.hand_z_offset_curve, c, w)
	pose.left_hand = Vector3(rest.x - hand_x, rest.y + hand_y, rest.z + hand_z)
	pose.right_hand = Vector3(-rest.x + hand_x, rest.y + hand_y, rest.z - hand_z)
	return pose


## The thesis' blend of two curves: [param a] at weight ≤ 0, [param b] at ≥ 1, lerp between.
## [br]A missing curve samples as 0.
static func sample_curve_blend(a: Curve, b: Curve, offset: float, weight: float) -> float:
	if weight <= 0.0:
		return 0.0 if a == null else a.sample(offset)
	if weight >= 1.0:
		return 0.0 if b == null else b.sample(offset)
	var va := 0.0 if a == null else a.sample(offset)
	var vb := 0.0 if b == null else b.sample(offset)
	return lerpf(va, vb, weight)


static func _blend_damping(
	a: UltraDampingCurve, b: UltraDampingCurve, offset: float, weight: float
) -> float:
	return sample_curve_blend(
		null if a == null else a.curve, null if b == null else b.curve, offset, weight
	)


# The thesis' damped blend: each damping curve followed from [param current], then blended.
static func _blend_damped(
	a: UltraDampingCurve,
	b: UltraDampingCurve,
	offset: float,
	weight: float,
	current: float,
	delta: float
) -> float:
	var va := 0.0 if a == null else a.sample_damped(offset, current, delta)
	if weight <= 0.0:
		return va
	var vb := 0.0 if b == null else b.sample_damped(offset, current, delta)
	return vb if weight >= 1.0 else lerpf(va, vb, weight)


## Forwards the [signal Resource.changed] of a nested curve, so editing it live reaches the users.
func _rewire(old: Resource, new: Resource) -> void:
	if old != null and old.changed.is_connected(emit_changed):
		old.changed.disconnect(emit_changed)
	if new != null and not new.changed.is_connected(emit_changed):
		new.changed.connect(emit_changed)
	emit_changed()
