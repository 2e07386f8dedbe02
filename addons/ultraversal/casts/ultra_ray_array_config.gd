@tool
class_name UltraRayArrayConfig
extends Resource
## A grid of parallel rays (vertical unless rotated), described in the body's space: where the grid
## sits, how long the rays are, and how many there are along X and Z.
##
## [method UltraPlayer.ray_cast_array] casts it from the player's
## [member UltraPlayer.body_transform] and returns an UltraRayArrayResult. Every ray starts at
## [code]position + basis · (x_offset, 0, z_offset)[/code] and goes [member length] metres along
## [code]basis · DOWN[/code], where [code]basis = Basis.from_euler(rotation)[/code].
## [codeblock]
## var config := UltraRayArrayConfig.new()
## config.position = Vector3(0, 1, -0.4)   # 1 m up, 40 cm in front of the body
## config.length = 1.5
## config.x_axis = UltraRayArrayAxis.create(5, 0.1)   # a row of 5 rays across
## var result := player.ray_cast_array(config)
## if result.all_hit() and result.all_within_steepness(deg_to_rad(30)):
##     ...
## [/codeblock]

@export_group("Placement")
## Where the grid's origin is, in the body's space (x right, y up, −z forward), in metres.
@export var position := Vector3.ZERO:
	set(value):
		position = value
		emit_changed()
## How far each ray reaches from its start, in metres.
@export_range(0.0, 10.0, 0.01, "or_greater", "suffix:m") var length := 1.0:
	set(value):
		length = value
		emit_changed()
## The grid's rotation in the body's space (rotates the grid and the rays' direction).
@export_custom(PROPERTY_HINT_RANGE, "-360,360,0.1,radians_as_degrees") var rotation := Vector3.ZERO:
	set(value):
		rotation = value
		emit_changed()

@export_group("Grid")
## The rays across the body (its X axis).
@export var x_axis: UltraRayArrayAxis = UltraRayArrayAxis.new():
	set(value):
		x_axis = value
		emit_changed()
## The rays along the body (its Z axis; negative is forward).
@export var z_axis: UltraRayArrayAxis = UltraRayArrayAxis.new():
	set(value):
		z_axis = value
		emit_changed()

@export_group("Casting")
## Prefix of every ray's id in the cast records: [code]"<prefix>/<x index>,<z index>"[/code].
@export var id_prefix := "ray_array"
## Whether a ray that starts inside a solid reports a hit (marked [member UltraCastRecord.inside]).
@export var hit_from_inside := false
## Whether the rays are meant to hit (only decides the records' success colour).
@export var hit_intended := true


## One ray of the grid, in the body's space.
class LocalRay:
	extends RefCounted
	## Index along the X axis.
	var x_index := 0
	## Index along the Z axis.
	var z_index := 0
	## The ray's grid offsets (x, z) before rotation, in metres.
	var offset := Vector2.ZERO
	## Start, in the body's space.
	var from := Vector3.ZERO
	## End, in the body's space.
	var to := Vector3.ZERO


## The lengths the body fit scales ([UltraBodyFit]), each by the measure it follows.
static func body_fit_table() -> Dictionary:
	return {
		&"position": UltraBodyFit.Rule.INHERIT,
		&"length": UltraBodyFit.Rule.INHERIT,
		&"x_axis": UltraBodyFit.Rule.INHERIT,
		&"z_axis": UltraBodyFit.Rule.INHERIT,
	}


## Every ray of the grid in the body's space, X index fastest:
## (0,0), (1,0), …, (count_x − 1, 0), (0,1), …
func local_rays() -> Array[LocalRay]:
	var basis := Basis.from_euler(rotation)
	var direction := basis * Vector3.DOWN * length
	var x := x_axis if x_axis != null else UltraRayArrayAxis.new()
	var z := z_axis if z_axis != null else UltraRayArrayAxis.new()
	var rays: Array[LocalRay] = []
	for zi in z.count:
		for xi in x.count:
			var ray := LocalRay.new()
			ray.x_index = xi
			ray.z_index = zi
			ray.offset = Vector2(x.offset_of(xi), z.offset_of(zi))
			ray.from = position + basis * Vector3(ray.offset.x, 0.0, ray.offset.y)
			ray.to = ray.from + direction
			rays.append(ray)
	return rays


## The id of the ray at ([param x_index], [param z_index]) in the cast records.
func ray_id(x_index: int, z_index: int) -> String:
	return "%s/%d,%d" % [id_prefix, x_index, z_index]
