extends PlayerStatesTest
## Vaulting: the Vault ability's checks and the Vaulting state's two endings.

## Where the obstacles' near face is (the player starts at the origin looking along −Z).
const EDGE_Z := -1.4

## The casts of every physics frame, collected while a test watches.
var frame_casts: Array[UltraCastRecord] = []


func before_each() -> void:
	super()
	frame_casts.clear()


## Walks forward for [param frames] frames, jumps, keeps forward held and steps
## [param after_frames] frames, collecting every cast.
func _run_and_jump(frames: int = 14, after_frames: int = 70) -> void:
	player.frame_casts_finished.connect(_collect)
	hold(&"move_forward")
	await step_physics(frames)
	tap(&"jump")
	await step_physics(after_frames)
	release_all()


func _collect(records: Array[UltraCastRecord]) -> void:
	frame_casts.append_array(records)


func _failed_casts(prefix: String) -> Array[UltraCastRecord]:
	return frame_casts.filter(
		func(r: UltraCastRecord) -> bool: return r.id.begins_with(prefix) and not r.success
	)


func test_vaults_onto_a_deep_1_m_box_and_crouches_on_it() -> void:
	level.add_floor()
	level.add_box(Vector3(2, 1, 1.5), Vector3(0, 0.5, EDGE_Z - 0.75))
	await spawn(Vector3.ZERO)
	await _run_and_jump()
	assert_true(went_through(["Jumping", "Vaulting"]), "jumps into a vault: %s" % [states])
	assert_true(went_through(["Vaulting", "Crouching"]), "lands crouched on it: %s" % [states])
	assert_almost_eq(player.global_position.y, 1.0, 0.05, "on the box's top")
	assert_lt(player.global_position.z, EDGE_Z, "beyond the near edge")
	assert_all_finite()
	assert_no_engine_errors()


func test_vaults_over_a_thin_1_m_wall_and_falls_beyond_it() -> void:
	level.add_floor()
	level.add_box(Vector3(2, 1, 0.2), Vector3(0, 0.5, EDGE_Z - 0.1))
	await spawn(Vector3.ZERO)
	await _run_and_jump(14, 120)
	assert_true(went_through(["Jumping", "Vaulting", "Falling"]), "over it: %s" % [states])
	assert_lt(player.global_position.z, EDGE_Z - 0.2 - 0.3, "beyond the wall")
	assert_almost_eq(player.global_position.y, 0.0, 0.05, "back on the floor")
	assert_all_finite()
	assert_no_engine_errors()


func test_hands_are_planted_on_the_top() -> void:
	level.add_floor()
	level.add_box(Vector3(2, 1, 1.5), Vector3(0, 0.5, EDGE_Z - 0.75))
	await spawn(Vector3.ZERO)
	hold(&"move_forward")
	await step_physics(14)
	tap(&"jump")
	var vaulting := await until_state("Vaulting", 40)
	assert_true(vaulting, "vaults: %s" % [states])
	var data := (player.get_node("Abilities/Vault") as ParkourVault).vault_data
	assert_almost_eq(data.left_hand_position.y, 1.0, 0.01, "left hand on the top")
	assert_almost_eq(data.right_hand_position.y, 1.0, 0.01, "right hand on the top")
	assert_lt(data.left_hand_position.x, data.right_hand_position.x, "left is left")
	assert_lt(data.left_hand_position.z, EDGE_Z + 0.01, "not in front of the box")
	await step_physics(15)
	var channels := UltraAnimationChannels.for_node(player)
	assert_lt(
		channels.left_hand_position.distance_to(data.left_hand_position),
		0.1,
		"the hand's channel goes to the found place"
	)
	release_all()


func test_no_vault_when_the_landing_is_blocked() -> void:
	level.add_floor()
	level.add_box(Vector3(2, 1, 1.5), Vector3(0, 0.5, EDGE_Z - 0.75))
	# A wall on the box where the body would end, too tall to vault onto.
	level.add_box(Vector3(2, 3.0, 1.0), Vector3(0, 2.5, EDGE_Z - 1.0))
	await spawn(Vector3.ZERO)
	await _run_and_jump()
	assert_false(states.has("Vaulting"), "never vaults: %s" % [states])
	assert_gt(_failed_casts("vault/path").size(), 0, "the path cast is recorded as failed")
	assert_all_finite()
	assert_no_engine_errors()


func test_no_vault_onto_a_too_steep_top() -> void:
	level.add_floor()
	# A ridge (a box turned 45° about X) about 1 m high: both its faces are steeper than 30°.
	level.add_box(
		Vector3(2, 1.2, 1.2), Vector3(0, 0.2, EDGE_Z - 0.65), Vector3(deg_to_rad(45.0), 0, 0)
	)
	await spawn(Vector3.ZERO)
	await _run_and_jump()
	assert_false(states.has("Vaulting"), "never vaults: %s" % [states])
	var refused := frame_casts.filter(
		func(r: UltraCastRecord) -> bool:
			return r.id.begins_with("vault/") and r.hit and not r.success
	)
	assert_gt(refused.size(), 0, "a hand ray that hit the slope is recorded as failed")
	for record: UltraCastRecord in refused:
		assert_gt(record.steepness(), deg_to_rad(30.0), "refused for steepness: %s" % record)
	assert_all_finite()
	assert_no_engine_errors()


func test_no_vault_without_forward_input() -> void:
	level.add_floor()
	level.add_box(Vector3(2, 1, 1.5), Vector3(0, 0.5, EDGE_Z - 0.75))
	await spawn(Vector3(0, 0, EDGE_Z + 0.6))
	tap(&"jump")
	await step_physics(60)
	assert_true(states.has("Jumping"), "jumps: %s" % [states])
	assert_false(states.has("Vaulting"), "no vault standing still: %s" % [states])


func test_the_parkour_line_tour_rolls_then_vaults_onto_the_box_and_over_the_wall() -> void:
	var line := (load("res://scenes/levels/parkour_line.tscn") as PackedScene).instantiate()
	player = line.get_node("Player") as ParkourPlayer
	add_node(line)
	for step: Dictionary in line.call(&"tour_steps"):
		if step.has("wait"):
			await step_physics(step["wait"] as int)
		if step.has("hold"):
			await hold_for(step["hold"], step.get("frames", 1) as int)
	assert_true(went_through(["Falling", "LandingContact", "Rolling"]), "%s" % [states])
	assert_false(states.has("LandingHarshly"), "the roll saved the landing")
	assert_true(went_through(["Vaulting", "Crouching"]), "onto the box: %s" % [states])
	assert_true(went_through(["Vaulting", "Falling"]), "over the wall: %s" % [states])
	assert_lt(player.global_position.z, ParkourLine.WALL_Z - 1.0, "beyond the wall")
	assert_all_finite()
	assert_no_engine_errors()
