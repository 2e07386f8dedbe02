class_name CourseSoak
extends Node
## A soak run: the course played with seeded random input for a number of physics frames,
## watched every frame. The same seed gives the same run.
##
## Add it under the root (it adds the course), await [signal finished], read the figures
## ([method report]). Every physics frame, at its very end, it checks the player: a NaN in the
## body, its velocity or any bone's pose; how long it stays below the kill plane. It counts the
## engine and script errors, the falls (the kill plane's respawns) and the states entered (their
## list is read from the player, not written here), and samples the node count, the object
## counts and the static memory every [member sample_seconds] of game time.
## [codeblock]
## var soak := CourseSoak.new(1234, 36000)
## get_tree().root.add_child(soak)
## await soak.finished
## print("\n".join(soak.report()))
## [/codeblock]

## Emitted once the last frame ran.
signal finished

const COURSE := "res://scenes/levels/course.tscn"
## The actions the random input presses (the debug keys would freeze or slow the game).
const MOVES: Array[Array] = [
	[],
	[&"move_forward"],
	[&"move_forward"],
	[&"move_forward"],
	[&"move_back"],
	[&"move_left"],
	[&"move_right"],
	[&"move_forward", &"move_left"],
	[&"move_forward", &"move_right"],
]
## Each extra action and the chance a stretch of input holds it.
const EXTRAS := {
	&"run": 0.5,
	&"jump": 0.2,
	&"crouch": 0.15,
	&"slide": 0.1,
	&"roll": 0.08,
	&"look_left": 0.15,
	&"look_right": 0.15,
	&"look_up": 0.03,
	&"look_down": 0.03,
}
## The chance a stretch starts with R (back on the parkour line's start).
const RESTART_CHANCE := 0.03
## How many stretches after R go along the line (forward, with jumps, rolls and runs).
const AFTER_RESTART := 6
## The chance an extra action held in one stretch is held in the next one too (a crouch held
## over a double tap forward rolls).
const KEEP_CHANCE := 0.6
## The chance a stretch is short (a tap), and the lengths of short and long stretches, frames.
const SHORT_CHANCE := 0.35
const SHORT_STRETCH := Vector2i(3, 14)
const LONG_STRETCH := Vector2i(15, 90)
## How many error messages are kept.
const MAX_MESSAGES := 10
## How many frames below the kill plane count as "a moment".
const MOMENT_FRAMES := 2

## The seed of the random input.
var seed_value := 0
## How many physics frames the soak runs.
var frames := 0
## Game seconds between two samples of the counts and the memory.
var sample_seconds := 60.0
## Print a progress line at every sample.
var verbose := false
## The player's replay recorder keeps this many frames (−1: as the scene says; 0: recording off).
var recorder_capacity := -1

## The course.
var course: Node3D
## The player.
var player: ParkourPlayer
## The course's kill plane.
var kill_plane: UltraKillPlane
## Frames run so far.
var frame := 0
## Engine and script errors logged (the first ones' messages are in [member error_messages]).
var error_count := 0
## The first [constant MAX_MESSAGES] error messages.
var error_messages: PackedStringArray = []
## Frames on which the body, its velocity or a bone held a NaN or an infinity.
var nan_frames := 0
## The first frame with a NaN (−1: none).
var first_nan_frame := -1
## The most frames in a row the body spent below the kill plane.
var longest_below := 0
## State name → how many times it was entered.
var visited: Dictionary[String, int] = {}
## Every state of the player (read from its StateMachine).
var all_states: PackedStringArray = []
## Samples: [code]{"frame", "seconds", "nodes", "objects", "resources", "orphans",
## "static_mb"}[/code], the first at frame 0.
var samples: Array[Dictionary] = []
## A checksum of the run (states entered, position every second): equal for equal runs.
var run_hash := 0

var _rng := RandomNumberGenerator.new()
var _held: Array[StringName] = []
var _stretch_left := 0
var _below := 0
var _after_restart := 0
var _skeleton: Skeleton3D
var _logger: ErrorCounter
var _server: UltraComponent.StateMachineScript


## Counts the engine errors logged while installed (and keeps the first messages).
class ErrorCounter:
	extends Logger
	var count := 0
	var messages: PackedStringArray = []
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
		if error_type == ERROR_TYPE_WARNING:
			return
		_mutex.lock()
		count += 1
		if messages.size() < MAX_MESSAGES:
			var text := rationale if not rationale.is_empty() else code
			messages.append("%s (%s:%d %s)" % [text, file.get_file(), line, function])
		_mutex.unlock()


func _init(p_seed: int = 1, p_frames: int = 600) -> void:
	seed_value = p_seed
	frames = p_frames
	name = "CourseSoak"


func _ready() -> void:
	process_physics_priority = (1 << 31) - 2
	_rng.seed = seed_value
	_logger = ErrorCounter.new()
	OS.add_logger(_logger)
	course = (load(COURSE) as PackedScene).instantiate() as Node3D
	player = course.get_node("Player") as ParkourPlayer
	kill_plane = course.get(&"kill_plane") as UltraKillPlane
	add_child(course)
	_skeleton = player.player_model.skeleton
	var recorder := player.get_node_or_null(^"ReplayRecorder") as UltraReplayRecorder
	if recorder != null and recorder_capacity >= 0:
		recorder.recording = recorder_capacity > 0
		recorder.capacity = recorder_capacity
	_server = get_node(^"/root/StateMachine") as UltraComponent.StateMachineScript
	_server.state_switched.connect(_on_state_switched)
	for state in _server.get_states(player):
		all_states.append(String(state.name))
	var first := _server.get_current_state(player)
	if first != null:
		_count_state(String(first.name))
	_sample()


func _exit_tree() -> void:
	_release_all()
	if _server != null and _server.state_switched.is_connected(_on_state_switched):
		_server.state_switched.disconnect(_on_state_switched)
	if _logger != null:
		OS.remove_logger(_logger)


func _physics_process(_delta: float) -> void:
	if frame >= frames:
		return
	frame += 1
	_check_body()
	if frame % Engine.physics_ticks_per_second == 0:
		var at := player.global_position
		run_hash = hash(
			[run_hash, snappedf(at.x, 1e-3), snappedf(at.y, 1e-3), snappedf(at.z, 1e-3)]
		)
	if frame % roundi(sample_seconds * Engine.physics_ticks_per_second) == 0:
		_sample()
	if frame >= frames:
		if samples.back()["frame"] != frame:
			_sample()
		error_count = _logger.count
		error_messages = _logger.messages
		_release_all()
		finished.emit()
		return
	_next_input()


## The states never entered.
func unvisited() -> PackedStringArray:
	var missing := PackedStringArray()
	for state_name in all_states:
		if not visited.has(state_name):
			missing.append(state_name)
	return missing


## How many times the player fell below the kill plane and was put back.
func falls() -> int:
	return 0 if kill_plane == null else kill_plane.respawn_count


## The sample taken at or after [param seconds] of game time (the last one if none).
func sample_at(seconds: float) -> Dictionary:
	for sample in samples:
		if sample["seconds"] >= seconds - 1e-6:
			return sample
	return samples.back()


## The figures, one line each.
func report() -> PackedStringArray:
	var lines := PackedStringArray()
	var first: Dictionary = samples.front()
	var last: Dictionary = samples.back()
	lines.append(
		(
			"soak: seed %d, %d frames (%.0f s of game time)"
			% [seed_value, frame, frame / float(Engine.physics_ticks_per_second)]
		)
	)
	lines.append("soak: errors %d%s" % [error_count, _listed(error_messages)])
	lines.append("soak: NaN frames %d (first %d)" % [nan_frames, first_nan_frame])
	lines.append(
		(
			"soak: falls %d (kill plane at y %.1f), longest below it %d frames"
			% [falls(), kill_plane.global_position.y, longest_below]
		)
	)
	for sample in samples:
		lines.append(
			(
				"soak: t %4.0f s  nodes %d  objects %d  resources %d  orphans %d  static %.2f MB"
				% [
					sample["seconds"],
					sample["nodes"],
					sample["objects"],
					sample["resources"],
					sample["orphans"],
					sample["static_mb"]
				]
			)
		)
	lines.append(
		(
			"soak: memory %.2f MB at the start, %.2f MB at %.0f s, %.2f MB at the end"
			% [
				first["static_mb"],
				sample_at(60.0)["static_mb"],
				sample_at(60.0)["seconds"],
				last["static_mb"]
			]
		)
	)
	var names := PackedStringArray()
	for state_name in all_states:
		names.append("%s %d" % [state_name, visited.get(state_name, 0)])
	lines.append(
		(
			"soak: states visited %d of %d: %s"
			% [all_states.size() - unvisited().size(), all_states.size(), ", ".join(names)]
		)
	)
	lines.append("soak: run hash %d" % run_hash)
	return lines


func _check_body() -> void:
	var finite := player.global_position.is_finite() and player.velocity.is_finite()
	for i in _skeleton.get_bone_count():
		var pose := _skeleton.get_bone_pose(i)
		if not (
			pose.origin.is_finite()
			and pose.basis.x.is_finite()
			and pose.basis.y.is_finite()
			and pose.basis.z.is_finite()
		):
			finite = false
			break
	if not finite:
		nan_frames += 1
		if first_nan_frame < 0:
			first_nan_frame = frame
	if player.global_position.y < kill_plane.global_position.y:
		_below += 1
		longest_below = maxi(longest_below, _below)
	else:
		_below = 0


func _next_input() -> void:
	_stretch_left -= 1
	if _stretch_left > 0:
		return
	var lengths := SHORT_STRETCH if _rng.randf() < SHORT_CHANCE else LONG_STRETCH
	_stretch_left = _rng.randi_range(lengths.x, lengths.y)
	var wanted: Array[StringName] = []
	for action: StringName in MOVES[_rng.randi_range(0, MOVES.size() - 1)]:
		wanted.append(action)
	for action: StringName in EXTRAS:
		var keep := _held.has(action) and _rng.randf() < KEEP_CHANCE
		if keep or _rng.randf() < (EXTRAS[action] as float):
			wanted.append(action)
	if _after_restart > 0:
		# Back on the line's start: along the line (off the tower, at the box) for a while.
		_after_restart -= 1
		wanted = [&"move_forward"]
		for action: StringName in [&"jump", &"roll", &"run"]:
			if _rng.randf() < 0.4:
				wanted.append(action)
	if _rng.randf() < RESTART_CHANCE:
		wanted.append(&"restart_run")
		_after_restart = AFTER_RESTART
	for action in _held:
		if not wanted.has(action):
			Input.action_release(action)
	for action in wanted:
		if not _held.has(action):
			Input.action_press(action)
	_held = wanted


func _release_all() -> void:
	for action in _held:
		Input.action_release(action)
	_held.clear()


func _sample() -> void:
	(
		samples
		. append(
			{
				"frame": frame,
				"seconds": frame / float(Engine.physics_ticks_per_second),
				"nodes": int(Performance.get_monitor(Performance.OBJECT_NODE_COUNT)),
				"objects": int(Performance.get_monitor(Performance.OBJECT_COUNT)),
				"resources": int(Performance.get_monitor(Performance.OBJECT_RESOURCE_COUNT)),
				"orphans": int(Performance.get_monitor(Performance.OBJECT_ORPHAN_NODE_COUNT)),
				"static_mb": Performance.get_monitor(Performance.MEMORY_STATIC) / 1048576.0,
			}
		)
	)
	if verbose:
		var sample := samples.back() as Dictionary
		print(
			(
				"soak: t %.0f s, %d falls, %d states of %d, nodes %d, objects %d, static %.2f MB"
				% [
					sample["seconds"],
					falls(),
					all_states.size() - unvisited().size(),
					all_states.size(),
					sample["nodes"],
					sample["objects"],
					sample["static_mb"]
				]
			)
		)


func _count_state(state_name: String) -> void:
	visited[state_name] = visited.get(state_name, 0) + 1
	run_hash = hash([run_hash, state_name, frame])


func _on_state_switched(entity: Node, switch: UltraStateSwitch) -> void:
	if entity == player:
		_count_state(String(switch.to_state.name))


static func _listed(messages: PackedStringArray) -> String:
	return "" if messages.is_empty() else ": " + " | ".join(messages)
