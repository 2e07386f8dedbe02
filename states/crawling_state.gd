@tool
class_name ParkourCrawling
extends ParkourState
## Crawling [3.3.4]: on all fours through low places (vents, caves), each
## limb stepping on its own (entered by the Crawl ability).
##
## Every limb is either a [ParkourCrawling.GroundedLimbData] (planted) or a
## [ParkourCrawling.SuspendedLimbData] (in the air). Each physics frame, limb by limb:
## [codeblock]
## grounded, farther than extremity_displacement_threshold from its default spot:
##     a neighbour suspended → is_deadlocked = true, else → suspended
## suspended: a floor ray under where the limb lands → last_good_rest_position
##     none yet and a grounded neighbour is deadlocked → Falling
##     time_left −= Δt; run out (with a rest position) → grounded there, detected_floor updated
## [/codeblock]
## [member detected_floor] is a [Plane] through the limb that touched down, the opposite limb, and
## that one plus a vector ⟂ to the motion and up; the body's height is
## [code]y = (D − n.x·x − n.z·z) / n.y[/code]. A lifted limb moves from its initial to its rest
## position by [member snap_curve] and rises by [member snap_y_offset_curve], at
## [code]progress = (extremity_snap_duration − time_left) / extremity_snap_duration[/code]. With
## room overhead and crouch released the Crouching helper stands the player up (→ Moving).
## Helpers: Crouching, Physics, NaturalBodyRotation, Colliders (a low set), Animator.

## The four limbs; neighbours share a side or a girdle, the opposite limb is the diagonal one.
enum Limb { LEFT_ARM, RIGHT_ARM, LEFT_LEG, RIGHT_LEG }

const _NEIGHBOURS: Array[Array] = [[1, 2], [0, 3], [0, 3], [1, 2]]
const _OPPOSITE: Array[int] = [3, 2, 1, 0]
const _NAMES: Array[String] = ["left_arm", "right_arm", "left_leg", "right_leg"]


## Base of a limb's data.
class LimbData:
	extends RefCounted


## A planted limb.
class GroundedLimbData:
	extends LimbData
	## Where the limb's extremity (hand or foot) rests, global.
	var extremity_position := Vector3.ZERO
	## Whether it should move but cannot, because a neighbour is in the air.
	var is_deadlocked := false

	func _init(position: Vector3, deadlocked: bool = false) -> void:
		extremity_position = position
		is_deadlocked = deadlocked


## A limb in the air, on its way to a new rest position.
class SuspendedLimbData:
	extends LimbData
	## Where the extremity was when it lifted, global.
	var initial_position := Vector3.ZERO
	## Seconds left until it touches down.
	var time_left := 0.0
	## The last floor point found under where it lands, global (valid when
	## [member has_rest_position]).
	var last_good_rest_position := Vector3.ZERO
	## Whether a rest position was found (the thesis' nullable position).
	var has_rest_position := false

	func _init(position: Vector3, time: float) -> void:
		initial_position = position
		time_left = time


@export_group("Crawl")
## The crawling speed with full input, m/s.
@export_range(0.0, 5.0, 0.01, "or_greater", "suffix:m/s") var crawl_speed := 0.9
## λ of the velocity's damping towards the input's: halvings per second.
@export_range(0.0, 30.0, 0.1, "or_greater", "suffix:1/s") var velocity_smoothness := 6.0
## Input below this length counts as none.
@export_range(0.0, 1.0, 0.01) var input_dead_zone := 0.1
## The core's drop while crawling, metres (the target of the layer's core Y damping).
@export_range(-1.5, 0.0, 0.01, "suffix:m") var core_y_offset := -0.55
@export_group("Limbs")
## The right arm's resting spot in the body's space (x right, −z forward); the left mirrors it.
@export var arm_spot := Vector3(0.2, 0.0, -0.4)
## The right leg's resting spot in the body's space; the left mirrors it.
@export var leg_spot := Vector3(0.15, 0.0, 0.35)
## A planted limb farther than this (metres, horizontally) from its spot must move.
@export_range(0.01, 1.0, 0.01, "suffix:m") var extremity_displacement_threshold := 0.2
## How long a limb is in the air, seconds.
@export_range(0.01, 2.0, 0.01, "or_greater", "suffix:s") var extremity_snap_duration := 0.3
## How far past its spot (along the motion) a limb lands, metres.
@export_range(0.0, 0.5, 0.01, "suffix:m") var step_lead := 0.05
## From the initial to the rest position (x: progress, y: 0 → 1). Empty: linear.
@export var snap_curve: Curve
## The lift over the step, metres (x: progress). Empty: none.
@export var snap_y_offset_curve: Curve
## Height of the ankle above the floor, metres (added to the feet's targets).
@export_range(0.0, 0.3, 0.005, "suffix:m") var ankle_height := 0.08
## Height of the wrist above the floor, metres (added to the hands' targets: the palm's
## thickness).
@export_range(0.0, 0.3, 0.005, "suffix:m") var wrist_height := 0.03
@export_group("Floor")
## Where a limb's floor ray starts, metres above the body's origin.
@export_range(0.0, 1.0, 0.01, "suffix:m") var ray_up := 0.35
## How far below the body's origin it reaches, metres.
@export_range(0.0, 2.0, 0.01, "suffix:m") var ray_down := 0.45
## The steepest floor a limb rests on.
@export_range(0.0, 89.0, 0.1, "radians_as_degrees") var max_floor_angle := deg_to_rad(45.0)

## The four limbs' data, by [enum Limb].
var limbs: Array[LimbData] = []
## The floor estimated from the limbs (updated on each touch-down).
var detected_floor := Plane(Vector3.UP, 0.0)
## Touch-downs since the state entered.
var touch_downs := 0


## The lengths the body fit scales ([UltraBodyFit]), each by the measure it follows.
static func body_fit_table() -> Dictionary:
	return {
		&"arm_spot": UltraBodyFit.Rule.HEIGHT,
		&"leg_spot": UltraBodyFit.Rule.HEIGHT,
		&"core_y_offset": UltraBodyFit.Rule.HIP,
		&"extremity_displacement_threshold": UltraBodyFit.Rule.HEIGHT,
		&"step_lead": UltraBodyFit.Rule.HEIGHT,
		&"ankle_height": UltraBodyFit.Rule.ANKLE,
		&"wrist_height": UltraBodyFit.Rule.HEIGHT,
		&"ray_up": UltraBodyFit.Rule.HEIGHT,
		&"ray_down": UltraBodyFit.Rule.HEIGHT,
	}


## Stands up when the Crouching helper finds room (crouch released) → Moving.
func uncrouch() -> void:
	queue_state_switch(ParkourMoving)


## The resting spot of [param limb] in the body's space.
func spot_of(limb: Limb) -> Vector3:
	var spot := arm_spot if limb <= Limb.RIGHT_ARM else leg_spot
	if limb == Limb.LEFT_ARM or limb == Limb.LEFT_LEG:
		spot.x = -spot.x
	return spot


## Whether [param limb] is planted.
func is_grounded(limb: Limb) -> bool:
	return limbs.size() > limb and limbs[limb] is GroundedLimbData


## The extremity's position of [param limb] now (global; mid-step for a suspended one).
func extremity_of(limb: Limb) -> Vector3:
	var data := limbs[limb]
	if data is GroundedLimbData:
		return (data as GroundedLimbData).extremity_position
	var air := data as SuspendedLimbData
	var progress := clampf(
		(extremity_snap_duration - air.time_left) / extremity_snap_duration, 0.0, 1.0
	)
	var target := air.last_good_rest_position if air.has_rest_position else air.initial_position
	var along := progress if snap_curve == null else snap_curve.sample(progress)
	var lift := 0.0 if snap_y_offset_curve == null else snap_y_offset_curve.sample(progress)
	return air.initial_position.lerp(target, along) + Vector3.UP * lift


## The height of [param plane] at [param at]'s x and z:
## [code](D − n.x·x − n.z·z) / n.y[/code] ([param at]'s y when the plane is vertical).
static func height_on(plane: Plane, at: Vector3) -> float:
	var n := plane.normal
	if absf(n.y) < 0.0001:
		return at.y
	return (plane.d - n.x * at.x - n.z * at.z) / n.y


## The floor plane through [param touched] and [param opposite] that holds the horizontal
## [param across] (⟂ to the motion); [param fallback] when they do not make a floor.
static func floor_plane(
	touched: Vector3, opposite: Vector3, across: Vector3, fallback: Plane, max_angle: float
) -> Plane:
	var normal := (opposite - touched).cross(across)
	if normal.length() < 0.000001:
		return fallback
	normal = normal.normalized()
	if normal.y < 0.0:
		normal = -normal
	if normal.angle_to(Vector3.UP) > max_angle:
		return fallback
	return Plane(normal, normal.dot(touched))


func _enter() -> void:
	var body := player
	body.velocity_v = 0.0
	touch_downs = 0
	detected_floor = Plane(Vector3.UP, body.global_position.y)
	limbs.clear()
	var frame := body.body_transform
	for limb: int in Limb.values():
		var spot := frame * spot_of(limb as Limb)
		var cast := _floor_ray(spot, "crawling/enter/" + _NAMES[limb])
		limbs.append(GroundedLimbData.new(cast.point if cast.hit else spot))
	_update_floor(Limb.LEFT_ARM, _across(body.direction_vector))


func _component_physics_process(delta: float) -> void:
	var body := player
	var wished := body.movement_to_velocity() if _has_input() else Vector2.ZERO
	body.velocity_h = damp_vector2(
		body.velocity_h, wished * crawl_speed, velocity_smoothness, delta
	)
	var motion := UltraPlayer.to_vector3(body.velocity_h)
	var along := motion.normalized() if motion.length() > 0.01 else body.direction_vector
	var frame := Transform3D(body.body_transform.basis, body.global_position + motion * delta)
	for limb: int in Limb.values():
		if not _step_limb(limb as Limb, frame, motion, along, delta):
			body.velocity_v = 0.0
			queue_state_switch(ParkourFalling)
			return
	body.velocity_v = velocity_to_height(height_on(detected_floor, frame.origin), delta)
	_animate()


## Steps one limb; returns false when crawling is impossible (→ Falling).
func _step_limb(
	limb: Limb, frame: Transform3D, motion: Vector3, along: Vector3, delta: float
) -> bool:
	var spot := frame * spot_of(limb)
	var data := limbs[limb]
	if data is GroundedLimbData:
		var grounded := data as GroundedLimbData
		var offset := grounded.extremity_position - spot
		if Vector2(offset.x, offset.z).length() <= extremity_displacement_threshold:
			grounded.is_deadlocked = false
			return true
		if _neighbour_suspended(limb):
			grounded.is_deadlocked = true
		else:
			limbs[limb] = SuspendedLimbData.new(
				grounded.extremity_position, extremity_snap_duration
			)
		return true
	var air := data as SuspendedLimbData
	var lands_at := spot + motion * maxf(air.time_left, 0.0) + along * step_lead
	var cast := _floor_ray(lands_at, "crawling/" + _NAMES[limb])
	if cast.hit:
		air.last_good_rest_position = cast.point
		air.has_rest_position = true
	elif not air.has_rest_position and _neighbour_deadlocked(limb):
		return false
	air.time_left -= delta
	if air.time_left <= 0.0 and air.has_rest_position:
		limbs[limb] = GroundedLimbData.new(air.last_good_rest_position)
		touch_downs += 1
		_update_floor(limb, _across(along))
	return true


func _update_floor(touched: Limb, across: Vector3) -> void:
	var opposite := _OPPOSITE[touched] as Limb
	if not is_grounded(opposite):
		return
	detected_floor = floor_plane(
		(limbs[touched] as GroundedLimbData).extremity_position,
		(limbs[opposite] as GroundedLimbData).extremity_position,
		across,
		detected_floor,
		max_floor_angle
	)


func _animate() -> void:
	if animator == null:
		return
	animator.set_target(UltraAnimationChannels.Channel.CORE_Y_OFFSET, core_y_offset)
	var lift := Vector3.UP * ankle_height
	animator.set_target(
		UltraAnimationChannels.Channel.LEFT_FOOT_POSITION, extremity_of(Limb.LEFT_LEG) + lift
	)
	animator.set_target(
		UltraAnimationChannels.Channel.RIGHT_FOOT_POSITION, extremity_of(Limb.RIGHT_LEG) + lift
	)
	var palm := Vector3.UP * wrist_height
	animator.set_target(
		UltraAnimationChannels.Channel.LEFT_HAND_POSITION, extremity_of(Limb.LEFT_ARM) + palm
	)
	animator.set_target(
		UltraAnimationChannels.Channel.RIGHT_HAND_POSITION, extremity_of(Limb.RIGHT_ARM) + palm
	)


func _neighbour_suspended(limb: Limb) -> bool:
	for other: int in _NEIGHBOURS[limb]:
		if limbs[other] is SuspendedLimbData:
			return true
	return false


func _neighbour_deadlocked(limb: Limb) -> bool:
	for other: int in _NEIGHBOURS[limb]:
		var grounded := limbs[other] as GroundedLimbData
		if grounded != null and grounded.is_deadlocked:
			return true
	return false


func _floor_ray(at: Vector3, id: String) -> UltraCastRecord:
	var base := Vector3(at.x, player.global_position.y, at.z)
	return cast_floor(base, ray_up, ray_down, id, max_floor_angle)


func _has_input() -> bool:
	return player.movement.length() > input_dead_zone


static func _across(along: Vector3) -> Vector3:
	var across := along.cross(Vector3.UP)
	return Vector3.RIGHT if across.length() < 0.001 else across.normalized()


func get_debug_text() -> Array[String]:
	var lines := super()
	var marks := ""
	for limb: int in limbs.size():
		var data := limbs[limb]
		marks += (
			"S"
			if data is SuspendedLimbData
			else ("D" if (data as GroundedLimbData).is_deadlocked else "G")
		)
	lines.append("limbs %s, touch-downs %d" % [marks, touch_downs])
	return lines


func _required_helpers() -> Array[Script]:
	return [UltraAnimatorHelper, UltraPhysicsHelper, UltraCrouchingHelper]
