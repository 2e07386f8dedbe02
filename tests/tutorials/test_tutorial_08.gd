extends ProjectTest
## Tutorial 08 played headless at 60 Hz: keys 1–4 teleport to the stations, each station's move
## happens with scripted input (a vault, a roll out of a hard landing, a slide under the bar, a
## crawl into the vent), and the casts that decided it are drawn.

const SCENE := "res://tutorials/08_parkour/parkour_tutorial.tscn"
const Tutorial := preload("res://tutorials/08_parkour/parkour_tutorial.gd")

var tutorial: Tutorial
var player: ParkourPlayer
## Every state the player entered since the last teleport, in order.
var states: Array[String] = []


func before_each() -> void:
	super()
	states.clear()
	StateMachine.state_switched.connect(_on_switched)
	tutorial = add_scene(SCENE) as Tutorial
	player = tutorial.get_node("%Player") as ParkourPlayer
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


func _until_state(state_name: String, max_frames: int) -> bool:
	return await step_until(func() -> bool: return _state() == state_name, max_frames)


func _on_switched(entity: Node, switch: UltraStateSwitch) -> void:
	if entity == player:
		states.append(String(switch.to_state.name))


func test_the_scene_loads_at_the_vault_station_with_its_signs() -> void:
	assert_eq(tutorial.station, 0, "starts at the first station")
	assert_almost_eq(player.global_position.z, 0.0, 0.1, "at the vault lane's start")
	for info: Dictionary in Tutorial.STATIONS:
		var sign_name := "%sSign" % info["name"]
		assert_not_null(tutorial.get_node_or_null(NodePath(sign_name)), sign_name)
	for action: StringName in Tutorial.STATION_ACTIONS:
		assert_true(InputMap.has_action(action), "%s is registered" % action)
	assert_eq(reported_errors, [] as Array[String], "no StateMachine errors")
	assert_no_engine_errors()


func test_number_keys_teleport_to_each_station() -> void:
	for index: int in [3, 2, 1, 0]:
		await _go_to(index)
		assert_eq(tutorial.station, index)
		var spawn := tutorial.spawn_point(index)
		assert_lt(
			(
				Vector2(player.global_position.x - spawn.x, player.global_position.z - spawn.z)
				. length()
			),
			0.2,
			"at station %d" % (index + 1)
		)
	assert_eq(reported_errors, [] as Array[String], "no StateMachine errors")
	assert_no_engine_errors()


func test_the_vault_station_vaults_and_draws_its_casts() -> void:
	hold(&"move_forward")
	var near := await step_until(
		func() -> bool: return player.global_position.z < Tutorial.VAULT_BOX_Z + 1.4, 150
	)
	assert_true(near, "walks up to the box")
	await tap(&"jump")
	var vaulted := await _until_state("Vaulting", 40)
	assert_true(vaulted, "jumps into a vault: %s" % [states])
	assert_gt(UltraDebugDraw.item_count(), 0, "the casts are drawn")
	var groups: Array[String] = []
	for record in tutorial.decision_casts:
		groups.append(Tutorial.cast_group(record.id))
	assert_has(groups, "vault/left_hand", "the hand rays decided it")
	assert_has(groups, "vault/path", "and the path sweep")
	var crouched := await _until_state("Crouching", 60)
	assert_true(crouched, "lands crouched on the box: %s" % [states])
	release_all()
	assert_no_engine_errors()


func test_the_roll_station_rolls_out_of_the_hard_landing() -> void:
	await _go_to(1)
	hold(&"move_forward")
	var fell := await _until_state("Falling", 120)
	assert_true(fell, "walks off the tower: %s" % [states])
	release_all()
	var low := await step_until(func() -> bool: return player.global_position.y < 1.2, 120)
	assert_true(low, "falls near the floor")
	await tap(&"roll")
	var rolled := await _until_state("Rolling", 30)
	assert_true(rolled, "rolls out of the landing: %s" % [states])
	assert_false(states.has("LandingHarshly"), "no harsh landing: %s" % [states])
	assert_gt(UltraDebugDraw.item_count(), 0, "the casts are drawn")
	assert_no_engine_errors()


func test_the_slide_station_slides_under_the_bar() -> void:
	await _go_to(2)
	var bar_z := tutorial.spawn_point(2).z - 8.0
	hold(&"move_forward")
	hold(&"run")
	var near := await step_until(func() -> bool: return player.global_position.z < bar_z + 3.0, 240)
	assert_true(near, "runs up to the bar")
	await tap(&"slide")
	assert_eq(_state(), "Sliding", "slide pressed at a run")
	assert_gt(UltraDebugDraw.item_count(), 0, "the casts are drawn")
	var passed := await step_until(
		func() -> bool: return _state() != "Sliding" or player.global_position.z < bar_z - 0.5, 120
	)
	assert_true(passed and _state() == "Sliding", "still sliding past the bar (%s)" % [states])
	release_all()
	assert_no_engine_errors()


func test_the_crawl_station_crawls_into_the_vent() -> void:
	await _go_to(3)
	var vent_z := tutorial.spawn_point(3).z - 2.0
	hold(&"crouch")
	hold(&"move_forward")
	var crawling := await _until_state("Crawling", 20)
	assert_true(crawling, "crouch + forward: Crawling (%s)" % [states])
	var inside := await step_until(
		func() -> bool: return player.global_position.z < vent_z - 1.0, 300
	)
	assert_true(inside, "crawled into the vent (z %.2f)" % player.global_position.z)
	assert_eq(_state(), "Crawling", "still crawling under the roof")
	assert_gt(UltraDebugDraw.item_count(), 0, "the casts are drawn")
	release_all()
	assert_no_engine_errors()


func test_the_crawl_draws_only_this_frames_stand_up_sweep() -> void:
	await _go_to(3)
	hold(&"crouch")
	hold(&"move_forward")
	var crawling := await _until_state("Crawling", 20)
	assert_true(crawling, "crouch + forward: Crawling (%s)" % [states])
	# Past the deciding frame's casts (drawn for DECISION_SECONDS).
	await step_physics(roundi(Tutorial.DECISION_SECONDS * 60.0) + 30)
	assert_eq(_state(), "Crawling", "still crawling")
	var drawn := UltraDebugDraw.item_count()
	var this_frame := player.get_last_frame_casts().size()
	assert_gt(this_frame, 0, "the crawl casts")
	# One frame's casts (a ray is a line and two spheres), not half a second of sweeps.
	assert_lt(drawn, this_frame * 3 + 4, "%d items drawn for %d casts" % [drawn, this_frame])
	release_all()
	assert_no_engine_errors()


func test_casts_are_grouped_by_what_made_them() -> void:
	assert_eq(Tutorial.cast_group("vault/left_hand/2,0"), "vault/left_hand")
	assert_eq(Tutorial.cast_group("vault/path"), "vault/path")
	assert_eq(Tutorial.cast_group("rolling/floor"), "rolling/floor")


## Runs tour steps (holds and waits) on the tutorial as [code]tools/tour.gd[/code] does.
func _run_steps(steps: Array[Dictionary]) -> void:
	var held: Array[StringName] = []
	for step in steps:
		var wanted: Array[StringName] = []
		for action: String in step.get("hold", []):
			wanted.append(StringName(action))
		# Like the tour: what stays held is not pressed again.
		for action in held:
			if not wanted.has(action):
				release(action)
		for action in wanted:
			if not held.has(action):
				hold(action)
		held = wanted
		await step_physics(step.get("wait", step.get("frames", 1)) as int)
	release_all()


func test_the_forgiveness_station_shows_a_coyote_jump_and_a_buffered_one() -> void:
	var coyote_windows: Array[int] = []
	var waiting_presses: Array[int] = []
	var collect := func(records: Array[UltraCastRecord]) -> void:
		for record in records:
			if record.id == "jump/coyote_window":
				coyote_windows.append(Engine.get_physics_frames())
			elif record.id == "input_buffer/jump" and record.success:
				waiting_presses.append(Engine.get_physics_frames())
	player.frame_casts_finished.connect(collect)
	await _run_steps(Tutorial.forgiveness_steps())
	player.frame_casts_finished.disconnect(collect)
	assert_eq(tutorial.station, 4, "at the forgiveness station")
	assert_true(
		went_through(["Falling", "Jumping", "Falling", "LandingContact", "Jumping"]),
		"a coyote jump off the ledge, then a jump on landing: %s" % [states]
	)
	assert_eq(coyote_windows.size(), 4, "the coyote window drawn on the fall's frames before it")
	assert_gt(waiting_presses.size(), 2, "the waiting press drawn, reaching the ground")
	assert_true(tutorial.forgiveness_text().begins_with("Coyote: "), "the panel's line")
	assert_no_engine_errors()


## Whether [param sequence] appears in [member states], in a row.
func went_through(sequence: Array[String]) -> bool:
	for start in states.size() - sequence.size() + 1:
		if states.slice(start, start + sequence.size()) == sequence:
			return true
	return false
