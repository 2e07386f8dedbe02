extends "res://tutorials/common/station_tutorial.gd"
## Tutorial 08 — parkour moves: one station per move (vault, roll, slide, crawl) and one for the
## jump's forgiveness (coyote time, input buffering), each with a sign saying what to press and
## which casts decide it, and the player's casts drawn live.
##
## Every physics frame the player's casts ([method UltraPlayer.get_last_frame_casts], sent by
## [signal UltraPlayer.frame_casts_finished]) are drawn with UltraFrameDrawer.draw_cast():
## green when a cast did what it was meant to (hit when a hit was intended, miss otherwise),
## red when not. When a move starts or ends, the casts of the deciding frame stay drawn for
## [constant DECISION_SECONDS], so you can look at why it happened. Keys 1–5 teleport to
## the stations; the panel shows the coyote window and a waiting jump press, frame by frame.
## The vault and roll stations are a small copy of [ParkourLine]; the slide bar and the vent
## are the course section [code]parkour_slide_crawl.tscn[/code]. The signs, keys, panel and
## cast drawing are the station tutorials' shared scaffolding
## ([code]tutorials/common/station_tutorial.gd[/code]).

## The moves the stations show: a switch into or out of one of them keeps its casts drawn.
const MOVES: Array[String] = ["Vaulting", "Rolling", "Sliding", "Crawling", "Jumping"]
## The teleport actions (registered when missing), keys 1–5.
const STATION_ACTIONS: Array[StringName] = [
	&"parkour_station_1",
	&"parkour_station_2",
	&"parkour_station_3",
	&"parkour_station_4",
	&"parkour_station_5",
]
const STATION_KEYS: Array[Key] = [KEY_1, KEY_2, KEY_3, KEY_4, KEY_5]
## Where the vault lane runs (x) and the near faces of its box and its thin wall (z).
const VAULT_X := 0.0
const VAULT_BOX_Z := -4.0
const VAULT_WALL_Z := -9.0
## Where the roll tower stands (x) and how high it is (a harsh landing without a roll).
const ROLL_X := -5.0
const TOWER_HEIGHT := 6.0
## Where the forgiveness ledge stands (x) and how high it is (a drop that lands in Moving).
const LEDGE_X := -10.0
const LEDGE_HEIGHT := 1.5
## The look pitch after a teleport, radians (a little down, so the rays are in view).
const LOOK_PITCH := -0.3
## The stations, in key order: name, the move's state, what to press, which casts decide it,
## and the rule they follow (the thesis' [3.3.1]–[3.3.4]).
const STATIONS: Array[Dictionary] = [
	{
		"name": "Vault",
		"move": "Vaulting",
		"press": "W to run at the box, Space about 1.5 m before it, keep W held",
		"casts": "vault/left_hand + vault/right_hand ray rows, vault/body sphere, vault/path sweep",
		"rule":
		(
			"While Jumping with forward input, each hand's row of vertical rays finds the"
			+ " obstacle's near edge (the nearest hit): refused (red) when it starts inside or"
			+ " the top is steeper than 30°. The sphere at the chest and the sphere swept to the"
			+ " end must hit nothing. At the end, vaulting/landing sweeps down: ground → Crouching"
			+ " on the box, room → Falling beyond the wall."
		),
	},
	{
		"name": "Roll",
		"move": "Rolling",
		"press": "W to walk off the tower, Q just before touching down (or crouch + W W)",
		"casts": "the Falling floor matrix (9 rays), rolling/floor under the roll",
		"rule":
		(
			"Falling's floor rays find the landing; a touch-down faster than the critical speed"
			+ " would be LandingHarshly, but a roll pressed within 0.3 s turns it into Rolling."
			+ " While rolling, one ray (rolling/floor) ahead keeps the body on the floor: no hit →"
			+ " Falling. From a crouch, forward tapped twice within 0.3 s rolls too."
		),
	},
	{
		"name": "Slide",
		"move": "Sliding",
		"press": "W + Shift to run, X to slide under the bar",
		"casts": "sliding/floor: a row of 5 rays across the motion, every frame",
		"rule":
		(
			"Slide at 3 m/s or faster while Moving. Each frame a row of rays at the next"
			+ " position looks for the surface: 0 hits → Falling, fewer than 3 → Crouching, the"
			+ " highest contact above the last position (a ledge) → Crouching; else the body"
			+ " rides the highest contact and the surface's friction damps (or, downhill, keeps)"
			+ " the speed."
		),
	},
	{
		"name": "Crawl",
		"move": "Crawling",
		"press": "hold C (crouch) and W into the vent; let go of C after it",
		"casts": "crawling/<limb> floor rays, crouching/stand_up sweep",
		"rule":
		(
			"Crouch + movement → Crawling. A limb too far from its spot lifts (unless a"
			+ " neighbour is in the air: deadlocked) and a ray under where it lands finds its"
			+ " rest; no ground and a deadlocked neighbour → Falling. The stand-up sweep above"
			+ " the body is red under the vent's roof: no room to stand."
		),
	},
	{
		"name": "Forgiveness",
		"move": "Jumping",
		"press": "W off the ledge, Space a little late (coyote) or just before landing (buffer)",
		"casts": "jump/coyote_window, jump/coyote, input_buffer/jump",
		"rule":
		(
			"Walked off an edge, a jump still comes within coyote time (0.1 s, Jump's"
			+ " coyote_time): jump/coyote_window runs from where the feet left the ground while it"
			+ " is open. A press in the air waits in the InputBuffer (0.12 s, window):"
			+ " input_buffer/jump reaches down as far as the body falls in the time left, green"
			+ " when the ground is within it — then the jump comes on landing. Letting go of"
			+ " Space early makes a lower jump (Jumping's tap_height_share)."
		),
	},
]
const HELP := """[b]Tutorial 08 — parkour moves[/b]   1–5: go to a station   V: first/third person
WASD move · Shift run · Space jump · C crouch · X slide · Q roll · mouse (click) look
Rays: [color=#4dff66]green[/color] = did what was intended, [color=#ff4d4d]red[/color] = did not"""

@onready var _section: Node3D = %SlideCrawlSection


func _init() -> void:
	stations = STATIONS
	station_actions = STATION_ACTIONS
	station_keys = STATION_KEYS
	help = HELP
	moves = MOVES
	look_pitch = LOOK_PITCH
	horizontal_speed = true


func _ready() -> void:
	_build_vault_and_roll()
	super()


## Where station [param index] starts (feet, global).
func spawn_point(index: int) -> Vector3:
	match index:
		0:
			return Vector3(VAULT_X, 0.0, 0.0)
		1:
			return Vector3(ROLL_X, TOWER_HEIGHT, 0.9)
		2:
			return _section.call(&"spawn_point", "SlideBar") as Vector3
		3:
			return _section.call(&"spawn_point", "Vent") as Vector3
		_:
			return Vector3(LEDGE_X, LEDGE_HEIGHT, 0.9)


## The panel's own line: the jump's two windows ([method forgiveness_text]).
func status_lines() -> Array[String]:
	return [forgiveness_text()]


## The jump's two windows now: the coyote window (frames since the feet left the ground, of
## how many) and a waiting jump press (its age, of the buffer's window).
func forgiveness_text() -> String:
	var jump := StateMachine.get_ability(_player, ParkourJump) as ParkourJump
	var buffer := StateMachine.get_ability(_player, ParkourInputBuffer) as ParkourInputBuffer
	var ticks := Engine.physics_ticks_per_second
	var coyote := "-"
	if jump != null and jump.is_acting():
		var late := jump.coyote_frames()
		if late >= 0:
			coyote = (
				"[color=#4dff66]open %d/%d frames[/color]" % [late, int(jump.coyote_time * ticks)]
			)
	var waiting := "-"
	if buffer != null and buffer.is_buffered(UltraInputActions.JUMP):
		waiting = (
			"[color=#4dff66]jump %d/%d frames[/color]"
			% [buffer.age_frames(UltraInputActions.JUMP), int(buffer.window * ticks)]
		)
	return "Coyote: %s   Buffered: %s" % [coyote, waiting]


## The vault lane (a waist-high deep box, then a thin wall) and the roll tower: a small copy of
## [ParkourLine], side by side; the forgiveness station's 1.5 m ledge beside them.
func _build_vault_and_roll() -> void:
	var geometry := Node3D.new()
	geometry.name = "Geometry"
	add_child(geometry)
	CourseGeometry.flat_floor(geometry, Vector2(40.0, 36.0), 0.0, Vector2(4.0, -6.0))
	CourseGeometry.box(
		geometry,
		Vector3(3.0, 1.0, 1.5),
		Transform3D(Basis.IDENTITY, Vector3(VAULT_X, 0.5, VAULT_BOX_Z - 0.75)),
		Color(0.55, 0.5, 0.42),
		"VaultBox"
	)
	CourseGeometry.box(
		geometry,
		Vector3(3.0, 1.0, 0.2),
		Transform3D(Basis.IDENTITY, Vector3(VAULT_X, 0.5, VAULT_WALL_Z - 0.1)),
		Color(0.55, 0.5, 0.42),
		"VaultWall"
	)
	CourseGeometry.box(
		geometry,
		Vector3(3.0, TOWER_HEIGHT, 3.0),
		Transform3D(Basis.IDENTITY, Vector3(ROLL_X, TOWER_HEIGHT * 0.5, 0.0)),
		Color(0.45, 0.47, 0.55),
		"RollTower"
	)
	CourseGeometry.box(
		geometry,
		Vector3(3.0, LEDGE_HEIGHT, 3.0),
		Transform3D(Basis.IDENTITY, Vector3(LEDGE_X, LEDGE_HEIGHT * 0.5, 0.0)),
		Color(0.5, 0.45, 0.55),
		"ForgivenessLedge"
	)


## The scripted input [code]make shots[/code] runs: each station in turn, a picture of each move
## with its casts, the forgiveness station's two windows last
## ([method forgiveness_steps]). Steps of [code]tools/tour.gd[/code].
func tour_steps() -> Array[Dictionary]:
	var steps: Array[Dictionary] = [
		{"wait": 20},
		{"hold": ["move_forward"], "frames": 97},
		{"hold": ["move_forward", "jump"], "frames": 1},
		{"hold": ["move_forward", "jump"], "frames": 14},
		{"shot": "vault", "picture": "res://tutorials/08_parkour/images/vault.jpg"},
		{"hold": ["move_forward", "jump"], "frames": 14},
		{"hold": ["move_forward"], "frames": 26},
		{"hold": ["parkour_station_2"], "frames": 1},
		{"wait": 20},
		{"hold": ["move_forward"], "frames": 92},
		{"wait": 58},
		{"hold": ["roll"], "frames": 1},
		{"wait": 10},
		{"shot": "roll", "picture": "res://tutorials/08_parkour/images/roll.jpg"},
		{"wait": 60},
		{"hold": ["parkour_station_3"], "frames": 1},
		{"wait": 20},
		{"hold": ["move_forward", "run"], "frames": 70},
		{"hold": ["move_forward", "run", "slide"], "frames": 1},
		{"hold": ["move_forward", "run"], "frames": 20},
		{"shot": "slide", "picture": "res://tutorials/08_parkour/images/slide.jpg"},
		{"wait": 60},
		{"hold": ["parkour_station_4"], "frames": 1},
		{"wait": 20},
		{"hold": ["crouch", "move_forward"], "frames": 150},
		{"shot": "crawl", "picture": "res://tutorials/08_parkour/images/crawl.jpg"},
	]
	steps.append_array(forgiveness_steps(true))
	return steps


## The forgiveness station's run (steps of [code]tools/tour.gd[/code]): walk off the ledge, the
## coyote window drawn two frames into the fall, a jump pressed five frames late (coyote time),
## then one pressed five frames before landing (drawn while it waits) that jumps on landing. With
## [param pictures], a picture of each window.
static func forgiveness_steps(pictures: bool = false) -> Array[Dictionary]:
	const IMAGES := "res://tutorials/08_parkour/images/"
	var steps: Array[Dictionary] = [
		{"hold": ["parkour_station_5"], "frames": 1},
		{"wait": 20},
		{"hold": ["move_forward"], "frames": 94},
		{"shot": "coyote", "picture": IMAGES + "coyote.jpg"},
		{"hold": ["move_forward"], "frames": 2},
		{"hold": ["move_forward", "jump"], "frames": 29},
		{"hold": ["move_forward"], "frames": 37},
		{"hold": ["move_forward", "jump"], "frames": 3},
		{"shot": "buffer", "picture": IMAGES + "buffer.jpg"},
		{"hold": ["move_forward", "jump"], "frames": 28},
		{"hold": ["move_forward"], "frames": 20},
	]
	return steps if pictures else without_shots(steps)
