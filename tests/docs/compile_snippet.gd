extends SceneTree
## Compiles one GDScript source file and prints each parse error as
## [code]DOCS_COMPILE_ERROR <line> <message>[/code]: the parser's messages for a docs snippet that
## does not compile (tests/docs/docs_facts.gd runs it in a Godot of its own, so that the errors
## are logged there, not in the test run).
## [codeblock]
## godot --headless --path . -s res://tests/docs/compile_snippet.gd -- /tmp/snippet.gd.txt
## [/codeblock]

const PREFIX := "DOCS_COMPILE_ERROR "


class Collector:
	extends Logger
	var found: Array[String] = []
	var _mutex := Mutex.new()

	func _log_error(
		_function: String,
		_file: String,
		line: int,
		code: String,
		rationale: String,
		_editor_notify: bool,
		error_type: int,
		_script_backtraces: Array[ScriptBacktrace]
	) -> void:
		if error_type == ERROR_TYPE_WARNING:
			return
		var message := code if rationale.is_empty() else code + ": " + rationale
		_mutex.lock()
		found.append("%d %s" % [line, message.strip_edges()])
		_mutex.unlock()


func _init() -> void:
	var arguments := OS.get_cmdline_user_args()
	if arguments.is_empty() or not FileAccess.file_exists(arguments[0]):
		print(PREFIX + "0 no source file given")
		quit(2)
		return
	var collector := Collector.new()
	OS.add_logger(collector)
	var script := GDScript.new()
	script.source_code = FileAccess.get_file_as_string(arguments[0])
	var error := script.reload()
	OS.remove_logger(collector)
	for entry in collector.found:
		print(PREFIX + entry)
	if error != OK and collector.found.is_empty():
		print(PREFIX + "0 " + error_string(error))
	quit(0)
