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

const UltraReplayData := preload("res://addons/ultraversal/replay/ultra_replay_data.gd")
const UltraReplayFrame := preload("res://addons/ultraversal/replay/ultra_replay_frame.gd")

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


## Draws [param frame]'s debug data for [param duration] seconds (0: one frame). Entries of other
## types than recorded (an odd file) are skipped.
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
	var input := UltraReplayData.vector2(player.get("movement"), Vector2.ZERO)
	# Input is relative to where the player looks (movement_to_velocity), not the body.
	var yaw := UltraReplayData.vector2(player.get("look_angle"), Vector2.ZERO).x
	var world := Vector3(input.x, 0, -input.y).rotated(Vector3.UP, yaw)
	if world.length() > 0.01:
		UltraDebugDraw.arrow(
			position + Vector3(0, 0.05, 0),
			position + Vector3(0, 0.05, 0) + world,
			INPUT_COLOR,
			duration
		)
	var targets := UltraReplayData.dictionary(player.get("limb_targets"))
	for limb: Variant in targets:
		var target := vector(targets[limb], Vector3.INF)
		if target.is_finite():
			UltraDebugDraw.sphere(target, 0.04, TARGET_COLOR, duration)
	for cast: Variant in UltraReplayData.array(player.get("casts")):
		if cast is Dictionary:
			draw_cast(cast as Dictionary, duration)
	for collider: Variant in UltraReplayData.array(player.get("colliders")):
		_draw_shape(UltraReplayData.dictionary(collider), COLLIDER_COLOR, duration, false)
	for extra: Variant in UltraReplayData.array(player.get("extra_shapes")):
		_draw_shape(UltraReplayData.dictionary(extra), EXTRA_COLOR, duration, true)


## Draws one recorded cast (a dictionary of [method UltraCastRecord.to_dictionary], as plain data).
static func draw_cast(cast: Dictionary, duration: float = 0.0) -> void:
	var color := SUCCESS_COLOR if UltraReplayData.flag(cast.get("success")) else FAILURE_COLOR
	if cast.has("from"):
		var from := vector(cast.get("from"), Vector3.ZERO)
		var to := vector(cast.get("to"), from)
		var hit := UltraReplayData.flag(cast.get("hit"))
		var end := vector(cast.get("point"), to) if hit else to
		UltraDebugDraw.line(from, end, color, duration)
		UltraDebugDraw.sphere(from, 0.015, ORIGIN_COLOR, duration)
		if hit:
			UltraDebugDraw.sphere(end, 0.02, color, duration)
		return
	var shape := shape_from(UltraReplayData.dictionary(cast.get("shape")))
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
	for cast: Variant in UltraReplayData.array(frame.player.get("casts")):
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


## A Vector3 from plain data ([x, y, z] of finite numbers, UltraReplayData.vector3()), or
## [param fallback].
static func vector(value: Variant, fallback: Vector3) -> Vector3:
	return UltraReplayData.vector3(value, fallback)


## A Transform3D from plain data (12 numbers: basis x, y, z, origin), or identity.
static func transform(value: Variant) -> Transform3D:
	return UltraReplayData.transform(value)


## A shape from its description ([method UltraCastRecord.describe_shape]), or [code]null[/code].
## Sizes are kept positive (at least a millimetre).
static func shape_from(description: Dictionary) -> Shape3D:
	var radius := maxf(UltraReplayData.number(description.get("radius")), 0.001)
	var height := UltraReplayData.number(description.get("height"))
	match UltraReplayData.text(description.get("type")):
		"SphereShape3D":
			var sphere := SphereShape3D.new()
			sphere.radius = radius
			return sphere
		"BoxShape3D":
			var box := BoxShape3D.new()
			var size := vector(description.get("size"), Vector3.ONE * 0.1).abs()
			box.size = size.max(Vector3.ONE * 0.001)
			return box
		"CapsuleShape3D":
			var capsule := CapsuleShape3D.new()
			capsule.radius = radius
			capsule.height = maxf(height, radius * 2.0)
			return capsule
		"CylinderShape3D":
			var cylinder := CylinderShape3D.new()
			cylinder.radius = radius
			cylinder.height = maxf(height, 0.001)
			return cylinder
	return null


static func _draw_shape(item: Dictionary, color: Color, duration: float, on_top: bool) -> void:
	var shape := shape_from(UltraReplayData.dictionary(item.get("shape")))
	if shape != null:
		UltraDebugDraw.shape(transform(item.get("transform")), shape, color, duration, on_top)
