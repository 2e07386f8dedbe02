@tool
@icon("res://addons/ultraversal/icons/ability.svg")
class_name ParkourVault
extends UltraAbility
## Vaults ([3.3.1], a "monkey" vault): while Jumping with forward input, two ray arrays look
## for the hands' places on an obstacle ahead; a sphere shape cast at the body and a sphere
## motion cast along the vault's path (its rise over the hands, then its glide: [method path_legs])
## prove there is room; then the hands go into [member vault_data] and the state switches to
## Vaulting.
## [br][br]While Falling it vaults too, on a jump press: one that waits in the InputBuffer ability
## (pressed at most its window ago), so a press just before the box is in reach vaults once it
## is; without a waiting press a fall casts nothing here.
##
## Each hand's array is a row of vertical rays going forward from the body; the nearest ray that
## hits is the obstacle's near edge. A hand is refused when that ray started inside the obstacle
## (too tall) or the surface is steeper than [member max_surface_steepness]; such a ray is
## recorded as failed, so the debug drawing and the replay show why there was no vault.

const AbilityWarnings := preload("ability_warnings.gd")

## How many straight pieces sweep the vault's rise (an eased curve).
const RISE_PIECES := 3

@export_group("Detection")
## Where the found hand positions go (the Vaulting state reads the same resource).
@export var vault_data: ParkourVaultData:
	set(value):
		vault_data = value
		update_configuration_warnings()
## The rays of the left hand, in the body's space (rays start inside a solid: hit from inside).
@export var left_hand_rays: UltraRayArrayConfig:
	set(value):
		left_hand_rays = value
		update_configuration_warnings()
## The rays of the right hand, in the body's space.
@export var right_hand_rays: UltraRayArrayConfig:
	set(value):
		right_hand_rays = value
		update_configuration_warnings()
## The steepest surface a hand is planted on.
@export_range(0.0, 89.0, 0.1, "radians_as_degrees") var max_surface_steepness := deg_to_rad(30.0)
## The least forward input (movement y) that asks for a vault.
@export_range(0.0, 1.0, 0.01) var min_forward_input := 0.5
@export_group("Room")
## The sphere swept at the body and along the vault.
@export var check_shape: Shape3D:
	set(value):
		check_shape = value
		update_configuration_warnings()
## Height of the checked sphere's centre above the feet, metres (the chest).
@export_range(0.0, 2.0, 0.01, "suffix:m") var check_height := 1.3


## The lengths the body fit scales ([UltraBodyFit]), each by the measure it follows.
static func body_fit_table() -> Dictionary:
	return {
		&"check_height": UltraBodyFit.Rule.HEIGHT,
		&"left_hand_rays": UltraBodyFit.Rule.HEIGHT,
		&"right_hand_rays": UltraBodyFit.Rule.HEIGHT,
		&"check_shape": UltraBodyFit.Rule.HEIGHT,
		&"vault_data": UltraBodyFit.Rule.OWN,
	}


## Acts in a jump, and in a fall (on a buffered jump press).
func _acts_in(state: UltraState) -> bool:
	return state is ParkourJumping or state is ParkourFalling


func _component_physics_process(_delta: float) -> void:
	var player := entity as UltraPlayer
	if player == null or vault_data == null or player.movement.y < min_forward_input:
		return
	var falling := current_state is ParkourFalling
	if falling and not ParkourInputBuffer.has_press(self, UltraInputActions.JUMP):
		return
	var left := find_hand(player, left_hand_rays)
	if left == null:
		return
	var right := find_hand(player, right_hand_rays)
	if right == null:
		return
	var direction := player.direction_vector
	var end := (
		(left.point + right.point) * 0.5
		+ direction * vault_data.vault_distance
		+ Vector3.UP * vault_data.clearance
	)
	if check_shape != null:
		var at := Transform3D(Basis.IDENTITY, player.global_position + Vector3.UP * check_height)
		if player.try_shape_cast(at, check_shape, false, "vault/body").hit:
			return
		for leg in path_legs(player.global_position, end, (left.point + right.point) * 0.5):
			var from := Transform3D(Basis.IDENTITY, leg[0] + Vector3.UP * check_height)
			if player.try_cast_motion(from, leg[1] - leg[0], check_shape, false, "vault/path").hit:
				return
	vault_data.left_hand_position = left.point
	vault_data.right_hand_position = right.point
	vault_data.direction = direction
	if falling:
		ParkourInputBuffer.take_press(self, UltraInputActions.JUMP)
	queue_state_switch(ParkourVaulting, QueuePolicy.OVERWRITE)


## The straight pieces of the path the body will take from [param start] to [param end] (feet,
## global) over hands at [param hands]: the Vaulting state's rise to the hands' plane, which eases
## out, as [constant RISE_PIECES] chords of [method ParkourVaulting.path_point], then its straight
## glide; one straight piece without a Vaulting state. Each piece is [code][from, to][/code]; the
## chest sphere is swept along every one.
func path_legs(start: Vector3, end: Vector3, hands: Vector3) -> Array[PackedVector3Array]:
	var legs: Array[PackedVector3Array] = []
	var vaulting := get_state(ParkourVaulting) as ParkourVaulting
	if vaulting == null:
		legs.append(PackedVector3Array([start, end]))
		return legs
	var share := ParkourVaulting.rise_share(
		start, end, hands, vaulting.body_reach, vaulting.min_rise_share
	)
	var rise_y := hands.y + vaulting.hands_clearance
	var previous := start
	for i in range(1, RISE_PIECES + 1):
		var p := share * i / RISE_PIECES
		var point := ParkourVaulting.path_point(start, end, rise_y, share, p)
		legs.append(PackedVector3Array([previous, point]))
		previous = point
	if share < 1.0:
		legs.append(PackedVector3Array([previous, end]))
	return legs


## The hand place [param rays] find for [param player] — the nearest hit along the row, when it
## is on a surface (not inside) no steeper than [member max_surface_steepness] — or
## [code]null[/code]. A refused nearest hit is marked failed in its record.
func find_hand(player: UltraPlayer, rays: UltraRayArrayConfig) -> UltraCastRecord:
	if rays == null:
		return null
	var result := player.ray_cast_array(rays)
	for ray in result.rays:
		if not ray.hit:
			continue
		if ray.inside or not ray.cast.is_within_steepness(max_surface_steepness):
			# Recorded as failed: the surface is there but unusable.
			ray.cast.hit_intended = false
			return null
		return ray.cast
	return null


func _get_configuration_warnings() -> PackedStringArray:
	var warnings := super() + AbilityWarnings.of(self, false, [ParkourVaulting])
	if vault_data == null:
		warnings.append("Set Vault Data: the resource the Vaulting state reads the hands from.")
	if left_hand_rays == null or right_hand_rays == null:
		warnings.append("Set both hands' ray arrays: without them no vault is found.")
	if check_shape == null:
		warnings.append("Set Check Shape: without it the vault's room is not checked.")
	return warnings
