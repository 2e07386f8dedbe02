@tool
class_name UltraRayArrayAxis
extends Resource
## One axis of a ray array: how many rays, how far apart, and which side of the origin they go.
##
## [codeblock]
## CENTERED  count 3, spacing 0.2 → −0.2, 0, 0.2
## POSITIVE  count 3, spacing 0.2 →  0, 0.2, 0.4
## NEGATIVE  count 3, spacing 0.2 →  0, −0.2, −0.4
## [/codeblock]

## Where the rays of the axis go relative to the array's position.
enum Offset {
	CENTERED,  ## Spread evenly on both sides (the middle ray at 0 for an odd count).
	POSITIVE,  ## From 0 towards the axis' positive direction.
	NEGATIVE,  ## From 0 towards the axis' negative direction.
}

## How many rays along this axis (at least 1).
@export_range(1, 64, 1, "or_greater") var count := 1:
	set(value):
		count = maxi(1, value)
		emit_changed()
## The distance between neighbouring rays, in metres.
@export_range(0.0, 2.0, 0.01, "or_greater", "suffix:m") var spacing := 0.1:
	set(value):
		spacing = value
		emit_changed()
## Which side of the array's position the rays go.
@export var offset_behaviour := Offset.CENTERED:
	set(value):
		offset_behaviour = value
		emit_changed()


## The lengths the body fit scales ([UltraBodyFit]), each by the measure it follows.
static func body_fit_table() -> Dictionary:
	return {
		&"spacing": UltraBodyFit.Rule.INHERIT,
	}


## An axis of [param ray_count] rays [param ray_spacing] apart, placed by [param behaviour].
static func create(
	ray_count: int, ray_spacing: float, behaviour: Offset = Offset.CENTERED
) -> UltraRayArrayAxis:
	var axis := UltraRayArrayAxis.new()
	axis.count = ray_count
	axis.spacing = ray_spacing
	axis.offset_behaviour = behaviour
	return axis


## The offset of ray [param index] (0 ≤ index < count) along the axis, in metres.
func offset_of(index: int) -> float:
	match offset_behaviour:
		Offset.POSITIVE:
			return index * spacing
		Offset.NEGATIVE:
			return -index * spacing
		_:
			return (index - (count - 1) * 0.5) * spacing


## Every ray's offset along the axis, in index order.
func offsets() -> PackedFloat32Array:
	var values := PackedFloat32Array()
	for i in count:
		values.append(offset_of(i))
	return values
