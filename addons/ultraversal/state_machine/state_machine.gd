extends Node
## The [code]StateMachine[/code] autoload: the registry of entities and their states and abilities.
##
## Components register themselves when ready; when their entity is ready, its abilities marked
## [member UltraAbility.enabled_on_start] are enabled (tree order) and then its initial state
## enters. Afterwards exactly one state per entity is active. Components reach this API through
## their base class ([UltraComponent]); other code may call it with the entity as first argument.
## [br][br]Every invalid call reports an error (engine error log, prefixed
## [code][ultraversal][physics_frame][/code], and [signal error_reported]) and changes nothing.
## [br][br]Queued switches are applied once per physics frame, for every entity, after all nodes
## processed: this node's [member Node.process_physics_priority] is [constant PHYSICS_PRIORITY].

## Emitted after an entity switched state (the switch is complete).
signal state_switched(entity: Node, switch: UltraStateSwitch)
## Emitted after an ability was enabled.
signal ability_enabled(entity: Node, ability: UltraAbility)
## Emitted after an ability was disabled.
signal ability_disabled(entity: Node, ability: UltraAbility)
## Emitted for every invalid call, with the message also sent to the error log.
signal error_reported(entity: Node, message: String)
## Emitted when an entity started (its first state entered).
signal entity_started(entity: Node)

const UltraEntity := preload("res://addons/ultraversal/state_machine/ultra_entity.gd")

## Physics priority of this autoload: it runs after every ordinary node of the frame.
const PHYSICS_PRIORITY := 1 << 30

const _SWITCH_IDLE := 0
const _SWITCH_EXITING := 1
const _SWITCH_ENTERING := 2

## Whether [method report_error] also writes to the engine's error log. Turn it off to handle
## [signal error_reported] yourself (the test suites do, for the errors they provoke).
var log_errors := true

## Entity → record; the per-entity data of the registry.
var _records: Dictionary = {}


class EntityRecord:
	extends RefCounted
	var entity: Node
	var states: Array[UltraState] = []
	var abilities: Array[UltraAbility] = []
	var enabled: Dictionary = {}
	var current_state: UltraState
	var current_switch: UltraStateSwitch
	var last_switch: UltraStateSwitch
	var switch_phase := 0
	var chained_target: UltraState
	var chained_initiator: Object
	var queued_target: UltraState
	var queued_initiator: Object
	var has_queued := false
	var started := false
	var logging := false
	## Counts the changes of the enabled abilities (enabled, disabled, registered, left).
	var abilities_version := 0
	## Script → the first state that is one (null: none), and the same for abilities; emptied
	## when a component registers or leaves and when the lists are sorted, so look-ups by script
	## cost a dictionary read.
	var states_by_script: Dictionary[Script, UltraComponent] = {}
	var abilities_by_script: Dictionary[Script, UltraComponent] = {}

	## The first state whose script is or extends [param script] (remembered), or null.
	func find_state(script: Script) -> UltraState:
		return _find(states, states_by_script, script) as UltraState

	## The first ability whose script is or extends [param script] (remembered), or null.
	func find_ability(script: Script) -> UltraAbility:
		return _find(abilities, abilities_by_script, script) as UltraAbility

	## Forgets every remembered look-up.
	func forget_look_ups() -> void:
		states_by_script.clear()
		abilities_by_script.clear()

	func _find(
		components: Array, cache: Dictionary[Script, UltraComponent], script: Script
	) -> UltraComponent:
		var known: UltraComponent = cache.get(script)
		if known != null or cache.has(script):
			return known
		for component: UltraComponent in components:
			if is_instance_of(component, script):
				known = component
				break
		cache[script] = known
		return known


func _ready() -> void:
	process_physics_priority = PHYSICS_PRIORITY
	process_mode = PROCESS_MODE_ALWAYS


func _physics_process(_delta: float) -> void:
	apply_queued_switches()


#region Registry
## Adds [param component] to its entity's registry. Called by [UltraComponent] when ready.
func register_component(component: UltraComponent) -> void:
	var entity := component.entity
	var record: EntityRecord = _records.get(entity)
	if record == null:
		record = EntityRecord.new()
		record.entity = entity
		record.logging = entity.get_meta(UltraEntity.LOG_META, false) == true
		_records[entity] = record
		if not entity.is_node_ready():
			entity.ready.connect(_start_entity.bind(record), CONNECT_ONE_SHOT)
	record.forget_look_ups()
	record.abilities_version += 1
	component._record = record
	if component is UltraState:
		record.states.append(component as UltraState)
		component.process_mode = Node.PROCESS_MODE_DISABLED
	elif component is UltraAbility:
		record.abilities.append(component as UltraAbility)
		component.process_mode = Node.PROCESS_MODE_DISABLED
	if record.started:
		# Added to a running entity: an ability follows its flag, a state waits to be switched to.
		var ability := component as UltraAbility
		if ability != null and ability.enabled_on_start:
			_set_enabled(record, ability, true)
		elif component is UltraState and record.current_state == null:
			_enter_first_state(record)
	elif entity.is_node_ready():
		_start_entity.call_deferred(record)


## Removes [param component] from its entity's registry. Called by [UltraComponent] on exit.
func unregister_component(component: UltraComponent) -> void:
	var record: EntityRecord = _records.get(component.entity)
	if record == null:
		return
	record.forget_look_ups()
	record.abilities_version += 1
	component._record = null
	if component is UltraState:
		record.states.erase(component as UltraState)
	elif component is UltraAbility:
		record.abilities.erase(component as UltraAbility)
		record.enabled.erase(component)
	if record.current_state == component:
		record.current_state = null
	if record.queued_target == component:
		record.has_queued = false
		record.queued_target = null
	if record.states.is_empty() and record.abilities.is_empty():
		_records.erase(component.entity)


## Every registered entity.
func get_entities() -> Array[Node]:
	var entities: Array[Node] = []
	entities.assign(_records.keys())
	return entities


## Whether [param entity] has registered components.
func has_entity(entity: Node) -> bool:
	return _records.has(entity)


## The states of [param entity], in tree order.
func get_states(entity: Node) -> Array[UltraState]:
	var record: EntityRecord = _records.get(entity)
	return [] as Array[UltraState] if record == null else record.states.duplicate()


## The abilities of [param entity], in tree order.
func get_abilities(entity: Node) -> Array[UltraAbility]:
	var record: EntityRecord = _records.get(entity)
	return [] as Array[UltraAbility] if record == null else record.abilities.duplicate()


## The state of [param entity] whose script is or extends [param script], or [code]null[/code].
func get_state(entity: Node, script: Script) -> UltraState:
	var record: EntityRecord = _records.get(entity)
	if record == null:
		return null
	return record.find_state(script)


## The ability of [param entity] whose script is or extends [param script], or [code]null[/code].
func get_ability(entity: Node, script: Script) -> UltraAbility:
	var record: EntityRecord = _records.get(entity)
	if record == null:
		return null
	return record.find_ability(script)


#endregion


#region States
## The active state of [param entity] ([code]null[/code] before it started).
func get_current_state(entity: Node) -> UltraState:
	var record: EntityRecord = _records.get(entity)
	return null if record == null else record.current_state


## The switch in progress for [param entity]: set only during the old state's exit and the new
## state's enter.
func get_current_switch(entity: Node) -> UltraStateSwitch:
	var record: EntityRecord = _records.get(entity)
	return null if record == null else record.current_switch


## The last completed switch of [param entity].
func get_last_switch(entity: Node) -> UltraStateSwitch:
	var record: EntityRecord = _records.get(entity)
	return null if record == null else record.last_switch


## Switches [param entity] to [param target] (a state node or script) now.
## [br]Asked during a state's enter, the switch runs right after that enter completes; asked
## during an exit, it is an error. Returns whether the switch was accepted.
func switch_state(entity: Node, target: Variant, initiator: Object = null) -> bool:
	var record := _record_or_error(entity, "switch_state")
	if record == null:
		return false
	var state := _resolve_state(record, target, "switch_state")
	if state == null:
		return false
	var problem := ""
	if record.switch_phase == _SWITCH_EXITING:
		problem = "during %s's exit: switch from enter or queue it" % record.current_state.name
	elif record.switch_phase == _SWITCH_ENTERING:
		if record.chained_target != null:
			problem = "a switch from this enter is chained already"
		else:
			record.chained_target = state
			record.chained_initiator = initiator
			return true
	elif state == record.current_state:
		problem = "it is the active state already"
	if not problem.is_empty():
		report_error(entity, "switch_state(%s): %s" % [state.name, problem])
		return false
	_do_switch(record, state, initiator)
	return true


## Queues a switch of [param entity] to [param target], applied at the end of the physics frame.
## [br][param if_already_queued] says what to do when a switch is already queued this frame.
func queue_state_switch(
	entity: Node,
	target: Variant,
	if_already_queued: UltraComponent.QueuePolicy = UltraComponent.QueuePolicy.DO_NOTHING,
	initiator: Object = null
) -> bool:
	var record := _record_or_error(entity, "queue_state_switch")
	if record == null:
		return false
	var state := _resolve_state(record, target, "queue_state_switch")
	if state == null:
		return false
	if record.has_queued:
		match if_already_queued:
			UltraComponent.QueuePolicy.DO_NOTHING:
				return false
			UltraComponent.QueuePolicy.ERROR:
				report_error(
					entity,
					(
						"queue_state_switch(%s): %s is queued already"
						% [state.name, record.queued_target.name]
					)
				)
				return false
	record.has_queued = true
	record.queued_target = state
	record.queued_initiator = initiator
	return true


## The state queued for [param entity] this frame, or [code]null[/code].
func get_queued_state(entity: Node) -> UltraState:
	var record: EntityRecord = _records.get(entity)
	return null if record == null or not record.has_queued else record.queued_target


## Applies every entity's queued switch. Runs once per physics frame, after all nodes.
func apply_queued_switches() -> void:
	for record: EntityRecord in _records.values():
		if not record.has_queued:
			continue
		var target := record.queued_target
		var initiator := record.queued_initiator
		record.has_queued = false
		record.queued_target = null
		record.queued_initiator = null
		switch_state(record.entity, target, initiator)


#endregion


#region Abilities
## Whether [param entity] has the ability [param target] (node or script) and it is enabled.
func can(entity: Node, target: Variant) -> bool:
	var record: EntityRecord = _records.get(entity)
	if record == null:
		return false
	var ability := _find_ability(record, target)
	return ability != null and record.enabled.has(ability)


## Whether [param ability] is enabled.
func is_ability_enabled(entity: Node, ability: UltraAbility) -> bool:
	var record: EntityRecord = _records.get(entity)
	return record != null and record.enabled.has(ability)


## The enabled abilities of [param entity], in tree order.
func get_enabled_abilities(entity: Node) -> Array[UltraAbility]:
	var result: Array[UltraAbility] = []
	var record: EntityRecord = _records.get(entity)
	if record != null:
		for ability in record.abilities:
			if record.enabled.has(ability):
				result.append(ability)
	return result


## The disabled abilities of [param entity], in tree order.
func get_disabled_abilities(entity: Node) -> Array[UltraAbility]:
	var result: Array[UltraAbility] = []
	var record: EntityRecord = _records.get(entity)
	if record != null:
		for ability in record.abilities:
			if not record.enabled.has(ability):
				result.append(ability)
	return result


## A number that changes whenever the enabled abilities of [param entity] may have changed
## (an ability enabled or disabled, a component registered or gone): users that remember
## [method get_enabled_abilities] compare it (-1 for an unknown entity).
func get_abilities_version(entity: Node) -> int:
	var record: EntityRecord = _records.get(entity)
	return -1 if record == null else record.abilities_version


## Enables [param target]; an error (and no change) if it is unknown or enabled already.
func enable_ability(entity: Node, target: Variant, _initiator: Object = null) -> bool:
	return _change_ability(entity, target, true, "enable_ability")


## Disables [param target]; an error (and no change) if it is unknown or disabled already.
func disable_ability(entity: Node, target: Variant, _initiator: Object = null) -> bool:
	return _change_ability(entity, target, false, "disable_ability")


## Flips [param target] between enabled and disabled.
func toggle_ability(entity: Node, target: Variant, _initiator: Object = null) -> bool:
	var record := _record_or_error(entity, "toggle_ability")
	if record == null:
		return false
	var ability := _resolve_ability(record, target, "toggle_ability")
	if ability == null:
		return false
	_set_enabled(record, ability, not record.enabled.has(ability))
	return true


#endregion


#region Logging
## Turns logging of [param entity]'s switches on or off (also: metadata
## UltraEntity.LOG_META on the entity).
func set_switch_logging(entity: Node, enabled: bool) -> void:
	var record := _record_or_error(entity, "set_switch_logging")
	if record != null:
		record.logging = enabled


## Whether [param entity]'s switches are logged.
func is_switch_logging(entity: Node) -> bool:
	var record: EntityRecord = _records.get(entity)
	return record != null and record.logging


## Reports an invalid call to the engine error log (with the physics frame)
## and to [signal error_reported].
func report_error(entity: Node, message: String) -> void:
	if log_errors:
		push_error("[ultraversal][%d] %s" % [Engine.get_physics_frames(), message])
	error_reported.emit(entity, message)


func _log(record: EntityRecord, message: String) -> void:
	if record.logging:
		print(
			"[ultraversal][%d] %s: %s" % [Engine.get_physics_frames(), record.entity.name, message]
		)


#endregion


#region Internals
func _start_entity(record: EntityRecord) -> void:
	if record.started or not is_instance_valid(record.entity):
		return
	record.started = true
	var by_tree_order := func(a: Node, b: Node) -> bool: return b.is_greater_than(a)
	record.states.sort_custom(by_tree_order)
	record.abilities.sort_custom(by_tree_order)
	record.forget_look_ups()
	if record.logging:
		for component: UltraComponent in record.states + record.abilities:
			var names: Array[String] = []
			for helper in component.helpers:
				names.append(helper.helper_name())
			_log(record, "%s loaded helpers [%s]" % [component.name, ", ".join(names)])
	for ability in record.abilities:
		if ability.enabled_on_start:
			_set_enabled(record, ability, true)
	_enter_first_state(record)
	entity_started.emit(record.entity)


func _enter_first_state(record: EntityRecord) -> void:
	if record.states.is_empty():
		return
	var initial: Array[UltraState] = record.states.filter(
		func(s: UltraState) -> bool: return s.initial_state
	)
	if initial.size() > 1:
		report_error(
			record.entity,
			(
				"%s has %d initial states; %s starts"
				% [record.entity.name, initial.size(), initial[0].name]
			)
		)
	_do_switch(record, record.states[0] if initial.is_empty() else initial[0], null)


func _do_switch(record: EntityRecord, target: UltraState, initiator: Object) -> void:
	var from := record.current_state
	var switch := UltraStateSwitch.new(initiator, from, target)
	record.current_switch = switch
	if from != null:
		record.switch_phase = _SWITCH_EXITING
		from.dispatch(UltraComponent.Event.EXIT)
		from.process_mode = Node.PROCESS_MODE_DISABLED
	record.switch_phase = _SWITCH_ENTERING
	record.current_state = target
	target.process_mode = Node.PROCESS_MODE_INHERIT
	target.dispatch(UltraComponent.Event.ENTER)
	for ability in record.abilities:
		if record.enabled.has(ability):
			ability._set_acting(ability._acts_in(target))
	record.switch_phase = _SWITCH_IDLE
	record.current_switch = null
	record.last_switch = switch
	_log(record, str(switch))
	if from != null:
		from.state_exited.emit(switch)
	target.state_entered.emit(switch)
	state_switched.emit(record.entity, switch)
	if record.chained_target != null:
		var chained := record.chained_target
		var chained_initiator := record.chained_initiator
		record.chained_target = null
		record.chained_initiator = null
		switch_state(record.entity, chained, chained_initiator)


func _change_ability(entity: Node, target: Variant, enable: bool, what: String) -> bool:
	var record := _record_or_error(entity, what)
	if record == null:
		return false
	var ability := _resolve_ability(record, target, what)
	if ability == null:
		return false
	if record.enabled.has(ability) == enable:
		report_error(
			entity,
			"%s(%s): it is %s already" % [what, ability.name, "enabled" if enable else "disabled"]
		)
		return false
	_set_enabled(record, ability, enable)
	return true


func _set_enabled(record: EntityRecord, ability: UltraAbility, enable: bool) -> void:
	record.abilities_version += 1
	if enable:
		record.enabled[ability] = true
		if record.current_state != null:
			ability._set_acting(ability._acts_in(record.current_state))
		ability.process_mode = Node.PROCESS_MODE_INHERIT
		ability.dispatch(UltraComponent.Event.ENABLED)
		_log(record, "enabled %s" % ability.name)
		ability.ability_enabled.emit()
		ability_enabled.emit(record.entity, ability)
	else:
		record.enabled.erase(ability)
		ability.dispatch(UltraComponent.Event.DISABLED)
		ability.process_mode = Node.PROCESS_MODE_DISABLED
		_log(record, "disabled %s" % ability.name)
		ability.ability_disabled.emit()
		ability_disabled.emit(record.entity, ability)


func _record_or_error(entity: Node, what: String) -> EntityRecord:
	var record: EntityRecord = _records.get(entity)
	if record == null:
		report_error(entity, "%s: %s is not a registered entity" % [what, entity])
	return record


func _resolve_state(record: EntityRecord, target: Variant, what: String) -> UltraState:
	var state: UltraState = null
	if target is UltraState:
		state = target if record.states.has(target) else null
	elif target is Script:
		state = get_state(record.entity, target as Script)
	if state == null:
		report_error(
			record.entity,
			"%s(%s): %s has no such state" % [what, _describe(target), record.entity.name]
		)
	return state


func _find_ability(record: EntityRecord, target: Variant) -> UltraAbility:
	if target is UltraAbility:
		return target if record.abilities.has(target) else null
	if target is Script:
		return get_ability(record.entity, target as Script)
	return null


func _resolve_ability(record: EntityRecord, target: Variant, what: String) -> UltraAbility:
	var ability := _find_ability(record, target)
	if ability == null:
		report_error(
			record.entity,
			"%s(%s): %s has no such ability" % [what, _describe(target), record.entity.name]
		)
	return ability


static func _describe(target: Variant) -> String:
	if target is Node:
		return String((target as Node).name)
	if target is Script:
		var script := target as Script
		return (
			String(script.get_global_name())
			if script.get_global_name() != &""
			else script.resource_path.get_file()
		)
	return str(target)
#endregion
