@tool
@icon("res://addons/ultraversal/icons/ability.svg")
class_name ParkourDrop
extends UltraAbility
## Lets go of the ledge [3.3] (design: docs/DESIGN.md, "Ledges and walls"): while Hanging,
## Clinging or HangingRecovering, crouch — or back with jump, pushed a little away from the wall
## — → Falling. With [member ParkourReceiveInput.toggle_crouch] it takes a new press of crouch
## (a crouch switched on before the catch does not let go), and the press does not switch
## crouching. The ledge's no-catch window starts ([method ParkourLedgeData.release]), so
## the same ledge is not caught again at once.

const AbilityWarnings := preload("ability_warnings.gd")

@export_group("Ledge")
## The resource the ledge states read (the same one).
@export var ledge_data: ParkourLedgeData:
	set(value):
		ledge_data = value
		update_configuration_warnings()
@export_group("Drop")
## The least backward input (−movement y) that, with jump, pushes away.
@export_range(0.0, 1.0, 0.01) var min_back_input := 0.5
## Speed away from the wall of a push-away drop, m/s.
@export_range(0.0, 5.0, 0.05, "suffix:m/s") var push_speed := 1.5


## The lengths the body fit scales ([UltraBodyFit]), each by the measure it follows.
static func body_fit_table() -> Dictionary:
	return {
		&"ledge_data": UltraBodyFit.Rule.OWN,
	}


## Acts in the hang: hanging, clinging and settling after a hard catch.
func _acts_in(state: UltraState) -> bool:
	return state is ParkourHanging or state is ParkourClinging or state is ParkourHangingRecovering


func _component_physics_process(_delta: float) -> void:
	var player := entity as UltraPlayer
	var input := ParkourReceiveInput.of(self)
	if player == null or input == null:
		return
	var push := input.jump_pressed and player.movement.y <= -min_back_input
	var crouch := input.crouch_requested()
	if not (crouch or push):
		return
	if crouch:
		input.take_crouch_press()
	player.velocity = Vector3.ZERO
	if ledge_data != null:
		if push:
			player.velocity = ledge_data.wall_normal * push_speed
		ledge_data.release()
	queue_state_switch(ParkourFalling, QueuePolicy.OVERWRITE)


func _get_configuration_warnings() -> PackedStringArray:
	var warnings := super() + AbilityWarnings.of(self, true, [ParkourFalling])
	if ledge_data == null:
		warnings.append("Set Ledge Data: the ledge to let go of (its no-catch window).")
	return warnings
