@tool
class_name ParkourVaulting
extends ParkourState
## Vaulting (SPEC §8.11): a "monkey" vault over an obstacle, hands planted where the Vault
## ability found them ([member vault_data]).
##
## On enter the start (the body's position) and the end
## ([method ParkourVaultData.end_position]) are fixed and the hands' channels are aimed at the
## found places. For the TimeDuration helper's duration the body is placed directly (no Physics
## helper: the thesis' hybrid movement) at [code]lerp(start, end, progress)[/code]. Then a
## motion cast below the end decides: no room (the obstacle is deep) → Crouching on it; room →
## Falling beyond it.

@export_group("Vault")
## The resource the Vault ability filled (the same one).
@export var vault_data: ParkourVaultData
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


func _enter() -> void:
	var body := player
	start_position = body.global_position
	end_position = start_position if vault_data == null else vault_data.end_position()
	if not end_position.is_finite():
		end_position = start_position
	body.velocity = Vector3.ZERO
	_plant_hands()


func _component_physics_process(delta: float) -> void:
	var body := player
	# The thesis: the position is lerped from start to end by the elapsed share of the duration.
	var target := start_position.lerp(end_position, progress)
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
