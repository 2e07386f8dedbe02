@tool
class_name UltraDriverContext
extends RefCounted
## The runtime values of one user of a driver preset: per piece, a small dictionary.
##
## Drivers, functions and layers ([UltraDriverResource]) keep their per-frame values here, keyed by
## the piece itself, so one [code].tres[/code] can drive many users at once: each user (an
## [UltraAnimatorHelper], a tutorial script) owns one context and passes it to every call.
## [br][br]Clearing a context resets every piece for that user at once. Pieces are keyed by
## instance id, so a context never keeps a preset alive. Calls without a context share
## [method get_default].
## [br][br]A piece used twice in one tree (the same sub-resource on two channels) shares its
## values between both uses within one context: give each channel its own driver.

static var _default: UltraDriverContext

## Counts the changes of which layer is used in this context (a layer toggled or chosen, the
## context cleared), so a user that remembers its drivers knows when to look them up again.
var choice_version := 0

## Piece instance id → Dictionary of its runtime values. Read it directly only in code that runs
## for every channel every frame and only reads (a missing entry: no values yet); everything else
## goes through [method data_for].
var values_by_id: Dictionary = {}


## The context used by calls that pass none (one implicit user).
static func get_default() -> UltraDriverContext:
	if _default == null:
		_default = UltraDriverContext.new()
	return _default


## The runtime values of [param piece] in this context (created empty on first use). Pieces
## read and write it directly.
func data_for(piece: Object) -> Dictionary:
	var id := piece.get_instance_id()
	var found: Variant = values_by_id.get(id)
	if found != null:
		return found
	var data := {}
	values_by_id[id] = data
	return data


## Whether [param piece] has runtime values here.
func has_data(piece: Object) -> bool:
	return values_by_id.has(piece.get_instance_id())


## Forgets the runtime values of [param piece].
func erase(piece: Object) -> void:
	if values_by_id.erase(piece.get_instance_id()):
		choice_version += 1


## Forgets every runtime value (every piece starts afresh).
func clear() -> void:
	values_by_id.clear()
	choice_version += 1


## Records that a layer choice changed here (see [member choice_version]).
func note_choice_changed() -> void:
	choice_version += 1


## How many pieces have runtime values here.
func size() -> int:
	return values_by_id.size()
