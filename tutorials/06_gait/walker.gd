extends Node3D
## Tutorial 06's walking body: one [UltraGaitState] advanced by the speed, the walk and run
## [UltraGaitAnimation] presets sampled at it, and the pose written to the mannequin's channels.
##
## Every physics frame:
## [codeblock]
## weight = inverse_lerp(walk_top, run_top, clamp(v, walk_top, run_top))   # 0 walk … 1 run
## gait.queued_step_length = step length for v                             # next cycle
## gait.advance_by_movement(v, 1.0, delta)                                  # v / step × Δt steps
## pose = UltraGaitAnimation.sample_blend(walk, run, gait, weight)          # body-local
## channels.left_foot_position = global_transform * pose.left_foot         # global, as the model
## [/codeblock]
## The node is an entity (group [code]ultra_entity[/code]) and has an
## [code]animation_channels[/code] property, so the mannequin below it finds the channels and
## applies them to its animators, exactly as it does for the player. The walker never moves:
## the treadmill under it does.

## Emitted after every physics frame, once the pose reached the channels.
signal pose_updated(pose: UltraGaitPose)

const UltraDamping := preload("res://addons/ultraversal/drivers/interpolation/ultra_damping.gd")
const UltraEntity := preload("res://addons/ultraversal/state_machine/ultra_entity.gd")
const UltraGaitPose := preload("res://addons/ultraversal/gait/ultra_gait_pose.gd")

@export_group("Animations")
## The walk cycle (blend weight 0). Edit its curves while the scene runs.
@export var walk_animation: UltraGaitAnimation
## The run cycle (blend weight 1).
@export var run_animation: UltraGaitAnimation

@export_group("Speeds")
## Up to this speed the body walks (blend weight 0).
@export_range(0.1, 10.0, 0.05, "or_greater", "suffix:m/s") var walk_top_speed := 1.8
## From this speed on the body runs (blend weight 1); between the two it blends.
@export_range(0.1, 15.0, 0.05, "or_greater", "suffix:m/s") var run_top_speed := 5.0
## Step length at speed 0 (x) and at [member run_top_speed] (y), linear between.
@export var step_length_range := Vector2(0.35, 0.95)
## How fast the speed follows [member target_speed] (halvings per second, as UltraDamping).
@export_range(0.0, 30.0, 0.1, "or_greater", "suffix:1/s") var speed_smoothness := 3.0

@export_group("Body")
## Height of the ankle above the sole: a gait pose places the sole, the leg IK the ankle.
@export_range(0.0, 0.3, 0.005, "suffix:m") var ankle_height := 0.08
## How much lower the core (and the hands with it) is while walking (x) and running (y), so the
## legs reach the ends of a long step.
@export var core_lowering := Vector2(0.06, 0.13)
@export_group("")

## The gait: where the cycle is, which foot bears the weight, the steps and cycles so far.
var gait := UltraGaitState.new()
## The channels the mannequin applies (found by [method UltraAnimationChannels.for_node]).
var animation_channels := UltraAnimationChannels.new()
## The pose of the last frame, in body-local space (x right, y up, −z forward).
var pose := UltraGaitPose.new()
## The speed asked for (the slider), in m/s.
var target_speed := 0.0
## The speed the body walks at now (follows [member target_speed]), in m/s.
var speed := 0.0
## The walk → run blend weight of the last frame (0 … 1).
var weight := 0.0


func _init() -> void:
	UltraEntity.mark(self)


func _ready() -> void:
	gait.current_step_length = step_length_for(0.0)
	gait.queued_step_length = gait.current_step_length
	_write_channels()


func _physics_process(delta: float) -> void:
	speed = UltraDamping.damp(speed, target_speed, speed_smoothness, delta)
	weight = blend_weight(speed)
	gait.queued_step_length = step_length_for(speed)
	gait.advance_by_movement(speed, 1.0, delta)
	_write_channels()


## The walk → run blend at [param velocity]:
## [code]inverse_lerp(walk_top, run_top, clamp(v, walk_top, run_top))[/code].
func blend_weight(velocity: float) -> float:
	var v := clampf(absf(velocity), walk_top_speed, run_top_speed)
	if run_top_speed <= walk_top_speed:
		return 0.0 if absf(velocity) < run_top_speed else 1.0
	return inverse_lerp(walk_top_speed, run_top_speed, v)


## The step length to queue at [param velocity] (from [member step_length_range]).
func step_length_for(velocity: float) -> float:
	var t := clampf(absf(velocity) / maxf(run_top_speed, 0.001), 0.0, 1.0)
	return lerpf(step_length_range.x, step_length_range.y, t)


## [param local] (a body-local point of the pose) in world space.
func to_global_point(local: Vector3) -> Vector3:
	return global_transform * local


## Samples the two animations at the gait and writes the pose to the channels.
func _write_channels() -> void:
	UltraGaitAnimation.sample_blend(walk_animation, run_animation, gait, weight, pose)
	var c := animation_channels
	var lowering := lerpf(core_lowering.x, core_lowering.y, weight)
	c.core_x_offset = pose.core_x_offset
	c.core_y_offset = pose.core_y_offset - lowering
	c.core_tilt = pose.core_tilt
	c.spine_twist = pose.spine_twist
	var ankle := Vector3(0.0, ankle_height, 0.0)
	c.left_foot_position = to_global_point(pose.left_foot + ankle)
	c.right_foot_position = to_global_point(pose.right_foot + ankle)
	# The hands ride on the lowered core.
	var down := Vector3(0.0, lowering, 0.0)
	c.left_hand_position = to_global_point(pose.left_hand - down)
	c.right_hand_position = to_global_point(pose.right_hand - down)
	# Written by hand rather than by an animator helper: say so, and the model applies them.
	c.updated.emit()
	pose_updated.emit(pose)
