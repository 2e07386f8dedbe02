class_name UltraStateSwitch
extends RefCounted
## One state switch: who asked for it, the state it left and the state it entered.
##
## Readable as [member UltraComponent.current_switch] while the old state exits and the new
## one enters; afterwards it is kept as [member UltraComponent.last_switch].

## The object that asked for the switch ([code]null[/code] for the entity's first state).
var initiator: Object
## The state being left ([code]null[/code] for the entity's first state).
var from_state: UltraState
## The state being entered.
var to_state: UltraState
## The physics frame ([method Engine.get_physics_frames]) on which the switch happened.
var physics_frame: int


func _init(p_initiator: Object, p_from: UltraState, p_to: UltraState) -> void:
	initiator = p_initiator
	from_state = p_from
	to_state = p_to
	physics_frame = Engine.get_physics_frames()


## The initiator's name for logs and the replay: its node name, class or [code]"-"[/code].
func initiator_name() -> String:
	if initiator == null:
		return "-"
	if initiator is Node:
		return String((initiator as Node).name)
	return initiator.get_class()


func _to_string() -> String:
	var from_name := "-" if from_state == null else String(from_state.name)
	return "%s -> %s (by %s)" % [from_name, to_state.name, initiator_name()]
