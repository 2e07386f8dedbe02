extends PlayerStatesTest
## Vaulting: the Vault ability's checks and the Vaulting state's two endings.

## Where the obstacles' near face is (the player starts at the origin looking along −Z).
const EDGE_Z := -1.4

## The vault's collider radius (the crouched capsule's), metres.
const COLLIDER_RADIUS := 0.3

## The casts of every physics frame, collected while a test watches.
var frame_casts: Array[UltraCastRecord] = []
## Points along both legs' thigh and shin bones at the last skeleton update (global).
var leg_points: Array[Vector3] = []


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


## Steps a run-up and jump at [param box] and, at every frame of the vault, checks that the body
## goes over it: the collider does not overlap it, the feet (the origin) are above its top
## whenever the collider's footprint is over it, the legs' bones are outside it. Returns the feet
## at the vault's last frame.
func _vault_over(box: StaticBody3D, after_frames: int) -> Vector3:
	var size := ((box.get_node("Collision") as CollisionShape3D).shape as BoxShape3D).size
	var bounds := AABB(box.global_position - size * 0.5, size)
	var footprint := Rect2(
		bounds.position.x - COLLIDER_RADIUS,
		bounds.position.z - COLLIDER_RADIUS,
		size.x + 2.0 * COLLIDER_RADIUS,
		size.z + 2.0 * COLLIDER_RADIUS
	)
	var skeleton := player.player_model.skeleton
	skeleton.skeleton_updated.connect(_capture_legs.bind(skeleton))
	hold(&"move_forward")
	await step_physics(14)
	tap(&"jump")
	var last := Vector3.INF
	var frames := 0
	for i in after_frames:
		await step_physics()
		if state() != "Vaulting":
			continue
		frames += 1
		last = player.global_position
		var at := "at %s (frame %d of the vault)" % [last, frames]
		assert_lt(overlap_depth(box), 0.005, "the collider does not overlap the box " + at)
		if footprint.has_point(Vector2(last.x, last.z)):
			assert_gt(last.y, bounds.end.y - 0.005, "the feet are above the top " + at)
		for point in leg_points:
			assert_false(bounds.has_point(point), "a leg is inside the box %s %s" % [point, at])
	release_all()
	assert_gt(frames, 10, "vaults for its duration: %s" % [states])
	return last


func _capture_legs(skeleton: Skeleton3D) -> void:
	leg_points.clear()
	for side: String in ["Left", "Right"]:
		var chain: Array[Vector3] = []
		for bone_name: String in ["UpperLeg", "LowerLeg", "Foot"]:
			var bone := skeleton.find_bone(side + bone_name)
			chain.append(skeleton.global_transform * skeleton.get_bone_global_pose(bone).origin)
		for k in 2:
			for step in 9:
				leg_points.append(chain[k].lerp(chain[k + 1], step / 8.0))


func test_the_body_rises_over_a_deep_box_and_ends_crouched_on_it() -> void:
	level.add_floor()
	var box := level.add_box(Vector3(2, 1, 1.5), Vector3(0, 0.5, EDGE_Z - 0.75))
	await spawn(Vector3.ZERO)
	var last := await _vault_over(box, 70)
	var data := (player.get_node("Abilities/Vault") as ParkourVault).vault_data
	assert_vector3_near(last, data.end_position(), 0.001, "the vault ends where it is aimed")
	assert_true(went_through(["Jumping", "Vaulting", "Crouching"]), "crouches: %s" % [states])
	assert_almost_eq(player.global_position.y, 1.0, 0.05, "on the box's top")
	assert_no_engine_errors()


func test_the_body_rises_over_a_thin_wall_and_falls_beyond_it() -> void:
	level.add_floor()
	var wall := level.add_box(Vector3(2, 1, 0.2), Vector3(0, 0.5, EDGE_Z - 0.1))
	await spawn(Vector3.ZERO)
	var last := await _vault_over(wall, 120)
	var data := (player.get_node("Abilities/Vault") as ParkourVault).vault_data
	assert_vector3_near(last, data.end_position(), 0.001, "the vault ends where it is aimed")
	assert_true(went_through(["Jumping", "Vaulting", "Falling"]), "falls: %s" % [states])
	assert_lt(player.global_position.z, EDGE_Z - 0.2 - 0.3, "beyond the wall")
	assert_almost_eq(player.global_position.y, 0.0, 0.05, "back on the floor")
	assert_no_engine_errors()


func test_path_rises_easing_out_then_glides_to_the_end() -> void:
	var start := Vector3(0.0, 0.0, 0.0)
	var end := Vector3(0.0, 1.0, -2.0)
	# Rise to 1.2 over the first half: y = 1.2·(1 − (1 − p/0.5)²); then 1.2 → 1.0 linearly.
	assert_vector3_near(ParkourVaulting.path_point(start, end, 1.2, 0.5, 0.0), start, 1e-6)
	assert_vector3_near(
		ParkourVaulting.path_point(start, end, 1.2, 0.5, 0.25), Vector3(0.0, 0.9, -0.5), 1e-6
	)
	assert_vector3_near(
		ParkourVaulting.path_point(start, end, 1.2, 0.5, 0.5), Vector3(0.0, 1.2, -1.0), 1e-6
	)
	assert_vector3_near(
		ParkourVaulting.path_point(start, end, 1.2, 0.5, 0.75), Vector3(0.0, 1.1, -1.5), 1e-6
	)
	assert_vector3_near(ParkourVaulting.path_point(start, end, 1.2, 0.5, 1.0), end, 1e-6)
	# A rise over the whole vault eases out to the end.
	assert_vector3_near(
		ParkourVaulting.path_point(start, end, 1.2, 1.0, 0.5), Vector3(0.0, 0.75, -1.0), 1e-6
	)


func test_rise_ends_where_the_body_reaches_the_hands() -> void:
	var start := Vector3(0.0, 0.0, 0.0)
	var end := Vector3(0.0, 1.0, -2.0)
	var hands := Vector3(0.0, 1.0, -1.0)
	# (1 m to the hands − 0.4 m reach) / 2 m.
	assert_almost_eq(ParkourVaulting.rise_share(start, end, hands, 0.4, 0.15), 0.3, 1e-6)
	# Already over the hands: the least share.
	assert_almost_eq(ParkourVaulting.rise_share(start, end, hands, 1.2, 0.15), 0.15, 1e-6)
	# No horizontal run: one rise over the whole vault.
	assert_almost_eq(ParkourVaulting.rise_share(start, start, hands, 0.4, 0.15), 1.0, 1e-6)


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


func test_the_room_check_sweeps_the_path_the_body_will_take() -> void:
	level.add_floor()
	level.add_box(Vector3(2, 1, 1.5), Vector3(0, 0.5, EDGE_Z - 0.75))
	await spawn(Vector3.ZERO)
	await _run_and_jump()
	assert_true(states.has("Vaulting"), "vaults: %s" % [states])
	var sweeps := frame_casts.filter(
		func(r: UltraCastRecord) -> bool: return r.id == "vault/path" and r.success
	)
	assert_eq(sweeps.size(), ParkourVault.RISE_PIECES + 1, "the rise's chords and the glide")
	var vault := player.get_node("Abilities/Vault") as ParkourVault
	var vaulting := player.get_node("States/Vaulting") as ParkourVaulting
	var data := vaulting.vault_data
	var lift := Vector3.UP * vault.check_height
	var start := (sweeps[0] as UltraCastRecord).transform.origin - lift
	var end := data.end_position()
	var hands := data.hands_center()
	var share := ParkourVaulting.rise_share(
		start, end, hands, vaulting.body_reach, vaulting.min_rise_share
	)
	assert_lt(share, 1.0, "the body rises before it glides")
	for i in sweeps.size():
		var sweep := sweeps[i] as UltraCastRecord
		var p := minf(share * (i + 1) / ParkourVault.RISE_PIECES, 1.0)
		var expected := ParkourVaulting.path_point(
			start, end, hands.y + vaulting.hands_clearance, share, p
		)
		if i == sweeps.size() - 1:
			expected = end
		assert_vector3_near(
			sweep.transform.origin + sweep.motion - lift,
			expected,
			1e-4,
			"piece %d ends on the path" % i
		)
		if i > 0:
			var before := sweeps[i - 1] as UltraCastRecord
			assert_vector3_near(
				before.transform.origin + before.motion, sweep.transform.origin, 1e-4, "joined"
			)
	var top := sweeps[ParkourVault.RISE_PIECES - 1] as UltraCastRecord
	assert_gt((top.transform.origin + top.motion - lift).y, hands.y, "above the hands' plane")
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
