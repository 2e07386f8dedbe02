@tool
class_name ParkourFalling
extends ParkourAirState
## Falling [3.2.6]: gravity up to a terminal speed, air control, and a floor search ahead
## of this frame's fall; a floor the feet can stand on → LandingContact.
##
## The floor rays run from [member floor_ray_cast_start_y_offset] above the body to
## [code]vy / physics_ticks_per_second − 0.025[/code] (below it). The landing velocity is kept in
## [member landing_velocity] for LandingContact.
## [br][br]Most of a fall is far from anything: first one box around the nine rays
## (UltraFloorMatrix.bounds(), recorded as [code]falling/floor_reach[/code]) asks whether
## anything is within their reach; only then are the rays cast. Where the box overlaps nothing
## the rays would have found nothing, so the landing is the same, at a ninth of the casts.

const UltraFloorMatrix := preload("res://addons/ultraversal/casts/ultra_floor_matrix.gd")

@export_group("Fall")
## The fastest fall, m/s (negative: down): [code]vy = max(vy + g·Δt, max_y_velocity)[/code].
@export_range(-100.0, 0.0, 0.5, "or_less", "suffix:m/s") var max_y_velocity := -40.0
@export_group("Floor")
## Where the floor rays start, metres above the body's origin.
@export_range(0.0, 2.0, 0.01, "suffix:m") var floor_ray_cast_start_y_offset := 0.3
## The steepest floor the player lands on.
@export_range(0.0, 89.0, 0.1, "radians_as_degrees") var max_floor_angle := deg_to_rad(45.0)
## The stance width of the landing floor matrix, in metres.
@export_range(0.05, 1.0, 0.01, "suffix:m") var stance_width := 0.3

## The velocity when the floor was found (read by LandingContact).
var landing_velocity := Vector3.ZERO
## The floor matrix of the landing (null until found).
var landing_floor: UltraFloorMatrix


## The lengths the body fit scales ([UltraBodyFit]), each by the measure it follows.
static func body_fit_table() -> Dictionary:
	return {
		&"floor_ray_cast_start_y_offset": UltraBodyFit.Rule.LEG,
		&"stance_width": UltraBodyFit.Rule.HEIGHT,
	}


## Whether anything solid is within the floor rays' reach from [param from_y] to [param to_y]
## (relative to the body): one recorded box cast around them. Either answer is the box doing
## its job, so the record is never marked failed (the rays it lets through tell the landing).
func floor_in_reach(from_y: float, to_y: float) -> bool:
	var bounds := UltraFloorMatrix.bounds(stance_width, from_y, to_y)
	# A new box each frame: the record keeps its shape, and the replay describes it later.
	var box := BoxShape3D.new()
	box.size = bounds.size
	var at := Transform3D(Basis.IDENTITY, player.global_position + bounds.get_center())
	var record := player.try_shape_cast(at, box, true, "falling/floor_reach")
	record.hit_intended = record.hit
	return record.hit


func _enter() -> void:
	super()
	landing_floor = null


func _component_physics_process(delta: float) -> void:
	apply_air_control(delta)
	var body := player
	body.velocity_v = maxf(body.velocity_v + gravity * delta, max_y_velocity)
	var ticks := float(Engine.physics_ticks_per_second)
	var end_y := body.velocity_v / ticks - 0.025
	if not floor_in_reach(floor_ray_cast_start_y_offset, end_y):
		return
	var matrix := body.floor_matrix(
		stance_width, floor_ray_cast_start_y_offset, end_y, max_floor_angle
	)
	if matrix.can_stand:
		landing_floor = matrix
		landing_velocity = body.velocity
		body.velocity_v = velocity_to_height(matrix.body_y, delta)
		queue_state_switch(ParkourLandingContact)
