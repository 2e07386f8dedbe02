extends ProjectTest
## The StateMachine's rules: one active state, switches and their data, queue policies, abilities,
## hook order and errors that change nothing.

const UltraEntity := preload("res://addons/ultraversal/state_machine/ultra_entity.gd")
const EventLog := preload("fixtures/event_log.gd")
const RecordingState := preload("fixtures/recording_state.gd")
const OtherState := preload("fixtures/other_state.gd")
const RecordingAbility := preload("fixtures/recording_ability.gd")
const RecordingHelper := preload("fixtures/recording_helper.gd")

var log: EventLog
var entity: Node3D
var a: RecordingState
var b: RecordingState
var c: OtherState
var jump: RecordingAbility
var dash: RecordingAbility


func before_each() -> void:
	super()
	log = EventLog.new()


## Builds an entity with states A (initial), B, C and abilities Jump (on) and Dash (off).
func _build(extra: Callable = Callable()) -> void:
	entity = Node3D.new()
	entity.name = "Entity"
	UltraEntity.mark(entity)
	a = _state(RecordingState.new(), "A", true)
	b = _state(RecordingState.new(), "B", false)
	c = _state(OtherState.new(), "C", false)
	jump = _ability("Jump", true)
	dash = _ability("Dash", false)
	if extra.is_valid():
		extra.call()
	add_node(entity)


func _state(state: RecordingState, state_name: String, initial: bool) -> RecordingState:
	state.name = state_name
	state.initial_state = initial
	state.log = log
	entity.add_child(state)
	return state


func _ability(ability_name: String, on: bool) -> RecordingAbility:
	var ability := RecordingAbility.new()
	ability.name = ability_name
	ability.enabled_on_start = on
	ability.log = log
	entity.add_child(ability)
	return ability


func _helper(host: Node, helper_name: String) -> RecordingHelper:
	var helper := RecordingHelper.new()
	helper.name = helper_name
	helper.log = log
	host.add_child(helper)
	return helper


#region Start and the one active state
func test_initial_state_is_active_once_entity_is_ready() -> void:
	_build()
	assert_eq(StateMachine.get_current_state(entity), a)
	assert_eq(a.current_state, a, "components see the same current state")
	assert_true(a.is_active())
	assert_false(b.is_active())
	assert_eq(log.starting_with("A.enter").size(), 1, "A entered once")
	assert_eq(log.starting_with("B.enter").size(), 0)


func test_first_state_in_tree_order_starts_without_initial_flag() -> void:
	_build(func() -> void: a.initial_state = false)
	assert_eq(StateMachine.get_current_state(entity), a)


func test_first_switch_has_no_initiator_and_no_previous_state() -> void:
	_build()
	var first := a.switch_seen_on_enter
	assert_not_null(first, "switch data visible during the first enter")
	assert_null(first.initiator)
	assert_null(first.from_state)
	assert_eq(first.to_state, a)


func test_only_the_active_state_processes() -> void:
	_build()
	await step_physics(5)
	assert_eq(a.physics_frames, 5, "active state ran every physics frame")
	assert_eq(b.physics_frames, 0, "inactive state never ran")
	assert_eq(c.physics_frames, 0)
	assert_eq(b.process_frames, 0, "inactive state has no process frames either")
	assert_eq(b.process_mode, Node.PROCESS_MODE_DISABLED)


func test_states_under_a_grouping_node_register() -> void:
	_build(
		func() -> void:
			var group := Node.new()
			group.name = "MoreStates"
			entity.add_child(group)
			var d := RecordingState.new()
			d.name = "D"
			group.add_child(d)
	)
	var d := entity.get_node("MoreStates/D") as UltraState
	assert_has(StateMachine.get_states(entity), d)
	assert_true(a.switch_state(d))
	assert_eq(StateMachine.get_current_state(entity), d)


#endregion


#region Switching now
func test_switch_state_exits_the_old_state_then_enters_the_new() -> void:
	_build()
	log.lines.clear()
	assert_true(a.switch_state(b))
	assert_eq(log.lines, ["A.exit", "B.enter"] as Array[String])
	assert_eq(StateMachine.get_current_state(entity), b)
	await step_physics(3)
	assert_eq(a.physics_frames, 0, "the old state stopped processing")
	assert_eq(b.physics_frames, 3)


func test_switch_state_by_script_class() -> void:
	_build()
	assert_true(a.switch_state(OtherState))
	assert_eq(StateMachine.get_current_state(entity), c)


func test_switch_to_the_active_state_is_an_error_and_changes_nothing() -> void:
	_build()
	watch_signals(StateMachine)
	log.lines.clear()
	assert_false(a.switch_state(a))
	assert_error_reported("active state already")
	assert_eq(StateMachine.get_current_state(entity), a)
	assert_eq(log.lines.size(), 0, "no exit or enter ran")
	assert_signal_emitted(StateMachine, "error_reported")
	assert_signal_not_emitted(StateMachine, "state_switched")


func test_switch_to_an_unknown_state_is_an_error_and_changes_nothing() -> void:
	_build()
	var stranger := RecordingState.new()
	add_node(stranger)
	assert_false(a.switch_state(stranger), "a state outside the entity")
	assert_false(a.switch_state(RecordingAbility), "a script the entity has no state of")
	assert_false(a.switch_state("B"), "a name is not a state")
	assert_error_reported("has no such state")
	assert_eq(StateMachine.get_current_state(entity), a)
	assert_eq(log.starting_with("A.exit").size(), 0)


func test_switch_data_is_visible_during_exit_and_enter_only() -> void:
	_build()
	assert_true(a.switch_state(b))
	var seen_exit := a.switch_seen_on_exit
	var seen_enter := b.switch_seen_on_enter
	assert_not_null(seen_exit, "visible during exit")
	assert_eq(seen_exit, seen_enter, "the same switch in exit and enter")
	assert_eq(seen_exit.initiator, a, "initiator is the component that asked")
	assert_eq(seen_exit.from_state, a)
	assert_eq(seen_exit.to_state, b)
	assert_null(a.current_switch, "gone once the switch completed")
	assert_eq(a.last_switch, seen_exit, "kept as the last switch")


func test_switch_asked_during_enter_runs_after_that_enter() -> void:
	_build()
	b.switch_from_enter = c
	log.lines.clear()
	assert_true(a.switch_state(b))
	assert_eq(
		log.lines, ["A.exit", "B.enter", "B.exit", "C.enter"] as Array[String], "chained in order"
	)
	assert_eq(StateMachine.get_current_state(entity), c)
	assert_eq(StateMachine.get_last_switch(entity).initiator, b)


func test_switch_asked_during_exit_is_an_error() -> void:
	_build()
	a.switch_from_exit = c
	assert_true(a.switch_state(b))
	assert_error_reported("exit")
	assert_eq(StateMachine.get_current_state(entity), b, "the first switch completed alone")


#endregion


#region Queued switches
func test_queued_switch_applies_at_the_end_of_the_physics_frame() -> void:
	_build()
	assert_true(a.queue_state_switch(b))
	assert_eq(StateMachine.get_current_state(entity), a, "nothing changes before the frame ends")
	var frame_before := Engine.get_physics_frames()
	await step_physics(1)
	assert_eq(StateMachine.get_current_state(entity), b)
	var switch := StateMachine.get_last_switch(entity)
	assert_eq(switch.initiator, a)
	assert_eq(switch.physics_frame, frame_before + 1, "applied on the next physics frame")
	assert_eq(a.physics_frames, 1, "A still ran its last frame before the switch")
	assert_eq(b.physics_frames, 0, "B starts processing on the frame after")


func test_queued_switch_is_applied_once() -> void:
	_build()
	watch_signals(StateMachine)
	a.queue_state_switch(b)
	await step_physics(4)
	assert_signal_emit_count(StateMachine, "state_switched", 1)
	assert_null(StateMachine.get_queued_state(entity))


func test_queue_policy_do_nothing_keeps_the_first_switch() -> void:
	_build()
	assert_true(a.queue_state_switch(b))
	assert_false(a.queue_state_switch(c, UltraComponent.QueuePolicy.DO_NOTHING))
	assert_eq(reported_errors.size(), 0, "doing nothing is not an error")
	await step_physics(1)
	assert_eq(StateMachine.get_current_state(entity), b)


func test_queue_policy_overwrite_replaces_the_first_switch() -> void:
	_build()
	assert_true(a.queue_state_switch(b))
	assert_true(a.queue_state_switch(c, UltraComponent.QueuePolicy.OVERWRITE))
	await step_physics(1)
	assert_eq(StateMachine.get_current_state(entity), c)
	assert_eq(log.starting_with("B.enter").size(), 0, "B never entered")


func test_queue_policy_error_reports_and_keeps_the_first_switch() -> void:
	_build()
	assert_true(a.queue_state_switch(b))
	assert_false(a.queue_state_switch(c, UltraComponent.QueuePolicy.ERROR))
	assert_error_reported("queued already")
	await step_physics(1)
	assert_eq(StateMachine.get_current_state(entity), b)


func test_queueing_an_unknown_state_is_an_error_and_queues_nothing() -> void:
	_build()
	assert_false(a.queue_state_switch(RecordingAbility))
	assert_error_reported("has no such state")
	assert_null(StateMachine.get_queued_state(entity))


#endregion


#region Abilities
func test_abilities_start_as_set_in_the_inspector() -> void:
	_build()
	assert_true(a.can(jump))
	assert_false(a.can(dash))
	assert_eq(a.get_enabled_abilities(), [jump] as Array[UltraAbility])
	assert_eq(a.get_disabled_abilities(), [dash] as Array[UltraAbility])
	assert_eq(log.starting_with("Jump.enabled").size(), 1)
	assert_eq(log.starting_with("Dash.enabled").size(), 0)


func test_disabled_ability_does_not_process() -> void:
	_build()
	await step_physics(3)
	assert_eq(jump.physics_frames, 3)
	assert_eq(dash.physics_frames, 0)
	assert_eq(dash.process_frames, 0)


func test_enable_and_disable_switch_processing() -> void:
	_build()
	assert_true(a.enable_ability(dash))
	assert_true(dash.is_enabled())
	await step_physics(2)
	assert_true(a.disable_ability(dash))
	await step_physics(2)
	assert_eq(dash.physics_frames, 2, "processed only while enabled")
	assert_eq(log.starting_with("Dash.enabled").size(), 1)
	assert_eq(log.starting_with("Dash.disabled").size(), 1)


func test_toggle_ability_flips_it() -> void:
	_build()
	assert_true(a.toggle_ability(jump))
	assert_false(a.can(jump))
	assert_true(a.toggle_ability(jump))
	assert_true(a.can(jump))


func test_enabling_an_enabled_ability_is_an_error_and_changes_nothing() -> void:
	_build()
	log.lines.clear()
	assert_false(a.enable_ability(jump))
	assert_error_reported("enabled already")
	assert_true(a.can(jump))
	assert_eq(log.lines.size(), 0, "no enabled event ran again")


func test_disabling_a_disabled_ability_is_an_error_and_changes_nothing() -> void:
	_build()
	assert_false(a.disable_ability(dash))
	assert_error_reported("disabled already")
	assert_false(a.can(dash))


func test_can_is_false_for_an_ability_the_entity_lacks() -> void:
	_build()
	assert_false(a.can(RecordingState), "no ability of that class")
	assert_false(a.can(null))
	assert_eq(reported_errors.size(), 0, "asking is not an error")


func test_ability_changes_are_independent_of_the_state() -> void:
	_build()
	a.switch_state(b)
	assert_true(b.can(jump))
	await step_physics(2)
	assert_eq(jump.physics_frames, 2)


#endregion


#region Look-ups
func test_states_and_abilities_are_looked_up_by_script_class() -> void:
	_build()
	assert_eq(a.get_state(OtherState), c)
	assert_eq(a.get_state(RecordingState), a, "a base class finds the first state extending it")
	assert_eq(a.get_ability(RecordingAbility), jump)
	assert_null(a.get_ability(OtherState))


#endregion


#region Hook order
func test_hooks_run_pre_then_own_then_post_in_tree_order_for_every_event() -> void:
	_build(
		func() -> void:
			_helper(b, "H1")
			_helper(b, "H2")
			_helper(dash, "H1")
			_helper(dash, "H2")
	)
	var expect := func(host: String, event: String) -> Array[String]:
		return (
			[
				"%s.H1.pre_%s" % [host, event],
				"%s.H2.pre_%s" % [host, event],
				"%s.%s" % [host, event],
				"%s.H1.post_%s" % [host, event],
				"%s.H2.post_%s" % [host, event],
			]
			as Array[String]
		)
	assert_eq(log.starting_with("B."), _expected_order("B", "ready"), "ready")
	log.lines.clear()
	a.switch_state(b)
	assert_eq(log.starting_with("B."), _expected_order("B", "enter"), "enter")
	log.lines.clear()
	await step_physics(1)
	assert_eq(
		log.starting_with("B.").filter(func(l: String) -> bool: return l.contains("physics")),
		_expected_order("B", "physics_process"),
		"physics_process"
	)
	await get_tree().process_frame
	log.lines.clear()
	await get_tree().process_frame
	assert_eq(
		log.starting_with("B.").filter(func(l: String) -> bool: return not l.contains("physics")),
		_expected_order("B", "process"),
		"process"
	)
	log.lines.clear()
	b.switch_state(a)
	assert_eq(log.starting_with("B."), _expected_order("B", "exit"), "exit")
	log.lines.clear()
	a.enable_ability(dash)
	assert_eq(log.starting_with("Dash."), _expected_order("Dash", "enabled"), "enabled")
	log.lines.clear()
	a.disable_ability(dash)
	assert_eq(log.starting_with("Dash."), _expected_order("Dash", "disabled"), "disabled")


func _expected_order(host: String, event: String) -> Array[String]:
	return (
		[
			"%s.H1.pre_%s" % [host, event],
			"%s.H2.pre_%s" % [host, event],
			"%s.%s" % [host, event],
			"%s.H1.post_%s" % [host, event],
			"%s.H2.post_%s" % [host, event],
		]
		as Array[String]
	)


func test_code_hooks_run_in_their_slot() -> void:
	_build()
	var pre := func() -> void: log.add("B.code.pre_enter")
	var post := func() -> void: log.add("B.code.post_enter")
	b.add_hook(UltraComponent.Event.ENTER, UltraComponent.Slot.POST, post)
	b.add_hook(UltraComponent.Event.ENTER, UltraComponent.Slot.PRE, pre)
	log.lines.clear()
	a.switch_state(b)
	assert_eq(
		log.starting_with("B."),
		["B.code.pre_enter", "B.enter", "B.code.post_enter"] as Array[String]
	)


func test_helpers_of_an_inactive_state_do_not_run() -> void:
	_build(func() -> void: _helper(b, "H1"))
	log.lines.clear()
	await step_physics(3)
	assert_eq(log.starting_with("B.").size(), 0)


#endregion


#region Errors and warnings
func test_component_without_an_entity_reports_and_stays_inert() -> void:
	var orphan := RecordingState.new()
	orphan.log = log
	add_node(orphan)
	assert_error_reported("no entity above it")
	assert_eq(orphan.process_mode, Node.PROCESS_MODE_DISABLED)
	await step_physics(2)
	assert_eq(orphan.physics_frames, 0)
	assert_eq(log.lines.size(), 0, "its own ready did not run")


func test_configuration_warnings_name_a_missing_entity() -> void:
	var orphan := RecordingState.new()
	assert_eq(orphan._get_configuration_warnings().size(), 1)
	assert_string_contains(orphan._get_configuration_warnings()[0], "No entity")
	orphan.free()


func test_configuration_warnings_name_a_nested_component() -> void:
	var body := Node3D.new()
	UltraEntity.mark(body)
	var outer := RecordingState.new()
	outer.initial_state = true
	var inner := RecordingAbility.new()
	body.add_child(outer)
	outer.add_child(inner)
	assert_string_contains(" ".join(inner._get_configuration_warnings()), "inside the component")
	assert_eq(outer._get_configuration_warnings().size(), 0, "the outer state is fine")
	body.free()


func test_configuration_warnings_name_two_initial_states() -> void:
	var body := Node3D.new()
	UltraEntity.mark(body)
	for i in 2:
		var state := RecordingState.new()
		state.initial_state = true
		body.add_child(state)
	var second := body.get_child(1) as UltraState
	assert_string_contains(" ".join(second._get_configuration_warnings()), "More than one")
	body.free()


func test_configuration_warnings_name_a_helper_without_a_host() -> void:
	var helper := RecordingHelper.new()
	var parent := Node.new()
	parent.add_child(helper)
	assert_string_contains(" ".join(helper._get_configuration_warnings()), "child of a state")
	parent.free()


func test_two_initial_states_report_and_the_first_starts() -> void:
	_build(func() -> void: b.initial_state = true)
	assert_error_reported("initial states")
	assert_eq(StateMachine.get_current_state(entity), a)


#endregion


func test_switch_logging_prints_each_switch_with_the_frame() -> void:
	_build()
	StateMachine.set_switch_logging(entity, true)
	a.switch_state(b)
	StateMachine.set_switch_logging(entity, false)
	a.switch_state(c)
	var lines := "\n".join(printed_lines())
	assert_string_contains(
		lines, "[ultraversal][%d] Entity: A -> B (by A)" % Engine.get_physics_frames()
	)
	assert_false(lines.contains("B -> C"), "not logged once turned off")


func test_logging_from_entity_metadata_lists_each_components_helpers() -> void:
	_build(
		func() -> void:
			entity.set_meta(UltraEntity.LOG_META, true)
			_helper(b, "H1")
	)
	assert_true(StateMachine.is_switch_logging(entity))
	var lines := "\n".join(printed_lines())
	assert_string_contains(lines, "B loaded helpers [H1]")
	assert_string_contains(lines, "-> A (by -)")


func test_has_below_finds_a_script_at_any_depth() -> void:
	var root := Node.new()
	var group := Node.new()
	root.add_child(group)
	var deep := OtherState.new()
	group.add_child(deep)
	assert_true(UltraEntity.has_below(root, OtherState), "under a grouping node")
	assert_true(UltraEntity.has_below(root, RecordingState), "a subclass counts (OtherState)")
	assert_false(UltraEntity.has_below(root, RecordingAbility), "no ability below")
	assert_false(UltraEntity.has_below(deep, OtherState), "the node itself is not below itself")
	root.free()
