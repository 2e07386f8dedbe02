class_name CourseGeometry
extends RefCounted
## Builds level blocks in code: static boxes, slopes, steps, stairs and ceilings on the
## [code]world[/code] physics layer (layer 1), drawn with the shared grid material.
##
## Used by the test course ([code]test_course.tscn[/code]) and by the test suites' level builder,
## so both make exactly the same geometry. Every block is a [StaticBody3D] with a box collision
## shape and a box mesh; positions are global when the parent sits at the origin.
## [codeblock]
## CourseGeometry.flat_floor(self, Vector2(40, 40))
## CourseGeometry.slope(self, 20.0, Vector3(0, 0, -5), 6.0, 2.0)
## CourseGeometry.step(self, 0.2, Vector3(3, 0, -2))
## [/codeblock]

## The physics layer of every block: layer 1, "world".
const WORLD_LAYER := 1
## How thick slopes, floors and ceilings are, in metres.
const SLAB_THICKNESS := 0.4
const _GRID_SHADER := preload("res://scenes/materials/grid.gdshader")

static var _materials: Dictionary = {}


## The shared grid material in [param color] (one material per colour).
static func grid_material(color: Color = Color(0.42, 0.44, 0.48)) -> ShaderMaterial:
	var key := color.to_html()
	if _materials.has(key):
		return _materials[key]
	var material := ShaderMaterial.new()
	material.shader = _GRID_SHADER
	material.set_shader_parameter(&"base_color", color)
	material.set_shader_parameter(&"line_color", color.darkened(0.3))
	_materials[key] = material
	return material


## A static box of [param size] at [param transform] (its centre) under [param parent].
static func box(
	parent: Node,
	size: Vector3,
	transform: Transform3D,
	color: Color = Color(0.42, 0.44, 0.48),
	block_name: String = "Box"
) -> StaticBody3D:
	var body := StaticBody3D.new()
	body.name = block_name
	body.collision_layer = WORLD_LAYER
	body.collision_mask = 0
	body.transform = transform
	var shape := BoxShape3D.new()
	shape.size = size
	var collision := CollisionShape3D.new()
	collision.name = "Collision"
	collision.shape = shape
	body.add_child(collision)
	var mesh := BoxMesh.new()
	mesh.size = size
	mesh.material = grid_material(color)
	var visual := MeshInstance3D.new()
	visual.name = "Mesh"
	visual.mesh = mesh
	body.add_child(visual)
	parent.add_child(body, true)
	return body


## A flat floor of [param size] (x, z) whose top is at [param top_y], centred on
## [param center] (x, z).
static func flat_floor(
	parent: Node, size: Vector2, top_y: float = 0.0, center: Vector2 = Vector2.ZERO
) -> StaticBody3D:
	var at := Vector3(center.x, top_y - SLAB_THICKNESS * 0.5, center.y)
	return box(
		parent,
		Vector3(size.x, SLAB_THICKNESS, size.y),
		Transform3D(Basis.IDENTITY, at),
		Color(0.36, 0.38, 0.42),
		"Floor"
	)


## A ramp rising at [param angle_degrees] away from [param start] (the middle of its lower edge,
## on the surface) along [param yaw]'s forward (−Z at yaw 0), [param length] metres along the
## surface and [param width] wide.
static func slope(
	parent: Node,
	angle_degrees: float,
	start: Vector3,
	length: float = 6.0,
	width: float = 2.0,
	yaw: float = 0.0
) -> StaticBody3D:
	var angle := deg_to_rad(angle_degrees)
	var basis := Basis(Vector3.UP, yaw) * Basis(Vector3.RIGHT, angle)
	var surface_middle := start + basis * (Vector3.FORWARD * length * 0.5)
	var center := surface_middle - basis * (Vector3.UP * SLAB_THICKNESS * 0.5)
	return box(
		parent,
		Vector3(width, SLAB_THICKNESS, length),
		Transform3D(basis, center),
		Color(0.45, 0.52, 0.6),
		"Slope%d" % roundi(angle_degrees)
	)


## A block whose top is [param height] above [param base] (the middle of its footprint on the
## ground), [param size] (x, z) wide.
static func step(
	parent: Node, height: float, base: Vector3, size: Vector2 = Vector2(2.0, 1.0)
) -> StaticBody3D:
	return box(
		parent,
		Vector3(size.x, height, size.y),
		Transform3D(Basis.IDENTITY, base + Vector3.UP * height * 0.5),
		Color(0.62, 0.43, 0.27),
		"Step%dcm" % roundi(height * 100.0)
	)


## [param count] steps of [param rise] × [param run] climbing forward (−Z) from [param base]
## (the middle of the first step's front edge on the ground), [param width] wide.
static func staircase(
	parent: Node,
	base: Vector3,
	count: int = 6,
	rise: float = 0.18,
	run: float = 0.3,
	width: float = 2.0
) -> Node3D:
	var stairs := Node3D.new()
	stairs.name = "Staircase"
	parent.add_child(stairs, true)
	for i in count:
		var height := rise * (i + 1)
		var foot := base + Vector3(0.0, 0.0, -run * (i + 0.5))
		var block := step(stairs, height, foot, Vector2(width, run))
		block.name = "Stair%d" % i
	return stairs


## A slab whose underside is [param clearance] above [param base] (the middle of the covered
## area on the ground), covering [param size] (x, z).
static func ceiling(
	parent: Node, clearance: float, base: Vector3, size: Vector2 = Vector2(2.0, 2.0)
) -> StaticBody3D:
	var center := base + Vector3.UP * (clearance + SLAB_THICKNESS * 0.5)
	return box(
		parent,
		Vector3(size.x, SLAB_THICKNESS, size.y),
		Transform3D(Basis.IDENTITY, center),
		Color(0.55, 0.4, 0.55),
		"Ceiling"
	)
