extends Node3D
## The playable course: the test course with the parkour player on it.
##
## The player starts at the spawn point [member start_spawn] of the course. [method tour_steps]
## is the scripted input that `make play` runs on a machine without a display (and the course
## test plays for a minute): a drop, a run, a skid, a crouch, a jump, a turn and a walk into a
## wall, with README pictures.

## The course's spawn point the player starts at (see the course's Spawns node).
@export var start_spawn := "Drop3"
## The player (the course places it on [member start_spawn]).
@export var player: ParkourPlayer
## The course geometry.
@export var course: Node3D


func _ready() -> void:
	UltraInputActions.ensure_registered()
	if player != null and course != null and course.has_method(&"spawn_point"):
		var at: Vector3 = course.call(&"spawn_point", start_spawn)
		player.global_position = at
		player.previous_position = at


## The scripted tour: steps of [code]tools/tour.gd[/code] ([code]wait[/code], [code]hold[/code],
## [code]shot[/code] with a README [code]picture[/code]).
func tour_steps() -> Array[Dictionary]:
	const IMAGES := "res://scenes/levels/images/"
	return [
		{"wait": 30},
		{"hold": ["toggle_view"], "frames": 1},
		{"wait": 20},
		{"shot": "standing", "picture": IMAGES + "standing.jpg"},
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
		{"hold": ["move_forward"], "frames": 14},
		{"shot": "jumping", "picture": IMAGES + "jumping.jpg"},
		{"hold": ["move_forward"], "frames": 50},
		{"hold": ["look_left"], "frames": 63},
		{"hold": ["move_forward", "run"], "frames": 200},
		{"shot": "wall"},
		{"wait": 30},
	]
