extends UltraTest
## Tutorial 10 played headless at 60 Hz: keys 1–8 teleport to the stations, and each station's
## move happens with scripted input: catches at 1.6, 2.2 and 3.0 m (from the box) and none at
## 3.6 m, a hard catch that swings, clinging that turns into hanging over the overhang, a shimmy
## stopped by the pillar, a muscle-up onto the top, a climb refused under the ceiling, a drop
## not re-caught at once, and wall jumps up the shaft to its top.

const SCENE := "res://tutorials/10_ledges_and_walls/ledges_tutorial.tscn"
const Tutorial := preload("res://tutorials/10_ledges_and_walls/ledges_tutorial.gd")
const Section := preload("res://scenes/levels/parkour_climbing.gd")

var tutorial: Tutorial
var player: ParkourPlayer
var section: Node3D
## Every state the player entered since the last teleport, in order.
var states: Array[String] = []


func before_each() -> void:
	super()
	states.clear()
	StateMachine.state_switched.connect(_on_switched)
	tutorial = add_scene(SCENE) as Tutorial
	player = tutorial.get_node("%Player") as ParkourPlayer
	section = tutorial.get_node("%ClimbingSection") as Node3D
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


## Walks at the wall in front, jumps [param run_up] frames in and holds forward until the player
## hangs or clings (at most [param max_frames]); whether it did.
func _jump_and_catch(run_up: int, max_frames: int = 90) -> bool:
	hold(&"move_forward")
	await step_physics(run_up)
	hold(&"jump")
	await step_physics(1)
	release(&"jump")
	var caught := await step_until(_on_ledge, max_frames)
	release_all()
	return caught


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
		var run_up := 58 if feature == "Ledge300" else 40
		if feature == "Ledge300":
			# Onto the box first, then a jump at the wall from its top.
			hold(&"move_forward")
			await step_physics(30)
			await tap(&"jump")
			hold(&"move_forward")
			await step_physics(run_up)
			run_up = 1
		var caught := await _jump_and_catch(run_up)
		assert_true(caught, "%s caught: %s" % [feature, states])
		assert_has(states, "CatchingLedge", feature)
		var top := Section.ledge_height(feature)
		assert_almost_eq(
			_hands_height(), top, 0.25, "%s: the hands are at the top (%.2f)" % [feature, top]
		)
		var groups := _groups(tutorial.decision_casts)
		assert_gt(UltraDebugDraw.item_count(), 0, "the casts are drawn")
		assert_true(groups.size() > 0, "%s: the deciding frame's casts are kept" % feature)
	assert_no_engine_errors()


func test_a_top_out_of_reach_is_not_caught() -> void:
	await _place("OutOfReach")
	var caught := await _jump_and_catch(40, 80)
	assert_false(caught, "3.6 m is out of reach: %s" % [states])
	assert_false(states.has("CatchingLedge"), "no catch: %s" % [states])
	assert_no_engine_errors()


func _hands_height() -> float:
	var skeleton := player.player_model.skeleton
	var total := 0.0
	for bone_name: String in ["Hand.L", "Hand.R"]:
		var bone := skeleton.find_bone(bone_name)
		total += (skeleton.global_transform * skeleton.get_bone_global_pose(bone).origin).y
	return total * 0.5
