class_name LedgeStatesTest
extends PlayerStatesTest
## Base of the ledge and wall suites: walls built in front of the player, the frame's casts,
## and per-frame checks of the hands on the edge, the feet on the wall and the body out of it.

## Where the wall's face is (the player starts at the origin looking along −Z).
const FACE_Z := -0.8
## The ledge's edge points are within this of the hands (wrists), metres.
const HAND_TOLERANCE := 0.02
## The feet are within this of the wall face while clinging, metres.
const FOOT_TOLERANCE := 0.03

## The casts of every physics frame since [method watch_casts].
var frame_casts: Array[UltraCastRecord] = []
## Skeleton updates with a non-finite bone since the spawn (checked after every test).
var non_finite_bone_updates := 0
## The edge points (left, right) when the skeleton last updated: the pose it made aims at them
## (a physics frame's new points reach the pose at that frame's skeleton update).
var posed_grips: Array[Vector3] = [Vector3.INF, Vector3.INF]


func before_each() -> void:
	super()
	frame_casts.clear()
	non_finite_bone_updates = 0
	posed_grips = [Vector3.INF, Vector3.INF]


func after_each() -> void:
	assert_eq(non_finite_bone_updates, 0, "no NaN in any bone on any frame")
	super()


func _capture_extremities(skeleton: Skeleton3D) -> void:
	super(skeleton)
	var data := ledge()
	if data != null:
		posed_grips = [data.left_hand_point, data.right_hand_point]
	for bone in skeleton.get_bone_count():
		var pose := skeleton.get_bone_global_pose(bone)
		if not (pose.origin.is_finite() and pose.basis.x.is_finite() and pose.basis.y.is_finite()):
			non_finite_bone_updates += 1
			return


## A wall across the way, its face at [param face_z] facing +Z, its top at [param top],
## [param width] wide and [param depth] deep, standing on [param base_y].
func add_wall(
	top: float,
	face_z: float = FACE_Z,
	width: float = 4.0,
	depth: float = 1.0,
	base_y: float = 0.0,
	center_x: float = 0.0
) -> StaticBody3D:
	var height := top - base_y
	return level.add_box(
		Vector3(width, height, depth),
		Vector3(center_x, base_y + height * 0.5, face_z - depth * 0.5)
	)


## Starts collecting every cast of every frame into [member frame_casts].
func watch_casts() -> void:
	player.frame_casts_finished.connect(_collect)


func _collect(records: Array[UltraCastRecord]) -> void:
	frame_casts.append_array(records)


## The collected casts whose id starts with [param prefix] that failed.
func failed_casts(prefix: String) -> Array[UltraCastRecord]:
	return frame_casts.filter(
		func(r: UltraCastRecord) -> bool: return r.id.begins_with(prefix) and not r.success
	)


## The collected casts whose id starts with [param prefix].
func casts_of(prefix: String) -> Array[UltraCastRecord]:
	return frame_casts.filter(func(r: UltraCastRecord) -> bool: return r.id.begins_with(prefix))


## The shared ledge resource of the player.
func ledge() -> ParkourLedgeData:
	return (player.get_node("Abilities/CatchLedge") as ParkourCatchLedge).ledge_data


## Whether the player is on the ledge (hanging or clinging).
func on_ledge() -> bool:
	return state() == "Hanging" or state() == "Clinging"


## Holds forward, taps jump and steps until the player hangs or clings (at most
## [param max_frames]); returns whether it does.
func jump_and_catch(max_frames: int = 90, forward := true) -> bool:
	if forward:
		hold(&"move_forward")
	await tap(&"jump")
	var caught := await step_until(on_ledge, max_frames)
	release_all()
	return caught


## Asserts the hands (wrists) are on the edge's points within [constant HAND_TOLERANCE]: the
## points the last pose was made for ([member posed_grips]).
func assert_hands_on_edge(message: String = "") -> void:
	assert_lt(
		hands[0].distance_to(posed_grips[0]),
		HAND_TOLERANCE,
		_join(message, "left hand %s on the edge %s" % [hands[0], posed_grips[0]])
	)
	assert_lt(
		hands[1].distance_to(posed_grips[1]),
		HAND_TOLERANCE,
		_join(message, "right hand %s on the edge %s" % [hands[1], posed_grips[1]])
	)


## Asserts the player's colliders do not overlap [param wall].
func assert_out_of(wall: CollisionObject3D, message: String = "") -> void:
	assert_lt(overlap_depth(wall), 0.005, _join(message, "the body is out of the wall"))


## Asserts no bone of the skeleton holds a NaN.
func assert_bones_finite(message: String = "") -> void:
	var skeleton := player.player_model.skeleton
	for bone in skeleton.get_bone_count():
		var pose := skeleton.get_bone_global_pose(bone)
		if not (pose.origin.is_finite() and pose.basis.x.is_finite() and pose.basis.y.is_finite()):
			assert_true(false, _join(message, "bone %s finite" % skeleton.get_bone_name(bone)))
			return
