@tool
class_name ParkourMovementConfiguration
extends Resource
## How one gait moves (MovementConfiguration [3.2.2]): the walk and the run each have one.
##
## Speeds in m/s, smoothness values are UltraDamping rates (halvings per second).

@export_group("Speed")
## The top speed on flat ground, m/s.
@export_range(0.0, 20.0, 0.05, "or_greater", "suffix:m/s") var top_speed := 1.8:
	set(value):
		top_speed = value
		emit_changed()
## The top speed's factor over the slope (x: slope in degrees, positive uphill; y: factor).
## Empty: 1 everywhere.
@export var speed_over_slope_angle: Curve:
	set(value):
		speed_over_slope_angle = value
		emit_changed()
## The step length at standstill (x) and at top speed (y), metres.
@export var step_length_range := Vector2(0.5, 0.8):
	set(value):
		step_length_range = value
		emit_changed()
@export_group("Acceleration")
## The addend of the start's acceleration: m/s gained per second.
@export_range(0.0, 40.0, 0.1, "or_greater", "suffix:m/s²") var acceleration_speed := 4.0:
	set(value):
		acceleration_speed = value
		emit_changed()
## The multiplier of the start's acceleration: the speed grows by this fraction per second.
@export_range(0.0, 20.0, 0.05, "or_greater", "suffix:1/s") var acceleration_factor := 2.0:
	set(value):
		acceleration_factor = value
		emit_changed()
## λ of the velocity vector's damping towards the input's while moving.
@export_range(0.0, 30.0, 0.1, "or_greater", "suffix:1/s") var velocity_vector_smoothness := 6.0:
	set(value):
		velocity_vector_smoothness = value
		emit_changed()
## How far the body leans into a turn: radians per m/s of velocity change across the motion.
@export_range(0.0, 1.0, 0.005, "or_greater") var lean_factor := 0.06:
	set(value):
		lean_factor = value
		emit_changed()
@export_group("Turning around")
## The least speed at which reversing the input turns around (a brake) instead of steering.
@export_range(0.0, 20.0, 0.05, "or_greater", "suffix:m/s")
var turn_around_enter_speed_threshold := 2.5:
	set(value):
		turn_around_enter_speed_threshold = value
		emit_changed()
## How long the turn around's brake lasts, seconds.
@export_range(0.0, 2.0, 0.01, "or_greater", "suffix:s") var turn_around_duration := 0.3:
	set(value):
		turn_around_duration = value
		emit_changed()
## The speed the player sets off with after turning around, m/s.
@export_range(0.0, 20.0, 0.05, "or_greater", "suffix:m/s") var turn_around_exit_speed := 1.5:
	set(value):
		turn_around_exit_speed = value
		emit_changed()
@export_group("Stopping")
## The velocity's factor when the input stops (entering the Stopping phase).
@export_range(0.0, 1.0, 0.01) var deceleration_factor := 0.7:
	set(value):
		deceleration_factor = value
		emit_changed()
## λ of the velocity's damping to zero while stopping.
@export_range(0.0, 30.0, 0.1, "or_greater", "suffix:1/s") var deceleration_smoothness := 6.0:
	set(value):
		deceleration_smoothness = value
		emit_changed()


## The lengths the body fit scales ([UltraBodyFit]), each by the measure it follows.
static func body_fit_table() -> Dictionary:
	return {
		&"step_length_range": UltraBodyFit.Rule.LEG,
	}


## The top speed on a slope of [param slope] radians (positive uphill).
func top_speed_on_slope(slope: float) -> float:
	if speed_over_slope_angle == null:
		return top_speed
	return top_speed * maxf(speed_over_slope_angle.sample(rad_to_deg(slope)), 0.0)


## The step length at [param speed]: from [code]step_length_range.x[/code] at rest to
## [code].y[/code] at [member top_speed].
func step_length_at(speed: float) -> float:
	var t := 0.0 if top_speed <= 0.0 else clampf(speed / top_speed, 0.0, 1.0)
	return lerpf(step_length_range.x, step_length_range.y, t)
