class_name CourseSoak
extends Node
## A soak run: the course played with seeded random input for a number of physics frames,
## watched every frame. The same seed gives the same run.
##
## The input is random stretches of held actions, now and then R (back on the parkour line's
## start, then along the line for a while) or a visit to a feature: the player goes to the next
## spawn point of the climbing section (or a step of the test course; each in turn, in a random
## order, as a player walking there) and plays like a climber for a while — still random, but
## biased by the situation: on the ground mostly forward with a jump when a wall is close in
## front (at an edge: walking or jumping off), in the air a new jump press when a wall comes
## within reach (a wall jump), on a ledge W held (climb), A or D (shimmy), crouch or S + Space
## (drop) or Space alone (a wall jump off a wall clung to), falling fast onto the floor a roll; a
## new state ends the stretch (the player reacts).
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
## The climbing section's node in the course (every spawn point of it is a feature the player
## seeks out) and the test course's features that are stepped onto (spawn names starting so).
const CLIMBING_SECTION := ^"ParkourClimbing"
const STEP_FEATURES: Array[String] = ["Step", "Staircase"]
## The chance a stretch sends the player to the next feature (done once the player stands or
## walks, Default or Moving, without crouch; the soak starts with one).
const CLIMB_CHANCE := 0.07
## How long the climber plays after going there, seconds.
const CLIMB_SECONDS := Vector2(4.0, 10.0)
## How far the climber's arrival is shifted sideways from the spawn point, metres, and turned
## from its facing, radians.
const CLIMB_SHIFT := 0.4
const CLIMB_TURN := 0.3
## The climber on a ledge (Hanging, Clinging): each choice of held actions and its weight.
const LEDGE_CHOICES: Array[Array] = [
	[[&"move_forward"], 5.0],
	[[&"move_forward", &"jump"], 1.0],
	[[&"move_left"], 2.0],
	[[&"move_right"], 2.0],
	[[&"crouch"], 1.0],
	[[&"move_back", &"jump"], 1.0],
	[[&"jump"], 2.0],
	[[], 1.0],
]
## How far in front a wall counts as close for the climber's jump on the ground and in the air
## (about the wall jump's reach), metres, and the height of that ray above the feet.
const WALL_NEAR_GROUND := 1.6
const WALL_NEAR_AIR := 0.7
const WALL_RAY_HEIGHT := 1.1
## Where the climber looks for a drop in front (a tower's edge), metres ahead, and how deep it
## must be, metres below the feet.
const DROP_AHEAD := 1.0
const DROP_DEPTH := 1.5
## A climber falling faster than this, m/s, with the floor this close below, metres, presses
## roll (a roll out of the landing).
const ROLL_FALL_SPEED := 6.0
const ROLL_HEIGHT := 1.5
## The chance per frame that a climber in the air reacts to a wall within reach (a new stretch,
## which presses jump more often than not).
const WALL_REACT_CHANCE := 0.25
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
## Physics frames of the climber left (0: the plain random input).
var _climbing := 0
var _climb_pending := true
var _climb_spawns: Array[Marker3D] = []
## The spawn points' indices not visited yet in this round of them.
var _climb_bag: Array[int] = []
## How many of the spawn points are the climbing section's, and whether the first round of them
## is still to come (the climbing section's features only).
var _climbing_features := 0
var _first_round := true
var _stretch_state: UltraState
var _wall_query := PhysicsRayQueryParameters3D.new()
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
	course.set(&"best_run_path", "")  # no best-run file read or written by the soak
	player = course.get_node("Player") as ParkourPlayer
	kill_plane = course.get(&"kill_plane") as UltraKillPlane
	add_child(course)
	_skeleton = player.player_model.skeleton
	var climbing := course.get_node_or_null(CLIMBING_SECTION) as CourseSection
	if climbing != null:
		for spawn_name in climbing.spawn_names():
			_climb_spawns.append(climbing.get_node("Spawns/" + spawn_name) as Marker3D)
	_climbing_features = _climb_spawns.size()
	var test_course := course.get(&"course") as CourseSection
	if test_course != null:
		for spawn_name in test_course.spawn_names():
			for prefix in STEP_FEATURES:
				if spawn_name.begins_with(prefix):
					_climb_spawns.append(test_course.get_node("Spawns/" + spawn_name) as Marker3D)
	_climb_pending = not _climb_spawns.is_empty()
	_wall_query.exclude = [player.get_rid()]
	_wall_query.collision_mask = player.solid_ground_mask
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
	var state := _server.get_current_state(player)
	if _climbing > 0:
		_climbing -= 1
		if _reacts(state):
			_stretch_left = 0
	_stretch_left -= 1
	if _stretch_left > 0:
		return
	var wanted: Array[StringName] = []
	var upright := state is ParkourDefault or state is ParkourMoving
	if _climb_pending and upright and not _held.has(&"crouch"):
		_climb_pending = false
		_go_climbing()
		state = _server.get_current_state(player)
	if _climbing > 0:
		wanted = _climber_input(state)
	else:
		wanted = _random_input()
	_stretch_state = state
	for action in _held:
		if not wanted.has(action):
			Input.action_release(action)
	for action in wanted:
		if not _held.has(action):
			Input.action_press(action)
	_held = wanted


## The plain random input of one stretch (and its length in [member _stretch_left]).
func _random_input() -> Array[StringName]:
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
	elif _rng.randf() < CLIMB_CHANCE and not _climb_spawns.is_empty():
		_climb_pending = true
	if _rng.randf() < RESTART_CHANCE and not _climb_pending:
		wanted.append(&"restart_run")
		_after_restart = AFTER_RESTART
	return wanted


## The climber's input of one stretch, by the situation (and its length in
## [member _stretch_left]). Jump is never held over two stretches: each one is a new press.
func _climber_input(state: UltraState) -> Array[StringName]:
	var wanted: Array[StringName] = []
	var jump_free := not _held.has(&"jump")
	if state is ParkourHanging or state is ParkourClinging:
		_stretch_left = _rng.randi_range(6, 40)
		var total := 0.0
		for choice: Array in LEDGE_CHOICES:
			total += choice[1] as float
		var pick := _rng.randf() * total
		for choice: Array in LEDGE_CHOICES:
			pick -= choice[1] as float
			if pick <= 0.0:
				for action: StringName in choice[0]:
					if action != &"jump" or jump_free:
						wanted.append(action)
				break
	elif state is ParkourAirState:
		_stretch_left = _rng.randi_range(2, 8)
		wanted.append(&"move_forward")
		if jump_free and _wall_ahead(WALL_NEAR_AIR) and _rng.randf() < 0.7:
			wanted.append(&"jump")
		elif player.velocity.y < -ROLL_FALL_SPEED and _floor_below(ROLL_HEIGHT):
			# Falling fast onto the floor: a roll out of the landing, more often than not.
			if not _held.has(&"roll") and _rng.randf() < 0.6:
				wanted.append(&"roll")
		elif _rng.randf() < 0.15:
			wanted.append(&"move_left" if _rng.randf() < 0.5 else &"move_right")
	elif state is ParkourLedgeState:
		# Catching, recovering, climbing: the moves held go on.
		_stretch_left = _rng.randi_range(3, 12)
		for action in _held:
			if action != &"jump":
				wanted.append(action)
	elif _drop_ahead():
		# At an edge (a tower's): walk off it or jump off, towards what is beyond.
		_stretch_left = _rng.randi_range(10, 40)
		if _rng.randf() < 0.9:
			wanted.append(&"move_forward")
		if jump_free and _rng.randf() < 0.3:
			wanted.append(&"jump")
	else:
		_stretch_left = _rng.randi_range(4, 30)
		if _rng.randf() < 0.8:
			wanted.append(&"move_forward")
		else:
			for action: StringName in MOVES[_rng.randi_range(0, MOVES.size() - 1)]:
				wanted.append(action)
		if _rng.randf() < 0.25:
			wanted.append(&"run")
		var jump_chance := 0.5 if _wall_ahead(WALL_NEAR_GROUND) else 0.08
		if jump_free and _rng.randf() < jump_chance:
			wanted.append(&"jump")
			_stretch_left = _rng.randi_range(2, 10)
		if _rng.randf() < 0.12:
			# A small turn (a tap: a few degrees to some 30°).
			wanted.append(&"look_left" if _rng.randf() < 0.5 else &"look_right")
			_stretch_left = _rng.randi_range(2, 10)
		if _rng.randf() < 0.04:
			wanted.append(&"crouch")
	return wanted


## Whether the climber reacts now: the state changed since the stretch started, or it is in
## the air with a wall within reach and jump up (by chance, [constant WALL_REACT_CHANCE]).
func _reacts(state: UltraState) -> bool:
	if state != _stretch_state:
		return true
	return (
		state is ParkourAirState
		and not _held.has(&"jump")
		and _wall_ahead(WALL_NEAR_AIR)
		and _rng.randf() < WALL_REACT_CHANCE
	)


## Puts the player on the climbing section's next spawn point (each one in turn, in a random
## order: a player trying every feature; shifted and turned a little),
## still, facing the feature, and starts the climber.
func _go_climbing() -> void:
	if _climb_bag.is_empty():
		# Every spawn point once, in a random order (Fisher–Yates with the soak's generator).
		# The first round: the climbing section's features only (the first in the list).
		var count := _climbing_features if _first_round else _climb_spawns.size()
		_first_round = false
		for i in count:
			_climb_bag.append(i)
		for i in range(_climb_bag.size() - 1, 0, -1):
			var j := _rng.randi_range(0, i)
			var kept := _climb_bag[i]
			_climb_bag[i] = _climb_bag[j]
			_climb_bag[j] = kept
	var spawn := _climb_spawns[_climb_bag.pop_back()]
	var yaw := spawn.global_rotation.y + _rng.randf_range(-CLIMB_TURN, CLIMB_TURN)
	var side := spawn.global_basis.x * _rng.randf_range(-CLIMB_SHIFT, CLIMB_SHIFT)
	var at := spawn.global_position + side
	player.global_position = at
	player.previous_position = at
	player.velocity = Vector3.ZERO
	player.previous_velocity = Vector3.ZERO
	player.look_angle = Vector2(yaw, 0.0)
	player.body_y_rotation = yaw
	var seconds := _rng.randf_range(CLIMB_SECONDS.x, CLIMB_SECONDS.y)
	_climbing = roundi(seconds * Engine.physics_ticks_per_second)
	run_hash = hash([run_hash, String(spawn.name), frame])


## Whether the floor drops away in front of the player: nothing under a point
## [constant DROP_AHEAD] metres ahead down to [constant DROP_DEPTH] below the feet.
func _drop_ahead() -> bool:
	var ahead := player.global_position + player.direction_vector * DROP_AHEAD
	_wall_query.from = ahead + Vector3.UP * 0.5
	_wall_query.to = ahead + Vector3.DOWN * DROP_DEPTH
	return player.get_world_3d().direct_space_state.intersect_ray(_wall_query).is_empty()


## Whether there is a floor within [param depth] metres below the player's feet.
func _floor_below(depth: float) -> bool:
	_wall_query.from = player.global_position + Vector3.UP * 0.1
	_wall_query.to = player.global_position + Vector3.DOWN * depth
	return not player.get_world_3d().direct_space_state.intersect_ray(_wall_query).is_empty()


## Whether a wall is within [param length] metres in front of the player at chest height.
func _wall_ahead(length: float) -> bool:
	var from := player.global_position + Vector3.UP * WALL_RAY_HEIGHT
	_wall_query.from = from
	_wall_query.to = from + player.direction_vector * length
	return not player.get_world_3d().direct_space_state.intersect_ray(_wall_query).is_empty()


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
