class_name UltraFrameDrawer
extends RefCounted
## Draws what decided a recorded (or live) frame with [UltraDebugDraw]: the player's position,
## its movement direction and input, the limb targets, every ray (green when it did what it was
## meant to, red otherwise) with its origin, shape casts, motion casts, the colliders, and the
## state's extra shapes.
##
## It reads only the frame's plain debug data, so the same drawing works live and in playback.
## [codeblock]
## UltraFrameDrawer.draw(frame)                    # this frame only
## var near := UltraFrameDrawer.cast_near(frame, camera, mouse_position)   # hovered ray
## [/codeblock]

## The player's position.
const POSITION_COLOR := Color(1, 1, 1)
## Its movement direction (horizontal velocity).
const DIRECTION_COLOR := Color(0.3, 0.6, 1)
## Its movement input, relative to the look.
const INPUT_COLOR := Color(1, 0.85, 0.2)
## The limb targets.
const TARGET_COLOR := Color(1, 0.5, 0.1)
## A cast that did what it was meant to (hit when a hit was intended, else missed).
const SUCCESS_COLOR := Color(0.3, 1, 0.4)
## A cast that did not.
const FAILURE_COLOR := Color(1, 0.3, 0.3)
## A ray's origin.
const ORIGIN_COLOR := Color(0.8, 0.8, 1)
## The body's enabled colliders.
const COLLIDER_COLOR := Color(0.4, 0.9, 1, 0.8)
## The state's extra shapes.
const EXTRA_COLOR := Color(0.9, 0.5, 1)


## Draws [param frame]'s debug data for [param duration] seconds (0: one frame).
static func draw(frame: UltraReplayFrame, duration: float = 0.0) -> void:
	if frame == null or not UltraDebugDraw.enabled:
		return
	var player := frame.player
	var position := vector(player.get("position"), frame.position)
	UltraDebugDraw.sphere(position, 0.06, POSITION_COLOR, duration)
	var velocity := vector(player.get("velocity"), Vector3.ZERO)
	var flat := Vector3(velocity.x, 0, velocity.z)
	if flat.length() > 0.01:
		UltraDebugDraw.arrow(position, position + flat.limit_length(2.0), DIRECTION_COLOR, duration)
	var movement: Variant = player.get("movement")
	if movement is Array and (movement as Array).size() == 2:
		var input := Vector2((movement as Array)[0] as float, (movement as Array)[1] as float)
		# Input is relative to where the player looks (movement_to_velocity), not the body.
		var look: Variant = player.get("look_angle")
		var yaw := (
			(look as Array)[0] as float if look is Array and (look as Array).size() == 2 else 0.0
		)
		var world := Vector3(input.x, 0, -input.y).rotated(Vector3.UP, yaw)
		if world.length() > 0.01:
			UltraDebugDraw.arrow(
				position + Vector3(0, 0.05, 0),
				position + Vector3(0, 0.05, 0) + world,
				INPUT_COLOR,
				duration
			)
	var targets: Variant = player.get("limb_targets")
	if targets is Dictionary:
		for limb: Variant in targets as Dictionary:
			UltraDebugDraw.sphere(
				vector((targets as Dictionary)[limb], Vector3.ZERO), 0.04, TARGET_COLOR, duration
			)
	for cast: Variant in player.get("casts", []) as Array:
		if cast is Dictionary:
			draw_cast(cast as Dictionary, duration)
	for collider: Variant in player.get("colliders", []) as Array:
		if collider is Dictionary:
			var data := collider as Dictionary
			var shape := shape_from(
				data.get("shape") as Dictionary if data.get("shape") is Dictionary else {}
			)
			if shape != null:
				UltraDebugDraw.shape(
					transform(data.get("transform")), shape, COLLIDER_COLOR, duration, false
				)
	for extra: Variant in player.get("extra_shapes", []) as Array:
		if extra is Dictionary:
			var item := extra as Dictionary
			var shape := shape_from(
				item.get("shape") as Dictionary if item.get("shape") is Dictionary else {}
			)
			if shape != null:
				UltraDebugDraw.shape(transform(item.get("transform")), shape, EXTRA_COLOR, duration)


## Draws one recorded cast (a dictionary of [method UltraCastRecord.to_dictionary], as plain data).
static func draw_cast(cast: Dictionary, duration: float = 0.0) -> void:
	var color := SUCCESS_COLOR if cast.get("success", false) == true else FAILURE_COLOR
	if cast.has("from"):
		var from := vector(cast.get("from"), Vector3.ZERO)
		var to := vector(cast.get("to"), from)
		var end := vector(cast.get("point"), to) if cast.get("hit", false) == true else to
		UltraDebugDraw.line(from, end, color, duration)
		UltraDebugDraw.sphere(from, 0.015, ORIGIN_COLOR, duration)
		if cast.get("hit", false) == true:
			UltraDebugDraw.sphere(end, 0.02, color, duration)
		return
	var shape := shape_from(
		cast.get("shape") as Dictionary if cast.get("shape") is Dictionary else {}
	)
	if shape == null:
		return
	var at := transform(cast.get("transform"))
	if cast.has("motion"):
		UltraDebugDraw.motion(
			at, shape, vector(cast.get("motion"), Vector3.ZERO), color, maxf(duration, 0.5)
		)
	else:
		UltraDebugDraw.shape(at, shape, color, duration)


## The recorded ray nearest to [param screen_point] (within [param max_pixels]) as seen by
## [param camera], or an empty dictionary: what the overlay describes under the mouse.
static func cast_near(
	frame: UltraReplayFrame, camera: Camera3D, screen_point: Vector2, max_pixels: float = 12.0
) -> Dictionary:
	var best := {}
	var best_distance := max_pixels
	if frame == null or camera == null:
		return best
	for cast: Variant in frame.player.get("casts", []) as Array:
		if not cast is Dictionary or not (cast as Dictionary).has("from"):
			continue
		var data := cast as Dictionary
		var a := vector(data.get("from"), Vector3.ZERO)
		var b := vector(data.get("to"), a)
		if camera.is_position_behind(a) or camera.is_position_behind(b):
			continue
		var sa := camera.unproject_position(a)
		var sb := camera.unproject_position(b)
		var closest := Geometry2D.get_closest_point_to_segment(screen_point, sa, sb)
		var distance := closest.distance_to(screen_point)
		if distance < best_distance:
			best_distance = distance
			best = data
	return best


## A Vector3 from plain data ([x, y, z]), or [param fallback].
static func vector(value: Variant, fallback: Vector3) -> Vector3:
	if value is Vector3:
		return value as Vector3
	if value is Array and (value as Array).size() == 3:
		var a := value as Array
		if (
			(a[0] is float or a[0] is int)
			and (a[1] is float or a[1] is int)
			and (a[2] is float or a[2] is int)
		):
			return Vector3(a[0] as float, a[1] as float, a[2] as float)
	return fallback


## A Transform3D from plain data (12 numbers: basis x, y, z, origin), or identity.
static func transform(value: Variant) -> Transform3D:
	if value is Transform3D:
		return value as Transform3D
	if value is Array and (value as Array).size() == 12:
		var n: Array[float] = []
		for item: Variant in value as Array:
			if not (item is float or item is int):
				return Transform3D.IDENTITY
			n.append(item as float)
		return Transform3D(
			Vector3(n[0], n[1], n[2]),
			Vector3(n[3], n[4], n[5]),
			Vector3(n[6], n[7], n[8]),
			Vector3(n[9], n[10], n[11])
		)
	return Transform3D.IDENTITY


## A shape from its description ([method UltraCastRecord.describe_shape]), or [code]null[/code].
static func shape_from(description: Dictionary) -> Shape3D:
	var radius := description.get("radius", 0.0) as float
	var height := description.get("height", 0.0) as float
	match str(description.get("type", "")):
		"SphereShape3D":
			var sphere := SphereShape3D.new()
			sphere.radius = maxf(radius, 0.001)
			return sphere
		"BoxShape3D":
			var box := BoxShape3D.new()
			box.size = vector(description.get("size"), Vector3.ONE * 0.1)
			return box
		"CapsuleShape3D":
			var capsule := CapsuleShape3D.new()
			capsule.radius = maxf(radius, 0.001)
			capsule.height = maxf(height, capsule.radius * 2.0)
			return capsule
		"CylinderShape3D":
			var cylinder := CylinderShape3D.new()
			cylinder.radius = maxf(radius, 0.001)
			cylinder.height = maxf(height, 0.001)
			return cylinder
	return null
