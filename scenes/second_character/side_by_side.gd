extends Node3D
## The second character beside the mannequin, both the real players walking forward side by side
## on a floor under one fixed camera: the README's picture of the two
## ([code]make shots SCENES=scenes/second_character/side_by_side.tscn[/code]). F6 plays it: both
## players take the same input; the view is the fixed camera's (the players' own cameras are
## off: [member ParkourPlayer.take_camera] false in the scene).

## Where the camera is and what it looks at, metres (ahead of the players, who walk along −Z).
const CAMERA_AT := Vector3(1.4, 1.45, -4.7)
const CAMERA_TARGET := Vector3(0.0, 0.9, -1.25)

## The players (their HUDs are hidden).
@export var players: Array[ParkourPlayer] = []
## The fixed camera.
@export var camera: Camera3D


func _ready() -> void:
	UltraInputActions.ensure_registered()
	for player in players:
		var hud := player.get_node_or_null("HUD") as CanvasLayer
		if hud != null:
			hud.visible = false
	CourseGeometry.flat_floor(self, Vector2(60.0, 60.0))
	if camera != null:
		camera.look_at_from_position(CAMERA_AT, CAMERA_TARGET)
		camera.make_current()


## The scripted tour of [code]tools/tour.gd[/code]: standing, then walking towards the camera.
func tour_steps() -> Array[Dictionary]:
	const IMAGES := "res://scenes/second_character/images/"
	return [
		{"wait": 30},
		{"hold": ["move_forward"], "frames": 52},
		{"shot": "side_by_side", "picture": IMAGES + "side_by_side.jpg"},
		{"wait": 1},
	]
