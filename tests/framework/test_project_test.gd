extends ProjectTest
## ProjectTest's own teardown, called the way GUT calls it: a test that ends inside the frame
## clock's signal (GUT runs after_each right then) tears down without an error and leaves nothing
## behind for the next test. The suite calls after_each and before_each itself mid-test (it
## overrides neither), with its own error capture around them.


func test_teardown_inside_the_frame_clock_signal_frees_the_tests_nodes() -> void:
	var level := add_node(Node3D.new())
	var child := Node3D.new()
	level.add_child(child)
	var old_clock := _clock
	var capture := ErrorCapture.new()
	OS.add_logger(capture)
	await step_physics(1)
	# Resumed inside the clock's frame_done: tear down right here, as GUT does.
	after_each()
	OS.remove_logger(capture)
	assert_eq(capture.messages(), PackedStringArray(), "no 'Object is locked' while it emits")
	assert_false(is_instance_valid(level), "the test's level is freed at once")
	assert_false(is_instance_valid(child), "with its children")
	before_each()
	await step_physics(2)
	assert_false(is_instance_valid(old_clock), "the old clock is gone after its frame")
	var clocks := 0
	for node in get_tree().root.get_children():
		if node is ProjectTest.FrameClock:
			clocks += 1
	assert_eq(clocks, 1, "only this test's clock is left")


func test_held_actions_are_released_and_reports_forgotten() -> void:
	hold(&"jump")
	reported_errors.append("from an earlier test")
	await step_physics(1)
	assert_true(Input.is_action_pressed(&"jump"))
	after_each()
	assert_false(Input.is_action_pressed(&"jump"), "released by after_each")
	before_each()
	assert_eq(reported_errors.size(), 0, "before_each forgets earlier reports")
