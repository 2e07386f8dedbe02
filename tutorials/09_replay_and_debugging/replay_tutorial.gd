extends Node3D
## Tutorial 09's scene: two obstacles of the same height — a box you can vault and a 45° ridge you
## cannot — and the player with its debug replay. Jump at the ridge, then find out why no vault
## happened: live with F4, in the replay with F5, or in the editor's Replay dock after F6; then
## ask "what if?": re-run the same input with the Vault ability's steepness limit raised
## ([method rerun_with_steeper_vaults]) and the refused vault becomes a vault.

const UltraReplay := preload("res://addons/ultraversal/replay/ultra_replay.gd")
const UltraReplayData := preload("res://addons/ultraversal/replay/ultra_replay_data.gd")
const UltraReplayFrame := preload("res://addons/ultraversal/replay/ultra_replay_frame.gd")
const UltraReplayFile := preload("res://addons/ultraversal/replay/ultra_replay_file.gd")
const UltraRerun := preload("res://addons/ultraversal/replay/ultra_rerun.gd")
const PLAYER := preload("res://scenes/player/player.tscn")
const GRID := preload("res://scenes/materials/grid.gdshader")
## Where [method save_replay] writes the replay (F6 writes timestamped files next to it).
const SAVED_REPLAY := "user://replays/tutorial_09.uvreplay"
## The "what if?" change: the Vault ability accepts surfaces up to 50° (its default: 30°), as
## typed in the inspector on Player → Abilities → Vault → Max Surface Steepness.
const STEEPER_VAULTS := (
	"res://scenes/player/player.tscn:Abilities/Vault:" + "max_surface_steepness=0.8727"
)
## Where the obstacles' near faces are, along −Z from the start.
const EDGE_Z := -1.4
const HELP := (
	"[b]Tutorial 09 — replay and debugging[/b]\n"
	+ "Run at the [color=#ffca5f]ridge[/color] (left) and jump: no vault. Why? [b]F4[/b] draws the"
	+ " casts (green did what they were meant to, red did not), [b]F5[/b] plays the last 30 s back"
	+ " (pause, step, Debug ▾ → Overlay, hover a red ray), [b]F6[/b] saves them for the editor's"
	+ " Replay dock. The [color=#8eef97]box[/color] (right) is as high: there the vault works."
)

## The player.
var player: ParkourPlayer
## The last re-run of [method rerun_with_steeper_vaults] ([code]null[/code] before one).
var last_rerun: UltraRerun.Result

@onready var _help: RichTextLabel = %Help


func _ready() -> void:
	UltraInputActions.ensure_registered()
	_build_level()
	player = PLAYER.instantiate() as ParkourPlayer
	player.position = Vector3(-1.5, 0.0, 0.0)
	player.name = "Player"
	add_child(player)
	player.third_person = true  # V toggles back to first person
	_help.text = HELP


## The scripted input `make shots` plays: a refused vault at the ridge, the live drawing, then the
## replay with its overlay.
func tour_steps() -> Array[Dictionary]:
	return [
		{"wait": 20},
		{"call": "draw_casts_on"},
		{"hold": ["move_forward"], "frames": 14},
		{"hold": ["move_forward", "jump"], "frames": 1},
		{"hold": ["move_forward", "jump"], "frames": 9},
		{
			"shot": "refused_live",
			"picture": "res://tutorials/09_replay_and_debugging/images/refused_live.jpg"
		},
		{"hold": ["move_forward", "jump"], "frames": 19},
		{"hold": ["move_forward"], "frames": 21},
		{"call": "save_replay"},
		# What if the vault took steeper surfaces? The same input, re-run (85 frames).
		{"call": "rerun_with_steeper_vaults"},
		{"wait": 100},
		{"call": "open_replay_at_the_jump"},
		{"wait": 2},
		{
			"shot": "replay_overlay",
			"picture": "res://tutorials/09_replay_and_debugging/images/replay_overlay.jpg"
		},
	]


## Turns the live drawing of the frame's casts on (what F4 does).
func draw_casts_on() -> void:
	var overlay := player.get_node("HUD/DebugOverlay") as UltraDebugOverlay
	overlay.draw_live = true
	overlay.visible = true


## Saves the last 30 s (what F6 does) as [constant SAVED_REPLAY], for the editor's Replay dock.
func save_replay() -> String:
	var recorder := player.get_node("ReplayRecorder") as UltraReplayRecorder
	return recorder.save_replay(SAVED_REPLAY)


## Saves the replay and re-runs it with [constant STEEPER_VAULTS] (what the Replay dock's
## "Re-run with the current values" does once the value is raised in the inspector, and
## [code]make rerun[/code] on the command line); prints the re-run's line and returns it. The
## re-run presses the recorded keys: this scene's player ignores them meanwhile.
func rerun_with_steeper_vaults() -> UltraRerun.Result:
	var loaded := UltraReplayFile.load_file(save_replay())
	if loaded.replay == null:
		push_warning(loaded.error)
		return null
	var receive := player.get_node("Abilities/ReceiveInput") as UltraAbility
	var was_enabled := receive.is_enabled()
	if was_enabled:
		receive.disable_ability(receive)
	last_rerun = await UltraRerun.run(get_tree(), loaded.replay, [STEEPER_VAULTS])
	if was_enabled:
		receive.enable_ability(receive)
	print(
		"tutorial 09: " + (last_rerun.line() if last_rerun.error.is_empty() else last_rerun.error)
	)
	return last_rerun


## Plays the debug replay back (what F5 does), stops at the frame of the refused vault, shows the
## overlay and the casts, and puts the refusing ray in the Extra Data panel (what hovering does).
func open_replay_at_the_jump() -> void:
	var debug_replay := player.get_node("DebugReplay") as UltraDebugReplay
	(player.get_node("HUD/DebugOverlay") as CanvasItem).visible = false
	if not debug_replay.start_playback():
		return
	var playback := debug_replay.playback
	playback.pause()
	var frame_index := find_refusal(playback.replay)
	playback.seek(frame_index)
	debug_replay.replay_camera.orbit_yaw = 2.3
	debug_replay.replay_camera.distance = 3.2
	debug_replay.ui.debug_option_toggled.emit(UltraReplayUI.DebugOption.OVERLAY, true)
	debug_replay.ui.debug_option_toggled.emit(UltraReplayUI.DebugOption.DEBUG_DRAW, true)
	debug_replay.overlay.set_hovered_cast(refusing_cast(playback.get_current_frame()))


## The vault cast of [param frame] that refused it (plain cast data): preferably a hand ray that
## hit a surface it did not accept (too steep), else any failed vault cast; empty if none.
static func refusing_cast(frame: UltraReplayFrame) -> Dictionary:
	var any_failure := {}
	if frame == null:
		return any_failure
	for cast: Variant in UltraReplayData.array(frame.player.get("casts")):
		var data := UltraReplayData.dictionary(cast)
		if not UltraReplayData.text(data.get("id")).begins_with("vault/"):
			continue
		if not UltraReplayData.flag_or(data.get("success"), true):
			if UltraReplayData.flag(data.get("hit")):
				return data
			if any_failure.is_empty():
				any_failure = data
	return any_failure


## The first frame where a hand ray hit a surface the vault refused (else any refusal).
static func find_refusal(replay: UltraReplay) -> int:
	var fallback := -1
	for i in replay.frame_count():
		var cast := refusing_cast(replay.get_frame(i))
		if UltraReplayData.flag(cast.get("hit")):
			return i
		if fallback < 0 and not cast.is_empty():
			fallback = i
	return fallback if fallback >= 0 else maxi(replay.frame_count() - 1, 0)


func _build_level() -> void:
	_box("Floor", Vector3(12, 1, 14), Vector3(0, -0.5, -3), Vector3.ZERO, Color(0.36, 0.38, 0.42))
	# Both about 1 m high; the ridge is a box turned 45° about X, its faces steeper than 30°.
	_box(
		"Ridge",
		Vector3(2, 1.2, 1.2),
		Vector3(-1.5, 0.2, EDGE_Z - 0.65),
		Vector3(PI / 4, 0, 0),
		Color(0.85, 0.62, 0.3)
	)
	_box(
		"Box",
		Vector3(2, 1, 1.5),
		Vector3(1.5, 0.5, EDGE_Z - 0.75),
		Vector3.ZERO,
		Color(0.35, 0.7, 0.45)
	)


func _box(
	box_name: String, size: Vector3, at: Vector3, rotation_euler: Vector3, color: Color
) -> void:
	var body := StaticBody3D.new()
	body.name = box_name
	body.position = at
	body.rotation = rotation_euler
	var shape := CollisionShape3D.new()
	var box_shape := BoxShape3D.new()
	box_shape.size = size
	shape.shape = box_shape
	body.add_child(shape)
	var mesh := MeshInstance3D.new()
	var box_mesh := BoxMesh.new()
	box_mesh.size = size
	var material := ShaderMaterial.new()
	material.shader = GRID
	material.set_shader_parameter(&"base_color", color)
	material.set_shader_parameter(&"line_color", color.darkened(0.3))
	box_mesh.material = material
	mesh.mesh = box_mesh
	body.add_child(mesh)
	add_child(body)
