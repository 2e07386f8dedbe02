@tool
@icon("res://addons/ultraversal/icons/replay.svg")
class_name UltraReplayGhost
extends Node3D
## A run's ghost: a translucent copy of the model alone, posed from a replay in step with a clock
## (a race's run timer), so you race the recorded run.
##
## It builds an [UltraReplayPlayer] holding a copy of [member model_scene] and an
## [UltraReplayPlayback] on it (the replay's own playback, never playing by itself), and
## [method show_time] seeks that playback to the frame recorded at the clock's time. No body,
## no collision, no states: the model only, its procedural animators and scripts quiet
## ([method quiet]), every mesh drawn translucent in [member color].
## [codeblock]
## var ghost := UltraReplayGhost.new()
## ghost.model_scene = preload("res://scenes/mannequin/mannequin.tscn")
## add_child(ghost)
## ghost.replay = best_run          # its frame 0 was recorded at run time ghost.start_time
## ghost.show_time(run_time)        # every physics frame of the next attempt
## [/codeblock]

const UltraReplay := preload("res://addons/ultraversal/replay/ultra_replay.gd")

## The model the ghost wears (a scene with a [Skeleton3D], e.g. the mannequin).
@export var model_scene: PackedScene:
	set(value):
		model_scene = value
		update_configuration_warnings()
## The ghost's colour; its alpha is how opaque it is.
@export var color := Color(0.55, 0.8, 1.0, 0.35)

## The run the ghost shows ([code]null[/code]: none, the ghost hides).
var replay: UltraReplay:
	set(value):
		replay = value
		if playback != null:
			playback.replay = value
## The clock's time, seconds, at which the replay's first frame was recorded.
var start_time := 0.0
## The ghost's playback (built when the ghost enters the tree).
var playback: UltraReplayPlayback
## The ghost's model holder (built when the ghost enters the tree).
var player: UltraReplayPlayer


func _get_configuration_warnings() -> PackedStringArray:
	if model_scene == null:
		return PackedStringArray(["Set Model Scene (e.g. the mannequin): the ghost's body."])
	return PackedStringArray()


func _ready() -> void:
	if Engine.is_editor_hint():
		return
	player = UltraReplayPlayer.new()
	player.name = "GhostModel"
	if model_scene != null:
		var model := model_scene.instantiate()
		player.add_child(model)
		var skeletons := model.find_children("*", "Skeleton3D", true, false)
		if model is Skeleton3D:
			skeletons.push_front(model)
		player.skeleton = skeletons[0] as Skeleton3D if not skeletons.is_empty() else null
		tint(model, color)
	add_child(player)
	player.silence_modifiers()
	if player.skeleton != null:
		quiet(player)
	playback = UltraReplayPlayback.new()
	playback.name = "GhostPlayback"
	playback.player = player
	add_child(playback)
	playback.replay = replay


## The frame recorded at the clock's [param seconds] (the nearest, clamped to the replay; −1
## without a replay).
func frame_for_time(seconds: float) -> int:
	if replay == null or replay.frame_count() == 0 or not is_finite(seconds):
		return -1
	var rate := replay.frame_rate if replay.frame_rate > 0.0 else 60.0
	return clampi(roundi((seconds - start_time) * rate), 0, replay.frame_count() - 1)


## The clock's time, seconds, at which frame [param index] was recorded.
func time_of_frame(index: int) -> float:
	var rate := 60.0 if replay == null or replay.frame_rate <= 0.0 else replay.frame_rate
	return start_time + index / rate


## Poses the ghost as the run was at the clock's [param seconds]; returns the frame shown (−1:
## none; a hidden ghost shows none and costs nothing).
func show_time(seconds: float) -> int:
	if not visible or playback == null:
		return -1
	var index := frame_for_time(seconds)
	if index >= 0:
		playback.seek(index)
	return index


## Stops everything under [param node] that would animate the model by itself: the scripts'
## own processing (a player model's animators) and the scripts listening to its skeleton's
## updates, so posing the ghost costs the pose only.
static func quiet(node: Node) -> void:
	var nodes := node.find_children("*", "", true, false)
	nodes.push_front(node)
	for found in nodes:
		if found.get_script() != null and not found is UltraReplayPlayer:
			found.set_process(false)
			found.set_physics_process(false)
		var skeleton := found as Skeleton3D
		if skeleton != null:
			for connection: Dictionary in skeleton.skeleton_updated.get_connections():
				var listener := connection["callable"] as Callable
				# Scripts' listeners only: the engine's bone attachments carry the meshes.
				var target := listener.get_object()
				if target != null and target.get_script() != null:
					skeleton.skeleton_updated.disconnect(listener)


## Draws every mesh under [param node] translucent in [param tint_color] (one shared material
## override; no shadow cast); returns how many meshes it changed.
static func tint(node: Node, tint_color: Color) -> int:
	var material := StandardMaterial3D.new()
	material.albedo_color = tint_color
	material.transparency = BaseMaterial3D.TRANSPARENCY_ALPHA
	material.shading_mode = BaseMaterial3D.SHADING_MODE_PER_PIXEL
	material.emission_enabled = true
	material.emission = Color(tint_color.r, tint_color.g, tint_color.b) * 0.35
	var changed := 0
	var meshes := node.find_children("*", "GeometryInstance3D", true, false)
	if node is GeometryInstance3D:
		meshes.push_front(node)
	for found in meshes:
		var geometry := found as GeometryInstance3D
		geometry.material_override = material
		geometry.cast_shadow = GeometryInstance3D.SHADOW_CASTING_SETTING_OFF
		changed += 1
	return changed
