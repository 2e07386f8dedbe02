extends Node3D
## The playable course: the test course and the parkour line, with the parkour player on it.
##
## The player starts at the spawn point [member start_spawn] of the course, or on the parkour
## line's start marker [member run_start] when it is [constant RUN_START]. The parkour line needs
## every move in order: roll off the 6 m tower, vault onto the box and over the thin wall
## ([ParkourLine]), slide under the bar, slide down the ice and the concrete ramp and crawl
## through the vent (the slide-and-crawl section), then cling to the 1.6 m wall and top out, hang
## from the overhang and muscle up, and wall-jump up the shaft (the climbing section,
## [code]parkour_climbing.gd[/code]) to the finish on its top. The run time (from leaving the
## start or the first input to the finish trigger) shows on the HUD; [code]R[/code]
## ([constant RESTART_RUN]) puts the player back on the start. A fall below the
## [member kill_plane] puts the player back on the spawn or, once on the line, on its start, and
## a run in progress starts over (a fall never counts as a finish).
## [br][br]The best run is kept ([member best_run_path], a replay of the model only, BestRun) and
## the next attempt races its ghost: a translucent mannequin ([UltraReplayGhost]) posed as the
## best run was at the same run time; [code]G[/code] ([constant TOGGLE_GHOST]) shows or hides
## it. At each checkpoint along the line (the Area3D children of [member checkpoint_root]) the
## HUD shows the split against the best run: ahead or behind. A faster finish replaces the best
## run. A missing or damaged best-run file gives no ghost and a warning
## ([member best_run_warning]), never an error.
## [br][br][code]K[/code] ([constant SWAP_CHARACTER], [method swap_character]) swaps the player
## for the second character's ([member second_player_scene]: a skinned character of Godot's
## humanoid convention, made with the project's own player maker) at the same place, looking the
## same way, and back (a run in progress is called off). The best run and its ghost are the
## first player's: the second character races the clock only (no ghost, its finishes are not
## kept).
## [br][method tour_steps] is the scripted input that `make play` runs on a machine without a
## display (and the course test plays for a minute): a look at the options menu (Esc), a drop,
## a run, a skid, a crouch, a jump, a turn and a walk into a wall, then the parkour line
## ([method parkour_run_steps]) and the start of a second attempt racing the first one's ghost
## ([method ghost_race_steps]), with README pictures.

## Emitted when the player enters the finish trigger during a run; [param seconds] of run time.
signal run_finished(seconds: float)
## Emitted when the player passes checkpoint [param index] during a run, at [param seconds] of
## run time; [param split] is that minus the best run's time there (negative: ahead; NAN
## without a best run).
signal checkpoint_passed(index: int, seconds: float, split: float)
## Emitted when a finished run became the best run (and was saved).
signal best_run_replaced(seconds: float)

## Where a run is: not on the line, waiting on the start, timed, done.
enum RunPhase { IDLE, READY, RUNNING, FINISHED }

## The spawn name that means the parkour line's start marker.
const RUN_START := "RunStart"
## The action that puts the player back on the start marker (registered by the course: R).
const RESTART_RUN := &"restart_run"
## The climbing section's script (its shaft's scripted climb is the run's last part).
const CLIMBING := preload("res://scenes/levels/parkour_climbing.gd")
## The action that shows or hides the best run's ghost (registered by the course: G).
const TOGGLE_GHOST := &"toggle_ghost"
## The action that swaps the player for the second character and back (registered by the
## course: K).
const SWAP_CHARACTER := &"swap_character"
## The best run's file and what it holds.
const BestRun := preload("res://scenes/levels/best_run.gd")
const UltraReplay := preload("res://addons/ultraversal/replay/ultra_replay.gd")
const UltraReplayFrame := preload("res://addons/ultraversal/replay/ultra_replay_frame.gd")

## The course's spawn point the player starts at (see the course's Spawns node), or
## [constant RUN_START].
@export var start_spawn := "Drop3"
## The player (the course places it on [member start_spawn]).
@export var player: ParkourPlayer
## The course geometry.
@export var course: Node3D
## The kill plane under the course (its checkpoint is the line's start once the player was there).
@export var kill_plane: UltraKillPlane

@export_group("Parkour line")
## The start marker of the parkour line (its −Z looks along the line).
@export var run_start: Marker3D
## The area around the start marker: the timer starts when the player leaves it.
@export var start_area: Area3D
## The finish trigger: entering it stops the timer.
@export var finish_area: Area3D
## The HUD label that shows the run time.
@export var run_label: Label
## The slide-and-crawl section (the course adds a kerb at the end of its ice run-out).
@export var slide_section: Node3D

@export_group("Best run and ghost")
## Where the best run is kept between sessions (a replay file; see BestRun). Empty: the best run
## is kept for this session only (no file read or written; the tests and the tour do this).
@export var best_run_path := "user://ultraversal_best_run.uvreplay"
## The model the best run's ghost wears (none: no ghost, the splits still show).
@export var ghost_model: PackedScene
## Whether the ghost shows (the [constant TOGGLE_GHOST] key flips it).
@export var ghost_enabled := true
## The checkpoints along the line: its Area3D children, in the order a run passes them.
@export var checkpoint_root: Node3D
## The HUD label that shows the split at the last checkpoint.
@export var split_label: Label

@export_group("Second character")
## The player scene [constant SWAP_CHARACTER] swaps in for the course's player (none: no swap).
@export var second_player_scene: PackedScene

## The run's time so far (or its final time once finished), seconds of physics time.
var run_time := 0.0
## Where the run is.
var run_phase := RunPhase.IDLE
## The best run so far ([code]null[/code] before the first finish).
var best_run: BestRun
## Why there is no best run ("" when there is one): a missing or damaged file.
var best_run_warning := ""
## The best run's ghost ([code]null[/code] without [member ghost_model]).
var ghost: UltraReplayGhost
## The run timer's time at each checkpoint of the run in progress (NAN: not passed yet).
var splits := PackedFloat64Array()
## Whether the second character ([member second_player_scene]) is the player now.
var second_character_on := false

# The run in progress, model-only (what becomes the best run), and the recorder it comes from.
var _run: BestRun
var _recorder: UltraReplayRecorder
var _checkpoints: Array[Area3D] = []
# The course's own player scene (what [method swap_character] swaps back to).
var _first_player_scene: PackedScene


func _ready() -> void:
	UltraInputActions.ensure_registered()
	UltraInputActions.ensure_key_actions(
		{RESTART_RUN: KEY_R, TOGGLE_GHOST: KEY_G, SWAP_CHARACTER: KEY_K}
	)
	if slide_section != null:
		# A slide off the ice ramp is far too fast to stop on the flat: a kerb ends it (a ledge
		# ends a slide in Crouching).
		var kerb_at := slide_section.to_global(Vector3(4.0, 0.0, -13.5))
		CourseGeometry.step(self, 0.3, kerb_at, Vector2(2.5, 1.0)).name = "IceKerb"
	if start_area != null:
		start_area.body_entered.connect(_on_start_entered)
		start_area.body_exited.connect(_on_start_exited)
	if finish_area != null:
		finish_area.body_entered.connect(_on_finish_entered)
	if kill_plane != null:
		kill_plane.respawned.connect(_on_respawned)
	_set_up_checkpoints()
	if player == null:
		return
	if not player.scene_file_path.is_empty():
		_first_player_scene = load(player.scene_file_path) as PackedScene
	_set_up_ghost()
	if start_spawn == RUN_START:
		place_on_run_start()
	elif course != null and course.has_method(&"spawn_point"):
		var at: Vector3 = course.call(&"spawn_point", start_spawn)
		player.global_position = at
		player.previous_position = at
	_show_time()


func _physics_process(delta: float) -> void:
	if player == null:
		return
	if Input.is_action_just_pressed(TOGGLE_GHOST):
		toggle_ghost()
	if Input.is_action_just_pressed(SWAP_CHARACTER):
		swap_character()
	if Input.is_action_just_pressed(RESTART_RUN):
		place_on_run_start()
	elif run_phase == RunPhase.READY and player.movement.length() > 0.0:
		_begin_run()
	if run_phase == RunPhase.RUNNING:
		run_time += delta
		_show_time()
	_show_ghost()


## Puts the player still on the start marker, looking along the line, and resets the timer.
func place_on_run_start() -> void:
	if player == null or run_start == null:
		return
	var at := run_start.global_position
	var yaw := run_start.global_rotation.y
	player.global_position = at
	player.previous_position = at
	player.velocity = Vector3.ZERO
	player.look_angle = Vector2(yaw, 0.0)
	player.body_y_rotation = yaw
	if kill_plane != null:
		kill_plane.set_checkpoint(run_start)
	_ready_run()


## Swaps the player for the second character's ([member second_player_scene]), or back to the
## course's own player: the new one takes the old one's place, view, body turn and velocity, and
## the old one is freed. False, and nothing changed, without a second player scene or when it is
## not a [ParkourPlayer] (an error is reported).
func swap_character() -> bool:
	if player == null or second_player_scene == null:
		return false
	var scene := _first_player_scene if second_character_on else second_player_scene
	var next := scene.instantiate() if scene != null else null
	if not next is ParkourPlayer:
		if next != null:
			next.free()
		StateMachine.report_error(
			self, "course: %s is not a ParkourPlayer scene; no swap" % scene.resource_path
		)
		return false
	var old := player
	var swapped := next as ParkourPlayer
	swapped.name = old.name
	swapped.transform = old.transform
	var index := old.get_index()
	remove_child(old)
	add_child(swapped)
	move_child(swapped, index)
	swapped.previous_position = swapped.global_position
	swapped.velocity = old.velocity
	swapped.look_angle = old.look_angle
	swapped.body_y_rotation = old.body_y_rotation
	old.queue_free()
	player = swapped
	second_character_on = not second_character_on
	if run_phase == RunPhase.RUNNING:
		# A run in progress is off: its recording is one character's.
		run_phase = RunPhase.IDLE
		_run = null
		_show_time()
	_hook_recorder()
	_show_ghost()
	return true


## Races without a best-run file from now on: forgets the best run (the next finish becomes it)
## and keeps it for this session only (the tour calls it, so its pictures never depend on a
## file left by an earlier session).
func race_this_session_only() -> void:
	best_run_path = ""
	load_best_run()


## Shows or hides the best run's ghost ([constant TOGGLE_GHOST]).
func toggle_ghost() -> void:
	ghost_enabled = not ghost_enabled
	_show_ghost()


## Reads the best run from [member best_run_path] (the ghost then races it); false, with
## [member best_run_warning] and a warning, when it is missing or damaged (no ghost then), and
## false without a warning when the path is empty.
func load_best_run() -> bool:
	var problem: Array[String] = []
	best_run = null if best_run_path.is_empty() else BestRun.read(best_run_path, problem)
	best_run_warning = "" if problem.is_empty() else problem[0]
	if not best_run_warning.is_empty():
		push_warning("[ultraversal] course: %s; no ghost to race" % best_run_warning)
	if ghost != null:
		ghost.replay = null if best_run == null else best_run.replay
		ghost.start_time = 0.0 if best_run == null else best_run.start_time
	_show_ghost()
	return best_run != null


## The run time as the HUD shows it, e.g. [code]"Run 0:23.4"[/code].
static func format_run_time(seconds: float) -> String:
	var tenths := floori(seconds * 10.0)
	return "Run %d:%02d.%d" % [tenths / 600, (tenths / 10) % 60, tenths % 10]


## The scripted tour: steps of [code]tools/tour.gd[/code] ([code]wait[/code], [code]hold[/code],
## [code]shot[/code] with a README [code]picture[/code]).
func tour_steps() -> Array[Dictionary]:
	const IMAGES := "res://scenes/levels/images/"
	var steps: Array[Dictionary] = [
		# The pictures never depend on a best run left by an earlier session.
		{"call": "race_this_session_only"},
		{"wait": 29},
		{"hold": ["toggle_view"], "frames": 1},
		{"wait": 20},
		{"shot": "standing", "picture": IMAGES + "standing.jpg"},
		{"wait": 1},
		{"hold": ["pause"], "frames": 1},
		{"wait": 1},
		{"shot": "options", "picture": IMAGES + "options_menu.jpg"},
		{"hold": ["pause"], "frames": 1},
		{"wait": 1},
		{"hold": ["move_forward"], "frames": 62},
		{"shot": "falling", "picture": IMAGES + "falling.jpg"},
		{"hold": ["move_forward"], "frames": 30},
		{"hold": ["move_forward", "run"], "frames": 70},
		{"shot": "running", "picture": IMAGES + "running.jpg"},
		{"wait": 12},
		{"shot": "grinding", "picture": IMAGES + "grinding.jpg"},
		{"wait": 120},
		{"hold": ["crouch"], "frames": 40},
		{"shot": "crouching", "picture": IMAGES + "crouching.jpg"},
		{"wait": 30},
		{"hold": ["move_forward"], "frames": 30},
		{"hold": ["move_forward", "jump"], "frames": 1},
		{"hold": ["move_forward", "jump"], "frames": 14},
		{"shot": "jumping", "picture": IMAGES + "jumping.jpg"},
		{"hold": ["move_forward", "jump"], "frames": 14},
		{"hold": ["move_forward"], "frames": 36},
		{"hold": ["look_left"], "frames": 63},
		{"hold": ["move_forward", "run"], "frames": 200},
		{"shot": "wall"},
		{"wait": 30},
		{"hold": [String(RESTART_RUN)], "frames": 1},
	]
	steps.append_array(parkour_run_steps())
	steps.append_array(ghost_race_steps())
	return steps


## A second attempt at the line, racing the first one's ghost (steps of
## [code]tools/tour.gd[/code]): back on the start, the same drop and roll, then a stop, so the
## ghost walks on and vaults the box ahead.
func ghost_race_steps() -> Array[Dictionary]:
	const IMAGES := "res://scenes/levels/images/"
	return [
		{"wait": 30},
		{"hold": [String(RESTART_RUN)], "frames": 1},
		{"wait": 20},
		{"hold": ["move_forward"], "frames": 92},
		{"wait": 58},
		{"hold": ["roll"], "frames": 1},
		{"wait": 72},
		# Standing there, the view turned 25° left: the ghost walks on and vaults the box.
		{"hold": ["look_left"], "frames": 17},
		{"wait": 40},
		{"shot": "ghost", "picture": IMAGES + "ghost.jpg"},
		{"wait": 10},
	]


## The scripted run of the parkour line from the start marker to the finish (steps of
## [code]tools/tour.gd[/code]), with a screenshot of each move.
func parkour_run_steps() -> Array[Dictionary]:
	const IMAGES := "res://scenes/levels/images/"
	var steps: Array[Dictionary] = [
		{"wait": 20},
		{"hold": ["move_forward"], "frames": 92},
		{"wait": 58},
		{"hold": ["roll"], "frames": 1},
		{"wait": 20},
		{"shot": "rolling", "picture": IMAGES + "rolling.jpg"},
		{"wait": 52},
		{"hold": ["move_forward"], "frames": 50},
		{"hold": ["move_forward", "jump"], "frames": 1},
		{"hold": ["move_forward", "jump"], "frames": 8},
		{"shot": "vaulting", "picture": IMAGES + "vaulting.jpg"},
		{"hold": ["move_forward"], "frames": 115},
		{"hold": ["move_forward", "jump"], "frames": 1},
		{"hold": ["move_forward", "jump"], "frames": 28},
		{"hold": ["move_forward"], "frames": 62},
		{"hold": ["move_forward", "run"], "frames": 92},
		{"hold": ["move_forward", "run", "slide"], "frames": 1},
		{"hold": ["move_forward", "run"], "frames": 30},
		{"shot": "sliding", "picture": IMAGES + "sliding.jpg"},
		{"hold": ["move_forward", "run"], "frames": 40},
		{"hold": ["look_left"], "frames": 63},
		{"hold": ["move_left", "run"], "frames": 40},
		{"wait": 15},
		{"hold": ["move_forward", "run"], "frames": 150},
		{"hold": ["look_left"], "frames": 63},
		{"hold": ["move_forward", "run"], "frames": 50},
		{"hold": ["move_forward", "run", "slide"], "frames": 1},
		{"hold": ["move_forward", "run"], "frames": 30},
		{"shot": "ice", "picture": IMAGES + "sliding_on_ice.jpg"},
		{"wait": 40},
		{"hold": ["look_left"], "frames": 63},
		{"hold": ["move_left", "run"], "frames": 56},
		{"wait": 15},
		{"hold": ["move_forward", "run"], "frames": 150},
		{"hold": ["look_left"], "frames": 63},
		{"hold": ["move_forward", "run"], "frames": 50},
		{"hold": ["move_forward", "run", "slide"], "frames": 1},
		{"hold": ["move_forward", "run"], "frames": 30},
		{"shot": "concrete", "picture": IMAGES + "sliding_on_concrete.jpg"},
		{"wait": 90},
		{"hold": ["look_left"], "frames": 63},
		{"hold": ["move_left", "run"], "frames": 56},
		{"wait": 15},
		{"hold": ["move_forward", "run"], "frames": 75},
		{"wait": 30},
		# The crawl's picture at the vent's mouth: further in, its roof hides the body.
		{"hold": ["move_forward", "crouch"], "frames": 60},
		{"shot": "crawling", "picture": IMAGES + "crawling.jpg"},
		{"hold": ["move_forward", "crouch"], "frames": 340},
	]
	steps.append_array(climbing_run_steps())
	return steps


## The parkour line's last part, through the climbing section from the vent's exit (steps of
## [code]tools/tour.gd[/code]): cling to the 1.6 m wall and top out, hang from the overhang and
## muscle up, wall-jump up the shaft, catch its top and climb out onto the finish.
func climbing_run_steps() -> Array[Dictionary]:
	const IMAGES := "res://scenes/levels/images/"
	var steps: Array[Dictionary] = [
		# Stand up out of the vent, turn to the climbing section, walk up to the 1.6 m wall.
		{"wait": 30},
		{"hold": ["look_left"], "frames": 31},
		{"wait": 15},
		{"hold": ["move_forward"], "frames": 185},
		{"hold": ["move_forward", "jump"], "frames": 1},
		{"hold": ["move_forward"], "frames": 6},
		{"shot": "catching", "picture": IMAGES + "catching.jpg"},
		{"hold": ["move_forward"], "frames": 8},
		{"wait": 25},
		{"shot": "clinging", "picture": IMAGES + "clinging.jpg"},
		{"wait": 15},
		# W held tops out (from Clinging), then on over the top and down to the overhang.
		{"hold": ["move_forward"], "frames": 26},
		{"shot": "climbing", "picture": IMAGES + "climbing.jpg"},
		{"hold": ["move_forward"], "frames": 34},
		{"hold": ["move_forward"], "frames": 132},
		{"hold": ["move_forward", "jump"], "frames": 1},
		{"hold": ["move_forward"], "frames": 14},
		{"wait": 30},
		{"shot": "hanging", "picture": IMAGES + "hanging.jpg"},
		{"wait": 10},
		# W held muscles up (from Hanging), then over the lip's top and on into the shaft.
		{"hold": ["move_forward"], "frames": 35},
		{"shot": "muscle_up", "picture": IMAGES + "muscle_up.jpg"},
		{"hold": ["move_forward"], "frames": 55},
		{"hold": ["move_forward"], "frames": 150},
		{"wait": 30},
		{"hold": ["move_forward"], "frames": 85},
	]
	steps.append_array(CLIMBING.shaft_climb_steps(IMAGES + "wall_jumping.jpg"))
	return steps


func _set_up_checkpoints() -> void:
	_checkpoints.clear()
	if checkpoint_root == null:
		return
	for child in checkpoint_root.get_children():
		var area := child as Area3D
		if area != null:
			area.body_entered.connect(_on_checkpoint_entered.bind(_checkpoints.size()))
			_checkpoints.append(area)


func _set_up_ghost() -> void:
	_hook_recorder()
	if ghost_model != null:
		ghost = UltraReplayGhost.new()
		ghost.name = "BestRunGhost"
		ghost.model_scene = ghost_model
		add_child(ghost)
	load_best_run()


# The best run records the course's own player only (the ghost wears its model).
func _hook_recorder() -> void:
	if _recorder != null and is_instance_valid(_recorder):
		if _recorder.frame_recorded.is_connected(_on_frame_recorded):
			_recorder.frame_recorded.disconnect(_on_frame_recorded)
	_recorder = null
	if second_character_on:
		return
	_recorder = UltraReplayRecorder.find_below(player, player)
	if _recorder != null:
		_recorder.frame_recorded.connect(_on_frame_recorded)


func _ready_run() -> void:
	run_time = 0.0
	run_phase = RunPhase.READY
	_run = null
	splits = PackedFloat64Array()
	if split_label != null:
		split_label.text = ""
	_show_time()


func _begin_run() -> void:
	run_phase = RunPhase.RUNNING
	_run = BestRun.new()
	if _recorder != null:
		_run.replay.frame_rate = _recorder.replay.frame_rate
		_run.replay.bone_names = _recorder.replay.bone_names
	splits = PackedFloat64Array()
	splits.resize(_checkpoints.size())
	splits.fill(NAN)


## Poses the ghost at the run time (at the start while waiting there), or hides it.
func _show_ghost() -> void:
	if ghost == null:
		return
	var racing := run_phase == RunPhase.READY or run_phase == RunPhase.RUNNING
	ghost.visible = ghost_enabled and best_run != null and racing and not second_character_on
	ghost.show_time(run_time)


func _finish_run() -> void:
	run_phase = RunPhase.FINISHED
	_show_time()
	var previous := INF if best_run == null else best_run.time
	if (
		_run != null
		and _run.replay.frame_count() > 0
		and (best_run == null or best_run.beaten_by(run_time))
	):
		_run.time = run_time
		_run.splits = splits
		var error := OK if best_run_path.is_empty() else _run.save(best_run_path)
		if error != OK:
			push_warning(
				(
					"[ultraversal] course: the best run was not saved to %s: %s"
					% [best_run_path, error_string(error)]
				)
			)
		best_run = _run
		best_run_warning = ""
		if ghost != null:
			ghost.replay = best_run.replay
			ghost.start_time = best_run.start_time
		best_run_replaced.emit(run_time)
	if split_label != null:
		split_label.text = (
			"Finish %s" % BestRun.split_text(run_time - previous)
			if is_finite(previous)
			else "First finish: your ghost is set"
		)
		if best_run == _run:
			split_label.text += "  ★ best"
	_run = null
	_show_ghost()
	run_finished.emit(run_time)


func _on_frame_recorded(frame: UltraReplayFrame) -> void:
	if run_phase != RunPhase.RUNNING or _run == null:
		return
	if _run.replay.frame_count() == 0:
		_run.start_time = run_time
	_run.replay.push_frame(BestRun.model_frame(frame))


func _on_checkpoint_entered(body: Node3D, index: int) -> void:
	if body != player or run_phase != RunPhase.RUNNING or index >= splits.size():
		return
	if not is_nan(splits[index]):
		return
	splits[index] = run_time
	var split := NAN if best_run == null else best_run.split_at(index, run_time)
	if split_label != null:
		var text := BestRun.split_text(split)
		split_label.text = (
			"Checkpoint %d  %s"
			% [index + 1, text if not text.is_empty() else format_run_time(run_time)]
		)
		split_label.modulate = (
			Color(0.5, 1.0, 0.55)
			if split < 0.0
			else Color(1.0, 0.55, 0.5) if split > 0.0 else Color.WHITE
		)
	checkpoint_passed.emit(index, run_time, split)


func _show_time() -> void:
	if run_label != null:
		run_label.text = (
			format_run_time(run_time) + (" ✓" if run_phase == RunPhase.FINISHED else "")
		)


func _on_start_entered(body: Node3D) -> void:
	if body == player and kill_plane != null:
		kill_plane.set_checkpoint(run_start)
	if body == player and run_phase != RunPhase.READY and run_phase != RunPhase.RUNNING:
		_ready_run()


func _on_start_exited(body: Node3D) -> void:
	if body == player and run_phase == RunPhase.READY:
		_begin_run()


func _on_finish_entered(body: Node3D) -> void:
	if body == player and run_phase == RunPhase.RUNNING:
		_finish_run()


func _on_respawned(body: Node3D, _fell_at: Vector3) -> void:
	if body == player and run_phase == RunPhase.RUNNING:
		_ready_run()
