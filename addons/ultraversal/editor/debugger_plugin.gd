@tool
extends EditorDebuggerPlugin
## Streams the running game's replay frames into the timeline dock, and carries the dock's
## requests (pause recording, save the captured span) back to the game.
##
## Messages (prefix [code]ultraversal[/code]): game → editor [code]ultraversal:frame[/code]
## (a compact frame, see [method UltraReplayRecorder.live_message]),
## [code]ultraversal:saved[/code] [path] and [code]ultraversal:hello[/code] [] (a recorder is
## ready: it is answered with [code]ultraversal:live[/code]); editor → game
## [code]ultraversal:live[/code] [bool],
## [code]ultraversal:recording[/code] [bool], [code]ultraversal:save[/code] [].

const PREFIX := "ultraversal"

## The dock fed (set by the plugin).
var dock: Control
## Called with the path when the game saved its replay.
var saved_callback: Callable


func _has_capture(prefix: String) -> bool:
	return prefix == PREFIX


func _capture(message: String, data: Array, session_id: int) -> bool:
	match message:
		"ultraversal:frame":
			var frame := UltraReplayRecorder.frame_from_live_message(data)
			if frame != null and dock != null and dock.has_method("add_live_frame"):
				dock.call("add_live_frame", frame)
			return true
		"ultraversal:hello":
			var session := get_session(session_id)
			if session != null and session.is_active():
				session.send_message("ultraversal:live", [true])
			return true
		"ultraversal:saved":
			if saved_callback.is_valid() and not data.is_empty():
				saved_callback.call(str(data[0]))
			return true
	return false


func _setup_session(session_id: int) -> void:
	get_session(session_id).started.connect(_on_session_started.bind(session_id))


func _on_session_started(session_id: int) -> void:
	get_session(session_id).send_message("ultraversal:live", [true])


## Sends [param message] with [param data] to every running game.
func broadcast(message: String, data: Array = []) -> void:
	for session: EditorDebuggerSession in get_sessions():
		if session.is_active():
			session.send_message(message, data)
