@tool
class_name ParkourLandingContact
extends ParkourState
## LandingContact [3.2.7]: the moment the feet touch down after a fall.
##
## A landing no faster than [member excessive_y_velocity_threshold] goes on to Moving at once
## (abilities such as LandSoftly may switch first: they run before the state). A faster one
## waits [member max_duration] for an ability; then above
## [member critical_y_velocity_threshold] → LandingHarshly, else Moving, slowed by the excess.
## Helpers: TimeDuration (its duration is [member max_duration]), Animator.

@export_group("Landing")
## The longest wait for an ability after an excessive landing, in seconds.
@export_range(0.0, 2.0, 0.01, "or_greater", "suffix:s") var max_duration := 0.12
## Landing speeds (m/s, downwards) above this are excessive: no immediate Moving.
@export_range(0.0, 40.0, 0.1, "or_greater", "suffix:m/s") var excessive_y_velocity_threshold := 7.0
## Landing speeds (m/s, downwards) above this end in LandingHarshly.
@export_range(0.0, 40.0, 0.1, "or_greater", "suffix:m/s") var critical_y_velocity_threshold := 10.0
## How much horizontal speed each m/s of excess landing speed takes away (m/s per m/s).
@export_range(0.0, 2.0, 0.01, "or_greater") var excess_slowdown := 0.5

## The landing's downward speed, m/s (positive).
var landing_speed := 0.0
## Whether the landing speed is above [member excessive_y_velocity_threshold].
var is_y_velocity_excessive: bool:
	get:
		return landing_speed > excessive_y_velocity_threshold
## The horizontal velocity at touch-down.
var landing_velocity_h := Vector2.ZERO


func _enter() -> void:
	var switch := current_switch
	var falling := null if switch == null else switch.from_state as ParkourFalling
	var velocity := player.velocity if falling == null else falling.landing_velocity
	landing_speed = maxf(-velocity.y, 0.0)
	landing_velocity_h = Vector2(velocity.x, velocity.z)
	player.velocity = Vector3.ZERO
	if time != null:
		time.restart(max_duration)


func _component_physics_process(_delta: float) -> void:
	var body := player
	body.velocity = Vector3.ZERO
	if not is_y_velocity_excessive:
		body.velocity_h = landing_velocity_h
		queue_state_switch(ParkourMoving)
	elif time == null or time.is_elapsed:
		if landing_speed > critical_y_velocity_threshold:
			queue_state_switch(ParkourLandingHarshly)
		else:
			var excess := landing_speed - excessive_y_velocity_threshold
			var speed := maxf(landing_velocity_h.length() - excess * excess_slowdown, 0.0)
			body.velocity_h = landing_velocity_h.normalized() * speed
			queue_state_switch(ParkourMoving)


func get_debug_text() -> Array[String]:
	return [
		"landing %.2f m/s%s" % [landing_speed, " (excessive)" if is_y_velocity_excessive else ""]
	]


func _required_helpers() -> Array[Script]:
	return [UltraAnimatorHelper, UltraTimeDurationHelper]
