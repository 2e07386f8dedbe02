@tool
@icon("res://addons/ultraversal/icons/ability.svg")
class_name ParkourJump
extends UltraAbility
## Jumps: a jump press while on the ground (Default, Moving, Stepping, Grinding) → Jumping, with
## two forgivenesses on top:
## [br]- [b]Coyote time[/b]: within [member coyote_time] after the feet left the ground without a
## jump (walked off an edge, a step down: Falling entered from a ground state), a press still
## jumps as from the ground (Falling → Jumping). After a jump's own take-off the window is shut.
## [br]- [b]Jump on landing[/b]: the press comes through the InputBuffer ability, so a press made
## shortly before touching down is taken on landing (LandingContact → Jumping).
## [br][br]While the coyote window is open, one ray from where the feet left the ground to the feet
## now is recorded ([code]jump/coyote_window[/code]); a coyote jump records
## [code]jump/coyote[/code] from there to the take-off, and a replay event says how late it was
## (frames and seconds). F4 draws both; the timeline marks the event.

const AbilityWarnings := preload("ability_warnings.gd")

@export_group("Forgiveness")
## Coyote time: how long after walking off the ground a press still jumps, seconds (0: never).
@export_range(0.0, 0.5, 0.01, "or_greater", "suffix:s") var coyote_time := 0.1
## Whether the open coyote window casts its recorded ray (drawn by F4, kept in the replay).
@export var record_coyote_window := true

## The last physics frame this ability ran in a ground state (−1: none yet).
var _ground_frame := -1
## The feet (body origin, global) on that frame.
var _ground_point := Vector3.ZERO


## Whether [param state] is one the player jumps from as from the ground.
static func is_ground_state(state: UltraState) -> bool:
	return (
		state is ParkourDefault
		or state is ParkourMoving
		or state is ParkourStepping
		or state is ParkourGrinding
	)


## Acts on the ground (standing, moving, stepping, grinding), on landing (LandingContact, for a
## buffered press) and falling (coyote time).
func _acts_in(state: UltraState) -> bool:
	return is_ground_state(state) or state is ParkourLandingContact or state is ParkourFalling


## How many frames the feet have been off the ground without a jump, when the coyote window is
## open (Falling entered from a ground state, at most [member coyote_time] ago); else −1.
func coyote_frames() -> int:
	if not current_state is ParkourFalling or _ground_frame < 0:
		return -1
	var switch := last_switch
	if switch == null or switch.to_state != current_state or not is_ground_state(switch.from_state):
		return -1
	var late := Engine.get_physics_frames() - _ground_frame
	var ticks := Engine.physics_ticks_per_second
	return late if ParkourInputBuffer.within_window(late, coyote_time, ticks) else -1


func _component_physics_process(_delta: float) -> void:
	var state := current_state
	var player := entity as UltraPlayer
	if is_ground_state(state):
		_ground_frame = Engine.get_physics_frames()
		if player != null:
			_ground_point = player.global_position
	elif state is ParkourFalling:
		_coyote(player)
		return
	if ParkourInputBuffer.take_press(self, UltraInputActions.JUMP):
		queue_state_switch(ParkourJumping, QueuePolicy.OVERWRITE)


## Falling: within the coyote window a press jumps; the window is drawn while open.
func _coyote(player: UltraPlayer) -> void:
	var late := coyote_frames()
	if late < 0 or player == null:
		return
	if not ParkourInputBuffer.take_press(self, UltraInputActions.JUMP):
		if record_coyote_window:
			player.ray_cast(
				_ground_point, player.global_position, false, false, "jump/coyote_window"
			)
		return
	player.ray_cast(_ground_point, player.global_position, false, false, "jump/coyote")
	UltraReplayRecorder.add_event_for(
		player,
		(
			"coyote jump %d frames (%.3f s) after leaving the ground"
			% [late, late / float(Engine.physics_ticks_per_second)]
		)
	)
	queue_state_switch(ParkourJumping, QueuePolicy.OVERWRITE)


func _get_configuration_warnings() -> PackedStringArray:
	return super() + AbilityWarnings.of(self, true, [ParkourJumping])
