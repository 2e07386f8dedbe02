class_name UltraDriverContext
extends RefCounted
## The runtime values of one user of a driver preset: per piece, a small dictionary.
##
## Drivers, functions and layers ([UltraDriverResource]) keep their per-frame values here, keyed by
## the piece itself, so one [code].tres[/code] can drive many users at once: each user (an
## [UltraAnimatorHelper], a tutorial script) owns one context and passes it to every call.
## [br][br]Clearing a context resets every piece for that user at once.
## [br][br]A piece used twice in one tree (the same sub-resource on two channels) shares its
## values between both uses within one context: give each channel its own driver.

## Piece → Dictionary of its runtime values.
var _data: Dictionary = {}


## The runtime values of [param piece] in this context (created empty on first use). Pieces
## read and write it directly.
func data_for(piece: Object) -> Dictionary:
	if not _data.has(piece):
		_data[piece] = {}
	var data: Dictionary = _data[piece]
	return data


## Whether [param piece] has runtime values here.
func has_data(piece: Object) -> bool:
	return _data.has(piece)


## Forgets the runtime values of [param piece].
func erase(piece: Object) -> void:
	_data.erase(piece)


## Forgets every runtime value (every piece starts afresh).
func clear() -> void:
	_data.clear()


## How many pieces have runtime values here.
func size() -> int:
	return _data.size()
