extends ProjectTest
## UltraGaitState: the cycle, the stance switches and the step length hand-over.

var gait: UltraGaitState


func before_each() -> void:
	super()
	gait = UltraGaitState.new()


func test_starts_with_the_right_foot_behind_and_the_left_foot_bearing() -> void:
	assert_eq(gait.cycle, -1.0)
	assert_true(gait.phase)
	assert_eq(gait.step_progress, 0.0)


func test_half_a_step_reaches_the_middle_of_the_cycle() -> void:
	gait.advance(0.5)
	assert_almost_eq(gait.cycle, 0.0, 1e-6)
	assert_almost_eq(gait.step_progress, 0.5, 1e-6)
	assert_true(gait.phase)


func test_a_full_step_switches_the_stance_foot() -> void:
	watch_signals(gait)
	gait.advance(1.0)
	assert_false(gait.phase, "the right foot bears now")
	assert_almost_eq(gait.cycle, 1.0, 1e-6, "left foot behind")
	assert_eq(gait.stance_switch_count, 1)
	assert_eq(gait.cycle_count, 0)
	assert_signal_emit_count(gait, "stance_switched", 1)


func test_the_cycle_falls_during_the_second_step() -> void:
	gait.advance(1.25)
	assert_false(gait.phase)
	assert_almost_eq(gait.cycle, 0.5, 1e-6)
	assert_almost_eq(gait.step_progress, 0.25, 1e-6)


func test_two_steps_complete_a_cycle() -> void:
	watch_signals(gait)
	gait.advance(2.0)
	assert_true(gait.phase)
	assert_almost_eq(gait.cycle, -1.0, 1e-6)
	assert_eq(gait.cycle_count, 1)
	assert_eq(gait.stance_switch_count, 2)
	assert_signal_emit_count(gait, "cycle_completed", 1)


func test_queued_step_length_waits_for_the_next_cycle() -> void:
	gait.queued_step_length = 0.9
	gait.advance(1.0)
	assert_eq(gait.current_step_length, 0.6, "unchanged after one step")
	gait.advance(1.0)
	assert_eq(gait.current_step_length, 0.9, "taken when the cycle completed")


func test_advance_by_movement_follows_the_thesis_formula() -> void:
	# x = v / step_length × fwd × Δt = 1.2 / 0.6 × 1 × 0.25 = 0.5 steps
	gait.advance_by_movement(1.2, 1.0, 0.25)
	assert_almost_eq(gait.step_progress, 0.5, 1e-6)
	gait.advance_by_movement(1.2, -1.0, 0.125)
	assert_almost_eq(gait.step_progress, 0.25, 1e-6, "backward walks the cycle back")


func test_many_small_advances_equal_one_large_one() -> void:
	var other := UltraGaitState.new()
	for i in 150:
		gait.advance(0.01)
	other.advance(1.5)
	assert_almost_eq(gait.cycle, other.cycle, 1e-4)
	assert_eq(gait.phase, other.phase)
	assert_eq(gait.stance_switch_count, other.stance_switch_count)


func test_walking_backwards_past_the_start_switches_the_stance() -> void:
	gait.advance(0.25)
	gait.advance(-0.5)
	assert_false(gait.phase, "crossed the start backwards")
	assert_almost_eq(gait.cycle, -0.5, 1e-6)
	assert_eq(gait.stance_switch_count, 1)


func test_non_finite_input_changes_nothing() -> void:
	gait.advance(0.3)
	var before := gait.cycle
	gait.advance(NAN)
	gait.advance(INF)
	gait.advance_by_movement(NAN, 1.0, 0.016)
	assert_eq(gait.cycle, before)
	assert_true(is_finite(gait.step_progress))


func test_copy_is_independent() -> void:
	gait.advance(0.4)
	var copy := gait.copy()
	copy.advance(0.4)
	assert_almost_eq(gait.cycle, -0.2, 1e-6)
	assert_almost_eq(copy.cycle, 0.6, 1e-6)
