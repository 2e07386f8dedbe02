extends RefCounted
## Reads a replay frame's debug data safely: typed getters with defaults, so a value of an
## unexpected type is shown as text or skipped — never a script error, never a NaN.
##
## Debug data comes from files (JSON: numbers, strings, booleans, null, arrays, dictionaries)
## and from the editor's live stream, so any entry may hold any of these. Every reader of it —
## the timeline, the overlay, the frame drawer, the editor's dock and 3D preview — goes through
## these getters instead of casting:
## [codeblock]
## var state := UltraReplayData.text(frame.player.get("state"), "-")   # any value, as text
## var held := UltraReplayData.names(frame.game.get("actions"))        # [] unless a list
## var at := UltraReplayData.vector3(frame.player.get("position"), frame.position)
## if UltraReplayData.flag(cast.get("hit")):                            # only [code]true[/code]
##     pass
## [/codeblock]
## A number counts only when finite and no larger than [constant MAX_NUMBER] (JSON's
## [code]1e999[/code] reads as infinity, and sums of huge numbers overflow). [method bounded]
## cuts nesting deeper than [constant MAX_DEPTH]: the engine's own printing, comparing and
## copying of values stop with an error at about 100 levels.

## Deepest nesting of arrays and dictionaries kept from a file (recorded data nests 4 deep).
const MAX_DEPTH := 16
## Largest magnitude a number may have to be used as a coordinate, size or angle.
const MAX_NUMBER := 1e9
## Most characters of a value shown as text.
const MAX_TEXT := 200
## Most names read from one list (abilities, actions, errors of a frame).
const MAX_NAMES := 64
## What stands for a cut-off part of a value in its text.
const ELLIPSIS := "…"
## Items of an array or dictionary written out in a value's text before the rest is cut.
const _TEXT_ITEMS := 8
## Nesting written out in a value's text before the rest is cut.
const _TEXT_DEPTH := 3
## A well-formed UTF-8 multi-byte sequence, its bytes read as Latin-1 characters (no overlong
## forms, no surrogates, nothing past U+10FFFF).
const _UTF8_SEQUENCE := (
	"[\\x{c2}-\\x{df}][\\x{80}-\\x{bf}]"
	+ "|\\x{e0}[\\x{a0}-\\x{bf}][\\x{80}-\\x{bf}]"
	+ "|[\\x{e1}-\\x{ec}\\x{ee}\\x{ef}][\\x{80}-\\x{bf}]{2}"
	+ "|\\x{ed}[\\x{80}-\\x{9f}][\\x{80}-\\x{bf}]"
	+ "|\\x{f0}[\\x{90}-\\x{bf}][\\x{80}-\\x{bf}]{2}"
	+ "|[\\x{f1}-\\x{f3}][\\x{80}-\\x{bf}]{3}"
	+ "|\\x{f4}[\\x{80}-\\x{8f}][\\x{80}-\\x{bf}]{2}"
)

static var _utf8_sequence: RegEx
static var _json_string: RegEx
static var _not_bracket: RegEx
static var _innermost: RegEx


#region Scalars
## [param value] as text: a string as it is, anything else as its text (containers shortened),
## at most [param max_chars] characters; [param default] for [code]null[/code].
static func text(value: Variant, default: String = "", max_chars: int = MAX_TEXT) -> String:
	if value == null:
		return default
	var result := value as String if value is String else _text(value, _TEXT_DEPTH)
	if result.length() > max_chars:
		return result.left(maxi(max_chars - 1, 0)) + ELLIPSIS
	return result


## [param value] as a number when it is a finite one no larger than [constant MAX_NUMBER];
## otherwise [param default] (strings and booleans are not numbers).
static func number(value: Variant, default: float = 0.0) -> float:
	if value is float or value is int:
		var n := value as float
		if is_finite(n) and absf(n) <= MAX_NUMBER:
			return n
	return default


## Whether [param value] is the boolean [code]true[/code] (a number, string or list is not).
static func flag(value: Variant) -> bool:
	return value is bool and value as bool


## Whether [param value] is a boolean: [method flag] of it, else [param default].
static func flag_or(value: Variant, default: bool) -> bool:
	return value as bool if value is bool else default


#endregion


#region Containers
## [param value] when it is an array, else an empty one.
static func array(value: Variant) -> Array:
	return value as Array if value is Array else []


## [param value] when it is a dictionary, else an empty one.
static func dictionary(value: Variant) -> Dictionary:
	return value as Dictionary if value is Dictionary else {}


## The names [param value] lists (at most [constant MAX_NAMES], each at most [param max_chars]
## long): an array's items as text, or a dictionary's keys whose value is [code]true[/code].
## Anything else lists none.
static func names(value: Variant, max_chars: int = MAX_TEXT) -> Array[String]:
	var result: Array[String] = []
	if value is Array:
		for item: Variant in value as Array:
			if result.size() >= MAX_NAMES:
				break
			result.append(text(item, "null", max_chars))
	elif value is Dictionary:
		var dict := value as Dictionary
		for key: Variant in dict:
			if result.size() >= MAX_NAMES:
				break
			if flag(dict[key]):
				result.append(text(key, "", max_chars))
	return result


## [param value] itself when it nests no deeper than [param max_depth]; otherwise a copy whose
## containers below that depth are replaced by their text.
static func bounded(value: Variant, max_depth: int = MAX_DEPTH) -> Variant:
	if _within(value, max_depth):
		return value
	return _cut(value, max_depth)


#endregion


#region Geometry
## A [Vector3] from plain data ([code][x, y, z][/code], see [method number]), or [param fallback].
static func vector3(value: Variant, fallback: Vector3 = Vector3.ZERO) -> Vector3:
	if value is Vector3:
		var v := value as Vector3
		return v if _usable(v.x) and _usable(v.y) and _usable(v.z) else fallback
	if value is Array and (value as Array).size() == 3:
		var a := value as Array
		if _usable(a[0]) and _usable(a[1]) and _usable(a[2]):
			return Vector3(a[0] as float, a[1] as float, a[2] as float)
	return fallback


## A [Vector2] from plain data ([code][x, y][/code], see [method number]), or [param fallback].
static func vector2(value: Variant, fallback: Vector2 = Vector2.ZERO) -> Vector2:
	if value is Vector2:
		var v := value as Vector2
		return v if _usable(v.x) and _usable(v.y) else fallback
	if value is Array and (value as Array).size() == 2:
		var a := value as Array
		if _usable(a[0]) and _usable(a[1]):
			return Vector2(a[0] as float, a[1] as float)
	return fallback


## A [Transform3D] from plain data (12 numbers: basis x, y, z, origin, as
## UltraReplayFrame.plain_transform() writes them), or [param fallback].
static func transform(value: Variant, fallback: Transform3D = Transform3D.IDENTITY) -> Transform3D:
	if value is Transform3D:
		var t := value as Transform3D
		return t if t.is_finite() and _bounded_transform(t) else fallback
	if not value is Array or (value as Array).size() != 12:
		return fallback
	var a := value as Array
	for item: Variant in a:
		if not _usable(item):
			return fallback
	return Transform3D(
		Vector3(a[0] as float, a[1] as float, a[2] as float),
		Vector3(a[3] as float, a[4] as float, a[5] as float),
		Vector3(a[6] as float, a[7] as float, a[8] as float),
		Vector3(a[9] as float, a[10] as float, a[11] as float)
	)


#endregion


#region Text in files
## Whether [param bytes] are valid UTF-8 text, checked without the engine's decoder (which logs
## every bad byte): pure ASCII, what recorders write, at once; otherwise every well-formed
## multi-byte sequence is removed and no byte ≥ 0x80 may be left.
static func is_utf8(bytes: PackedByteArray) -> bool:
	# Read as Latin-1 each byte is one character; a byte ≥ 0x80 becomes two when encoded back.
	# (A NUL ends both readings, and the engine's decoder stops there too.)
	var latin := bytes.get_string_from_ascii()
	if latin.to_utf8_buffer().size() == latin.length():
		return true
	if _utf8_sequence == null:
		_utf8_sequence = RegEx.create_from_string(_UTF8_SEQUENCE)
	var rest := _utf8_sequence.sub(latin, "", true)
	return rest.to_utf8_buffer().size() == rest.length()


## Whether the JSON text [param json] (already known to parse) nests no deeper than
## [param levels], checked natively: its strings are dropped, then everything but brackets, then
## the innermost pairs, one level a pass.
static func json_within(json: String, levels: int = MAX_DEPTH) -> bool:
	if _json_string == null:
		_json_string = RegEx.create_from_string('"(?:[^"\\\\]++|\\\\.)*+"')
		_not_bracket = RegEx.create_from_string("[^\\[\\]{}]++")
		_innermost = RegEx.create_from_string("\\[\\]|\\{\\}")
	var brackets := _not_bracket.sub(_json_string.sub(json, "", true), "", true)
	for level in levels:
		if brackets.is_empty():
			return true
		brackets = _innermost.sub(brackets, "", true)
	return brackets.is_empty()


## [param bytes] as text when they are valid UTF-8 ([method is_utf8]), else [code]null[/code].
static func utf8_text(bytes: PackedByteArray) -> Variant:
	return bytes.get_string_from_utf8() if is_utf8(bytes) else null


## [param value] (text from a file) with BBCode's opening brackets escaped, for a
## [RichTextLabel] that shows it as written.
static func escaped(value: String) -> String:
	return value.replace("[", "[lb]")


#endregion


static func _usable(value: Variant) -> bool:
	if value is float or value is int:
		var n := value as float
		return is_finite(n) and absf(n) <= MAX_NUMBER
	return false


static func _bounded_transform(t: Transform3D) -> bool:
	for v: Vector3 in [t.basis.x, t.basis.y, t.basis.z, t.origin]:
		if absf(v.x) > MAX_NUMBER or absf(v.y) > MAX_NUMBER or absf(v.z) > MAX_NUMBER:
			return false
	return true


## The text of [param value] with at most [constant _TEXT_ITEMS] items per container and
## [param depth] levels (the engine's [method @GlobalScope.str] walks everything, and errors on
## deep values).
static func _text(value: Variant, depth: int) -> String:
	if value is Array:
		var items := value as Array
		if depth <= 0:
			return "[%s]" % ELLIPSIS if not items.is_empty() else "[]"
		var parts: PackedStringArray = []
		for i in mini(items.size(), _TEXT_ITEMS):
			parts.append(_text(items[i], depth - 1))
		if items.size() > _TEXT_ITEMS:
			parts.append(ELLIPSIS)
		return "[%s]" % ", ".join(parts)
	if value is Dictionary:
		var dict := value as Dictionary
		if depth <= 0:
			return "{%s}" % ELLIPSIS if not dict.is_empty() else "{}"
		var parts: PackedStringArray = []
		for key: Variant in dict:
			if parts.size() >= _TEXT_ITEMS:
				parts.append(ELLIPSIS)
				break
			var label := key as String if key is String else _text(key, 0)
			parts.append("%s: %s" % [label, _text(dict[key], depth - 1)])
		return "{%s}" % ", ".join(parts)
	if value is String:
		var s := value as String
		return '"%s"' % (s if s.length() <= MAX_TEXT else s.left(MAX_TEXT) + ELLIPSIS)
	return str(value)


## Whether [param value] nests no deeper than [param levels] (early exit).
static func _within(value: Variant, levels: int) -> bool:
	if value is Array:
		if levels <= 0:
			return false
		for item: Variant in value as Array:
			if (item is Array or item is Dictionary) and not _within(item, levels - 1):
				return false
	elif value is Dictionary:
		if levels <= 0:
			return false
		var dict := value as Dictionary
		for key: Variant in dict:
			var item: Variant = dict[key]
			if (item is Array or item is Dictionary) and not _within(item, levels - 1):
				return false
	return true


static func _cut(value: Variant, levels: int) -> Variant:
	if value is Array:
		if levels <= 0:
			return "[%s]" % ELLIPSIS
		var items: Array = []
		for item: Variant in value as Array:
			items.append(_cut(item, levels - 1))
		return items
	if value is Dictionary:
		if levels <= 0:
			return "{%s}" % ELLIPSIS
		var dict := value as Dictionary
		var copy := {}
		for key: Variant in dict:
			copy[key] = _cut(dict[key], levels - 1)
		return copy
	return value
