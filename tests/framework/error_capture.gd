class_name ErrorCapture
extends Logger
## Collects the engine errors logged while it is installed ([method OS.add_logger]).
##
## Used by tests to assert that invalid calls were reported, and that a run logged no error.

## Every captured error: [code]{"message", "file", "line", "function"}[/code].
var errors: Array[Dictionary] = []
## Every line printed meanwhile (print, print_rich, printerr).
var printed: Array[String] = []
## Every warning logged meanwhile ([method @GlobalScope.push_warning]): not errors, kept apart.
var warnings: Array[String] = []

var _mutex := Mutex.new()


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
	var message := rationale if not rationale.is_empty() else code
	if error_type == ERROR_TYPE_WARNING:
		_mutex.lock()
		warnings.append(message)
		_mutex.unlock()
		return
	_mutex.lock()
	errors.append({"message": message, "file": file, "line": line, "function": function})
	_mutex.unlock()


func _log_message(message: String, _error: bool) -> void:
	_mutex.lock()
	printed.append(message)
	_mutex.unlock()


## The captured messages, one per error.
func messages() -> PackedStringArray:
	var result := PackedStringArray()
	_mutex.lock()
	for error in errors:
		result.append(str(error["message"]))
	_mutex.unlock()
	return result


## Forgets everything captured so far.
func clear() -> void:
	_mutex.lock()
	errors.clear()
	printed.clear()
	warnings.clear()
	_mutex.unlock()
