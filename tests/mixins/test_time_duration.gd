extends ProjectTest
## The TimeDuration helper: countdown from enter, progress, elapsed, restart, and the progress a
## duck-typed reader finds on the state.

const ProbeState := preload("res://tests/player/fixtures/probe_state.gd")
const TimedState := preload("fixtures/timed_state.gd")

var player: UltraPlayer
var idle: ProbeState
var timed: TimedState
var time: UltraTimeDurationHelper


func before_each() -> void:
	super()
	var level := add_node(LevelBuilder.new()) as LevelBuilder
	level.add_floor()
	idle = ProbeState.new()
	idle.name = "Idle"
	timed = TimedState.new()
	timed.name = "Timed"
	time = UltraTimeDurationHelper.new()
	time.name = "TimeDuration"
	time.duration = 0.5
	timed.add_child(time)
	player = level.add_player(Vector3.ZERO, [idle, timed] as Array[UltraState])
	await step_physics(1)


func test_enter_resets_time_left_to_the_duration() -> void:
	time.time_left = -3.0
	idle.switch_state(timed)
	assert_eq(time.time_left, 0.5)
	assert_eq(time.progress, 0.0)
	assert_false(time.is_elapsed)


func test_progress_counts_up_with_the_frames() -> void:
	idle.switch_state(timed)
	await step_physics(15)
	assert_almost_eq(time.time_left, 0.25, 1e-4)
	assert_almost_eq(time.time_elapsed, 0.25, 1e-4)
	assert_almost_eq(time.progress, 0.5, 1e-3, "1 − 0.25 / 0.5")
	assert_false(time.is_elapsed)
	await step_physics(9)
	assert_almost_eq(time.progress, 0.8, 1e-3)


func test_elapsed_once_time_left_is_negative() -> void:
	watch_signals(time)
	idle.switch_state(timed)
	var elapsed := await step_until(func() -> bool: return time.is_elapsed, 60)
	assert_true(elapsed)
	assert_lt(time.time_left, 0.0)
	assert_between(time.time_elapsed, 0.5, 0.5 + 2.0 * PHYSICS_DELTA)
	assert_eq(time.progress, 1.0, "clamped")
	assert_gt(time.raw_progress, 1.0, "the raw formula passes 1")
	assert_signal_emit_count(time, "elapsed", 1)
	await step_physics(5)
	assert_signal_emit_count(time, "elapsed", 1, "once")


func test_time_only_runs_while_the_state_is_active() -> void:
	idle.switch_state(timed)
	await step_physics(6)
	timed.switch_state(idle)
	var left := time.time_left
	await step_physics(10)
	assert_eq(time.time_left, left, "an inactive state's helper does not run")
	idle.switch_state(timed)
	assert_eq(time.time_left, 0.5, "reset on the next enter")


func test_restart_takes_a_new_duration() -> void:
	idle.switch_state(timed)
	await step_physics(3)
	time.restart(2.0)
	assert_eq(time.duration, 2.0)
	await step_physics(30)
	assert_almost_eq(time.progress, 0.25, 1e-3, "0.5 s of 2 s")


func test_zero_duration_is_done_at_once() -> void:
	time.duration = 0.0
	idle.switch_state(timed)
	assert_eq(time.progress, 1.0)
	await step_physics(1)
	assert_true(time.is_elapsed)


func test_the_state_exposes_progress_for_duck_typed_readers() -> void:
	idle.switch_state(timed)
	await step_physics(15)
	var reader: Node = timed
	assert_true(&"progress" in reader, "a reader finds `progress` on the state")
	var value := reader.get(&"progress") as float
	assert_almost_eq(value, 0.5, 1e-3)
	assert_eq(UltraTimeDurationHelper.find_on(timed), time)
	assert_null(UltraTimeDurationHelper.find_on(idle))
