extends Logger
## Collects the engine's error messages as they are logged, for the replay's per-frame errors.
##
## Installed once with [method install]; [method drain] hands over what was logged since the
## last call. Thread-safe (the engine may log from any thread).

const UltraErrorLog := preload("res://addons/ultraversal/replay/ultra_error_log.gd")

## The most messages kept between two drains (older ones are dropped).
const MAX_PENDING := 64

static var _instance: UltraErrorLog

var _pending: PackedStringArray = PackedStringArray()
var _mutex := Mutex.new()


## The shared log, installed into the engine on first use.
static func install() -> UltraErrorLog:
	if _instance == null:
		_instance = UltraErrorLog.new()
		OS.add_logger(_instance)
	return _instance


## The messages logged since the last drain, oldest first; forgets them.
func drain() -> PackedStringArray:
	_mutex.lock()
	var messages := _pending
	_pending = PackedStringArray()
	_mutex.unlock()
	return messages


func _log_error(
	function: String,
	file: String,
	line: int,
	code: String,
	rationale: String,
	_editor_notify: bool,
	error_type: int,
	_script_backtraces: Array[ScriptBacktrace]
) -> void:
	if error_type == ERROR_TYPE_WARNING:
		return
	var text := rationale if not rationale.is_empty() else code
	var where := "%s:%d %s" % [file.get_file(), line, function]
	_mutex.lock()
	if _pending.size() < MAX_PENDING:
		_pending.append("%s (%s)" % [text, where])
	_mutex.unlock()
