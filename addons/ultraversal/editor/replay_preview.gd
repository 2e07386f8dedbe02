@tool
extends Node3D
## The scrubbed frame in the editor's 3D viewport: the model posed as recorded and the frame's
## casts as lines (green: did what was meant, red: did not). It is added to the edited scene
## without an owner, so it is never saved into the scene file.

const UltraFrameDrawer := preload("res://addons/ultraversal/debug_draw/ultra_frame_drawer.gd")
const UltraReplayData := preload("res://addons/ultraversal/replay/ultra_replay_data.gd")
const UltraReplayFrame := preload("res://addons/ultraversal/replay/ultra_replay_frame.gd")

## The model the pose is shown on (a scene with a Skeleton3D).
var model_scene: PackedScene
## The replay's bone names: each recorded pose goes to the model's bone of that name (empty: by
## bone index).
var bone_names := PackedStringArray()

var _model: Node3D
var _modifier: UltraReplayPoseModifier
var _skeleton: Skeleton3D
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
	_ensure_model()
	if _model != null and _skeleton != null and frame.model_transform.is_finite():
		var skeleton_in_model := (
			_model.global_transform.affine_inverse() * _skeleton.global_transform
		)
		_model.global_transform = frame.model_transform * skeleton_in_model.affine_inverse()
	if _modifier != null:
		_modifier.bone_names = bone_names
		_modifier.frame = frame
	_draw_casts(frame)


## Line segments drawn for the last frame (for tests).
func segment_count() -> int:
	return _segments


func _ensure_model() -> void:
	if _model != null or model_scene == null:
		return
	_model = model_scene.instantiate() as Node3D
	if _model == null:
		return
	add_child(_model)
	var skeletons := _model.find_children("*", "Skeleton3D", true, false)
	if skeletons.is_empty():
		return
	var skeleton := skeletons[0] as Skeleton3D
	_skeleton = skeleton
	for child in skeleton.get_children():
		if child is SkeletonModifier3D:
			(child as SkeletonModifier3D).active = false
	_modifier = UltraReplayPoseModifier.new()
	skeleton.add_child(_modifier)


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
