extends RefCounted
## What a ray array found: one [UltraRayArrayResult.Ray] per ray of the grid, and the questions the
## states ask of them (did all hit, is any surface too steep, which contact is highest …).
##
## Made by [method UltraPlayer.ray_cast_array] (or [method from_casts] in tests). Rays keep the grid
## order of [method UltraRayArrayConfig.local_rays] (X index fastest).
## [codeblock]
## var row := player.ray_cast_array(slide_rays)
## if row.hit_count() < threshold:
##     switch_state(Crouching)
## var highest := row.ordered_by_y()[0]
## [/codeblock]

const UltraRayArrayResult := preload("res://addons/ultraversal/casts/ultra_ray_array_result.gd")


## One ray of the array and its cast.
class Ray:
	extends RefCounted
	## Index along the X axis.
	var x_index := 0
	## Index along the Z axis.
	var z_index := 0
	## The ray's grid offsets (x, z), in metres, before rotation.
	var offset := Vector2.ZERO
	## The cast (hit, point, normal, inside …).
	var cast: UltraCastRecord

	## Whether the ray hit something (a hit from inside counts).
	var hit: bool:
		get:
			return cast.hit
	## Whether the ray started inside a solid.
	var inside: bool:
		get:
			return cast.inside
	## Where it hit (global).
	var point: Vector3:
		get:
			return cast.point
	## The normal where it hit.
	var normal: Vector3:
		get:
			return cast.normal


## Every ray, in grid order.
var rays: Array[Ray] = []


## A result from casts made elsewhere: [param casts] in grid order for a grid of
## [param config]'s size (the offsets come from [param config]).
static func from_casts(
	config: UltraRayArrayConfig, casts: Array[UltraCastRecord]
) -> UltraRayArrayResult:
	var result := UltraRayArrayResult.new()
	var local := config.local_rays()
	for i in mini(local.size(), casts.size()):
		var ray := Ray.new()
		ray.x_index = local[i].x_index
		ray.z_index = local[i].z_index
		ray.offset = local[i].offset
		ray.cast = casts[i]
		result.rays.append(ray)
	return result


#region Hit and miss
## Whether every ray hit (false for an empty array).
func all_hit() -> bool:
	return not rays.is_empty() and rays.all(func(r: Ray) -> bool: return r.hit)


## Whether at least one ray hit.
func any_hit() -> bool:
	return rays.any(func(r: Ray) -> bool: return r.hit)


## Whether every ray missed.
func all_miss() -> bool:
	return rays.all(func(r: Ray) -> bool: return not r.hit)


## Whether at least one ray missed.
func any_miss() -> bool:
	return rays.any(func(r: Ray) -> bool: return not r.hit)


## Whether every ray started inside a solid (false for an empty array).
func all_inside() -> bool:
	return not rays.is_empty() and rays.all(func(r: Ray) -> bool: return r.inside)


## Whether at least one ray started inside a solid.
func any_inside() -> bool:
	return rays.any(func(r: Ray) -> bool: return r.inside)


## How many rays hit.
func hit_count() -> int:
	return hits().size()


## The rays that hit, in grid order.
func hits() -> Array[Ray]:
	return rays.filter(func(r: Ray) -> bool: return r.hit)


## The rays that hit a surface from outside (not [member UltraCastRecord.inside]), in grid order.
func surface_hits() -> Array[Ray]:
	return rays.filter(func(r: Ray) -> bool: return r.hit and not r.inside)


#endregion


#region Steepness
## Whether every ray hit a surface no steeper than [param max_angle] radians from flat.
func all_within_steepness(max_angle: float) -> bool:
	return (
		not rays.is_empty()
		and rays.all(func(r: Ray) -> bool: return r.cast.is_within_steepness(max_angle))
	)


## Whether at least one ray hit a surface steeper than [param max_angle] radians (or from inside).
func any_steeper_than(max_angle: float) -> bool:
	return rays.any(
		func(r: Ray) -> bool: return r.hit and not r.cast.is_within_steepness(max_angle)
	)


## The rays that hit a surface no steeper than [param max_angle] radians, in grid order.
func hits_within_steepness(max_angle: float) -> Array[Ray]:
	return rays.filter(func(r: Ray) -> bool: return r.cast.is_within_steepness(max_angle))


#endregion


#region Ordering
## Every ray ordered by its X offset (ascending: leftmost first; [param descending] flips it).
## Rays with the same X offset keep their grid order.
func ordered_by_x_offset(descending: bool = false) -> Array[Ray]:
	var sorted := rays.duplicate()
	var sign := -1.0 if descending else 1.0
	sorted.sort_custom(
		func(a: Ray, b: Ray) -> bool:
			if is_equal_approx(a.offset.x, b.offset.x):
				return rays.find(a) < rays.find(b)
			return a.offset.x * sign < b.offset.x * sign
	)
	return sorted


## The rays that hit, ordered by the hit point's height (highest first; [param descending]
## false puts the lowest first).
func ordered_by_y(descending: bool = true) -> Array[Ray]:
	var sorted := surface_hits()
	sorted.sort_custom(
		func(a: Ray, b: Ray) -> bool:
			return a.point.y > b.point.y if descending else a.point.y < b.point.y
	)
	return sorted


## The ray whose hit point is closest to [param target] (global), or [code]null[/code] when
## none hit.
func closest_to(target: Vector3) -> Ray:
	var best: Ray = null
	var best_distance := INF
	for ray in surface_hits():
		var distance := ray.point.distance_squared_to(target)
		if distance < best_distance:
			best = ray
			best_distance = distance
	return best


## The ray at grid indices ([param x_index], [param z_index]), or [code]null[/code].
func at(x_index: int, z_index: int) -> Ray:
	for ray in rays:
		if ray.x_index == x_index and ray.z_index == z_index:
			return ray
	return null


## The cast records, in grid order.
func casts() -> Array[UltraCastRecord]:
	var records: Array[UltraCastRecord] = []
	for ray in rays:
		records.append(ray.cast)
	return records
#endregion
