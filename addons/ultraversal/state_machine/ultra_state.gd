@tool
@icon("res://addons/ultraversal/icons/state.svg")
class_name UltraState
extends UltraComponent
## A state of an entity: exactly one is active at a time, the others do not process at all.
##
## Extend it and override [method _enter], [method _exit] and the [code]_component_*[/code]
## virtuals. Switch with [method UltraComponent.switch_state] (now) or
## [method UltraComponent.queue_state_switch] (at the end of the physics frame); during
## [method _exit] and [method _enter], [member UltraComponent.current_switch] tells who
## asked and from where.
## [codeblock]
## func _component_physics_process(_delta: float) -> void:
##     var body := entity as CharacterBody3D
##     if not body.is_on_floor():
##         switch_state(ParkourFalling)  # a state's script (class), or its node
## [/codeblock]

## Emitted after the state entered (after its post-enter hooks).
signal state_entered(switch: UltraStateSwitch)
## Emitted after the state exited (after its post-exit hooks).
signal state_exited(switch: UltraStateSwitch)

## The state the entity starts in. Exactly one state of an entity should have it;
## with none, the first state in tree order starts.
@export var initial_state := false:
	set(value):
		initial_state = value
		if Engine.is_editor_hint() and is_inside_tree():
			for state in _sibling_states():
				state.update_configuration_warnings()


## Whether this is the entity's active state.
func is_active() -> bool:
	return _server != null and _server.get_current_state(_entity) == self


## Called when the state becomes active, between the enter slots.
func _enter() -> void:
	pass


## Called when the state stops being active, between the exit slots.
func _exit() -> void:
	pass


func _handle(event: Event, delta: float) -> void:
	match event:
		Event.ENTER:
			_enter()
		Event.EXIT:
			_exit()
		_:
			super(event, delta)


func _framework_script() -> Script:
	return UltraState


func _kind() -> String:
	return "state"


func _get_configuration_warnings() -> PackedStringArray:
	var warnings := super()
	var states := _sibling_states()
	var initial: Array[UltraState] = states.filter(
		func(s: UltraState) -> bool: return s.initial_state
	)
	if initial_state and initial.size() > 1:
		warnings.append(
			"More than one state of this entity is marked Initial State; only the first one starts."
		)
	elif initial.is_empty() and not states.is_empty() and states[0] == self:
		warnings.append(
			"No state of this entity is marked Initial State; this one (the first) will start."
		)
	return warnings


## Every state of this state's entity, in tree order (editor and runtime alike).
func _sibling_states() -> Array[UltraState]:
	var found: Array[UltraState] = []
	var owner_entity := UltraEntity.find_above(self)
	if owner_entity != null:
		_collect_states(owner_entity, found)
	return found


static func _collect_states(node: Node, into: Array[UltraState]) -> void:
	for child in node.get_children():
		if child is UltraState:
			into.append(child as UltraState)
		elif not child is UltraComponent and not UltraEntity.is_entity(child):
			_collect_states(child, into)
