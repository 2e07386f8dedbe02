@tool
extends MeshInstance3D
## Draws a limb's last IK solve with lines, in the editor and at runtime: the triangle
## root–elbow–end (yellow), the limb vector root → end (white), the elbow base on it (cyan
## cross) and the bend vector from the base to the elbow (magenta), of length h. Lines are
## thin tubes (a plain line is one pixel wide).
##
## It reads [member UltraLimbAnimator.pose] (the UltraLimbPose of the last skeleton update,
## in the skeleton's space) every frame and rebuilds one [ImmediateMesh]. The elbow base is the
## elbow projected on the limb vector: [code]elbow_base = lerp(root, end, weight)[/code], and
## [code]elbow = elbow_base + bend_direction · h[/code].

const UltraLimbPose := preload("res://addons/ultraversal/ik/ultra_limb_pose.gd")

## Line colours.
const TRIANGLE := Color(1.0, 0.85, 0.2)
const LIMB_VECTOR := Color(1.0, 1.0, 1.0)
const ELBOW_BASE := Color(0.2, 0.95, 1.0)
const BEND := Color(1.0, 0.3, 0.9)

## The limb whose solve is drawn.
@export var limb: UltraLimbAnimator:
	set(value):
		limb = value
		update_configuration_warnings()
## Size of the crosses on the joints (metres).
@export_range(0.005, 0.2, 0.005, "suffix:m") var cross_size := 0.03
## Thickness of the lines (metres): each is drawn as a thin square tube, visible at any zoom.
@export_range(0.0005, 0.02, 0.0005, "suffix:m") var thickness := 0.004

## How many line segments the last frame drew.
var drawn_segments := 0

var _lines := ImmediateMesh.new()


func _ready() -> void:
	mesh = _lines
	top_level = true
	global_transform = Transform3D.IDENTITY
	var material := StandardMaterial3D.new()
	material.shading_mode = BaseMaterial3D.SHADING_MODE_UNSHADED
	material.vertex_color_use_as_albedo = true
	material.no_depth_test = true
	material.cull_mode = BaseMaterial3D.CULL_DISABLED
	material_override = material
	cast_shadow = GeometryInstance3D.SHADOW_CASTING_SETTING_OFF


func _process(_delta: float) -> void:
	_lines.clear_surfaces()
	drawn_segments = 0
	var skeleton := limb.get_skeleton() if limb != null else null
	if skeleton == null:
		return
	var pose := limb.pose
	var to_world := skeleton.global_transform
	var root := to_world * pose.root
	var elbow := to_world * pose.elbow
	var end := to_world * pose.end
	var base := to_world * elbow_base(pose)
	_lines.surface_begin(Mesh.PRIMITIVE_TRIANGLES)
	_line(root, elbow, TRIANGLE)
	_line(elbow, end, TRIANGLE)
	_line(end, root, LIMB_VECTOR)
	_line(base, elbow, BEND)
	_cross(base, ELBOW_BASE)
	_cross(elbow, TRIANGLE)
	_lines.surface_end()


## Where the elbow's height meets the limb vector: the elbow projected on root → end.
static func elbow_base(pose: UltraLimbPose) -> Vector3:
	var limb_vector := pose.end - pose.root
	var length_squared := limb_vector.length_squared()
	if length_squared < 1e-12:
		return pose.root
	var weight := (pose.elbow - pose.root).dot(limb_vector) / length_squared
	return pose.root.lerp(pose.end, weight)


## One segment as a square tube of [member thickness]: four long faces, two triangles each.
func _line(from: Vector3, to: Vector3, colour: Color) -> void:
	var along := to - from
	if along.length_squared() < 1e-12:
		return
	var u := along.cross(Vector3.UP if absf(along.normalized().y) < 0.9 else Vector3.RIGHT)
	u = u.normalized() * thickness * 0.5
	var v := along.cross(u).normalized() * thickness * 0.5
	var corners: Array[Vector3] = [u + v, u - v, -u - v, -u + v]
	_lines.surface_set_color(colour)
	for i in 4:
		var a := corners[i]
		var b := corners[(i + 1) % 4]
		for point: Vector3 in [from + a, to + a, to + b, from + a, to + b, from + b]:
			_lines.surface_add_vertex(point)
	drawn_segments += 1


func _cross(at: Vector3, colour: Color) -> void:
	var s := cross_size
	for axis: Vector3 in [Vector3.RIGHT, Vector3.UP, Vector3.BACK]:
		_line(at - axis * s, at + axis * s, colour)


func _get_configuration_warnings() -> PackedStringArray:
	if limb == null:
		return PackedStringArray(["Set Limb to the UltraLimbAnimator whose solve is drawn."])
	return PackedStringArray()
