class_name UltraCastRecord
extends RefCounted
## One physics query the player made this frame, and what it found: a ray, a shape or a motion cast.
##
## [UltraPlayer]'s cast helpers ([method UltraPlayer.ray_cast], [method UltraPlayer.try_shape_cast],
## [method UltraPlayer.try_cast_motion]) return one and keep it in the frame's list for debug
## drawing and the replay. [member success] is the thesis' colour of a cast: [i]hit when a hit
## was intended, miss otherwise[/i] — a floor ray that finds the floor succeeds, and so does a
## head-room check that finds nothing.
## [codeblock]
## var floor := player.ray_cast(from, from + Vector3.DOWN, false, true, "floor")
## if floor.hit:
##     body_y = floor.point.y
## [/codeblock]

## What kind of query it was.
enum Kind {
	RAY,  ## A ray from [member from] to [member to].
	SHAPE,  ## A shape overlap test at [member transform].
	MOTION,  ## A shape swept from [member transform] along [member motion].
}

const UltraReplayFrame := preload("res://addons/ultraversal/replay/ultra_replay_frame.gd")

## A name for debugging and the replay (for example [code]"floor_matrix/4"[/code]).
var id: String
## The kind of query.
var kind: Kind
## Ray: where it starts (global).
var from: Vector3
## Ray: where it ends (global).
var to: Vector3
## Shape and motion casts: the shape's global transform (at the start of the motion).
var transform: Transform3D
## Shape and motion casts: the shape.
var shape: Shape3D
## Motion casts: the global motion vector.
var motion: Vector3
## Whether the query found something.
var hit: bool
## Whether the caller wanted it to find something (decides [member success]).
var hit_intended := true
## Ray: whether the hit is the ray starting inside a solid (only with hit-from-inside rays;
## then [member point] is [member from] and [member normal] is zero).
var inside: bool
## Where it hit (global); zero when it missed. Motion casts: the contact at the stop.
var point: Vector3
## The surface normal at [member point]; zero when it missed (or when [member inside]).
var normal: Vector3
## The object hit ([code]null[/code] when it missed).
var collider: Object
## Motion casts: the fraction of [member motion] that is free (1 when nothing is in the way).
var safe_fraction := 1.0
## Motion casts: the fraction at which the shape first touches (1 when nothing is in the way).
var unsafe_fraction := 1.0
## The physics frame ([method Engine.get_physics_frames]) of the query.
var physics_frame: int

## Whether the cast got what it wanted: hit when a hit was intended, a miss otherwise.
var success: bool:
	get:
		return hit == hit_intended


## A ray record (used by the player; handy for tests of code that reads rays).
static func ray(
	ray_id: String,
	ray_from: Vector3,
	ray_to: Vector3,
	did_hit: bool,
	hit_point: Vector3 = Vector3.ZERO,
	hit_normal: Vector3 = Vector3.ZERO,
	intended: bool = true
) -> UltraCastRecord:
	var record := UltraCastRecord.new()
	record.id = ray_id
	record.kind = Kind.RAY
	record.from = ray_from
	record.to = ray_to
	record.hit = did_hit
	record.point = hit_point if did_hit else Vector3.ZERO
	record.normal = hit_normal if did_hit else Vector3.ZERO
	record.hit_intended = intended
	record.physics_frame = Engine.get_physics_frames()
	return record


## A ray record that hit [param hit_point] with [param hit_normal], cast straight down 1 m onto it.
static func floor_hit(hit_point: Vector3, hit_normal: Vector3 = Vector3.UP) -> UltraCastRecord:
	return ray(
		"",
		hit_point + Vector3.UP * 0.5,
		hit_point + Vector3.DOWN * 0.5,
		true,
		hit_point,
		hit_normal
	)


## A ray record that found nothing.
static func miss(ray_id: String = "") -> UltraCastRecord:
	return ray(ray_id, Vector3.ZERO, Vector3.DOWN, false)


## The angle in radians between the hit normal and up (0 on flat ground; [constant @GDScript.PI]
## when it missed or hit from inside, so it never passes a steepness test).
func steepness() -> float:
	if not hit or normal.is_zero_approx():
		return PI
	return normal.angle_to(Vector3.UP)


## Whether it hit a surface no steeper than [param max_angle] radians.
func is_within_steepness(max_angle: float) -> bool:
	return steepness() <= max_angle


## The record as plain data (no objects but the shape's description), for the replay's
## serialisation with [method @GlobalScope.var_to_bytes].
func to_dictionary() -> Dictionary:
	var data := {
		"id": id,
		"kind": kind,
		"hit": hit,
		"hit_intended": hit_intended,
		"success": success,
		"inside": inside,
		"point": point,
		"normal": normal,
		"physics_frame": physics_frame,
	}
	match kind:
		Kind.RAY:
			data["from"] = from
			data["to"] = to
		_:
			data["transform"] = transform
			data["shape"] = describe_shape(shape)
			if kind == Kind.MOTION:
				data["motion"] = motion
				data["safe_fraction"] = safe_fraction
				data["unsafe_fraction"] = unsafe_fraction
	return data


## The record as plain data, for the replay: [code]UltraReplayFrame.plain(to_dictionary())
## [/code], built directly (no intermediate dictionary; the recorder calls it for every cast of
## every frame).
func to_plain() -> Dictionary:
	var data := {
		"id": id,
		"kind": kind,
		"hit": hit,
		"hit_intended": hit_intended,
		"success": success,
		"inside": inside,
		"point": [point.x, point.y, point.z],
		"normal": [normal.x, normal.y, normal.z],
		"physics_frame": physics_frame,
	}
	match kind:
		Kind.RAY:
			data["from"] = [from.x, from.y, from.z]
			data["to"] = [to.x, to.y, to.z]
		_:
			data["transform"] = UltraReplayFrame.plain_transform(transform)
			data["shape"] = UltraReplayFrame.plain(describe_shape(shape))
			if kind == Kind.MOTION:
				data["motion"] = [motion.x, motion.y, motion.z]
				data["safe_fraction"] = safe_fraction
				data["unsafe_fraction"] = unsafe_fraction
	return data


## A short plain-data description of [param value] (type and size) for the replay and overlay.
static func describe_shape(value: Shape3D) -> Dictionary:
	if value == null:
		return {"type": ""}
	var data := {"type": value.get_class()}
	if value is SphereShape3D:
		data["radius"] = (value as SphereShape3D).radius
	elif value is BoxShape3D:
		data["size"] = (value as BoxShape3D).size
	elif value is CapsuleShape3D:
		data["radius"] = (value as CapsuleShape3D).radius
		data["height"] = (value as CapsuleShape3D).height
	elif value is CylinderShape3D:
		data["radius"] = (value as CylinderShape3D).radius
		data["height"] = (value as CylinderShape3D).height
	return data


func _to_string() -> String:
	var what := "miss"
	if hit:
		what = "inside" if inside else "hit %s n%s" % [point, normal]
	return "<%s %s %s %s>" % [Kind.keys()[kind], id, what, "ok" if success else "failed"]
