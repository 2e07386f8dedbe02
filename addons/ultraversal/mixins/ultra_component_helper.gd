@tool
@icon("res://addons/ultraversal/icons/helper.svg")
class_name UltraComponentHelper
extends Node
## A small node that adds behaviour to the state or ability it is a child of (the thesis' mixins).
##
## It finds its host (the nearest [UltraComponent] above it) when it enters the tree and hooks
## the host's pre and post slots: override the [code]_pre_*[/code] / [code]_post_*[/code] methods
## you need. Two helpers on one host run in tree order, in both slots.
## [codeblock]
## pre helpers → host's own handler → post helpers
## [/codeblock]
## Helpers never process on their own: they run only when their host dispatches an event, so a
## helper of an inactive state costs nothing.

const UltraEntity := preload("res://addons/ultraversal/state_machine/ultra_entity.gd")

## Slot methods by [enum UltraComponent.Event], in the enum's order.
const _PRE_METHODS: Array[StringName] = [
	&"_pre_ready",
	&"_pre_process",
	&"_pre_physics_process",
	&"_pre_enter",
	&"_pre_exit",
	&"_pre_enabled",
	&"_pre_disabled",
]
const _POST_METHODS: Array[StringName] = [
	&"_post_ready",
	&"_post_process",
	&"_post_physics_process",
	&"_post_enter",
	&"_post_exit",
	&"_post_enabled",
	&"_post_disabled",
]

# Script → method name → how many scripts of its inheritance chain declare it (see
# [method declarations]), counted once per script.
static var _declarations_by_script: Dictionary[Script, Dictionary] = {}

## The component this helper belongs to.
var host: UltraComponent:
	get:
		return _host

var _host: UltraComponent


#region Slots to override
## Before the host's ready handler.
func _pre_ready() -> void:
	pass


## After the host's ready handler.
func _post_ready() -> void:
	pass


## Before the host's process handler.
func _pre_process(_delta: float) -> void:
	pass


## After the host's process handler.
func _post_process(_delta: float) -> void:
	pass


## Before the host's physics process handler.
func _pre_physics_process(_delta: float) -> void:
	pass


## After the host's physics process handler.
func _post_physics_process(_delta: float) -> void:
	pass


## Before the host state's enter handler.
func _pre_enter() -> void:
	pass


## After the host state's enter handler.
func _post_enter() -> void:
	pass


## Before the host state's exit handler.
func _pre_exit() -> void:
	pass


## After the host state's exit handler.
func _post_exit() -> void:
	pass


## Before the host ability's enabled handler.
func _pre_enabled() -> void:
	pass


## After the host ability's enabled handler.
func _post_enabled() -> void:
	pass


## Before the host ability's disabled handler.
func _pre_disabled() -> void:
	pass


## After the host ability's disabled handler.
func _post_disabled() -> void:
	pass


#endregion


## The helper's name in logs: its script's class name, or its node name.
func helper_name() -> String:
	var script: Script = get_script()
	if script != null and script.get_global_name() != &"":
		return String(script.get_global_name())
	return String(name)


## Extra warnings of a subclass (for example a required host type); shown in the editor.
func _get_helper_warnings(_candidate_host: UltraComponent) -> PackedStringArray:
	return PackedStringArray()


## Whether this helper's script fills in the [param slot] of [param event] (overrides
## [code]_pre_…[/code] / [code]_post_…[/code]); the host only hooks the slots that are filled in.
func fills_slot(event: UltraComponent.Event, slot: UltraComponent.Slot) -> bool:
	var methods := _PRE_METHODS if slot == UltraComponent.Slot.PRE else _POST_METHODS
	return overrides(get_script() as Script, methods[event])


## Whether [param script] (or one of its base scripts) overrides [param method], a method that
## a base script of it declares: the method is declared more than once along the inheritance
## chain ([method declarations] > 1).
static func overrides(script: Script, method: StringName) -> bool:
	return declarations(script, method) > 1


## How many scripts of [param script]'s inheritance chain (itself included) declare
## [param method]. Counted once per script and remembered: a script edited while the game runs
## (hot reload) keeps the counts of its first use.
static func declarations(script: Script, method: StringName) -> int:
	if script == null:
		return 0
	var counts: Dictionary = _declarations_by_script.get(script, {})
	if counts.is_empty() and not _declarations_by_script.has(script):
		for info in script.get_script_method_list():
			var method_name: StringName = info["name"]
			counts[method_name] = (counts.get(method_name, 0) as int) + 1
		_declarations_by_script[script] = counts
	return counts.get(method, 0) as int


func _pre_hook(event: UltraComponent.Event) -> Callable:
	return Callable(self, _PRE_METHODS[event])


func _post_hook(event: UltraComponent.Event) -> Callable:
	return Callable(self, _POST_METHODS[event])


static func _find_host(node: Node) -> UltraComponent:
	var parent := node.get_parent()
	while parent != null:
		if parent is UltraComponent:
			return parent as UltraComponent
		if UltraEntity.is_entity(parent):
			return null
		parent = parent.get_parent()
	return null


func _enter_tree() -> void:
	if Engine.is_editor_hint():
		update_configuration_warnings()
		return
	_host = _find_host(self)
	if _host == null:
		var message := "%s: a helper must be a child of a state or ability" % get_path()
		var server := get_node_or_null(^"/root/StateMachine") as UltraComponent.StateMachineScript
		if server != null:
			server.report_error(UltraEntity.find_above(self), message)
		else:
			push_error("[ultraversal] " + message)
		return
	_host._attach_helper(self)


func _exit_tree() -> void:
	if _host != null:
		_host._detach_helper(self)
		_host = null


func _notification(what: int) -> void:
	if what == NOTIFICATION_PARENTED or what == NOTIFICATION_UNPARENTED:
		if Engine.is_editor_hint():
			update_configuration_warnings()


func _get_configuration_warnings() -> PackedStringArray:
	var candidate := _find_host(self)
	if candidate == null:
		return PackedStringArray(
			["A helper works only as a child of a state or an ability (an UltraComponent)."]
		)
	return _get_helper_warnings(candidate)
