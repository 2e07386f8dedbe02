@tool
@icon("res://addons/ultraversal/icons/helper.svg")
class_name UltraTimeDurationHelper
extends UltraComponentHelper
## The TimeDuration mixin [3.1.7]: a countdown of [member duration] seconds that restarts each
## time its state enters.
##
## [member time_left] starts at [member duration] on enter and drops by the frame's delta at the
## start of every physics frame (pre slot, so the state's logic reads this frame's value).
## [member progress] = 1 − time_left / duration, [member is_elapsed] = time_left < 0.
## [br][br]Readers that look for a [code]progress[/code] on the state (the animator's time
## curves) find it when the state forwards it — declare on the state:
## [codeblock]
## @onready var _time: UltraTimeDurationHelper = $TimeDuration
##
## var progress: float:
##     get:
##         return _time.progress
##
## func _enter() -> void:
##     _time.restart(lerpf(0.2, 0.4, speed_weight))   # a duration decided on enter
## [/codeblock]

## Emitted in the physics frame the countdown passes zero.
signal elapsed

## How long the state lasts, in seconds (read on enter).
@export_range(0.0, 10.0, 0.01, "or_greater", "suffix:s") var duration := 1.0

## Seconds left; negative once elapsed.
var time_left := 0.0
## Seconds since the state entered: [code]duration − time_left[/code].
var time_elapsed: float:
	get:
		return _started_with - time_left
## How far through the countdown: [code]1 − time_left / duration[/code], clamped to [0, 1]
## (1 for a zero duration).
var progress: float:
	get:
		return clampf(raw_progress, 0.0, 1.0)
## [code]1 − time_left / duration[/code] without the clamp (past 1 once elapsed).
var raw_progress: float:
	get:
		return 1.0 if _started_with <= 0.0 else 1.0 - time_left / _started_with
## Whether the countdown passed zero: [code]time_left < 0[/code].
var is_elapsed: bool:
	get:
		return time_left < 0.0

var _started_with := 1.0


## The first TimeDuration helper of [param component], or [code]null[/code].
static func find_on(component: UltraComponent) -> UltraTimeDurationHelper:
	return (
		null if component == null else component.find_helper(UltraTimeDurationHelper)
		as UltraTimeDurationHelper
	)


## Starts the countdown again from [param new_duration] seconds ([member duration] when negative).
func restart(new_duration: float = -1.0) -> void:
	if new_duration >= 0.0:
		duration = new_duration
	_started_with = duration
	time_left = duration


func _pre_enter() -> void:
	restart()


func _pre_physics_process(delta: float) -> void:
	var was_elapsed := is_elapsed
	time_left -= delta
	if is_elapsed and not was_elapsed:
		elapsed.emit()


func _get_helper_warnings(candidate_host: UltraComponent) -> PackedStringArray:
	var warnings := PackedStringArray()
	if not candidate_host is UltraState:
		warnings.append("TimeDuration restarts when its state enters: put it under a state.")
	return warnings
