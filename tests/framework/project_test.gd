class_name ProjectTest
extends ProjectTestBase
## Base class of Ultraversal's test suites: GUT 9's [code]GutTest[/code] plus what the suites share.
##
## Adds near-equality for [Vector3], [Quaternion] and [Transform3D], scripted input (press and
## hold actions for N physics frames), scene instancing with automatic clean-up, and a capture
## of engine errors. [ProjectTestBase] is the runner: GUT's [code]GutTest[/code] when
## [code]addons/gut[/code] is installed, else gd-tools' [code]GdToolsTest[/code] speaking GUT's
## names ([code]make setup[/code] generates the choice, see tests/framework/runners/). Suites
## use GUT's API and these helpers, and never name a runner.
## [codeblock]
## func test_capsule_walks_forward() -> void:
##     var level := add_scene("res://tutorials/01_state_machine/state_machine_tutorial.tscn")
##     await hold_for(&"move_forward", 30)
##     assert_gt(level.get_node("%Capsule").position.z, 0.5)
## [/codeblock]
## [b]Under both runners[/b]: GUT runs all of a suite's tests on one instance and all suites in
## one process, gd-tools makes an instance per test; so [method before_each] sets every member a
## test changes, and everything a test adds or connects is gone after [method after_each]. Both
## runners fail a test that logs an engine error: errors provoked on purpose are checked through
## [signal StateMachine.error_reported] ([method assert_error_reported]), not the log.

## The physics step every test runs at (the runner's Godot uses [code]--fixed-fps 60[/code]).
const PHYSICS_DELTA := 1.0 / 60.0

## The errors the StateMachine reported during this test (see [method assert_error_reported]).
var reported_errors: Array[String] = []

var _added_nodes: Array[Node] = []
var _held_actions: Array[StringName] = []
var _errors: ErrorCapture
var _clock: FrameClock


## Emits [signal frame_done] at the very end of every physics frame: after every node, after
## the StateMachine applied the frame's queued switches and after a replay recorder took it.
class FrameClock:
	extends Node
	signal frame_done

	func _ready() -> void:
		process_physics_priority = (1 << 31) - 1
		process_mode = PROCESS_MODE_ALWAYS

	func _physics_process(_delta: float) -> void:
		frame_done.emit()


## Call [code]super()[/code] first when a suite overrides it.
func before_each() -> void:
	reported_errors.clear()
	# No settings file: every player starts with its scene's own values, whatever the options
	# menu saved on this machine, and no test writes the developer's settings.
	ProjectSettings.set_setting(UltraSettings.FILE_SETTING, "")
	_errors = ErrorCapture.new()
	OS.add_logger(_errors)
	_clock = FrameClock.new()
	get_tree().root.add_child(_clock)
	var server := _state_machine()
	if server != null:
		# Errors the suites provoke on purpose are checked through the signal; keeping them out
		# of the engine log keeps the runner's "no engine error" rule for everything else.
		server.log_errors = false
		server.error_reported.connect(_on_error_reported)


## Call [code]super()[/code] when a suite overrides it.
func after_each() -> void:
	release_all()
	var server := _state_machine()
	if server != null:
		server.log_errors = true
		if server.error_reported.is_connected(_on_error_reported):
			server.error_reported.disconnect(_on_error_reported)
	if is_instance_valid(_clock):
		# The test usually resumed inside the clock's frame_done (GUT calls after_each right
		# away): freeing it while it emits is refused, so it goes at the end of this frame, still
		# in the tree (not an orphan) and with nothing connected any more.
		_clock.set_physics_process(false)
		_clock.queue_free()
	_clock = null
	for node in _added_nodes:
		if is_instance_valid(node):
			# A test may have taken it out itself (and queued its free, not yet done).
			if node.get_parent() != null:
				node.get_parent().remove_child(node)
			node.free()
	_added_nodes.clear()
	if _errors != null:
		OS.remove_logger(_errors)
		_errors = null
	ProjectSettings.set_setting(UltraSettings.FILE_SETTING, null)


#region Near-equality
## Asserts [param actual] is within [param tolerance] of [param expected] (distance).
func assert_vector3_near(
	actual: Vector3, expected: Vector3, tolerance: float, message: String = ""
) -> void:
	var distance := actual.distance_to(expected)
	var ok := distance <= tolerance
	var detail := "%s ≈ %s (distance %s > %s)" % [actual, expected, distance, tolerance]
	assert_true(ok, _join(message, detail))


## Asserts two rotations differ by at most [param tolerance_radians]
## (q and −q are the same rotation).
func assert_quaternion_near(
	actual: Quaternion, expected: Quaternion, tolerance_radians: float, message: String = ""
) -> void:
	var angle := rotation_between(actual, expected)
	var detail := "%s ≈ %s (%s rad apart > %s)" % [actual, expected, angle, tolerance_radians]
	assert_true(angle <= tolerance_radians, _join(message, detail))


## Asserts origins within [param tolerance] and bases within [param tolerance_radians] of rotation
## and [param tolerance] of scale.
func assert_transform_near(
	actual: Transform3D,
	expected: Transform3D,
	tolerance: float,
	tolerance_radians: float,
	message: String = ""
) -> void:
	assert_vector3_near(actual.origin, expected.origin, tolerance, _join(message, "origin"))
	assert_quaternion_near(
		actual.basis.get_rotation_quaternion(),
		expected.basis.get_rotation_quaternion(),
		tolerance_radians,
		_join(message, "rotation")
	)
	assert_vector3_near(
		actual.basis.get_scale(), expected.basis.get_scale(), tolerance, _join(message, "scale")
	)


## The angle in radians of the rotation taking [param a] to [param b] (0 for q and −q).
## [br]Measured with atan2 on the difference rotation: acos of a dot product loses small angles
## to 32-bit rounding (an error of about 0.02°).
static func rotation_between(a: Quaternion, b: Quaternion) -> float:
	var d := a.normalized().inverse() * b.normalized()
	return 2.0 * atan2(Vector3(d.x, d.y, d.z).length(), absf(d.w))


#endregion


#region Scripted input
## Presses [param action] until [method release] (full strength unless [param strength] says
## less). The next physics frame sees it as just pressed.
func hold(action: StringName, strength: float = 1.0) -> void:
	Input.action_press(action, strength)
	if not _held_actions.has(action):
		_held_actions.append(action)


## Releases [param action].
func release(action: StringName) -> void:
	Input.action_release(action)
	_held_actions.erase(action)


## Releases every action this test holds.
func release_all() -> void:
	for action: StringName in _held_actions.duplicate():
		release(action)


## Holds [param actions] (one name or an array) for the next [param frames] physics frames (the
## first sees them as just pressed) and releases them after the last one ran.
func hold_for(actions: Variant, frames: int) -> void:
	var names := _action_list(actions)
	for action in names:
		hold(action)
	await step_physics(frames)
	for action in names:
		release(action)


## Presses [param action] for exactly one physics frame (seen as just pressed in it).
func tap(action: StringName) -> void:
	await hold_for(action, 1)


static func _action_list(actions: Variant) -> Array[StringName]:
	var names: Array[StringName] = []
	if actions is Array:
		for action: Variant in actions:
			names.append(StringName(str(action)))
	else:
		names.append(StringName(str(actions)))
	return names


#endregion


#region Scenes and physics
## Instances [param path], adds it under the root and frees it after the test; returns its root.
func add_scene(path: String) -> Node:
	var packed := load(path) as PackedScene
	assert_not_null(packed, "scene %s loads" % path)
	if packed == null:
		return null
	return add_node(packed.instantiate())


## Adds [param node] under the root and frees it after the test; returns it.
func add_node(node: Node) -> Node:
	get_tree().root.add_child(node)
	_added_nodes.append(node)
	return node


## Steps [param frames] physics frames (1/60 s each); returns once the last one fully ran
## (every node processed, queued switches applied).
func step_physics(frames: int = 1) -> void:
	for i in frames:
		await _clock.frame_done


## Steps physics until [param condition] returns true or [param max_frames] pass; returns whether
## it became true.
func step_until(condition: Callable, max_frames: int) -> bool:
	for i in max_frames:
		if condition.call():
			return true
		await _clock.frame_done
	return condition.call()


#endregion


#region Engine errors
## The engine errors logged since this test started.
func logged_errors() -> PackedStringArray:
	return PackedStringArray() if _errors == null else _errors.messages()


## The lines printed since this test started.
func printed_lines() -> Array[String]:
	return [] as Array[String] if _errors == null else _errors.printed.duplicate()


## The warnings logged since this test started ([method @GlobalScope.push_warning]; a warning
## fails no test).
func logged_warnings() -> Array[String]:
	return [] as Array[String] if _errors == null else _errors.warnings.duplicate()


## Asserts that no engine error was logged since this test started.
func assert_no_engine_errors(message: String = "") -> void:
	var errors := logged_errors()
	assert_eq(errors.size(), 0, _join(message, "engine errors: %s" % "\n".join(errors)))


## Asserts that the StateMachine reported an error containing [param fragment], then forgets
## the reports.
func assert_error_reported(fragment: String, message: String = "") -> void:
	var found := false
	for text in reported_errors:
		if text.contains(fragment):
			found = true
	assert_true(
		found, _join(message, "an error containing '%s' in %s" % [fragment, reported_errors])
	)
	reported_errors.clear()


func _on_error_reported(_entity: Node, message: String) -> void:
	reported_errors.append(message)


func _state_machine() -> UltraComponent.StateMachineScript:
	return get_tree().root.get_node_or_null(^"StateMachine") as UltraComponent.StateMachineScript


#endregion


static func _join(message: String, detail: String) -> String:
	return detail if message.is_empty() else "%s: %s" % [message, detail]
