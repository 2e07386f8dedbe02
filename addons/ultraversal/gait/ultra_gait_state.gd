class_name UltraGaitState
extends RefCounted
## Where a walk or run cycle is: which foot bears the weight and how far the step has come.
##
## [member cycle] runs from −1 to 1 and back: at −1 the right foot is behind, at 1 the left
## foot is. While [member phase] is [code]true[/code] the left foot is the stance foot and the
## right one swings forward (cycle rising); at the end of the step the roles switch (cycle
## falling). One full cycle is two steps. States that walk carry one [UltraGaitState] across
## switches (the UsesGaitState helper), so a run flows into a step or a stop without a jump.
## [codeblock]
## gait.queued_step_length = 0.7
## gait.advance_by_movement(speed, 1.0, delta)  # x = v / step_length × fwd × Δt
## var lift := swing_curve.sample(gait.step_progress)
## [/codeblock]

## Emitted when the stance foot changes (every step).
signal stance_switched(left_is_stance: bool)
## Emitted when a full cycle (two steps) completes.
signal cycle_completed(count: int)

## Position in the cycle, in [−1, 1]: −1 right foot behind, 1 left foot behind.
var cycle := -1.0
## [code]true[/code]: the left foot is the stance foot and the right foot swings.
var phase := true
## Full cycles completed.
var cycle_count := 0
## Stance switches (steps) completed.
var stance_switch_count := 0
## The step length in use, in metres; changes only when a new cycle starts.
var current_step_length := 0.6
## The step length to use from the next cycle on (the public knob), in metres.
var queued_step_length := 0.6

## How far the current step has come, in [0, 1] (0: the swing foot is behind, 1: in front).
var step_progress: float:
	get:
		return (cycle + 1.0) * 0.5 if phase else (1.0 - cycle) * 0.5


## Moves the cycle by [param steps] steps (a fraction: 0.5 is half a step); negative walks
## the cycle backwards. The cycle rises while [member phase] is set and falls otherwise; at ±1 it
## turns back, switches the stance and, after two switches, counts a cycle and takes
## [member queued_step_length]. Non-finite input is ignored.
func advance(steps: float) -> void:
	if not is_finite(steps):
		return
	# One step covers the whole range [−1, 1], so it moves the cycle by 2.
	var remaining := absf(steps) * 2.0
	var forward := steps >= 0.0
	var guard := 0
	while remaining > 0.0 and guard < 64:
		guard += 1
		var rising := phase == forward
		var room := (1.0 - cycle) if rising else (cycle + 1.0)
		if remaining < room:
			cycle += remaining if rising else -remaining
			return
		remaining -= room
		cycle = 1.0 if rising else -1.0
		_switch_stance()


## Advances by the distance walked this frame: [code]x = v / step_length × fwd × Δt[/code]
## (the thesis' formula; fwd = 1 forward, −1 backward) steps.
func advance_by_movement(speed: float, forward_sign: float, delta: float) -> void:
	if current_step_length <= 0.0:
		return
	advance(speed / current_step_length * signf(forward_sign) * delta)


## Starts again from the first step, keeping the step lengths.
func reset() -> void:
	cycle = -1.0
	phase = true
	cycle_count = 0
	stance_switch_count = 0


## A copy (for a state that wants to look ahead without moving this one).
func copy() -> UltraGaitState:
	var other := UltraGaitState.new()
	other.cycle = cycle
	other.phase = phase
	other.cycle_count = cycle_count
	other.stance_switch_count = stance_switch_count
	other.current_step_length = current_step_length
	other.queued_step_length = queued_step_length
	return other


func _switch_stance() -> void:
	phase = not phase
	stance_switch_count += 1
	stance_switched.emit(phase)
	# Two steps make a cycle, whichever way it is walked.
	if stance_switch_count % 2 == 0:
		cycle_count += 1
		current_step_length = queued_step_length
		cycle_completed.emit(cycle_count)
