@tool
class_name ParkourCatchingLedge
extends ParkourLedgeState
## CatchingLedge [3.3] ("catches a ledge"; design: docs/DESIGN.md, "Ledges and walls"): the
## hands close on the edge the CatchLedge ability found and the body is pulled to the hang.
##
## On enter the velocity stops (the catch speed is kept in
## [member ParkourLedgeData.catch_velocity]). For the TimeDuration helper's duration the body is
## placed directly on [method pull_point], from where it caught to
## [method ParkourLedgeData.hang_position], turning to face the wall; the hands' channels blend
## onto the edge's points (the preset's fixed-time interpolation). Then: a hard catch (falling
## faster than [member recover_speed_threshold], [method is_hard_catch]) → HangingRecovering;
## else Clinging when the feet find the wall ([method ParkourLedgeState.find_wall_under_feet]),
## Hanging when they do not.

@export_group("Catch")
## A catch falling faster than this, m/s (the downward speed at the catch only: how fast the
## player runs does not count), swings before the hang settles (HangingRecovering). A fall from
## rest reaches [code]√(2 g h)[/code]: the default 5 m/s is a fall of about 1.3 m, so a catch
## after a fall of 1.5 m or more (5.4 m/s) is hard, a walking or running jump's catch (falling
## at most a metre from its top) is gentle.
@export_range(0.0, 20.0, 0.1, "or_greater", "suffix:m/s") var recover_speed_threshold := 5.0

## Where the catch started (feet, global).
var start_position := Vector3.ZERO
## Where the pull ends: the hang position (feet, global).
var end_position := Vector3.ZERO
## The body's yaw when the catch started.
var start_yaw := 0.0


func _enter() -> void:
	var body := player
	start_position = body.global_position
	start_yaw = body.body_y_rotation
	end_position = start_position
	if ledge_data != null:
		var hang := ledge_data.hang_position()
		if hang.is_finite():
			end_position = hang
	body.velocity = Vector3.ZERO
	plant_hands()


func _component_physics_process(_delta: float) -> void:
	var body := player
	var p := progress
	body.global_position = pull_point(start_position, end_position, p)
	if ledge_data != null:
		body.body_y_rotation = lerp_angle(start_yaw, ledge_data.facing_yaw(), smooth(p))
	plant_hands()
	if time == null or time.is_elapsed:
		body.global_position = end_position
		if ledge_data == null:
			queue_state_switch(ParkourFalling)
			return
		ledge_data.can_brace = find_wall_under_feet()
		if is_hard_catch(ledge_data.catch_velocity, recover_speed_threshold):
			queue_state_switch(ParkourHangingRecovering)
		else:
			queue_state_switch(settled_state())


## Whether a catch at [param velocity] is hard: falling faster than [param threshold] m/s,
## [code]−v_y > threshold[/code] (the horizontal speed does not count).
static func is_hard_catch(velocity: Vector3, threshold: float) -> bool:
	return -velocity.y > threshold


## The body's place at [param p] (0 → 1) of the pull from [param start] to [param end]: a
## smooth step, [code]lerp(start, end, 3p² − 2p³)[/code].
static func pull_point(start: Vector3, end: Vector3, p: float) -> Vector3:
	return start.lerp(end, smooth(p))


## The smooth step [code]3p² − 2p³[/code] of [param p] clamped to 0 → 1.
static func smooth(p: float) -> float:
	var t := clampf(p, 0.0, 1.0)
	return t * t * (3.0 - 2.0 * t)


func _required_helpers() -> Array[Script]:
	return [UltraAnimatorHelper, UltraTimeDurationHelper]
