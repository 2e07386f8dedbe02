@tool
class_name ParkourVaulting
extends ParkourState
## Vaulting [3.3.1]: a "monkey" vault over an obstacle, hands planted where the Vault
## ability found them ([member vault_data]).
##
## On enter the start (the body's position) and the end
## ([method ParkourVaultData.end_position]) are fixed and the hands' channels are aimed at the
## found places. For the TimeDuration helper's duration the body is placed directly (no Physics
## helper: the thesis' hybrid movement) on a path over the obstacle ([method path_point]):
## horizontally the thesis' [code]lerp(start, end, progress)[/code]; vertically it rises (easing
## out) to [member hands_clearance] above the hands' plane by the time the body's front reaches
## the hands, then glides to the end — so the body never passes through the obstacle's near edge
## and never climbs higher than it must (the shoulders stay within reach of the hands). Then a
## motion cast below the end decides: no room (the obstacle is deep) → Crouching on it; room →
## Falling beyond it.

@export_group("Vault")
## The resource the Vault ability filled (the same one).
@export var vault_data: ParkourVaultData:
	set(value):
		vault_data = value
		update_configuration_warnings()
@export_group("Path")
## How far the body reaches ahead of its origin, metres (its collider's radius plus the hand
## rays' spacing, as the hands may be that far beyond the near edge): the rise ends where this
## reach gets to the hands.
@export_range(0.0, 1.0, 0.01, "or_greater", "suffix:m") var body_reach := 0.4
## How high above the hands' plane the feet are when the rise ends, metres.
@export_range(0.0, 0.5, 0.01, "or_greater", "suffix:m") var hands_clearance := 0.1
## The least share of the vault the rise takes (when the body starts already over the hands).
@export_range(0.05, 1.0, 0.01) var min_rise_share := 0.15
@export_group("Landing check")
## The shape swept down from the end to look for ground under it.
@export var landing_check_shape: Shape3D
## Height of the shape's centre above the feet at the start of the sweep, metres.
@export_range(0.0, 2.0, 0.01, "suffix:m") var landing_check_height := 0.35
## How far below the feet the sweep reaches, metres.
@export_range(0.0, 2.0, 0.01, "suffix:m") var landing_check_depth := 0.3
## The share of the vault's horizontal speed kept when falling beyond the obstacle.
@export_range(0.0, 1.0, 0.01) var exit_speed_factor := 0.6

## Where the vault started (feet, global).
var start_position := Vector3.ZERO
## Where the vault ends (feet, global).
var end_position := Vector3.ZERO
## The share of the vault spent rising (see [method rise_share]).
var rise_end := 1.0
## The feet's height when the rise ends (global y): [member hands_clearance] above the hands.
var rise_height := 0.0


## The lengths the body fit scales ([UltraBodyFit]), each by the measure it follows.
static func body_fit_table() -> Dictionary:
	return {
		&"body_reach": UltraBodyFit.Rule.HEIGHT,
		&"hands_clearance": UltraBodyFit.Rule.HEIGHT,
		&"landing_check_height": UltraBodyFit.Rule.LEG,
		&"landing_check_depth": UltraBodyFit.Rule.LEG,
		&"landing_check_shape": UltraBodyFit.Rule.HEIGHT,
		&"vault_data": UltraBodyFit.Rule.OWN,
	}


func _enter() -> void:
	var body := player
	start_position = body.global_position
	end_position = start_position if vault_data == null else vault_data.end_position()
	if not end_position.is_finite():
		end_position = start_position
	body.velocity = Vector3.ZERO
	rise_end = 1.0
	rise_height = end_position.y
	if vault_data != null:
		var hands := vault_data.hands_center()
		rise_end = rise_share(start_position, end_position, hands, body_reach, min_rise_share)
		rise_height = hands.y + hands_clearance
	_plant_hands()


func _component_physics_process(delta: float) -> void:
	var body := player
	var target := path_point(start_position, end_position, rise_height, rise_end, progress)
	body.velocity = (target - body.global_position) / delta if delta > 0.0 else Vector3.ZERO
	body.global_position = target
	_plant_hands()
	if time == null or time.is_elapsed:
		var horizontal := end_position - start_position
		horizontal.y = 0.0
		var duration := 0.0 if time == null else time.duration
		var speed := horizontal.length() / duration if duration > 0.0 else 0.0
		body.velocity = horizontal.normalized() * speed * exit_speed_factor
		if has_room_below():
			queue_state_switch(ParkourFalling)
		else:
			body.velocity = Vector3.ZERO
			queue_state_switch(ParkourCrouching)


## The body's place (feet, global) at [param p] (0 → 1) of a vault from [param start] to
## [param end]. Horizontally the thesis' path, [code]lerp(start, end, p)[/code]; vertically a
## rise to [param rise_y] over the first [param rise_share] of the vault, easing out
## ([code]y = lerp(start.y, rise_y, 1 − (1 − p/r)²)[/code], r = rise_share), then a straight
## glide [code]lerp(rise_y, end.y, (p − r)/(1 − r))[/code] to the end.
static func path_point(
	start: Vector3, end: Vector3, rise_y: float, rise_share: float, p: float
) -> Vector3:
	var point := start.lerp(end, p)
	if rise_share >= 1.0 or p < rise_share:
		var t := 1.0 - p / rise_share if rise_share > 0.0 else 0.0
		point.y = lerpf(start.y, rise_y if rise_share < 1.0 else end.y, 1.0 - t * t)
	else:
		point.y = lerpf(rise_y, end.y, (p - rise_share) / (1.0 - rise_share))
	return point


## The share of a vault from [param start] to [param end] at which the body's front,
## [param reach] metres ahead of its origin, gets to [param hands] (their centre, on the
## obstacle's near edge): [code](distance to the hands along the vault − reach) / length[/code],
## at least [param min_share] and at most 1.
static func rise_share(
	start: Vector3, end: Vector3, hands: Vector3, reach: float, min_share: float
) -> float:
	var run := Vector2(end.x - start.x, end.z - start.z)
	var length := run.length()
	if length < 0.001:
		return 1.0
	var to_hands := Vector2(hands.x - start.x, hands.z - start.z).dot(run / length)
	return clampf((to_hands - reach) / length, minf(min_share, 1.0), 1.0)


## Whether there is nothing under the body's end position (a motion cast down, recorded as
## [code]vaulting/landing[/code]).
func has_room_below() -> bool:
	if landing_check_shape == null:
		return not (
			cast_floor(player.global_position, 0.2, landing_check_depth, "vaulting/landing").hit
		)
	var at := Transform3D(
		Basis.IDENTITY, player.global_position + Vector3.UP * landing_check_height
	)
	var motion := Vector3.DOWN * (landing_check_height + landing_check_depth)
	return not (
		player.try_cast_motion(at, motion, landing_check_shape, false, "vaulting/landing").hit
	)


func get_debug_text() -> Array[String]:
	var lines := super()
	lines.append("vault %s → %s" % [start_position, end_position])
	lines.append("rise to y %.2f by %.0f%%" % [rise_height, rise_end * 100.0])
	return lines


func _plant_hands() -> void:
	if animator == null or vault_data == null:
		return
	animator.set_target(
		UltraAnimationChannels.Channel.LEFT_HAND_POSITION, vault_data.left_hand_position
	)
	animator.set_target(
		UltraAnimationChannels.Channel.RIGHT_HAND_POSITION, vault_data.right_hand_position
	)


func _required_helpers() -> Array[Script]:
	return [UltraAnimatorHelper, UltraTimeDurationHelper]


func _get_configuration_warnings() -> PackedStringArray:
	var warnings := super()
	if vault_data == null:
		warnings.append("Set Vault Data: the same resource as the Vault ability's.")
	return warnings
