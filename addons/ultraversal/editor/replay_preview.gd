@tool
extends Node3D
## The scrubbed frame in the editor's 3D viewport: the model posed as recorded and the frame's
## casts as lines (green: did what was meant, red: did not), and, comparing two runs, the second
## run's pose as a translucent ghost ([method show_ghost]). It is added to the edited scene
## without an owner, so it is never saved into the scene file.

const UltraFrameDrawer := preload("res://addons/ultraversal/debug_draw/ultra_frame_drawer.gd")
const UltraReplayData := preload("res://addons/ultraversal/replay/ultra_replay_data.gd")
const UltraReplayFrame := preload("res://addons/ultraversal/replay/ultra_replay_frame.gd")

## The model the pose is shown on (a scene with a Skeleton3D).
var model_scene: PackedScene
## The second run's ghost colour (alpha: how opaque).
var ghost_color := Color(0.2, 0.7, 1.0, 0.5)
## The replay's bone names: each recorded pose goes to the model's bone of that name (empty: by
## bone index).
var bone_names := PackedStringArray()

var _model: Node3D
var _modifier: UltraReplayPoseModifier
var _skeleton: Skeleton3D
var _ghost: Node3D
var _ghost_modifier: UltraReplayPoseModifier
var _ghost_skeleton: Skeleton3D
var _lines: MeshInstance3D
var _mesh := ImmediateMesh.new()
var _segments := 0


func _ready() -> void:
	name = "UltraversalReplayPreview"
	_lines = MeshInstance3D.new()
	_lines.mesh = _mesh
	var material := StandardMaterial3D.new()
	material.shading_mode = BaseMaterial3D.SHADING_MODE_UNSHADED
	material.vertex_color_use_as_albedo = true
	material.no_depth_test = true
	_lines.material_override = material
	add_child(_lines)


## Shows [param frame]: the pose at its position, and its casts.
func show_frame(frame: UltraReplayFrame) -> void:
	if frame == null:
		return
	if _model == null:
		var parts := _make_model()
		if not parts.is_empty():
			_model = parts[0]
			_skeleton = parts[1]
			_modifier = parts[2]
	_place(_model, _skeleton, _modifier, frame)
	_draw_casts(frame)


## Shows [param frame] of the second run as a translucent ghost ([code]null[/code] hides it).
func show_ghost(frame: UltraReplayFrame) -> void:
	if frame == null or not frame.has_model:
		if _ghost != null:
			_ghost.visible = false
		return
	if _ghost == null:
		var parts := _make_model()
		if parts.is_empty():
			return
		_ghost = parts[0]
		_ghost_skeleton = parts[1]
		_ghost_modifier = parts[2]
		_ghost.name = "SecondRunGhost"
		UltraReplayGhost.tint(_ghost, ghost_color)
	_ghost.visible = true
	_place(_ghost, _ghost_skeleton, _ghost_modifier, frame)


## Whether the second run's ghost is shown.
func ghost_shown() -> bool:
	return _ghost != null and _ghost.visible


## Line segments drawn for the last frame (for tests).
func segment_count() -> int:
	return _segments


## A new copy of the model under this node, its modifiers off and a pose modifier added:
## [code][model, skeleton, modifier][/code], or empty without a model with a skeleton.
func _make_model() -> Array:
	if model_scene == null:
		return []
	var model := model_scene.instantiate() as Node3D
	if model == null:
		return []
	add_child(model)
	var skeletons := model.find_children("*", "Skeleton3D", true, false)
	if skeletons.is_empty():
		return [model, null, null]
	var skeleton := skeletons[0] as Skeleton3D
	for child in skeleton.get_children():
		if child is SkeletonModifier3D:
			(child as SkeletonModifier3D).active = false
	var modifier := UltraReplayPoseModifier.new()
	skeleton.add_child(modifier)
	return [model, skeleton, modifier]


## Stands [param model] so its skeleton is where [param frame]'s was, posed by [param modifier].
func _place(
	model: Node3D, skeleton: Skeleton3D, modifier: UltraReplayPoseModifier, frame: UltraReplayFrame
) -> void:
	if model != null and skeleton != null and frame.model_transform.is_finite():
		var skeleton_in_model := model.global_transform.affine_inverse() * skeleton.global_transform
		model.global_transform = frame.model_transform * skeleton_in_model.affine_inverse()
	if modifier != null:
		modifier.bone_names = bone_names
		modifier.frame = frame


func _draw_casts(frame: UltraReplayFrame) -> void:
	_mesh.clear_surfaces()
	_segments = 0
	var casts: Array = []
	for cast: Variant in UltraReplayData.array(frame.player.get("casts")):
		if cast is Dictionary:
			casts.append(cast)
	if casts.is_empty():
		return
	_mesh.surface_begin(Mesh.PRIMITIVE_LINES)
	for cast: Dictionary in casts:
		var data := cast
		var ok := UltraReplayData.flag(data.get("success"))
		_mesh.surface_set_color(
			UltraFrameDrawer.SUCCESS_COLOR if ok else UltraFrameDrawer.FAILURE_COLOR
		)
		if data.has("from"):
			var from := UltraFrameDrawer.vector(data.get("from"), Vector3.ZERO)
			var to := UltraFrameDrawer.vector(data.get("to"), from)
			if UltraReplayData.flag(data.get("hit")):
				to = UltraFrameDrawer.vector(data.get("point"), to)
			_mesh.surface_add_vertex(from)
			_mesh.surface_add_vertex(to)
			_segments += 1
		else:
			var at := UltraFrameDrawer.transform(data.get("transform")).origin
			var motion := UltraFrameDrawer.vector(data.get("motion"), Vector3.ZERO)
			for axis: Vector3 in [Vector3.RIGHT, Vector3.UP, Vector3.BACK]:
				_mesh.surface_add_vertex(at - axis * 0.1)
				_mesh.surface_add_vertex(at + axis * 0.1)
				_segments += 1
			if motion != Vector3.ZERO:
				_mesh.surface_add_vertex(at)
				_mesh.surface_add_vertex(at + motion)
				_segments += 1
	_mesh.surface_end()
