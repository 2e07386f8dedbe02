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
## [br][method tour_steps] is the scripted input that `make play` runs on a machine without a
## display (and the course test plays for a minute): a look at the options menu (Esc), a drop,
## a run, a skid, a crouch, a jump, a turn and a walk into a wall, then the parkour line
## ([method parkour_run_steps]), with README pictures.

## Emitted when the player enters the finish trigger during a run; [param seconds] of run time.
signal run_finished(seconds: float)

## Where a run is: not on the line, waiting on the start, timed, done.
enum RunPhase { IDLE, READY, RUNNING, FINISHED }

## The spawn name that means the parkour line's start marker.
const RUN_START := "RunStart"
## The action that puts the player back on the start marker (registered by the course: R).
const RESTART_RUN := &"restart_run"
## The climbing section's script (its shaft's scripted climb is the run's last part).
const CLIMBING := preload("res://scenes/levels/parkour_climbing.gd")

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

## The run's time so far (or its final time once finished), seconds of physics time.
var run_time := 0.0
## Where the run is.
var run_phase := RunPhase.IDLE


func _ready() -> void:
	UltraInputActions.ensure_registered()
	UltraInputActions.ensure_key_actions({RESTART_RUN: KEY_R})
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
	if player == null:
		return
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
	if Input.is_action_just_pressed(RESTART_RUN):
		place_on_run_start()
	elif run_phase == RunPhase.READY and player.movement.length() > 0.0:
		run_phase = RunPhase.RUNNING
	if run_phase == RunPhase.RUNNING:
		run_time += delta
		_show_time()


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
	run_time = 0.0
	run_phase = RunPhase.READY
	_show_time()


## The run time as the HUD shows it, e.g. [code]"Run 0:23.4"[/code].
static func format_run_time(seconds: float) -> String:
	var tenths := floori(seconds * 10.0)
	return "Run %d:%02d.%d" % [tenths / 600, (tenths / 10) % 60, tenths % 10]


## The scripted tour: steps of [code]tools/tour.gd[/code] ([code]wait[/code], [code]hold[/code],
## [code]shot[/code] with a README [code]picture[/code]).
func tour_steps() -> Array[Dictionary]:
	const IMAGES := "res://scenes/levels/images/"
	var steps: Array[Dictionary] = [
		{"wait": 30},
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
	return steps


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


func _show_time() -> void:
	if run_label != null:
		run_label.text = (
			format_run_time(run_time) + (" ✓" if run_phase == RunPhase.FINISHED else "")
		)


func _on_start_entered(body: Node3D) -> void:
	if body == player and kill_plane != null:
		kill_plane.set_checkpoint(run_start)
	if body == player and run_phase != RunPhase.READY and run_phase != RunPhase.RUNNING:
		run_time = 0.0
		run_phase = RunPhase.READY
		_show_time()


func _on_start_exited(body: Node3D) -> void:
	if body == player and run_phase == RunPhase.READY:
		run_phase = RunPhase.RUNNING


func _on_finish_entered(body: Node3D) -> void:
	if body == player and run_phase == RunPhase.RUNNING:
		run_phase = RunPhase.FINISHED
		_show_time()
		run_finished.emit(run_time)


func _on_respawned(body: Node3D, _fell_at: Vector3) -> void:
	if body == player and run_phase == RunPhase.RUNNING:
		run_time = 0.0
		run_phase = RunPhase.READY
		_show_time()
