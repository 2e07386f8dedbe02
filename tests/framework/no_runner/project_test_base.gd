class_name ProjectTestBase
extends Node
## ProjectTest's parent before a test runner is set up: the runner API the suites call, refusing.
##
## The suites speak GUT 9's [code]GutTest[/code] API. Until [code]make setup[/code] (or
## [code]make test[/code]) chooses a runner — GUT when [code]addons/gut[/code] is installed,
## else gd-tools — this class stands in so that a fresh clone opened in the editor compiles
## every suite. Once a runner is chosen, the generated
## [code]tests/framework/selected/project_test_base.gd[/code] takes over the class name and this
## folder gets a [code].gdignore[/code]. Every method here fails loudly: nothing runs tests on
## this class. A suite may call only the runner methods declared here (the project's test
## checks list any other).

## The runner's name, as [code]make test[/code] prints it.
const RUNNER := "none"


## Called before each test (ProjectTest overrides it).
func before_each() -> void:
	pass


## Called after each test (ProjectTest overrides it).
func after_each() -> void:
	pass


## Called once before a suite's tests.
func before_all() -> void:
	pass


## Called once after a suite's tests.
func after_all() -> void:
	pass


## GUT: asserts [param got] == [param expected].
func assert_eq(_got: Variant, _expected: Variant, _text: Variant = "") -> void:
	_no_runner()


## GUT: asserts [param got] != [param expected].
func assert_ne(_got: Variant, _expected: Variant, _text: Variant = "") -> void:
	_no_runner()


## GUT: asserts |got − expected| ≤ [param interval].
func assert_almost_eq(
	_got: Variant, _expected: Variant, _interval: Variant, _text: Variant = ""
) -> void:
	_no_runner()


## GUT: asserts [param got] > [param expected].
func assert_gt(_got: Variant, _expected: Variant, _text: Variant = "") -> void:
	_no_runner()


## GUT: asserts [param got] ≥ [param expected].
func assert_gte(_got: Variant, _expected: Variant, _text: Variant = "") -> void:
	_no_runner()


## GUT: asserts [param got] < [param expected].
func assert_lt(_got: Variant, _expected: Variant, _text: Variant = "") -> void:
	_no_runner()


## GUT: asserts [param got] ≤ [param expected].
func assert_lte(_got: Variant, _expected: Variant, _text: Variant = "") -> void:
	_no_runner()


## GUT: asserts low ≤ got ≤ high.
func assert_between(_got: Variant, _low: Variant, _high: Variant, _text: Variant = "") -> void:
	_no_runner()


## GUT: asserts [param got] is true.
func assert_true(_got: Variant, _text: Variant = "") -> void:
	_no_runner()


## GUT: asserts [param got] is false.
func assert_false(_got: Variant, _text: Variant = "") -> void:
	_no_runner()


## GUT: asserts [param got] is null.
func assert_null(_got: Variant, _text: Variant = "") -> void:
	_no_runner()


## GUT: asserts [param got] is not null.
func assert_not_null(_got: Variant, _text: Variant = "") -> void:
	_no_runner()


## GUT: asserts [param container] has [param element].
func assert_has(_container: Variant, _element: Variant, _text: Variant = "") -> void:
	_no_runner()


## GUT: asserts [param container] does not have [param element].
func assert_does_not_have(_container: Variant, _element: Variant, _text: Variant = "") -> void:
	_no_runner()


## GUT: asserts [param object] is an instance of [param type].
func assert_is(_object: Variant, _type: Variant, _text: Variant = "") -> void:
	_no_runner()


## GUT: asserts [param text] contains [param search].
func assert_string_contains(_text: Variant, _search: Variant, _match_case: Variant = true) -> void:
	_no_runner()


## GUT: records [param object]'s signals for the signal assertions.
func watch_signals(_object: Variant) -> void:
	_no_runner()


## GUT: asserts a watched signal was emitted.
func assert_signal_emitted(_object: Variant, _signal: Variant = "", _text: Variant = "") -> void:
	_no_runner()


## GUT: asserts a watched signal was not emitted.
func assert_signal_not_emitted(
	_object: Variant, _signal: Variant = "", _text: Variant = ""
) -> void:
	_no_runner()


## GUT: asserts a watched signal was emitted [param times] times.
func assert_signal_emit_count(
	_object: Variant, _signal: Variant, _times: Variant = 0, _text: Variant = ""
) -> void:
	_no_runner()


## GUT: asserts a watched signal's emission had these parameters.
func assert_signal_emitted_with_parameters(
	_object: Variant, _signal: Variant, _parameters: Variant = -1, _index: Variant = -1
) -> void:
	_no_runner()


## GUT: waits [param frames] physics frames ([code]await wait_physics_frames(n)[/code];
## ProjectTest's [code]step_physics[/code] returns after the frames' last node ran).
func wait_physics_frames(_frames: Variant) -> void:
	_no_runner()


## GUT: waits [param time] seconds ([code]await wait_seconds(t)[/code]).
func wait_seconds(_time: Variant) -> void:
	_no_runner()


## GUT: passes the test explicitly.
func pass_test(_text: Variant) -> void:
	_no_runner()


## GUT: fails the test.
func fail_test(_text: Variant) -> void:
	_no_runner()


## GUT: marks the test pending.
func pending(_text: Variant = "") -> void:
	_no_runner()


func _no_runner() -> void:
	push_error(
		"No test runner is set up: run `make test` (GUT when addons/gut is installed, else gd-tools)."
	)
