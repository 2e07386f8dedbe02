extends RefCounted
## What a replay timeline shows, computed from a replay without any UI: frame ↔ time ↔ pixel,
## the state as coloured spans, ability and input tracks, and markers for switches and errors.
##
## The editor's timeline dock and the in-game playback both draw from it, and the tests check it
## directly. It reads the debug keys the recorder writes into each frame:
## [codeblock]
## frame.player["state"]      the active state's name
## frame.player["abilities"]  the enabled abilities' names
## frame.game["actions"]      the input actions held
## frame.game["errors"]       the errors logged this frame
## frame.game["events"]       the game's events this frame (e.g. a respawn; optional)
## [/codeblock]
## A value of another type (from an odd file) is shown as its text, or skipped for a list of
## names (UltraReplayData).

const UltraReplay := preload("res://addons/ultraversal/replay/ultra_replay.gd")
const UltraReplayData := preload("res://addons/ultraversal/replay/ultra_replay_data.gd")
const UltraReplayFrame := preload("res://addons/ultraversal/replay/ultra_replay_frame.gd")
const UltraTimelineModel := preload("res://addons/ultraversal/replay/ultra_timeline_model.gd")

## Player debug key: the active state's name.
const STATE_KEY := "state"
## Player debug key: the enabled abilities' names.
const ABILITIES_KEY := "abilities"
## Game debug key: the held input actions' names.
const ACTIONS_KEY := "actions"
## Game debug key: the messages of the errors logged this frame.
const ERRORS_KEY := "errors"
## Game debug key: the game's events this frame (a respawn by an [UltraKillPlane], …).
const EVENTS_KEY := "events"
## Most characters of an error message kept on a marker.
const MESSAGE_CHARS := 2000


## A run of consecutive frames with the same value on one track: [member first] to [member last]
## inclusive.
class Span:
	extends RefCounted
	## The track's value over the span (a state, ability or action name).
	var label := ""
	## First frame of the span.
	var first := 0
	## Last frame of the span (inclusive).
	var last := 0

	func _init(p_label: String, p_first: int, p_last: int) -> void:
		label = p_label
		first = p_first
		last = p_last

	## Frames in the span.
	func length() -> int:
		return last - first + 1


## A point of interest on the timeline.
class Marker:
	extends RefCounted
	## What happened: [code]"switch"[/code], [code]"error"[/code] or [code]"event"[/code].
	var kind := ""
	## The frame it happened on.
	var frame := 0
	## A line describing it (the new state, the error message).
	var text := ""

	func _init(p_kind: String, p_frame: int, p_text: String) -> void:
		kind = p_kind
		frame = p_frame
		text = p_text


## Frames in the replay.
var frame_count := 0
## Frames per second.
var frame_rate := 60.0
## The state track: one span per stay in a state.
var state_spans: Array[Span] = []
## Ability name → the spans it was enabled.
var ability_spans: Dictionary[String, Array] = {}
## Action name → the spans it was held.
var action_spans: Dictionary[String, Array] = {}
## Switches, errors and events, in frame order.
var markers: Array[Marker] = []


## Builds the model of [param replay].
static func from_replay(replay: UltraReplay) -> UltraTimelineModel:
	var model := UltraTimelineModel.new()
	model.frame_rate = replay.frame_rate
	model.frame_count = replay.frame_count()
	var open_abilities: Dictionary[String, Span] = {}
	var open_actions: Dictionary[String, Span] = {}
	var previous_state := ""
	for i in model.frame_count:
		var frame := replay.get_frame(i)
		if frame == null:
			frame = UltraReplayFrame.new()  # undecodable: an empty frame on the timeline
		var state := UltraReplayData.text(frame.player.get(STATE_KEY))
		if i == 0 or state != previous_state:
			model.state_spans.append(Span.new(state, i, i))
			if i > 0:
				model.markers.append(Marker.new("switch", i, "%s → %s" % [previous_state, state]))
		else:
			model.state_spans[-1].last = i
		previous_state = state
		_extend(
			model.ability_spans,
			open_abilities,
			UltraReplayData.names(frame.player.get(ABILITIES_KEY)),
			i
		)
		_extend(
			model.action_spans, open_actions, UltraReplayData.names(frame.game.get(ACTIONS_KEY)), i
		)
		for message in UltraReplayData.names(frame.game.get(ERRORS_KEY), MESSAGE_CHARS):
			model.markers.append(Marker.new("error", i, message))
		for message in UltraReplayData.names(frame.game.get(EVENTS_KEY), MESSAGE_CHARS):
			model.markers.append(Marker.new("event", i, message))
	return model


## The replay's length in seconds.
func duration() -> float:
	return frame_count / frame_rate if frame_rate > 0.0 else 0.0


## The time of [param frame], in seconds from the start.
func frame_to_time(frame: int) -> float:
	return frame / frame_rate if frame_rate > 0.0 else 0.0


## The frame shown at [param seconds] (the last frame that started by then), clamped to the replay.
func time_to_frame(seconds: float) -> int:
	if frame_count == 0 or not is_finite(seconds):
		return 0
	return clampi(floori(seconds * frame_rate + 1e-6), 0, frame_count - 1)


## The x of [param frame]'s left edge on a timeline [param width] pixels wide.
func frame_to_x(frame: int, width: float) -> float:
	return 0.0 if frame_count == 0 else frame * width / frame_count


## The frame under [param x] on a timeline [param width] pixels wide, clamped to the replay.
func x_to_frame(x: float, width: float) -> int:
	if frame_count == 0 or width <= 0.0 or not is_finite(x):
		return 0
	return clampi(floori(x / width * frame_count), 0, frame_count - 1)


## The state span holding [param frame], or [code]null[/code].
func state_span_at(frame: int) -> Span:
	for span in state_spans:
		if frame >= span.first and frame <= span.last:
			return span
	return null


## The markers of [param kind] ("" for all), in frame order.
func markers_of(kind: String = "") -> Array[Marker]:
	if kind.is_empty():
		return markers.duplicate()
	return markers.filter(func(marker: Marker) -> bool: return marker.kind == kind)


## The next marker after [param frame] (for "jump to next error"), or [code]null[/code].
func next_marker(frame: int, kind: String = "") -> Marker:
	for marker in markers_of(kind):
		if marker.frame > frame:
			return marker
	return null


## Extends or opens a span for every name present on [param frame], closing the others.
static func _extend(
	tracks: Dictionary[String, Array],
	open: Dictionary[String, Span],
	present: Array[String],
	frame: int
) -> void:
	for name_present in present:
		var span: Span = open.get(name_present)
		if span != null and span.last == frame - 1:
			span.last = frame
		else:
			span = Span.new(name_present, frame, frame)
			open[name_present] = span
			if not tracks.has(name_present):
				tracks[name_present] = []
			tracks[name_present].append(span)
