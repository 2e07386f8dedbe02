@tool
@icon("res://addons/ultraversal/icons/ability.svg")
class_name ParkourClimbUp
extends UltraAbility
## Climbs up onto the ledge [3.3] (design: docs/DESIGN.md, "Ledges and walls"): while Hanging
## or Clinging, forward with jump (or forward held for [member hold_duration]) and room on the
## top → ClimbingUpMuscleUp from Hanging, ClimbingUpTopOut from Clinging.
##
## The room is a capsule shape cast on the top where the climb ends
## ([method ParkourClimbingUp.end_on_top]): first the [member standing_shape]
## ([code]climb/room[/code]), then, when that overlaps, the [member crouched_shape]
## ([code]climb/room_crouched[/code]); the one that fits decides whether the climb ends standing
## or crouched ([member ParkourLedgeData.climb_crouched]). Neither fits (a low ceiling): the
## climb is refused — both casts are recorded as failed — and the player keeps hanging.

const AbilityWarnings := preload("ability_warnings.gd")

@export_group("Ledge")
## The resource the ledge states read (the same one).
@export var ledge_data: ParkourLedgeData:
	set(value):
		ledge_data = value
		update_configuration_warnings()
@export_group("Input")
## The least forward input (movement y) that asks for a climb.
@export_range(0.0, 1.0, 0.01) var min_forward_input := 0.5
## How long forward alone must be held to climb without jump, seconds (0: jump needed).
@export_range(0.0, 2.0, 0.01, "suffix:s") var hold_duration := 0.25
@export_group("Room")
## The body standing on the top (a capsule, its bottom at the feet).
@export var standing_shape: Shape3D:
	set(value):
		standing_shape = value
		update_configuration_warnings()
## The body crouched on the top.
@export var crouched_shape: Shape3D:
	set(value):
		crouched_shape = value
		update_configuration_warnings()
## How far onto the top the room is checked, metres, when the player has no climbing state
## (otherwise the state's own [member ParkourClimbingUp.climb_forward]).
@export_range(0.0, 1.5, 0.01, "suffix:m") var climb_forward := 0.45
## How high above the top the shapes' bottoms are, metres.
@export_range(0.0, 0.3, 0.005, "suffix:m") var lift := 0.05

## Seconds forward has been held in the hang.
var held_time := 0.0
## Whether the last ask was refused (asked again only by a new jump press or a new hold).
var _refused := false


## The lengths the body fit scales ([UltraBodyFit]), each by the measure it follows.
static func body_fit_table() -> Dictionary:
	return {
		&"climb_forward": UltraBodyFit.Rule.HEIGHT,
		&"lift": UltraBodyFit.Rule.HEIGHT,
		&"standing_shape": UltraBodyFit.Rule.HEIGHT,
		&"crouched_shape": UltraBodyFit.Rule.HEIGHT,
		&"ledge_data": UltraBodyFit.Rule.OWN,
	}


## Acts in the hang: hanging and clinging.
func _acts_in(state: UltraState) -> bool:
	return state is ParkourHanging or state is ParkourClinging


## Each hang starts with no hold and no refusal.
func _acting_changed(_now_acting: bool) -> void:
	held_time = 0.0
	_refused = false


func _component_physics_process(delta: float) -> void:
	var from_hanging := current_state is ParkourHanging
	var player := entity as UltraPlayer
	var input := ParkourReceiveInput.of(self)
	if player == null or ledge_data == null or input == null:
		return
	if player.movement.y < min_forward_input:
		held_time = 0.0
		_refused = false
		return
	held_time += delta
	# A jump press waits in the InputBuffer: pressed while the hands were still catching the
	# ledge, it climbs once they hang.
	var pressed := ParkourInputBuffer.has_press(self, UltraInputActions.JUMP)
	var asked := pressed or (hold_duration > 0.0 and held_time >= hold_duration)
	if not asked or (_refused and not input.jump_pressed):
		return
	var target: Script = ParkourClimbingUpMuscleUp if from_hanging else ParkourClimbingUpTopOut
	var room := room_on_top(player, get_state(target) as ParkourClimbingUp)
	if room < 0:
		_refused = true
		return
	ledge_data.climb_crouched = room == 1
	ParkourInputBuffer.take_press(self, UltraInputActions.JUMP)
	queue_state_switch(target, QueuePolicy.OVERWRITE)


## The room on the top for the end of the climb [param climbing] will make (its
## [member ParkourClimbingUp.climb_forward]; [member climb_forward] without one): 0 standing,
## 1 crouched, −1 none (each shape cast recorded; the casts that overlap are failed).
func room_on_top(player: UltraPlayer, climbing: ParkourClimbingUp = null) -> int:
	var forward := climb_forward if climbing == null else climbing.climb_forward
	var end := ParkourClimbingUp.end_on_top(ledge_data, forward)
	var shapes: Array[Shape3D] = [standing_shape, crouched_shape]
	var ids: Array[String] = ["climb/room", "climb/room_crouched"]
	for i in 2:
		var shape := shapes[i]
		if shape == null:
			continue
		var at := Transform3D(Basis.IDENTITY, end + Vector3.UP * (lift + bottom_to_center(shape)))
		if not player.try_shape_cast(at, shape, false, ids[i]).hit:
			return i
	return -1


## How far above its bottom the centre of [param shape] is, metres (half a capsule's or a box's
## height, a sphere's radius).
static func bottom_to_center(shape: Shape3D) -> float:
	if shape is CapsuleShape3D:
		return (shape as CapsuleShape3D).height * 0.5
	if shape is SphereShape3D:
		return (shape as SphereShape3D).radius
	if shape is BoxShape3D:
		return (shape as BoxShape3D).size.y * 0.5
	if shape is CylinderShape3D:
		return (shape as CylinderShape3D).height * 0.5
	return 0.0


func _get_configuration_warnings() -> PackedStringArray:
	var warnings := (
		super()
		+ AbilityWarnings.of(self, true, [ParkourClimbingUpMuscleUp, ParkourClimbingUpTopOut])
	)
	if ledge_data == null:
		warnings.append("Set Ledge Data: the resource the ledge states read.")
	if standing_shape == null and crouched_shape == null:
		warnings.append("Set Standing Shape or Crouched Shape: the room on top is not checked.")
	return warnings
