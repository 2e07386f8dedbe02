class_name UltraDebugDrawer
extends Node3D
## The node that draws [UltraDebugDraw]'s items: every frame it rebuilds two line meshes (one drawn
## on top of everything, one depth-tested) from the items alive, then ages them.
##
## Created by [UltraDebugDraw] on first use and freed when drawing is switched off.

## What an item draws.
enum Kind { LINE, ARROW, SPHERE, BOX, CAPSULE, SHAPE, MOTION }


## One queued drawing.
class Item:
	extends RefCounted
	## What to draw.
	var kind := Kind.LINE
	## Where (for a line: its start in the origin).
	var transform := Transform3D.IDENTITY
	## Its colour.
	var color := Color.WHITE
	## Seconds it stays (0: one frame).
	var duration := 0.0
	## Seconds it has been drawn.
	var age := 0.0
	## Drawn over everything (true) or hidden by geometry.
	var on_top := true
	## Kind-specific values: to, radius, size, height, shape, motion.
	var data: Dictionary = {}


var _items: Array[Item] = []
var _meshes: Array[ImmediateMesh] = []
var _segments := 0
var _line_cache: Dictionary = {}


func _ready() -> void:
	# Drawing goes on while the game is paused (replay playback freezes the live scene).
	process_mode = Node.PROCESS_MODE_ALWAYS
	top_level = true
	process_priority = 1 << 20
	for on_top: bool in [false, true]:
		var mesh := ImmediateMesh.new()
		var instance := MeshInstance3D.new()
		instance.mesh = mesh
		instance.cast_shadow = GeometryInstance3D.SHADOW_CASTING_SETTING_OFF
		instance.material_override = _material(on_top)
		add_child(instance)
		_meshes.append(mesh)


## Queues [param item].
func add(item: Item) -> void:
	_items.append(item)


## Items alive.
func item_count() -> int:
	return _items.size()


## Line segments drawn in the last frame (for tests and statistics).
func segment_count() -> int:
	return _segments


func _process(delta: float) -> void:
	redraw()
	var alive: Array[Item] = []
	for item in _items:
		item.age += delta
		if item.age < item.duration:
			alive.append(item)
	_items = alive


## Rebuilds the meshes from the items alive now.
func redraw() -> void:
	_segments = 0
	for index in _meshes.size():
		var mesh := _meshes[index]
		mesh.clear_surfaces()
		var on_top := index == 1
		var started := false
		for item in _items:
			if item.on_top != on_top:
				continue
			if not started:
				mesh.surface_begin(Mesh.PRIMITIVE_LINES)
				started = true
			_draw_item(mesh, item)
		if started:
			mesh.surface_end()


func _draw_item(mesh: ImmediateMesh, item: Item) -> void:
	mesh.surface_set_color(item.color)
	var t := item.transform
	match item.kind:
		Kind.LINE:
			_segment(mesh, t.origin, item.data["to"] as Vector3)
		Kind.ARROW:
			_arrow(mesh, t.origin, item.data["to"] as Vector3)
		Kind.SPHERE:
			_sphere(mesh, t, item.data["radius"] as float)
		Kind.BOX:
			_box(mesh, t, item.data["size"] as Vector3)
		Kind.CAPSULE:
			_capsule(mesh, t, item.data["radius"] as float, item.data["height"] as float)
		Kind.SHAPE:
			_shape(mesh, t, item.data["shape"] as Shape3D)
		Kind.MOTION:
			var shape := item.data["shape"] as Shape3D
			var motion := item.data["motion"] as Vector3
			_shape(mesh, t, shape)
			_shape(mesh, t.translated(motion), shape)
			var progress := 1.0 if item.duration <= 0.0 else clampf(item.age / item.duration, 0, 1)
			_shape(mesh, t.translated(motion * progress), shape)
			_segment(mesh, t.origin, t.origin + motion)


func _segment(mesh: ImmediateMesh, a: Vector3, b: Vector3) -> void:
	mesh.surface_add_vertex(a)
	mesh.surface_add_vertex(b)
	_segments += 1


func _arrow(mesh: ImmediateMesh, from: Vector3, to: Vector3) -> void:
	_segment(mesh, from, to)
	var direction := to - from
	var length := direction.length()
	if length < 1e-5:
		return
	var forward := direction / length
	var side := forward.cross(Vector3.UP if absf(forward.y) < 0.9 else Vector3.RIGHT).normalized()
	var head := minf(0.15, length * 0.3)
	_segment(mesh, to, to - forward * head + side * head * 0.5)
	_segment(mesh, to, to - forward * head - side * head * 0.5)


func _circle(
	mesh: ImmediateMesh, t: Transform3D, axis_a: Vector3, axis_b: Vector3, r: float
) -> void:
	var previous := t * (axis_a * r)
	for i in range(1, UltraDebugDraw.CIRCLE_SEGMENTS + 1):
		var angle := TAU * i / UltraDebugDraw.CIRCLE_SEGMENTS
		var point := t * ((axis_a * cos(angle) + axis_b * sin(angle)) * r)
		_segment(mesh, previous, point)
		previous = point


func _sphere(mesh: ImmediateMesh, t: Transform3D, radius: float) -> void:
	_circle(mesh, t, Vector3.RIGHT, Vector3.UP, radius)
	_circle(mesh, t, Vector3.UP, Vector3.BACK, radius)
	_circle(mesh, t, Vector3.BACK, Vector3.RIGHT, radius)


func _box(mesh: ImmediateMesh, t: Transform3D, size: Vector3) -> void:
	var h := size * 0.5
	var corners: Array[Vector3] = []
	for i in 8:
		var c := Vector3(h.x if i & 1 else -h.x, h.y if i & 2 else -h.y, h.z if i & 4 else -h.z)
		corners.append(t * c)
	for i in 8:
		for bit: int in [1, 2, 4]:
			if i & bit == 0:
				_segment(mesh, corners[i], corners[i | bit])


func _capsule(mesh: ImmediateMesh, t: Transform3D, radius: float, height: float) -> void:
	var half := maxf(height * 0.5 - radius, 0.0)
	var top := t.translated_local(Vector3(0, half, 0))
	var bottom := t.translated_local(Vector3(0, -half, 0))
	_circle(mesh, top, Vector3.RIGHT, Vector3.BACK, radius)
	_circle(mesh, bottom, Vector3.RIGHT, Vector3.BACK, radius)
	_circle(mesh, top, Vector3.RIGHT, Vector3.UP, radius)
	_circle(mesh, bottom, Vector3.RIGHT, Vector3.UP, radius)
	_circle(mesh, top, Vector3.BACK, Vector3.UP, radius)
	_circle(mesh, bottom, Vector3.BACK, Vector3.UP, radius)
	for side: Vector3 in [Vector3.RIGHT, Vector3.LEFT, Vector3.BACK, Vector3.FORWARD]:
		_segment(mesh, top * (side * radius), bottom * (side * radius))


func _shape(mesh: ImmediateMesh, t: Transform3D, shape: Shape3D) -> void:
	if shape is SphereShape3D:
		_sphere(mesh, t, (shape as SphereShape3D).radius)
	elif shape is BoxShape3D:
		_box(mesh, t, (shape as BoxShape3D).size)
	elif shape is CapsuleShape3D:
		var capsule := shape as CapsuleShape3D
		_capsule(mesh, t, capsule.radius, capsule.height)
	elif shape is CylinderShape3D:
		var cylinder := shape as CylinderShape3D
		var half := cylinder.height * 0.5
		_circle(
			mesh,
			t.translated_local(Vector3(0, half, 0)),
			Vector3.RIGHT,
			Vector3.BACK,
			cylinder.radius
		)
		_circle(
			mesh,
			t.translated_local(Vector3(0, -half, 0)),
			Vector3.RIGHT,
			Vector3.BACK,
			cylinder.radius
		)
		for side: Vector3 in [Vector3.RIGHT, Vector3.LEFT, Vector3.BACK, Vector3.FORWARD]:
			_segment(
				mesh,
				t * (side * cylinder.radius + Vector3(0, half, 0)),
				t * (side * cylinder.radius - Vector3(0, half, 0))
			)
	elif shape is SeparationRayShape3D:
		_segment(mesh, t.origin, t * Vector3(0, 0, (shape as SeparationRayShape3D).length))
	else:
		# Convex, concave, height maps…: the engine's own debug lines for the shape.
		var lines := _debug_lines(shape)
		for i in range(0, lines.size() - 1, 2):
			_segment(mesh, t * lines[i], t * lines[i + 1])


## The line segments (pairs of points) of [param shape]'s debug mesh, cached per shape.
func _debug_lines(shape: Shape3D) -> PackedVector3Array:
	var cached: Variant = _line_cache.get(shape)
	if cached is PackedVector3Array:
		return cached as PackedVector3Array
	var lines := PackedVector3Array()
	var mesh := shape.get_debug_mesh()
	for surface in mesh.get_surface_count():
		var arrays := mesh.surface_get_arrays(surface)
		lines.append_array(arrays[Mesh.ARRAY_VERTEX] as PackedVector3Array)
	if _line_cache.size() > 256:
		_line_cache.clear()
	_line_cache[shape] = lines
	return lines


static func _material(on_top: bool) -> StandardMaterial3D:
	var material := StandardMaterial3D.new()
	material.shading_mode = BaseMaterial3D.SHADING_MODE_UNSHADED
	material.vertex_color_use_as_albedo = true
	material.no_depth_test = on_top
	material.render_priority = 10 if on_top else 0
	material.transparency = BaseMaterial3D.TRANSPARENCY_ALPHA
	return material
