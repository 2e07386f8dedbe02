@tool
@icon("res://addons/ultraversal/icons/component.svg")
class_name UltraComponent
extends Node
## Base of every state and ability: a plain [Node] below an entity, run by the StateMachine.
##
## A component gives its subclasses the whole controller API ([member current_state],
## [method switch_state], [method can], ...) and wraps each lifecycle event in a [i]pre[/i] and a
## [i]post[/i] slot, where helper nodes ([UltraComponentHelper]) and code hooks run:
## [codeblock]
## pre hooks (in the order they were added: helpers in tree order)
## the component's own handler (_component_ready, _component_process, ...)
## post hooks (same order)
## [/codeblock]
## Override the [code]_component_*[/code], [method UltraState._enter]/[method UltraState._exit] and
## [method UltraAbility._enabled]/[method UltraAbility._disabled] virtuals, not [method Node._ready]
## or [method Node._physics_process]: the base class owns those to run the slots.
## [br][br]Only what has work to do is called: the engine processes a component every (physics)
## frame only when its script overrides [method _component_process]
## ([method _component_physics_process]) or a hook waits for that event, and a helper is hooked
## only into the slots its script fills in ([method processes_event],
## [method UltraComponentHelper.fills_slot]), and an ability only in the states it acts in
## ([method UltraAbility._acts_in]). A dozen abilities that each check one condition per physics
## frame cost no idle process calls.
## [br][br]Components are [code]@tool[/code] so that a wrong tree shows a warning in the editor; the
## base class keeps every handler from running in the editor, so a subclass may be
## [code]@tool[/code] too without guarding its own code.

## The lifecycle events a component dispatches.
enum Event { READY, PROCESS, PHYSICS_PROCESS, ENTER, EXIT, ENABLED, DISABLED }
## Where a hook runs relative to the component's own handler.
enum Slot { PRE, POST }
## What [method queue_state_switch] does when a switch is already queued for the frame.
enum QueuePolicy {
	DO_NOTHING,  ## Keep the switch queued first; ignore this one.
	OVERWRITE,  ## Replace the queued switch with this one.
	ERROR,  ## Report an error and keep the switch queued first.
}

const UltraEntity := preload("res://addons/ultraversal/state_machine/ultra_entity.gd")
const StateMachineScript := preload("state_machine.gd")
const _AUTOLOAD_PATH := ^"/root/StateMachine"

## The entity this component belongs to: the nearest ancestor in the group
## UltraEntity.GROUP.
var entity: Node:
	get:
		return _entity
## The entity's active state.
var current_state: UltraState:
	get:
		return null if _record == null else _record.current_state
## The switch in progress: set only while the old state exits and the new one enters.
var current_switch: UltraStateSwitch:
	get:
		return null if _server == null else _server.get_current_switch(_entity)
## The entity's last completed switch ([code]null[/code] before the first state entered).
var last_switch: UltraStateSwitch:
	get:
		return null if _server == null else _server.get_last_switch(_entity)
## The helper nodes attached to this component, in tree order.
var helpers: Array[UltraComponentHelper]:
	get:
		return _helpers.duplicate()

var _entity: Node
var _server: StateMachineScript
var _helpers: Array[UltraComponentHelper] = []
# The entity's record in the StateMachine while registered (set by it): fast reads of the state.
var _record: StateMachineScript.EntityRecord
# Script → the first helper that is one (null: none); emptied when helpers change.
var _helper_by_script: Dictionary[Script, UltraComponentHelper] = {}
# Whether physics hooks wait (else the engine's physics call goes straight to the handler).
var _physics_hooked := true
## Hooks per (event, slot): index [code]event * 2 + slot[/code].
var _hooks: Array[Array] = []


func _init() -> void:
	for i in Event.size() * 2:
		_hooks.append([] as Array[Callable])


#region Controller API
## Switches the entity to [param target] now: a state node or a state script (class).
## [br]Returns [code]false[/code] and changes nothing on an error (unknown state, already active).
func switch_state(target: Variant) -> bool:
	return _server != null and _server.switch_state(_entity, target, self)


## Queues a switch to [param target], applied once at the end of this physics frame.
## [br][param if_already_queued] decides what happens when another switch is queued already.
func queue_state_switch(
	target: Variant, if_already_queued: QueuePolicy = QueuePolicy.DO_NOTHING
) -> bool:
	return _server != null and _server.queue_state_switch(_entity, target, if_already_queued, self)


## Whether the entity has the ability [param target] (node or script) and it is enabled.
func can(target: Variant) -> bool:
	return _server != null and _server.can(_entity, target)


## Enables the ability [param target]; an error if it is enabled already.
func enable_ability(target: Variant) -> bool:
	return _server != null and _server.enable_ability(_entity, target, self)


## Disables the ability [param target]; an error if it is disabled already.
func disable_ability(target: Variant) -> bool:
	return _server != null and _server.disable_ability(_entity, target, self)


## Enables [param target] if disabled, disables it if enabled.
func toggle_ability(target: Variant) -> bool:
	return _server != null and _server.toggle_ability(_entity, target, self)


## The entity's state whose script is (or extends) [param script], or [code]null[/code].
func get_state(script: Script) -> UltraState:
	if _record != null:
		return _record.find_state(script)
	return null if _server == null else _server.get_state(_entity, script)


## The entity's ability whose script is (or extends) [param script], or [code]null[/code].
func get_ability(script: Script) -> UltraAbility:
	if _record != null:
		# Most look-ups are remembered: read the record's cache first (this runs many times a frame).
		var known := _record.abilities_by_script.get(script) as UltraAbility
		if known != null:
			return known
		return _record.find_ability(script)
	return null if _server == null else _server.get_ability(_entity, script)


## The entity's enabled abilities, in tree order.
func get_enabled_abilities() -> Array[UltraAbility]:
	return [] as Array[UltraAbility] if _server == null else _server.get_enabled_abilities(_entity)


## The entity's disabled abilities, in tree order.
func get_disabled_abilities() -> Array[UltraAbility]:
	return [] as Array[UltraAbility] if _server == null else _server.get_disabled_abilities(_entity)


## The first attached helper whose script is or extends [param script], or [code]null[/code]
## (no copy of [member helpers] is made: cheap enough to call every frame).
func find_helper(script: Script) -> UltraComponentHelper:
	var known: UltraComponentHelper = _helper_by_script.get(script)
	if known != null or _helper_by_script.has(script):
		return known
	for helper in _helpers:
		if is_instance_of(helper, script):
			known = helper
			break
	_helper_by_script[script] = known
	return known


## The attached helpers whose script is or extends [param script], in tree order.
func find_helpers(script: Script) -> Array[UltraComponentHelper]:
	var found: Array[UltraComponentHelper] = []
	for helper in _helpers:
		if is_instance_of(helper, script):
			found.append(helper)
	return found


## Whether this component processes now (the active state, or an enabled ability).
func is_active() -> bool:
	return false


#endregion


#region Hooks
## Runs [param hook] in [param slot] around this component's handler for [param event].
## [br]Process hooks get [code]delta[/code]; the others get no argument.
func add_hook(event: Event, slot: Slot, hook: Callable) -> void:
	var hooks: Array[Callable] = _hooks[event * 2 + slot]
	if hooks.has(hook):
		_report("%s: hook %s is already added" % [name, hook])
		return
	hooks.append(hook)
	_update_processing()


## Removes a hook added with [method add_hook].
func remove_hook(event: Event, slot: Slot, hook: Callable) -> void:
	var hooks: Array[Callable] = _hooks[event * 2 + slot]
	hooks.erase(hook)
	_update_processing()


## Whether the engine calls this component every process frame ([param physics] false) or every
## physics frame (true): only when its script overrides the matching virtual
## ([method _component_process], [method _component_physics_process]) or a hook waits for the
## event. A component with nothing to do in a frame costs nothing in it.
func processes_event(physics: bool) -> bool:
	var event := Event.PHYSICS_PROCESS if physics else Event.PROCESS
	if not (_hooks[event * 2].is_empty() and _hooks[event * 2 + 1].is_empty()):
		return true
	var method := &"_component_physics_process" if physics else &"_component_process"
	return UltraComponentHelper.overrides(get_script() as Script, method) or _extends_handle()


## Dispatches [param event] now: pre hooks, own handler, post hooks. Used by the StateMachine.
func dispatch(event: Event, delta: float = 0.0) -> void:
	var pre: Array[Callable] = _hooks[event * 2]
	var post: Array[Callable] = _hooks[event * 2 + 1]
	if pre.is_empty() and post.is_empty():
		_handle(event, delta)
		return
	var with_delta := event == Event.PROCESS or event == Event.PHYSICS_PROCESS
	for hook in pre:
		if with_delta:
			hook.call(delta)
		else:
			hook.call()
	_handle(event, delta)
	for hook in post:
		if with_delta:
			hook.call(delta)
		else:
			hook.call()


func _attach_helper(helper: UltraComponentHelper) -> void:
	if _helpers.has(helper):
		return
	_helpers.append(helper)
	_helper_by_script.clear()
	# Only the slots the helper's script fills in: an empty slot would be a call for nothing.
	for event: int in Event.values():
		if helper.fills_slot(event, Slot.PRE):
			add_hook(event, Slot.PRE, helper._pre_hook(event))
		if helper.fills_slot(event, Slot.POST):
			add_hook(event, Slot.POST, helper._post_hook(event))


func _detach_helper(helper: UltraComponentHelper) -> void:
	if not _helpers.has(helper):
		return
	_helpers.erase(helper)
	_helper_by_script.clear()
	for event: int in Event.values():
		remove_hook(event, Slot.PRE, helper._pre_hook(event))
		remove_hook(event, Slot.POST, helper._post_hook(event))


func _update_processing() -> void:
	if not is_node_ready() or Engine.is_editor_hint() or _server == null or _entity == null:
		return
	var wanted := _wants_processing()
	set_process(wanted and processes_event(false))
	set_physics_process(wanted and processes_event(true))
	var physics := Event.PHYSICS_PROCESS * 2
	_physics_hooked = (
		not (_hooks[physics].is_empty() and _hooks[physics + 1].is_empty()) or _extends_handle()
	)


# Whether the component may be processed at all now (an ability: only in the states it acts in).
func _wants_processing() -> bool:
	return true


# Whether this component's script extends _handle() beyond the framework's own classes (then
# every event goes through it, as the dispatch does).
func _extends_handle() -> bool:
	var own := UltraComponentHelper.declarations(get_script() as Script, &"_handle")
	return own > UltraComponentHelper.declarations(_framework_script(), &"_handle")


# The framework class this component is made from (UltraState, UltraAbility or UltraComponent).
func _framework_script() -> Script:
	return UltraComponent


#endregion


#region Virtuals
## Called once when the component is ready (after its helpers), between the ready slots.
func _component_ready() -> void:
	pass


## Called every process frame while the component is active.
func _component_process(_delta: float) -> void:
	pass


## Called every physics frame while the component is active.
func _component_physics_process(_delta: float) -> void:
	pass


## Runs the component's own handler for [param event]; states and abilities extend it.
func _handle(event: Event, delta: float) -> void:
	match event:
		Event.READY:
			_component_ready()
		Event.PROCESS:
			_component_process(delta)
		Event.PHYSICS_PROCESS:
			_component_physics_process(delta)


#endregion


#region Engine callbacks
func _enter_tree() -> void:
	if Engine.is_editor_hint():
		update_configuration_warnings()
		return
	_entity = UltraEntity.find_above(self)
	_server = get_node_or_null(_AUTOLOAD_PATH) as StateMachineScript


func _ready() -> void:
	if Engine.is_editor_hint():
		set_process(false)
		set_physics_process(false)
		return
	if _server == null:
		push_error(
			(
				"[ultraversal] %s: the StateMachine autoload is missing; enable the Ultraversal plugin"
				% get_path()
			)
		)
		process_mode = PROCESS_MODE_DISABLED
		return
	if _entity == null:
		_server.report_error(
			null,
			(
				"%s has no entity above it: add the group '%s' to the node it belongs to"
				% [get_path(), UltraEntity.GROUP]
			)
		)
		process_mode = PROCESS_MODE_DISABLED
		return
	_server.register_component(self)
	dispatch(Event.READY)
	_update_processing()


func _exit_tree() -> void:
	if Engine.is_editor_hint() or _server == null or _entity == null:
		return
	_server.unregister_component(self)


func _process(delta: float) -> void:
	dispatch(Event.PROCESS, delta)


func _physics_process(delta: float) -> void:
	if _physics_hooked:
		dispatch(Event.PHYSICS_PROCESS, delta)
	else:
		_component_physics_process(delta)


func _notification(what: int) -> void:
	if what == NOTIFICATION_PARENTED or what == NOTIFICATION_UNPARENTED:
		if Engine.is_editor_hint():
			update_configuration_warnings()


func _get_configuration_warnings() -> PackedStringArray:
	var warnings := PackedStringArray()
	if UltraEntity.find_above(self) == null:
		warnings.append(
			(
				(
					"No entity above this %s. Add the group '%s' to the body it belongs to "
					+ "(Node dock → Groups), or move it under such a node."
				)
				% [_kind(), UltraEntity.GROUP]
			)
		)
	var parent := get_parent()
	while parent != null and not UltraEntity.is_entity(parent):
		if parent is UltraComponent:
			(
				warnings
				. append(
					(
						(
							"This %s is inside the component '%s'. States and abilities belong directly "
							+ "under the entity or under a plain grouping node."
						)
						% [_kind(), parent.name]
					)
				)
			)
			break
		parent = parent.get_parent()
	return warnings


#endregion


func _kind() -> String:
	return "component"


func _report(message: String) -> void:
	if _server != null:
		_server.report_error(_entity, message)
	else:
		push_error("[ultraversal] " + message)
