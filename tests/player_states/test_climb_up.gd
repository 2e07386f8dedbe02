extends LedgeStatesTest
## ClimbUp and the two climbs: onto the top standing or crouched, refused under a ceiling, and
## Drop with its no-catch window.

const UltraTimelineModel := preload("res://addons/ultraversal/replay/ultra_timeline_model.gd")
const TOP := 2.2


## A slab sticking out of a wall set back behind it (a free hang), the top at [constant TOP].
func add_overhang() -> StaticBody3D:
	var slab := add_wall(TOP, FACE_Z, 4.0, 1.5, TOP - 0.3)
	add_wall(TOP - 0.3, FACE_Z - 1.2, 4.0, 1.0)
	return slab


## Hangs, then asks for the climb with forward and jump; steps [param frames] frames.
func climb(frames: int = 90) -> void:
	assert_true(await jump_and_catch(), "catches: %s" % [states])
	await step_physics(10)
	hold(&"move_forward")
	await tap(&"jump")
	await step_physics(frames)
	release_all()


func test_a_muscle_up_from_hanging_ends_standing_on_the_top() -> void:
	level.add_floor()
	var slab := add_overhang()
	await spawn(Vector3.ZERO)
	assert_true(await jump_and_catch(), "catches: %s" % [states])
	await step_physics(10)
	assert_eq(state(), "Hanging", "hangs free: %s" % [states])
	hold(&"move_forward")
	await tap(&"jump")
	for i in 90:
		await step_physics()
		assert_out_of(slab, "frame %d in %s" % [i, state()])
		assert_bones_finite("frame %d" % i)
		if state() == "Default":
			break
	release_all()
	assert_true(went_through(["Hanging", "ClimbingUpMuscleUp", "Default"]), "%s" % [states])
	assert_almost_eq(player.global_position.y, TOP, 0.02, "on the top")
	assert_lt(player.global_position.z, FACE_Z - 0.3, "beyond the edge")
	assert_all_finite()
	assert_no_engine_errors()


func test_a_top_out_from_clinging_ends_standing_on_the_top() -> void:
	level.add_floor()
	var wall := add_wall(TOP)
	await spawn(Vector3.ZERO)
	assert_true(await jump_and_catch(), "catches: %s" % [states])
	await step_physics(10)
	assert_eq(state(), "Clinging", "braced: %s" % [states])
	hold(&"move_forward")
	await tap(&"jump")
	for i in 60:
		await step_physics()
		assert_out_of(wall, "frame %d in %s" % [i, state()])
		if state() == "Default":
			break
	release_all()
	assert_true(went_through(["Clinging", "ClimbingUpTopOut", "Default"]), "%s" % [states])
	assert_almost_eq(player.global_position.y, TOP, 0.02, "on the top")
	assert_lt(player.global_position.z, FACE_Z - 0.3, "beyond the edge")
	assert_bones_finite()
	assert_no_engine_errors()


func test_forward_held_alone_climbs_too() -> void:
	level.add_floor()
	add_wall(TOP)
	await spawn(Vector3.ZERO)
	assert_true(await jump_and_catch(), "catches: %s" % [states])
	await hold_for(&"move_forward", 80)
	assert_true(went_through(["Clinging", "ClimbingUpTopOut"]), "%s" % [states])


func test_under_a_low_ceiling_the_climb_is_refused_and_the_player_keeps_hanging() -> void:
	level.add_floor()
	add_wall(TOP)
	# A slab 0.8 m over the top, beyond the edge: no room to stand or crouch there.
	level.add_box(Vector3(4, 0.3, 1.0), Vector3(0, TOP + 0.8 + 0.15, FACE_Z - 0.5))
	await spawn(Vector3.ZERO)
	watch_casts()
	await climb(60)
	assert_false(states.has("ClimbingUpTopOut"), "no climb: %s" % [states])
	assert_true(on_ledge(), "keeps hanging: %s" % [states])
	assert_gt(failed_casts("climb/room").size(), 0, "the standing room is a failed cast")
	assert_gt(failed_casts("climb/room_crouched").size(), 0, "so is the crouched room")
	assert_all_finite()
	assert_no_engine_errors()


func test_under_a_ceiling_high_enough_to_crouch_the_climb_ends_crouched() -> void:
	level.add_floor()
	add_wall(TOP)
	# 1.45 m over the top: room to crouch, not to stand.
	level.add_box(Vector3(4, 0.3, 1.0), Vector3(0, TOP + 1.45 + 0.15, FACE_Z - 0.5))
	await spawn(Vector3.ZERO)
	await climb(60)
	assert_true(went_through(["ClimbingUpTopOut", "Crouching"]), "crouched on top: %s" % [states])
	assert_almost_eq(player.global_position.y, TOP, 0.02, "on the top")
	assert_no_engine_errors()


func test_crouch_drops_to_falling_and_the_ledge_is_not_caught_again_at_once() -> void:
	level.add_floor()
	var wall := add_wall(3.0)
	level.add_box(Vector3(2, 1, 1.4), Vector3(0, 0.5, FACE_Z + 0.7))
	await spawn(Vector3(0, 1, 0))
	assert_true(await jump_and_catch(), "catches: %s" % [states])
	await step_physics(10)
	var before := states.size()
	# Crouch to drop while pushing towards the wall: only the window keeps it from a re-catch.
	hold(&"crouch")
	hold(&"move_forward")
	await step_physics(2)
	release(&"crouch")
	var data := ledge()
	assert_eq(state(), "Falling", "drops: %s" % [states])
	assert_false(data.may_catch(wall), "the window is on")
	var window := ceili(data.no_catch_window * Engine.physics_ticks_per_second) - 4
	await step_physics(window)
	release_all()
	assert_false(states.slice(before).has("CatchingLedge"), "no re-catch: %s" % [states])
	await step_physics(10)
	assert_true(data.may_catch(wall), "the window is over")
	assert_all_finite()
	assert_no_engine_errors()


func test_with_toggle_crouch_a_crouch_switched_on_before_the_catch_does_not_let_go() -> void:
	level.add_floor()
	add_wall(3.0)
	level.add_box(Vector3(2, 1, 1.4), Vector3(0, 0.5, FACE_Z + 0.7))
	await spawn(Vector3(0, 1, 0))
	var input := player.get_node("Abilities/ReceiveInput") as ParkourReceiveInput
	input.toggle_crouch = true
	hold(&"move_forward")
	await tap(&"jump")
	await tap(&"crouch")
	assert_true(input.crouch_held, "crouch switched on in the air")
	var caught := await step_until(on_ledge, 90)
	release_all()
	assert_true(caught, "catches: %s" % [states])
	await step_physics(30)
	assert_true(on_ledge(), "still on the ledge half a second on: %s" % [states])
	# The control: a new press lets go, and does not switch crouching off.
	await tap(&"crouch")
	await step_physics(2)
	assert_eq(state(), "Falling", "a new press drops: %s" % [states])
	assert_true(input.crouch_held, "the press that let go left crouching as it was")
	assert_no_engine_errors()


func test_back_and_jump_drops_away_from_the_wall() -> void:
	level.add_floor()
	add_overhang()
	await spawn(Vector3.ZERO)
	assert_true(await jump_and_catch(), "catches: %s" % [states])
	await step_physics(5)
	var z := player.global_position.z
	hold(&"move_back")
	await tap(&"jump")
	await step_physics(5)
	release_all()
	assert_true(went_through(["Hanging", "Falling"]), "drops: %s" % [states])
	assert_gt(player.global_position.z, z + 0.05, "pushed away from the wall")


func test_climb_path_rises_then_goes_forward() -> void:
	var start := Vector3(0, 0, 0)
	var end := Vector3(0, 2, -1)
	assert_vector3_near(ParkourClimbingUp.path_point(start, end, 2.05, 0.5, 0.0), start, 1e-6)
	# Halfway up the rise: y = 2.05 · (1 − 0.5²), no horizontal move.
	assert_vector3_near(
		ParkourClimbingUp.path_point(start, end, 2.05, 0.5, 0.25), Vector3(0, 1.5375, 0), 1e-6
	)
	assert_vector3_near(
		ParkourClimbingUp.path_point(start, end, 2.05, 0.5, 0.5), Vector3(0, 2.05, 0), 1e-6
	)
	# Halfway forward: smooth(0.5) = 0.5 of the way, y halfway 2.05 → 2.
	assert_vector3_near(
		ParkourClimbingUp.path_point(start, end, 2.05, 0.5, 0.75), Vector3(0, 2.025, -0.5), 1e-6
	)
	assert_vector3_near(ParkourClimbingUp.path_point(start, end, 2.05, 0.5, 1.0), end, 1e-6)
	var data := ParkourLedgeData.new()
	data.set_hands(Vector3(-0.2, 2, -1), Vector3(0.2, 2, -1), Vector3.BACK)
	assert_vector3_near(ParkourClimbingUp.end_on_top(data, 0.45), Vector3(0, 2, -1.45), 1e-6)
	assert_almost_eq(ParkourClimbUp.bottom_to_center(CapsuleShape3D.new()), 1.0, 1e-6)


func test_the_replay_timeline_shows_the_ledge_states_and_their_casts() -> void:
	level.add_floor()
	add_wall(TOP)
	await spawn(Vector3.ZERO)
	await climb(60)
	var recorder := player.get_node("ReplayRecorder") as UltraReplayRecorder
	var model := UltraTimelineModel.from_replay(recorder.replay)
	var labels: Array[String] = []
	for span in model.state_spans:
		labels.append(span.label)
	for name: String in ["CatchingLedge", "Clinging", "ClimbingUpTopOut"]:
		assert_has(labels, name, "the timeline shows %s" % name)
	var ids: Array[String] = []
	for frame in recorder.replay.frames():
		for cast: Dictionary in frame.player.get("casts", []):
			ids.append(str(cast.get("id", "")))
	for id: String in ["ledge/top/l", "cling/feet/l", "climb/room"]:
		assert_has(ids, id, "the replay keeps the %s cast" % id)


func test_forward_already_held_then_jump_tops_out_while_clinging() -> void:
	level.add_floor()
	add_wall(TOP)
	await spawn(Vector3.ZERO)
	assert_true(await jump_and_catch(), "catches: %s" % [states])
	await step_physics(10)
	assert_eq(state(), "Clinging", "braced: %s" % [states])
	# W held for a few frames first (less than the hold that climbs alone), then Space.
	hold(&"move_forward")
	await step_physics(4)
	assert_eq(state(), "Clinging", "forward alone has not climbed yet")
	await tap(&"jump")
	await step_physics(2)
	release_all()
	assert_true(went_through(["Clinging", "ClimbingUpTopOut"]), "tops out: %s" % [states])
	assert_false(states.has("WallJumping"), "no wall jump: %s" % [states])
	assert_no_engine_errors()
