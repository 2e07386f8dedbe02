@tool
class_name ParkourSliding
extends ParkourState
## Sliding [3.3.3]: a low slide on the back that passes under obstacles and
## keeps its speed down a slope (entered by the Slide ability from Moving).
##
## Every physics frame a row of vertical rays across the motion ([member ray_count] rays,
## [member ray_spacing] apart, at this frame's next position) looks for the surface:
## [codeblock]
## 0 hits                                   → Falling
## fewer than successful_ray_cast_threshold → Crouching (no surface to slide on)
## highest contact above the previous position (by more than ledge_tolerance) → Crouching
## else: body y = highest contact; friction = the surface's PhysicsMaterial friction
## slope = π/2 − DOWN.angle_to(previous_position → position)      (positive: downhill)
## slope > maintain_speed_slope_angle:
##     v = damp(v, dir × min(top_speed / friction, max_speed × cos(slope)), speed_up_smoothness)
## else: factor = max(0, inverse_lerp(maintain_speed_slope_angle, 0, slope)) × friction
##       v = v.move_toward(0, horizontal_velocity_damping × factor × Δt)
## |v| < stop_velocity_threshold (after min_duration) → Crouching, |v| limited to
## exit_velocity_limit
## [/codeblock]
## The slope goes to the layer's slope-angle transformers. Helpers: TimeDuration, Physics,
## Colliders (a low set), Animator.

@export_group("Slide")
## The shortest slide, seconds: a slower slide does not stop before it.
@export_range(0.0, 3.0, 0.01, "or_greater", "suffix:s") var min_duration := 0.4
## Deceleration on flat ground at friction 1, m/s² (the thesis applies it per frame; here it
## is scaled by Δt, so the slide is the same at any tick rate).
@export_range(0.0, 30.0, 0.1, "or_greater", "suffix:m/s²") var horizontal_velocity_damping := 4.0
## Slower than this (m/s) the slide is over → Crouching.
@export_range(0.0, 5.0, 0.01, "or_greater", "suffix:m/s") var stop_velocity_threshold := 1.0
## The speed a slide reaches down a slope at friction 1, m/s (divided by the friction).
@export_range(0.0, 30.0, 0.1, "or_greater", "suffix:m/s") var top_speed := 7.0
## The fastest a slide may go, m/s along its motion: the thesis' top_speed / friction has no
## bound on ice (a friction of 0.05 asks for 20 × the top speed), so the horizontal target is
## capped at [code]max_speed × cos(slope)[/code] (the body also moves down the slope).
@export_range(0.0, 40.0, 0.1, "or_greater", "suffix:m/s") var max_speed := 12.0
## λ of the speed-up towards the top speed down a slope: halvings per second.
@export_range(0.0, 30.0, 0.01, "or_greater", "suffix:1/s") var speed_up_smoothness := 1.5
## The horizontal speed the slide leaves with at most, m/s.
@export_range(0.0, 30.0, 0.1, "or_greater", "suffix:m/s") var exit_velocity_limit := 2.0
## The downhill slope from which the slide keeps (and gains) its speed.
@export_range(0, 89, 0.1, "radians_as_degrees") var maintain_speed_slope_angle := deg_to_rad(8.0)
@export_group("Surface")
## The steepest surface a ray counts as slidable.
@export_range(0.0, 89.0, 0.1, "radians_as_degrees") var max_slope_angle := deg_to_rad(45.0)
## How many rays of the row must find a slidable surface to go on sliding.
@export_range(1, 32, 1) var successful_ray_cast_threshold := 3
## The rays across the motion.
@export_range(1, 32, 1) var ray_count := 5
## Distance between two neighbouring rays, metres.
@export_range(0.01, 1.0, 0.01, "suffix:m") var ray_spacing := 0.1
## Where the rays start, metres above the body's origin (keep it below what to slide under).
@export_range(0.0, 1.0, 0.01, "suffix:m") var ray_up := 0.4
## How far below the body's origin the rays reach, metres.
@export_range(0.0, 1.0, 0.01, "suffix:m") var ray_down := 0.4
## A contact higher than the previous position by more than this (metres) is a ledge.
@export_range(0.0, 0.5, 0.005, "suffix:m") var ledge_tolerance := 0.08
## The least friction used: the speeds divide by it.
@export_range(0.01, 1.0, 0.01) var min_friction := 0.1

## The slope of this frame's motion, radians (positive: downhill).
var slope_angle := 0.0
## The friction of the surface under the slide (1 without a PhysicsMaterial).
var friction := 1.0
## How many rays found a slidable surface this frame.
var successful_rays := 0
## The direction of the slide (horizontal, unit).
var direction := Vector2(0.0, -1.0)

var _rays := UltraRayArrayConfig.new()


## The lengths the body fit scales ([UltraBodyFit]), each by the measure it follows.
static func body_fit_table() -> Dictionary:
	return {
		&"ray_spacing": UltraBodyFit.Rule.HEIGHT,
		&"ray_up": UltraBodyFit.Rule.HEIGHT,
		&"ray_down": UltraBodyFit.Rule.HEIGHT,
		&"ledge_tolerance": UltraBodyFit.Rule.HEIGHT,
	}


func _enter() -> void:
	var body := player
	slope_angle = 0.0
	friction = 1.0
	var v := body.velocity_h
	direction = v.normalized() if v.length() > 0.01 else _forward(body)
	body.velocity_v = 0.0
	body.body_y_rotation = atan2(-direction.x, -direction.y)


func _exit() -> void:
	var body := player
	var next := current_switch
	if next != null and next.to_state is ParkourFalling:
		return
	body.velocity_h = body.velocity_h.limit_length(exit_velocity_limit)


func _component_physics_process(delta: float) -> void:
	var body := player
	var v := body.velocity_h
	if v.length() > 0.01:
		direction = v.normalized()
	var next := body.global_position + UltraPlayer.to_vector3(v) * delta
	var row := body.ray_cast_array_at(_ray_config(), _frame(next))
	var surface := row.hits_within_steepness(max_slope_angle)
	successful_rays = surface.size()
	if successful_rays == 0:
		body.velocity_v = 0.0
		queue_state_switch(ParkourFalling)
		return
	if successful_rays < successful_ray_cast_threshold:
		_stop()
		return
	var highest := surface[0]
	for ray in surface:
		if ray.point.y > highest.point.y:
			highest = ray
	var previous := body.previous_position
	if highest.point.y - previous.y > ledge_tolerance:
		_stop()
		return
	friction = maxf(surface_friction(highest.cast.collider), min_friction)
	next.y = highest.point.y
	slope_angle = motion_slope(previous, next)
	if slope_angle > maintain_speed_slope_angle:
		var target := minf(top_speed / friction, max_speed * cos(slope_angle))
		v = damp_vector2(v, direction * target, speed_up_smoothness, delta)
	else:
		var factor := maxf(0.0, inverse_lerp(maintain_speed_slope_angle, 0.0, slope_angle))
		factor *= friction
		v = v.move_toward(Vector2.ZERO, horizontal_velocity_damping * factor * delta)
	body.velocity_h = v
	body.velocity_v = velocity_to_height(highest.point.y, delta)
	if animator != null:
		animator.set_slope_angle(slope_angle)
	var long_enough := time == null or time.time_elapsed >= min_duration
	if v.length() < stop_velocity_threshold and long_enough:
		_stop()


## The slope of the motion [param from] → [param to]:
## [code]π/2 − DOWN.angle_to(to − from)[/code] (positive downhill, 0 for no horizontal motion).
static func motion_slope(from: Vector3, to: Vector3) -> float:
	var motion := to - from
	if Vector2(motion.x, motion.z).length() < 0.0001:
		return 0.0
	return PI / 2.0 - Vector3.DOWN.angle_to(motion)


## The friction of [param collider]'s [PhysicsMaterial] (1, Godot's default, without one).
static func surface_friction(collider: Object) -> float:
	var material: PhysicsMaterial = null
	if collider is StaticBody3D:
		material = (collider as StaticBody3D).physics_material_override
	elif collider is RigidBody3D:
		material = (collider as RigidBody3D).physics_material_override
	return 1.0 if material == null else material.friction


func get_debug_text() -> Array[String]:
	var lines := super()
	lines.append(
		(
			"slope %.1f°, friction %.2f, rays %d/%d"
			% [rad_to_deg(slope_angle), friction, successful_rays, ray_count]
		)
	)
	return lines


func _stop() -> void:
	player.velocity_v = 0.0
	queue_state_switch(ParkourCrouching)


## The frame of the ray row: at [param at], its X axis across the slide.
func _frame(at: Vector3) -> Transform3D:
	return Transform3D(Basis(Vector3.UP, atan2(-direction.x, -direction.y)), at)


func _ray_config() -> UltraRayArrayConfig:
	_rays.position = Vector3(0.0, ray_up, 0.0)
	_rays.length = ray_up + ray_down
	if _rays.x_axis.count != ray_count or not is_equal_approx(_rays.x_axis.spacing, ray_spacing):
		_rays.x_axis = UltraRayArrayAxis.create(ray_count, ray_spacing)
	_rays.id_prefix = "sliding/floor"
	return _rays


static func _forward(body: UltraPlayer) -> Vector2:
	var forward := body.direction_vector
	return Vector2(forward.x, forward.z).normalized()


func _required_helpers() -> Array[Script]:
	return [UltraAnimatorHelper, UltraPhysicsHelper, UltraTimeDurationHelper]
