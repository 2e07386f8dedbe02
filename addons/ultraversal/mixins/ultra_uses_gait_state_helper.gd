@tool
@icon("res://addons/ultraversal/icons/helper.svg")
class_name UltraUsesGaitStateHelper
extends UltraPlayerHelper
## The UsesGaitState mixin [3.1.3]: carries one [UltraGaitState] across the states that walk.
##
## Before its state enters it looks at the state being left: if that state has a UsesGaitState
## helper too, this one takes over its [member gait_state] (the cycle goes on where it was, so a
## run flows into a step or a stop); otherwise it starts a fresh one.
## [codeblock]
## var gait := UltraUsesGaitStateHelper.find_on(self).gait_state
## gait.advance_by_movement(speed, 1.0, delta)
## [/codeblock]

## The walk cycle of this state (shared with the previous state when it walked too).
var gait_state := UltraGaitState.new()


## The first UsesGaitState helper of [param component], or [code]null[/code].
static func find_on(component: UltraComponent) -> UltraUsesGaitStateHelper:
	return (
		null if component == null else component.find_helper(UltraUsesGaitStateHelper)
		as UltraUsesGaitStateHelper
	)


func _pre_enter() -> void:
	var switch := host.current_switch
	var previous: UltraState = null if switch == null else switch.from_state
	var other := find_on(previous)
	if other != null and other != self:
		gait_state = other.gait_state
	else:
		var fresh := UltraGaitState.new()
		fresh.current_step_length = gait_state.queued_step_length
		fresh.queued_step_length = gait_state.queued_step_length
		gait_state = fresh


func _get_helper_warnings(candidate_host: UltraComponent) -> PackedStringArray:
	var warnings := super(candidate_host)
	if not candidate_host is UltraState:
		warnings.append("UsesGaitState hands the gait over on enter: put it under a state.")
	return warnings
