@tool
class_name ParkourVaultData
extends Resource
## What the Vault ability found for the Vaulting state [3.3.1]: where the hands go on the
## obstacle and which way the vault goes. Shared by the ParkourVault ability and the Vaulting
## state of one player (keep it local to the scene: it holds that player's runtime values).
##
## The vault's end is [code]hands' centre + direction × vault_distance + up × clearance[/code]
## (feet level): the ability sweeps its path there, the state moves the body there.

@export_group("Vault")
## How far beyond the hands' centre the body ends, metres along the vault.
@export_range(0.0, 3.0, 0.01, "or_greater", "suffix:m") var vault_distance := 0.9:
	set(value):
		vault_distance = value
		emit_changed()
## How high above the hands the feet end, metres.
@export_range(0.0, 1.0, 0.01, "or_greater", "suffix:m") var clearance := 0.1:
	set(value):
		clearance = value
		emit_changed()

## Where the left hand is planted (global).
var left_hand_position := Vector3.ZERO
## Where the right hand is planted (global).
var right_hand_position := Vector3.ZERO
## The vault's horizontal direction (unit length).
var direction := Vector3.FORWARD


## The lengths the body fit scales ([UltraBodyFit]), each by the measure it follows.
static func body_fit_table() -> Dictionary:
	return {
		&"vault_distance": UltraBodyFit.Rule.HEIGHT,
		&"clearance": UltraBodyFit.Rule.HEIGHT,
	}


## The point between the two hands (global).
func hands_center() -> Vector3:
	return (left_hand_position + right_hand_position) * 0.5


## Where the body's origin (the feet) ends the vault (global).
func end_position() -> Vector3:
	return hands_center() + direction * vault_distance + Vector3.UP * clearance
