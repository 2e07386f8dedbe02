class_name PlayerStatesTest
extends ProjectTest
## Base of the player-state suites: the real player scene in a level the test builds, the state
## sequence it went through, and readers for its pose (feet, collider).

const PLAYER_SCENE := "res://scenes/player/player.tscn"

var level: LevelBuilder
var player: ParkourPlayer
## Every state the player entered, in order (the first one included).
var states: Array[String] = []
## The feet bones' global positions at the last skeleton update (x: left, y: right).
var feet: Array[Vector3] = [Vector3.ZERO, Vector3.ZERO]
## The hand (wrist) bones' global positions at the last skeleton update (x: left, y: right).
var hands: Array[Vector3] = [Vector3.ZERO, Vector3.ZERO]
## How many skeleton updates ran since the spawn.
var skeleton_updates := 0
## Whether [method spawn] turns the variable jump height off (Jumping's
## [member ParkourJumping.tap_height_share] 1): the suites that tap jump for one frame to mean a
## whole jump (written before it) keep their arcs; the suites of the jump's feel set it false.
var full_jumps := true


func before_each() -> void:
	super()
	states.clear()
	feet = [Vector3.ZERO, Vector3.ZERO]
	hands = [Vector3.ZERO, Vector3.ZERO]
	skeleton_updates = 0
	full_jumps = true
	StateMachine.state_switched.connect(_on_switched)
	level = add_node(LevelBuilder.new()) as LevelBuilder


func after_each() -> void:
	if StateMachine.state_switched.is_connected(_on_switched):
		StateMachine.state_switched.disconnect(_on_switched)
	player = null
	super()


## Puts the real player at [param at] (feet), looking along [param look_yaw], and lets it settle
## for [param frames] frames.
func spawn(at: Vector3, frames: int = 10, look_yaw: float = 0.0) -> ParkourPlayer:
	player = (load(PLAYER_SCENE) as PackedScene).instantiate() as ParkourPlayer
	player.position = at
	player.look_angle = Vector2(look_yaw, 0.0)
	player.body_y_rotation = look_yaw
	if full_jumps:
		var jumping := player.get_node_or_null(^"States/Jumping") as ParkourJumping
		if jumping != null:
			jumping.tap_height_share = 1.0
	level.add_child(player)
	var skeleton := player.player_model.skeleton
	skeleton.skeleton_updated.connect(_capture_extremities.bind(skeleton))
	await step_physics(frames)
	return player


## The active state's name.
func state() -> String:
	var current := StateMachine.get_current_state(player)
	return "-" if current == null else String(current.name)


## Steps until the player is in [param state_name] (at most [param max_frames]).
func until_state(state_name: String, max_frames: int) -> bool:
	return await step_until(func() -> bool: return state() == state_name, max_frames)


## Whether [param sequence] appears in [member states] in this order (other states may come in
## between only when [param contiguous] is false).
func went_through(sequence: Array[String], contiguous: bool = true) -> bool:
	for start in states.size():
		var matched := 0
		var i := start
		while i < states.size() and matched < sequence.size():
			if states[i] == sequence[matched]:
				matched += 1
			elif contiguous:
				break
			i += 1
		if matched == sequence.size():
			return true
	return false


## The floor height under [param at] (a ray from 1 m above to 2 m below; NAN for none).
func floor_under(at: Vector3) -> float:
	var query := PhysicsRayQueryParameters3D.create(at + Vector3.UP, at + Vector3.DOWN * 2.0, 1)
	var hit := player.get_world_3d().direct_space_state.intersect_ray(query)
	if hit.is_empty():
		return NAN
	var point: Vector3 = hit["position"]
	return point.y


func _capture_extremities(skeleton: Skeleton3D) -> void:
	skeleton_updates += 1
	for i in 2:
		var bone := skeleton.find_bone("LeftFoot" if i == 0 else "RightFoot")
		feet[i] = skeleton.global_transform * skeleton.get_bone_global_pose(bone).origin
		bone = skeleton.find_bone("LeftHand" if i == 0 else "RightHand")
		hands[i] = skeleton.global_transform * skeleton.get_bone_global_pose(bone).origin


## The highest point of the player's enabled collision shapes, metres above its origin.
func collider_top() -> float:
	var top := -INF
	for owner_id in player.get_shape_owners():
		if player.is_shape_owner_disabled(owner_id):
			continue
		var shape_transform := player.shape_owner_get_transform(owner_id)
		for i in player.shape_owner_get_shape_count(owner_id):
			var capsule := player.shape_owner_get_shape(owner_id, i) as CapsuleShape3D
			if capsule != null:
				top = maxf(top, shape_transform.origin.y + capsule.height * 0.5)
	return top


## How deep the player's enabled collision shapes overlap [param body] now, metres (the longest
## contact-pair distance of a shape query; 0 when they do not touch).
func overlap_depth(body: CollisionObject3D) -> float:
	var space := player.get_world_3d().direct_space_state
	var deepest := 0.0
	for owner_id in player.get_shape_owners():
		if player.is_shape_owner_disabled(owner_id):
			continue
		var at := player.global_transform * player.shape_owner_get_transform(owner_id)
		for i in player.shape_owner_get_shape_count(owner_id):
			var query := PhysicsShapeQueryParameters3D.new()
			query.shape = player.shape_owner_get_shape(owner_id, i)
			query.transform = at
			query.collision_mask = body.collision_layer
			var others: Array[RID] = []
			for hit: Dictionary in space.intersect_shape(query, 32):
				var rid: RID = hit["rid"]
				if rid != body.get_rid():
					others.append(rid)
			others.append(player.get_rid())
			query.exclude = others
			var points := space.collide_shape(query, 32)
			for k in range(0, points.size() - 1, 2):
				deepest = maxf(deepest, points[k].distance_to(points[k + 1]))
	return deepest


## Asserts no component of the player holds a NaN: position, velocity, channels.
func assert_all_finite(message: String = "") -> void:
	assert_true(player.global_position.is_finite(), _join(message, "position finite"))
	assert_true(player.velocity.is_finite(), _join(message, "velocity finite"))
	var channels := UltraAnimationChannels.for_node(player).to_dictionary()
	for channel_name: String in channels:
		var value: Variant = channels[channel_name]
		var finite := (
			(value as Vector3).is_finite() if value is Vector3 else is_finite(value as float)
		)
		assert_true(finite, _join(message, "channel %s finite" % channel_name))


func _on_switched(entity: Node, switch: UltraStateSwitch) -> void:
	if entity == player:
		states.append(String(switch.to_state.name))
