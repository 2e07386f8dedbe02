class_name ParkourLine
extends Node3D
## A parkour line for the Vaulting and Rolling states: a 6 m drop where a roll saves the landing,
## a waist-high box to vault onto and a thin wall to vault over, one after another along −Z.
##
## The geometry is built when the scene is ready ([CourseGeometry], the test course's
## builder); the player (a child) starts on the tower. [method tour_steps] is the scripted run
## through the line ([code]tools/godot.sh -s tools/tour.gd -- scene=<this scene>[/code]).

## Height of the tower the line starts on, metres (a harsh landing without a roll).
const TOWER_HEIGHT := 6.0
## Where the waist-high box's near face is, metres along −Z.
const BOX_Z := -8.0
## Where the thin wall's near face is, metres along −Z.
const WALL_Z := -13.0

## Where the player starts on the tower, metres from the line's origin.
const START := Vector3(0.0, TOWER_HEIGHT, 0.9)

## The player (put on the tower when the line is ready).
@export var player: ParkourPlayer
## Whether the line is a level of its own, with its floor, sun and player.
## [br]Off when a course instances it: the course brings those, and the line's own player and
## sun are freed before they enter the tree.
@export var standalone := true


func _enter_tree() -> void:
	if standalone:
		return
	for child: Node in [player, get_node_or_null(^"Sun")]:
		if child != null:
			remove_child(child)
			child.free()
	player = null


func _ready() -> void:
	UltraInputActions.ensure_registered()
	if standalone:
		CourseGeometry.flat_floor(self, Vector2(8.0, 30.0), 0.0, Vector2(0.0, -10.0))
	CourseGeometry.box(
		self,
		Vector3(3.0, TOWER_HEIGHT, 3.0),
		Transform3D(Basis.IDENTITY, Vector3(0.0, TOWER_HEIGHT * 0.5, 0.0))
	)
	CourseGeometry.box(
		self, Vector3(3.0, 1.0, 1.5), Transform3D(Basis.IDENTITY, Vector3(0.0, 0.5, BOX_Z - 0.75))
	)
	CourseGeometry.box(
		self, Vector3(3.0, 1.0, 0.2), Transform3D(Basis.IDENTITY, Vector3(0.0, 0.5, WALL_Z - 0.1))
	)
	if player != null:
		player.global_position = to_global(START)
		player.previous_position = player.global_position


## The scripted run: walk off the tower and roll out of the landing, then vault onto the box,
## walk off it and vault over the wall. Steps of [code]tools/tour.gd[/code].
func tour_steps() -> Array[Dictionary]:
	return [
		{"wait": 20},
		{"hold": ["move_forward"], "frames": 92},
		{"wait": 58},
		{"hold": ["roll"], "frames": 1},
		{"wait": 72},
		{"hold": ["move_forward"], "frames": 50},
		{"hold": ["move_forward", "jump"], "frames": 1},
		{"hold": ["move_forward"], "frames": 123},
		{"hold": ["move_forward", "jump"], "frames": 1},
		{"hold": ["move_forward", "jump"], "frames": 28},
		{"hold": ["move_forward"], "frames": 62},
		{"wait": 30},
	]
