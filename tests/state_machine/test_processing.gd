extends ProjectTest
## The StateMachine processes only what has work to do: a component's engine callbacks run only
## when its script overrides the per-frame virtuals or a hook waits, helpers hook only the slots
## they fill in, and look-ups by script follow components and helpers coming and going.

const UltraEntity := preload("res://addons/ultraversal/state_machine/ultra_entity.gd")
const RecordingAbility := preload("fixtures/recording_ability.gd")
const OtherState := preload("fixtures/other_state.gd")
const RecordingState := preload("fixtures/recording_state.gd")

var entity: Node3D
var a: RecordingState
var c: OtherState
var jump: RecordingAbility


## Builds an entity with states A (initial) and C and the ability Jump (on).
func _build(extra: Callable = Callable()) -> void:
	entity = Node3D.new()
	entity.name = "Entity"
	UltraEntity.mark(entity)
	a = RecordingState.new()
	a.name = "A"
	a.initial_state = true
	entity.add_child(a)
	c = OtherState.new()
	c.name = "C"
	entity.add_child(c)
	jump = RecordingAbility.new()
	jump.name = "Jump"
	jump.enabled_on_start = true
	entity.add_child(jump)
	if extra.is_valid():
		extra.call()
	add_node(entity)


## An ability whose script fills in nothing per frame.
class QuietAbility:
	extends UltraAbility


## A helper that fills in only the physics slots.
class PhysicsOnlyHelper:
	extends UltraComponentHelper
	var calls := 0

	func _pre_physics_process(_delta: float) -> void:
		calls += 1


func _quiet(ability_name: String) -> QuietAbility:
	var quiet := QuietAbility.new()
	quiet.name = ability_name
	quiet.enabled_on_start = true
	entity.add_child(quiet)
	return quiet


func test_a_component_without_per_frame_code_is_not_processed() -> void:
	_build(func() -> void: _quiet("Quiet"))
	var quiet := a.get_ability(QuietAbility) as QuietAbility
	await step_physics(1)
	assert_true(StateMachine.is_ability_enabled(entity, quiet))
	assert_false(quiet.is_processing(), "no _component_process: no process calls")
	assert_false(quiet.is_physics_processing(), "no _component_physics_process: no physics calls")
	assert_true(jump.is_processing() and jump.is_physics_processing(), "overrides both: both")
	var physics_before := jump.physics_frames
	await step_physics(3)
	assert_eq(jump.physics_frames, physics_before + 3)


func test_a_hook_turns_processing_on_and_removing_it_off() -> void:
	_build(func() -> void: _quiet("Quiet"))
	var quiet := a.get_ability(QuietAbility) as QuietAbility
	var calls := [0]
	var hook := func(_delta: float) -> void: calls[0] += 1
	quiet.add_hook(UltraComponent.Event.PHYSICS_PROCESS, UltraComponent.Slot.POST, hook)
	assert_true(quiet.is_physics_processing())
	assert_false(quiet.is_processing(), "only the hooked event")
	await step_physics(2)
	assert_eq(calls[0], 2)
	quiet.remove_hook(UltraComponent.Event.PHYSICS_PROCESS, UltraComponent.Slot.POST, hook)
	assert_false(quiet.is_physics_processing())
	await step_physics(2)
	assert_eq(calls[0], 2, "not called once removed")


func test_a_helper_hooks_only_the_slots_it_fills_in() -> void:
	var helper := PhysicsOnlyHelper.new()
	_build(func() -> void: _quiet("Quiet").add_child(helper))
	var quiet := a.get_ability(QuietAbility) as QuietAbility
	assert_true(helper.fills_slot(UltraComponent.Event.PHYSICS_PROCESS, UltraComponent.Slot.PRE))
	assert_false(helper.fills_slot(UltraComponent.Event.PROCESS, UltraComponent.Slot.PRE))
	assert_false(helper.fills_slot(UltraComponent.Event.PHYSICS_PROCESS, UltraComponent.Slot.POST))
	assert_true(quiet.is_physics_processing(), "the helper's physics slot needs the calls")
	assert_false(quiet.is_processing(), "no helper fills a process slot")
	await step_physics(3)
	assert_eq(helper.calls, 3)
	helper.free()
	assert_false(quiet.is_physics_processing(), "the helper left: nothing to do per frame")


func test_overrides_reads_the_inheritance_chain() -> void:
	var ability_script: Script = RecordingAbility
	assert_true(UltraComponentHelper.overrides(ability_script, &"_component_physics_process"))
	assert_false(UltraComponentHelper.overrides(QuietAbility, &"_component_physics_process"))
	assert_false(UltraComponentHelper.overrides(UltraComponent, &"_component_process"))
	assert_false(UltraComponentHelper.overrides(null, &"_component_process"))


func test_look_ups_by_script_follow_components_and_helpers_coming_and_going() -> void:
	_build()
	assert_eq(a.get_ability(QuietAbility), null)
	assert_eq(a.find_helper(PhysicsOnlyHelper), null)
	var quiet := _quiet("Quiet")
	assert_eq(a.get_ability(QuietAbility), quiet, "a new ability is found after a miss")
	var helper := PhysicsOnlyHelper.new()
	a.add_child(helper)
	assert_eq(a.find_helper(PhysicsOnlyHelper), helper, "a new helper is found after a miss")
	helper.free()
	assert_eq(a.find_helper(PhysicsOnlyHelper), null, "a helper that left is not found")
	quiet.free()
	assert_eq(a.get_ability(QuietAbility), null, "an ability that left is not found")
	assert_eq(a.get_state(OtherState), c)


## An ability that counts its physics frames in _handle (the dispatch's own handler).
class HandlingAbility:
	extends UltraAbility
	var physics_events := 0

	func _handle(event: Event, delta: float) -> void:
		if event == Event.PHYSICS_PROCESS:
			physics_events += 1
		super(event, delta)


func test_a_component_that_extends_handle_gets_every_physics_event() -> void:
	var handling := HandlingAbility.new()
	handling.name = "Handling"
	handling.enabled_on_start = true
	_build(func() -> void: entity.add_child(handling))
	await step_physics(3)
	assert_true(handling.is_physics_processing())
	assert_eq(handling.physics_events, 3, "its _handle runs every physics frame")


func test_a_state_look_up_does_not_hide_an_ability_of_the_same_script() -> void:
	_build()
	assert_eq(a.get_state(RecordingAbility), null, "no state is a RecordingAbility")
	assert_eq(a.get_ability(RecordingAbility), jump, "the ability is still found")
	assert_true(a.can(RecordingAbility))
	assert_eq(a.get_ability(UltraComponent), jump, "the first ability, not the first state")
	assert_eq(a.get_state(UltraComponent), a, "the first state")


## An ability that acts only in OtherState (C), counting its frames and logging its changes.
class InCOnlyAbility:
	extends UltraAbility
	var physics_frames := 0
	var changes: Array[bool] = []

	func _acts_in(state: UltraState) -> bool:
		return state is OtherState

	func _acting_changed(now_acting: bool) -> void:
		changes.append(now_acting)

	func _component_physics_process(_delta: float) -> void:
		physics_frames += 1


## An ability acting in every state that queues a switch to C on its first frame.
class SwitchToCAbility:
	extends UltraAbility
	var queued := false

	func _component_physics_process(_delta: float) -> void:
		if not queued:
			queued = true
			queue_state_switch(OtherState)


func _in_c_only(enabled: bool = true) -> InCOnlyAbility:
	var ability := InCOnlyAbility.new()
	ability.name = "InCOnly"
	ability.enabled_on_start = enabled
	entity.add_child(ability)
	return ability


func test_an_ability_is_not_processed_outside_the_states_it_acts_in() -> void:
	_build(func() -> void: _in_c_only())
	var only := a.get_ability(InCOnlyAbility) as InCOnlyAbility
	await step_physics(3)
	assert_true(only.is_enabled(), "enabled")
	assert_false(only.is_acting(), "A is not a state it acts in")
	assert_false(only.is_physics_processing(), "so the engine does not call it")
	assert_eq(only.physics_frames, 0)
	StateMachine.switch_state(entity, c)
	assert_true(only.is_acting() and only.is_physics_processing(), "C: it acts")
	await step_physics(2)
	assert_eq(only.physics_frames, 2, "one call per frame in C")
	StateMachine.switch_state(entity, a)
	await step_physics(2)
	assert_false(only.is_physics_processing())
	assert_eq(only.physics_frames, 2, "no calls after leaving C")
	assert_eq(only.changes, [false, true, false] as Array[bool], "told of each change")


func test_an_ability_enabled_in_a_state_it_ignores_waits_for_one_it_acts_in() -> void:
	_build(func() -> void: _in_c_only(false))
	var only := a.get_ability(InCOnlyAbility) as InCOnlyAbility
	await step_physics(1)
	assert_false(only.is_acting(), "disabled: not acting")
	jump.enable_ability(only)
	assert_false(only.is_acting(), "enabled in A: still not acting")
	await step_physics(2)
	assert_eq(only.physics_frames, 0)
	StateMachine.switch_state(entity, c)
	await step_physics(1)
	assert_eq(only.physics_frames, 1)
	jump.disable_ability(only)
	assert_false(only.is_acting(), "disabled in C: not acting")


func test_a_queued_switch_reaches_the_abilities_with_the_next_frame() -> void:
	var switcher := SwitchToCAbility.new()
	switcher.name = "Switcher"
	switcher.enabled_on_start = true
	_build(
		func() -> void:
			entity.add_child(switcher)
			_in_c_only()
	)
	var only := a.get_ability(InCOnlyAbility) as InCOnlyAbility
	await step_physics(1)
	assert_true(switcher.queued, "the switch to C was queued in the first frame")
	assert_eq(StateMachine.get_current_state(entity), c, "and applied at the frame's end")
	assert_eq(only.physics_frames, 0, "the frame was A's for every ability")
	await step_physics(1)
	assert_eq(only.physics_frames, 1, "the next frame is C's")
