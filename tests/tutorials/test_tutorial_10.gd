extends ProjectTest
## Tutorial 10 played headless at 60 Hz: keys 1–8 teleport to the stations, and each station's
## move happens with scripted input: catches at 1.6, 2.2 and 3.0 m (from the box) and none at
## 4.0 m, a hard catch that swings, clinging that turns into hanging over the overhang, a shimmy
## stopped by the pillar, a muscle-up onto the top, a climb refused under the ceiling, a drop
## not re-caught at once, and wall jumps up the shaft to its top; a walk off the floor's edge is
## put back by the kill plane.

const SCENE := "res://tutorials/10_ledges_and_walls/ledges_tutorial.tscn"
const Tutorial := preload("res://tutorials/10_ledges_and_walls/ledges_tutorial.gd")
const Section := preload("res://scenes/levels/parkour_climbing.gd")

## How close to a wall's face the body walks before it jumps at it, metres.
const WALL_NEAR := 0.8

var tutorial: Tutorial
var player: ParkourPlayer
var section: Node3D
## Every state the player entered since the last teleport, in order.
var states: Array[String] = []
## The wrists' global positions at the last skeleton update (after the IK): left, right.
var hands: Array[Vector3] = [Vector3.ZERO, Vector3.ZERO]


func before_each() -> void:
	super()
	states.clear()
	StateMachine.state_switched.connect(_on_switched)
	tutorial = add_scene(SCENE) as Tutorial
	player = tutorial.get_node("%Player") as ParkourPlayer
	section = tutorial.get_node("%ClimbingSection") as Node3D
	player.player_model.skeleton.skeleton_updated.connect(_capture_hands)
	await step_physics(5)


func after_each() -> void:
	if StateMachine.state_switched.is_connected(_on_switched):
		StateMachine.state_switched.disconnect(_on_switched)
	super()


func _state() -> String:
	var current := StateMachine.get_current_state(player)
	return "-" if current == null else String(current.name)


## Presses the station's key and lets the player settle at its spawn.
func _go_to(index: int) -> void:
	await tap(Tutorial.STATION_ACTIONS[index])
	states.clear()
	await step_physics(15)


## Puts the player on the section's spawn point [param feature] (standing, looking along −Z).
func _place(feature: String) -> void:
	var at: Vector3 = section.call(&"spawn_point", feature)
	player.global_position = at
	player.previous_position = at
	player.velocity = Vector3.ZERO
	player.look_angle = Vector2.ZERO
	player.body_y_rotation = 0.0
	StateMachine.switch_state(player, ParkourDefault, self)
	await step_physics(10)
	states.clear()


func _until_state(state_name: String, max_frames: int) -> bool:
	return await step_until(func() -> bool: return _state() == state_name, max_frames)


func _on_ledge() -> bool:
	return _state() == "Hanging" or _state() == "Clinging"


## Walks up to the wall in front (its face [constant WALL_NEAR] ahead at most [param max_frames]
## frames), jumps and holds forward until the player is in CatchingLedge; whether it is.
func _jump_at_wall(max_frames: int = 150) -> bool:
	hold(&"move_forward")
	var near := await step_until(_wall_near, max_frames)
	if not near:
		release_all()
		return false
	await tap(&"jump")
	hold(&"move_forward")
	return await _until_state("CatchingLedge", 40)


## Walks up to the wall, jumps and holds forward until the player hangs or clings; whether it
## does.
func _jump_and_catch(max_frames: int = 150) -> bool:
	var catching := await _jump_at_wall(max_frames)
	var caught := catching and await step_until(_on_ledge, 60)
	release_all()
	return caught


## Whether a wall is within [constant WALL_NEAR] in front of the body (a ray at the waist or
## one at the head: an overhang's lip is above the first).
func _wall_near() -> bool:
	for height: float in [1.0, 1.8]:
		var from := player.global_position + Vector3.UP * height
		var query := PhysicsRayQueryParameters3D.create(
			from, from + player.direction_vector * WALL_NEAR, 1
		)
		if not player.get_world_3d().direct_space_state.intersect_ray(query).is_empty():
			return true
	return false


func _on_switched(entity: Node, switch: UltraStateSwitch) -> void:
	if entity == player:
		states.append(String(switch.to_state.name))


func _groups(records: Array[UltraCastRecord]) -> Array[String]:
	var groups: Array[String] = []
	for record in records:
		groups.append(Tutorial.cast_group(record.id))
	return groups


func test_the_scene_loads_at_the_first_station_with_its_signs() -> void:
	assert_eq(tutorial.station, 0, "starts at the first station")
	var spawn := tutorial.spawn_point(0)
	assert_lt(player.global_position.distance_to(spawn), 0.2, "at the catch station's spawn")
	for info: Dictionary in Tutorial.STATIONS:
		var sign_name := "%sSign" % info["name"]
		assert_not_null(tutorial.get_node_or_null(NodePath(sign_name)), sign_name)
		assert_has(section.call(&"spawn_names"), info["spawn"], "the section has its spawn")
	for action: StringName in Tutorial.STATION_ACTIONS:
		assert_true(InputMap.has_action(action), "%s is registered" % action)
	assert_eq(reported_errors, [] as Array[String], "no StateMachine errors")
	assert_no_engine_errors()


func test_number_keys_teleport_to_each_station() -> void:
	for index: int in [7, 1, 4, 2, 6, 3, 5, 0]:
		await _go_to(index)
		assert_eq(tutorial.station, index)
		var spawn := tutorial.spawn_point(index)
		var off := Vector2(player.global_position.x - spawn.x, player.global_position.z - spawn.z)
		assert_lt(off.length(), 0.2, "at station %d" % (index + 1))
		assert_almost_eq(player.global_position.y, spawn.y, 0.1, "on its floor")
	assert_eq(reported_errors, [] as Array[String], "no StateMachine errors")
	assert_no_engine_errors()


func test_the_catch_station_catches_all_three_heights_and_draws_its_casts() -> void:
	for feature: String in ["Ledge160", "Ledge220", "Ledge300"]:
		await _place(feature)
		if feature == "Ledge300":
			# Onto the box first (a vault: it is waist-high), stand up, then jump at the wall.
			hold(&"move_forward")
			await step_physics(30)
			await tap(&"jump")
			var on_box := await step_until(func() -> bool: return _state() == "Crouching", 90)
			release_all()
			assert_true(on_box, "onto the box: %s" % [states])
			var standing := await _until_state("Default", 90)
			assert_true(standing, "stands up on the box: %s" % [states])
		var catching := await _jump_at_wall()
		assert_true(catching, "%s caught: %s" % [feature, states])
		var groups := _groups(tutorial.decision_casts)
		assert_has(groups, "ledge/wall", "%s: the wall rays decided it" % feature)
		assert_has(groups, "ledge/hands_room", "%s: and the room for the hands" % feature)
		assert_gt(UltraDebugDraw.item_count(), 0, "the casts are drawn")
		var on_ledge := await step_until(_on_ledge, 60)
		release_all()
		assert_true(on_ledge, "%s: hangs or clings: %s" % [feature, states])
		await step_physics(10)
		_assert_on_edge(Section.ledge_height(feature), feature)
	assert_no_engine_errors()


func test_a_top_out_of_reach_is_not_caught() -> void:
	await _place("OutOfReach")
	var caught := await _jump_and_catch()
	assert_false(caught, "4.0 m is out of reach: %s" % [states])
	assert_false(states.has("CatchingLedge"), "no catch: %s" % [states])
	assert_no_engine_errors()


## The shared ledge resource of the player (what the catch found).
func _ledge() -> ParkourLedgeData:
	return (player.get_node("Abilities/CatchLedge") as ParkourCatchLedge).ledge_data


## Asserts the catch found a top at [param top] and the wrists are on its edge points.
func _assert_on_edge(top: float, message: String) -> void:
	var data := _ledge()
	assert_almost_eq(data.top_height, top, 0.02, "%s: the top's height" % message)
	assert_lt(hands[0].distance_to(data.left_hand_point), 0.03, "%s: left hand on it" % message)
	assert_lt(hands[1].distance_to(data.right_hand_point), 0.03, "%s: right hand on it" % message)


func _capture_hands() -> void:
	var skeleton := player.player_model.skeleton
	for i in 2:
		var bone := skeleton.find_bone("LeftHand" if i == 0 else "RightHand")
		hands[i] = skeleton.global_transform * skeleton.get_bone_global_pose(bone).origin


func test_the_hard_catch_station_swings_before_it_hangs() -> void:
	await _go_to(1)
	assert_gt(player.global_position.y, 5.0, "on the tower")
	hold(&"move_forward")
	var caught := await step_until(_on_ledge, 200)
	release_all()
	assert_true(caught, "caught the wall below: %s" % [states])
	assert_true(
		states.has("CatchingLedge") and states.has("HangingRecovering"),
		"a hard catch recovers: %s" % [states]
	)
	assert_lt(
		states.find("CatchingLedge"), states.find("HangingRecovering"), "catch, then the swing"
	)
	_assert_on_edge(Section.HARD_CATCH_HEIGHT, "the hard catch")
	assert_no_engine_errors()


func test_clinging_turns_into_hanging_over_the_overhang_and_back() -> void:
	await _go_to(2)
	var caught := await _jump_and_catch()
	assert_true(caught, "caught the ledge: %s" % [states])
	assert_eq(_state(), "Clinging", "a wall under the feet: %s" % [states])
	hold(&"move_right")
	var hanging := await _until_state("Hanging", 240)
	assert_true(hanging, "shimmied over the overhang: %s" % [states])
	release_all()
	hold(&"move_left")
	var clinging := await _until_state("Clinging", 240)
	release_all()
	assert_true(clinging, "and back onto the wall: %s" % [states])
	var groups := _groups(player.get_last_frame_casts())
	assert_has(groups, "cling/feet/l", "the feet rays look for the wall")
	assert_no_engine_errors()


func test_the_shimmy_stops_at_the_pillar_and_at_the_end() -> void:
	await _go_to(3)
	var caught := await _jump_and_catch()
	assert_true(caught, "caught the ledge: %s" % [states])
	var start_x := player.global_position.x
	hold(&"move_right")
	await step_physics(300)
	release_all()
	var pillar_x := tutorial.spawn_point(3).x + 1.0 + Section.SHIMMY_LENGTH * 0.5 - 1.0
	var right_x := player.global_position.x
	assert_gt(right_x, start_x + 1.0, "moved right along the edge")
	assert_lt(right_x, pillar_x - 0.25, "stopped before the pillar (%.2f)" % right_x)
	assert_true(_on_ledge(), "still on the ledge: %s" % [states])
	_assert_on_edge(Section.SHIMMY_HEIGHT, "at the pillar")
	hold(&"move_left")
	await step_physics(600)
	release_all()
	var left_end := tutorial.spawn_point(3).x + 1.0 - Section.SHIMMY_LENGTH * 0.5
	assert_gt(player.global_position.x, left_end, "stopped at the left end")
	assert_lt(player.global_position.x, left_end + 0.8, "near the left end")
	assert_true(_on_ledge(), "still on the ledge: %s" % [states])
	assert_no_engine_errors()


func test_the_climb_station_muscles_up_onto_the_overhang() -> void:
	await _go_to(4)
	var caught := await _jump_and_catch()
	assert_true(caught, "caught the overhang: %s" % [states])
	assert_eq(_state(), "Hanging", "nothing to brace on: %s" % [states])
	hold(&"move_forward")
	hold(&"jump")
	var climbing := await _until_state("ClimbingUpMuscleUp", 10)
	release(&"jump")
	assert_true(climbing, "a muscle-up: %s" % [states])
	var done := await step_until(func() -> bool: return not _state().begins_with("Climbing"), 120)
	release_all()
	assert_true(done, "the climb ends: %s" % [states])
	assert_almost_eq(player.global_position.y, Section.OVERHANG_HEIGHT, 0.1, "on the top")
	assert_lt(player.global_position.z, tutorial.spawn_point(4).z - 3.0, "beyond the edge")
	assert_no_engine_errors()


func test_the_climb_is_refused_under_the_low_ceiling() -> void:
	await _go_to(5)
	var caught := await _jump_and_catch()
	assert_true(caught, "caught the ledge: %s" % [states])
	hold(&"move_forward")
	hold(&"jump")
	await step_physics(1)
	var groups: Array[String] = []
	var failed: Array[String] = []
	for record in player.get_last_frame_casts():
		groups.append(Tutorial.cast_group(record.id))
		if not record.success:
			failed.append(record.id)
	release(&"jump")
	await step_physics(30)
	release_all()
	assert_has(failed, "climb/room", "the standing room is refused: %s" % [groups])
	assert_has(failed, "climb/room_crouched", "and the crouched room")
	assert_false(states.has("ClimbingUpTopOut"), "no climb: %s" % [states])
	assert_false(states.has("ClimbingUpMuscleUp"), "no climb: %s" % [states])
	assert_true(_on_ledge(), "still on the ledge: %s" % [states])
	assert_no_engine_errors()


func test_a_drop_falls_and_is_not_caught_again_at_once() -> void:
	await _go_to(6)
	var caught := await _jump_and_catch()
	assert_true(caught, "caught the ledge: %s" % [states])
	states.clear()
	hold(&"crouch")
	await step_physics(2)
	release_all()
	assert_has(states, "Falling", "let go")
	hold(&"move_forward")
	await step_physics(20)
	release_all()
	assert_false(states.has("CatchingLedge"), "not caught again at once: %s" % [states])
	assert_no_engine_errors()


func test_the_shaft_is_wall_jumped_to_its_top() -> void:
	await _go_to(7)
	for step: Dictionary in Tutorial.shaft_steps():
		if not (step.has("hold") or step.has("wait")):
			continue
		var actions: Array = step.get("hold", [])
		release_all()
		for action: Variant in actions:
			hold(StringName(str(action)))
		await step_physics(step.get("frames", step.get("wait", 1)) as int)
	release_all()
	await step_physics(60)
	assert_gt(states.count("WallJumping"), 1, "wall to wall: %s" % [states])
	assert_has(states, "CatchingLedge", "caught the top: %s" % [states])
	assert_almost_eq(player.global_position.y, Section.SHAFT_DEPTH, 0.1, "out on the top")
	assert_no_engine_errors()


func test_walking_off_the_floor_edge_puts_the_player_back() -> void:
	var plane := tutorial.get_node_or_null(^"KillPlane") as UltraKillPlane
	assert_not_null(plane, "the tutorial has a kill plane")
	if plane == null:
		return
	var spawn_at := player.global_position
	# The section's floor ends 8 m behind its origin (+Z): walk off it, facing +Z.
	var at := Vector3(0.0, 0.1, 6.5)
	player.global_position = at
	player.previous_position = at
	player.look_angle = Vector2(PI, 0.0)
	player.body_y_rotation = PI
	await step_physics(5)
	hold(&"move_forward")
	var fell := await step_until(func() -> bool: return plane.respawn_count > 0, 400)
	release_all()
	assert_true(fell, "walked off and fell through the plane (at %s)" % player.global_position)
	assert_vector3_near(player.global_position, spawn_at, 0.05, "back where it started")
	assert_eq(_state(), "Default", "back in the standing state")
	await step_physics(30)
	assert_gt(player.global_position.y, -0.1, "stays on the floor")
	assert_no_engine_errors()
