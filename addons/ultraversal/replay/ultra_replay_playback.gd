@tool
@icon("res://addons/ultraversal/icons/replay.svg")
class_name UltraReplayPlayback
extends Node
## Plays a replay back on an [UltraReplayPlayer]: one frame per physics frame, pause, seek, step.
##
## At the end it pauses and seeks back to the first frame [2.6.2]. It runs while the game is
## paused ([constant Node.PROCESS_MODE_ALWAYS]), so the live scene can be frozen underneath.

## Emitted whenever a frame is shown (playing, seeking or stepping).
signal frame_shown(index: int, frame: UltraReplayFrame)
## Emitted when playback reached the last frame (it pauses and returns to the first).
signal finished

const UltraReplay := preload("res://addons/ultraversal/replay/ultra_replay.gd")
const UltraReplayFrame := preload("res://addons/ultraversal/replay/ultra_replay_frame.gd")

## The model the frames are shown on.
@export var player: UltraReplayPlayer:
	set(value):
		player = value
		update_configuration_warnings()

## The replay played.
var replay: UltraReplay:
	set(value):
		replay = value
		current_frame = 0
		playing = false
		_show()
## Whether frames advance by themselves.
var playing := false
## The frame shown.
var current_frame := 0


func _get_configuration_warnings() -> PackedStringArray:
	var warnings := PackedStringArray()
	if player == null:
		warnings.append("Set Player: the UltraReplayPlayer the frames are shown on.")
	return warnings


func _ready() -> void:
	if Engine.is_editor_hint():
		return
	process_mode = Node.PROCESS_MODE_ALWAYS


func _physics_process(_delta: float) -> void:
	if Engine.is_editor_hint():
		return
	if playing:
		advance()


## Frames in the replay.
func frame_count() -> int:
	return 0 if replay == null else replay.frame_count()


## The time of the frame shown, in seconds.
func current_time() -> float:
	return 0.0 if replay == null else current_frame / replay.frame_rate


## Starts playing (from the frame shown).
func play() -> void:
	playing = frame_count() > 0


## Stops at the frame shown.
func pause() -> void:
	playing = false


## Plays if paused, pauses if playing.
func toggle() -> void:
	if playing:
		pause()
	else:
		play()


## Shows the next frame; at the end pauses, returns to the first and emits [signal finished].
## Returns [code]false[/code] at the end.
func advance() -> bool:
	if current_frame + 1 >= frame_count():
		playing = false
		seek(0)
		finished.emit()
		return false
	current_frame += 1
	_show()
	return true


## Shows frame [param index] (clamped to the replay).
func seek(index: int) -> void:
	current_frame = clampi(index, 0, maxi(frame_count() - 1, 0))
	_show()


## Shows the frame at [param seconds].
func seek_time(seconds: float) -> void:
	if replay != null and is_finite(seconds):
		seek(floori(seconds * replay.frame_rate + 1e-6))


## Pauses and moves [param frames] frames (negative: back).
func step(frames: int = 1) -> void:
	playing = false
	seek(current_frame + frames)


## The frame shown, or [code]null[/code].
func get_current_frame() -> UltraReplayFrame:
	return null if replay == null else replay.get_frame(current_frame)


func _show() -> void:
	var shown := get_current_frame()
	if shown == null:
		return
	if player != null:
		player.bone_names = replay.bone_names
		player.show_frame(shown)
	frame_shown.emit(current_frame, shown)
