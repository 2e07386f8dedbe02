extends "res://tutorials/common/station_tutorial.gd"
## Tutorial 10 — ledges and walls: one station per idea (catching at three heights, a hard
## catch, hanging and clinging, shimmying, the two climbs, a climb refused, dropping, the
## wall-jump shaft), each with a sign saying what to press and which casts decide it, and the
## player's casts drawn live.
##
## The geometry is the course's climbing section ([code]scenes/levels/parkour_climbing.tscn[/code],
## with its own floor). Every physics frame the player's casts
## ([method UltraPlayer.get_last_frame_casts], sent by [signal UltraPlayer.frame_casts_finished])
## are drawn with UltraFrameDrawer.draw_cast(): green when a cast did what it was meant
## to, red when not. When a ledge move starts or ends, the casts of the deciding frame stay drawn
## for [constant DECISION_SECONDS]. Keys 1–8 teleport to the stations. The signs, keys, panel
## and cast drawing are the station tutorials' shared scaffolding
## ([code]tutorials/common/station_tutorial.gd[/code]).

## The moves the stations show: a switch into or out of one of them keeps its casts drawn.
const MOVES: Array[String] = [
	"CatchingLedge",
	"HangingRecovering",
	"Hanging",
	"Clinging",
	"ClimbingUpMuscleUp",
	"ClimbingUpTopOut",
	"WallJumping",
]
## The teleport actions (registered when missing), keys 1–8.
const STATION_ACTIONS: Array[StringName] = [
	&"ledge_station_1",
	&"ledge_station_2",
	&"ledge_station_3",
	&"ledge_station_4",
	&"ledge_station_5",
	&"ledge_station_6",
	&"ledge_station_7",
	&"ledge_station_8",
]
const STATION_KEYS: Array[Key] = [KEY_1, KEY_2, KEY_3, KEY_4, KEY_5, KEY_6, KEY_7, KEY_8]
## The look pitch after a teleport, radians (a little up, at the ledges).
const LOOK_PITCH := 0.1
## The stations, in key order: name, the section's spawn point it starts at, what to press,
## which casts decide it and the rule they follow.
const STATIONS: Array[Dictionary] = [
	{
		"name": "Catch",
		"spawn": "Ledge160",
		"press": "walk up to the 1.6 m wall and jump; try 2.2 m, 3.0 m (from the box), 4.0 m",
		"casts": "ledge/wall rays, ledge/top rays, ledge/hands_room sphere",
		"rule":
		(
			"While Jumping or Falling towards a wall, a forward ray array at chest-to-head height"
			+ " finds a near-vertical wall; rays down just beyond its face find the top within"
			+ " the hands' reach (about 1.3–2.3 m above the feet, not steeper than the limit); a"
			+ " sphere proves room for the hands. All green → CatchingLedge. 4.0 m is out of reach"
			+ " from the ground: the top rays miss."
		),
	},
	{
		"name": "HardCatch",
		"spawn": "HardCatch",
		"press": "walk off the tower (W): you fall past the wall's top and catch it",
		"casts": "the same catch casts, at a high falling speed",
		"rule":
		(
			"A catch faster than the hard-catch speed goes through HangingRecovering: the body"
			+ " swings under the hands, damped, its amplitude from the catch speed; only a drop"
			+ " works until it settles."
		),
	},
	{
		"name": "HangCling",
		"spawn": "Cling",
		"press": "catch the ledge, then D: the left half is a wall, the right half an overhang",
		"casts": "cling/feet/l + r: from the hang towards the wall, every frame",
		"rule":
		(
			"Rays under the ledge at the feet look for a wall to brace on: found → Clinging (feet"
			+ " on the wall, knees bent), none → Hanging (the body free under the hands). Shimmy"
			+ " across: it switches when the wall under the feet comes or goes."
		),
	},
	{
		"name": "Shimmy",
		"spawn": "Shimmy",
		"press": "catch the ledge, hold D to the red pillar, A to the left end",
		"casts": "shimmy/top, shimmy/hand_room, shimmy/body ahead of the leading hand",
		"rule":
		(
			"Sideways input moves the hands along the edge, hand over hand; rays ahead of the"
			+ " leading hand look for the edge and for anything in the way: the ledge's end or"
			+ " the pillar stops the move."
		),
	},
	{
		"name": "ClimbUp",
		"spawn": "Overhang",
		"press": "catch the overhang, then hold W: a muscle-up (clinging, a top-out)",
		"casts": "climb/room capsule on the top (climb/room_crouched if it overlaps)",
		"rule":
		(
			"Forward held (or forward + jump) on the ledge, if a capsule (standing, else crouched)"
			+ " fits on the top: from Hanging a muscle-up (up until the chest clears the edge,"
			+ " then forward), from Clinging a quicker top-out (the feet push off the wall)."
		),
	},
	{
		"name": "Refused",
		"spawn": "LowCeiling",
		"press": "catch the ledge under the red ceiling, then hold W",
		"casts": "climb/room and climb/room_crouched: both red under the ceiling",
		"rule":
		(
			"0.8 m between the top and the ceiling: neither the standing nor the crouched"
			+ " capsule fits, the climb is refused (a failed cast in the replay) and you keep"
			+ " hanging."
		),
	},
	{
		"name": "Drop",
		"spawn": "Ledge220",
		"press": "catch the 2.2 m ledge, then C: you drop and are not caught again at once",
		"casts": "the ledge/* casts stop at the ledge let go of, for the window",
		"rule":
		(
			"Crouch (or back + jump) lets go → Falling. For a short no-catch window the same"
			+ " ledge is not caught again, so the drop does not end in the hands at once."
		),
	},
	{
		"name": "WallJump",
		"spawn": "Shaft",
		"press": "in the shaft face a wall, jump at it, Space again at each wall",
		"casts": "wall_jump/wall ray in front, then the ledge/* casts at the top",
		"rule":
		(
			"Jump pressed with a wall close in front (or while Clinging) → WallJumping: pushed"
			+ " away from the wall and up, the body turning with the push. After the no-catch"
			+ " window CatchLedge looks again: the shaft is climbed wall to wall and the top is"
			+ " caught."
		),
	},
]
const Section := preload("res://scenes/levels/parkour_climbing.gd")
const HELP := """[b]Tutorial 10 — ledges and walls[/b]   1–8: go to a station   V: first/third view
WASD move · Space jump (at a wall: catch) · mouse (click) look
On a ledge: A/D shimmy · W held climb · Space wall-jump (clinging) · C drop
Rays: [color=#4dff66]green[/color] = did what was intended, [color=#ff4d4d]red[/color] = did not"""

@onready var _section: Node3D = %ClimbingSection


func _init() -> void:
	stations = STATIONS
	station_actions = STATION_ACTIONS
	station_keys = STATION_KEYS
	help = HELP
	moves = MOVES
	look_pitch = LOOK_PITCH
	# Up in the gap left of the lane, over the run-up: readable from the spawn, out of the
	# camera's way when the player moves right along a ledge.
	sign_offset = Vector3(-2.5, 3.2, -1.5)


## Where station [param index] starts (feet, global): its spawn point in the section.
func spawn_point(index: int) -> Vector3:
	var info: Dictionary = STATIONS[clampi(index, 0, STATIONS.size() - 1)]
	return _section.call(&"spawn_point", info["spawn"]) as Vector3


func _on_frame_casts_finished(records: Array[UltraCastRecord]) -> void:
	super(records)
	for record in records:
		if record.id.begins_with("climb/") and not record.success:
			# A refused climb switches nothing: keep its casts drawn like a decision's.
			decision_casts = records.duplicate()
			draw_casts(decision_casts, DECISION_SECONDS)
			return


## The scripted input [code]make shots[/code] runs: each station in turn, a picture of each move
## with its casts. Steps of [code]tools/tour.gd[/code].
func tour_steps() -> Array[Dictionary]:
	const IMAGES := "res://tutorials/10_ledges_and_walls/images/"
	var steps: Array[Dictionary] = [{"wait": 20}]
	# 1: up to the 1.6 m wall, jump: the hands reach for the edge.
	steps.append_array(_catch_steps(IMAGES + "catch.jpg"))
	# 2: off the tower onto the wall below: the swing.
	var hard_catch: Array[Dictionary] = [
		{"hold": ["ledge_station_2"], "frames": 1},
		{"wait": 15},
		{"hold": ["move_forward"], "frames": 130},
		{"shot": "hard_catch", "picture": IMAGES + "hard_catch.jpg"},
		{"wait": 40},
		{"hold": ["ledge_station_3"], "frames": 1},
		{"wait": 15},
	]
	steps.append_array(hard_catch)
	# 3: clinging on the wall, then shimmied over the overhang: hanging.
	steps.append_array(_catch_steps())
	var cling_and_hang: Array[Dictionary] = [
		{"wait": 40},
		{"shot": "cling", "picture": IMAGES + "cling.jpg"},
		{"hold": ["move_right"], "frames": 170},
		{"wait": 10},
		{"shot": "hang", "picture": IMAGES + "hang.jpg"},
		{"hold": ["ledge_station_4"], "frames": 1},
		{"wait": 15},
	]
	steps.append_array(cling_and_hang)
	# 4: along the ledge to the pillar.
	steps.append_array(_catch_steps())
	var shimmy: Array[Dictionary] = [
		{"wait": 40},
		{"hold": ["move_right"], "frames": 240},
		{"shot": "shimmy", "picture": IMAGES + "shimmy.jpg"},
		{"hold": ["ledge_station_5"], "frames": 1},
		{"wait": 15},
	]
	steps.append_array(shimmy)
	# 5: the muscle-up from the overhang (W held).
	steps.append_array(_catch_steps())
	var muscle_up: Array[Dictionary] = [
		{"wait": 50},
		{"hold": ["move_forward"], "frames": 40},
		{"shot": "muscle_up", "picture": IMAGES + "muscle_up.jpg"},
		{"hold": ["move_forward"], "frames": 40},
		{"hold": ["ledge_station_6"], "frames": 1},
		{"wait": 15},
	]
	steps.append_array(muscle_up)
	# 6: no room under the ceiling: both room capsules red.
	steps.append_array(_catch_steps())
	var refused: Array[Dictionary] = [
		{"wait": 40},
		{"hold": ["move_forward"], "frames": 20},
		{"wait": 10},
		{"shot": "refused", "picture": IMAGES + "refused.jpg"},
		{"hold": ["ledge_station_8"], "frames": 1},
		{"wait": 15},
	]
	steps.append_array(refused)
	# 8: wall to wall up the shaft.
	steps.append_array(shaft_steps(IMAGES + "wall_jump.jpg"))
	return steps


## Walk up to the wall in front of a station's spawn, jump and catch it (steps); with a
## [param picture] path, a shot of the hands reaching for the edge is saved there.
static func _catch_steps(picture: String = "") -> Array[Dictionary]:
	var steps: Array[Dictionary] = [
		{"hold": ["move_forward"], "frames": 85},
		{"hold": ["move_forward", "jump"], "frames": 1},
		{"hold": ["move_forward", "jump"], "frames": 6},
	]
	if not picture.is_empty():
		steps.append({"shot": "catch", "picture": picture})
	steps.append({"hold": ["move_forward"], "frames": 8})
	return steps


## The scripted input that climbs the shaft from its station's spawn: into the middle of the
## shaft, then the section's [code]shaft_climb_steps()[/code] (wall to wall, catch the top,
## climb out). The tour and the tutorial's test play the same steps.
## With a [param picture] path, a shot of the first wall jump is saved there.
static func shaft_steps(picture: String = "") -> Array[Dictionary]:
	var steps: Array[Dictionary] = [{"hold": ["move_forward"], "frames": 160}]
	steps.append_array(Section.shaft_climb_steps(picture))
	return steps
