@tool
class_name ParkourLandingSoftly
extends ParkourState
## LandingSoftly [3.2.9]: a controlled landing that rolls the fall into a step forward
## (entered by the LandSoftly ability). For the TimeDuration helper's duration the body moves
## [code]pos = lerp(p0, p0 + dir × C(1), C(1 − t_left / t_total))[/code], C =
## [member body_movement_curve]; then → Moving at [code]dir × exit_speed[/code].

@export_group("Landing")
## The body's travel over the landing: x = progress (0 → 1), y = metres along the direction.
@export var body_movement_curve: Curve
## The speed the player leaves with, m/s, along the landing direction.
@export_range(0.0, 10.0, 0.05, "or_greater", "suffix:m/s") var exit_speed := 1.5
## Height of the floor search around the body while landing, metres above and below.
@export_range(0.0, 1.0, 0.01, "suffix:m") var floor_search := 0.4

## Where the landing started.
var initial_position := Vector3.ZERO
## The horizontal direction of the landing (the body's when it fell straight down).
var direction := Vector3.FORWARD


## The lengths the body fit scales ([UltraBodyFit]), each by the measure it follows.
static func body_fit_table() -> Dictionary:
	return {
		&"floor_search": UltraBodyFit.Rule.LEG,
	}


func _enter() -> void:
	var body := player
	initial_position = body.global_position
	var horizontal := UltraPlayer.to_vector3(body.velocity_h)
	var switch := current_switch
	var contact := null if switch == null else switch.from_state as ParkourLandingContact
	if contact != null:
		horizontal = UltraPlayer.to_vector3(contact.landing_velocity_h)
	direction = horizontal.normalized() if horizontal.length() > 0.1 else body.direction_vector
	body.velocity = Vector3.ZERO


func _component_physics_process(delta: float) -> void:
	var body := player
	var end := _curve(1.0)
	var t := _curve(time.raw_progress if time != null else 1.0)
	var target := initial_position.lerp(initial_position + direction * end, t)
	var floor_cast := cast_floor(target, floor_search, floor_search, "landing_softly/floor")
	if floor_cast.hit:
		target.y = floor_cast.point.y
	var motion := target - body.global_position
	body.velocity = motion / delta if delta > 0.0 else Vector3.ZERO
	body.move_and_slide()
	body.velocity = Vector3.ZERO
	if time == null or time.is_elapsed:
		body.velocity_h = Vector2(direction.x, direction.z) * exit_speed
		queue_state_switch(ParkourMoving)


func _curve(x: float) -> float:
	return x if body_movement_curve == null else body_movement_curve.sample(clampf(x, 0.0, 1.0))


func _required_helpers() -> Array[Script]:
	return [UltraAnimatorHelper, UltraTimeDurationHelper]
