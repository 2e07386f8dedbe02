@tool
extends RefCounted
## Marks a node as an entity: the owner of the states and abilities the StateMachine runs.
##
## Any node can be an entity (the player is a [CharacterBody3D]): put it in the group
## [constant GROUP] — in the editor, Node dock → Groups → [code]ultra_entity[/code], or from code
## with [method mark]. Its components are the [UltraState] and [UltraAbility] nodes below it,
## directly or under plain grouping nodes.

## The group that marks an entity.
const GROUP := &"ultra_entity"
## Metadata key: when [code]true[/code] on an entity, its state switches are logged.
const LOG_META := &"ultra_log_switches"


## Marks [param node] as an entity (adds it to [constant GROUP], persistent in saved scenes).
static func mark(node: Node) -> void:
	node.add_to_group(GROUP, true)


## Whether [param node] is marked as an entity.
static func is_entity(node: Node) -> bool:
	return node != null and node.is_in_group(GROUP)


## Whether a node below [param entity], at any depth, is or extends [param script]. It walks the
## whole subtree: for configuration warnings, not for every frame.
static func has_below(entity: Node, script: Script) -> bool:
	for node in entity.find_children("*", "Node", true, false):
		if is_instance_of(node, script):
			return true
	return false


## The nearest ancestor of [param node] that is an entity, or [code]null[/code].
static func find_above(node: Node) -> Node:
	var parent := node.get_parent()
	while parent != null:
		if parent.is_in_group(GROUP):
			return parent
		parent = parent.get_parent()
	return null
