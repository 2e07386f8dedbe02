@tool
@icon("res://addons/ultraversal/icons/driver_function.svg")
class_name UltraDriverResource
extends Resource
## Base of every piece of the driver system: drivers, driver functions and driver layers.
##
## A piece holds only [i]parameters[/i] (what the inspector shows and a [code].tres[/code] preset
## saves). Everything that changes while the game runs — a fixed-time driver's time left, a
## transformer's previous body transform, a target set from code — lives in an
## [UltraDriverContext], one per user of the preset (each [UltraAnimatorHelper] owns one). So two
## players sharing one preset never see each other's runtime values, and editing the preset in the
## inspector reaches every running user on its next frame.
## [br][br]Calls made without a context use [method UltraDriverContext.get_default]: fine for a
## single user and in tests; every second user needs a context of its own.
## [codeblock]
## var context := UltraDriverContext.new()
## value = driver.drive(value, delta, context)
## [/codeblock]


## The pieces nested directly in this one (inner drivers, functions, layers), without nulls.
## [br]Override it in a new kind of piece so traversals ([method collect]) find its children.
func get_nested() -> Array[UltraDriverResource]:
	return [] as Array[UltraDriverResource]


## Forgets this piece's runtime values in [param context] and resets every nested piece.
## [br]Called for every driver when a state enters.
func reset(context: UltraDriverContext = null) -> void:
	var resolved := resolve_context(context)
	resolved.erase(self)
	for piece in get_nested():
		piece.reset(resolved)


## [param context], or the default context when it is [code]null[/code].
func resolve_context(context: UltraDriverContext) -> UltraDriverContext:
	return context if context != null else UltraDriverContext.get_default()


## Every piece in the tree below [param root], [param root] first, depth first, each once.
static func collect(root: UltraDriverResource) -> Array[UltraDriverResource]:
	var found: Array[UltraDriverResource] = []
	if root != null:
		_collect_into(root, found, {})
	return found


## The pieces below [param root] (itself included) whose script is or extends [param type].
static func collect_of_type(root: UltraDriverResource, type: Script) -> Array[UltraDriverResource]:
	return collect(root).filter(
		func(piece: UltraDriverResource) -> bool: return is_instance_of(piece, type)
	)


## Appends [param piece] to [param list] when it is not [code]null[/code] (for [method get_nested]).
static func append_if_set(list: Array[UltraDriverResource], piece: UltraDriverResource) -> void:
	if piece != null:
		list.append(piece)


static func _collect_into(
	piece: UltraDriverResource, found: Array[UltraDriverResource], seen: Dictionary
) -> void:
	if seen.has(piece):
		return
	seen[piece] = true
	found.append(piece)
	for nested in piece.get_nested():
		_collect_into(nested, found, seen)
