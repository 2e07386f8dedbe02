extends PlayerStatesTest
## Crawling: entering it, the limbs stepping, a 0.6 m vent, an edge.

## The vent's inner height, metres.
const VENT_CLEARANCE := 0.6
## The vent runs from z −2 to z −5.
const VENT_NEAR := -2.0
const VENT_FAR := -5.0
## Each limb's neighbours (left arm, right arm, left leg, right leg).
const NEIGHBOURS := [[1, 2], [0, 3], [0, 3], [1, 2]]


func _crawling() -> ParkourCrawling:
	return player.get_node("States/Crawling") as ParkourCrawling


## A 1 m wide vent from [constant VENT_NEAR] to [constant VENT_FAR]: two walls and a slab.
func _vent() -> void:
	var length := VENT_NEAR - VENT_FAR
	var middle := (VENT_NEAR + VENT_FAR) * 0.5
	level.add_box(Vector3(0.4, 2.0, length), Vector3(-0.7, 1.0, middle))
	level.add_box(Vector3(0.4, 2.0, length), Vector3(0.7, 1.0, middle))
	level.add_ceiling(VENT_CLEARANCE, Vector3(0.0, 0.0, middle), Vector2(1.8, length))


func test_crouch_and_movement_crawls_and_the_limbs_step() -> void:
	level.add_floor()
	await spawn(Vector3.ZERO)
	hold(&"crouch")
	hold(&"move_forward")
	var crawling := await until_state("Crawling", 10)
	assert_true(crawling, "crouch + movement: Crawling (%s)" % [states])
	await step_physics(120)
	assert_eq(state(), "Crawling", "crawls while crouch is held")
	assert_gt(_crawling().touch_downs, 4, "the limbs step")
	assert_lt(player.global_position.z, -1.0, "went forward")
	assert_almost_eq(player.global_position.y, 0.0, 0.02, "on the floor")
	assert_lt(collider_top(), VENT_CLEARANCE, "the crawl's collider fits a 0.6 m vent")
	assert_all_finite()
	assert_no_engine_errors()


func test_the_hands_are_planted_on_the_floor_while_crawling() -> void:
	level.add_floor()
	await spawn(Vector3.ZERO)
	hold(&"crouch")
	hold(&"move_forward")
	await until_state("Crawling", 10)
	# Past the entry: the torso lowering and the arms' first steps (both start on their spots and
	# must move at once, so one waits for the other and ends out of reach for a moment).
	await step_physics(60)
	var crawl := _crawling()
	var channels := UltraAnimationChannels.for_node(player)
	var arms: Array[ParkourCrawling.Limb] = [
		ParkourCrawling.Limb.LEFT_ARM, ParkourCrawling.Limb.RIGHT_ARM
	]
	var planted := 0
	var farthest_wrist := 0.0
	var previous: Array[Vector3] = [channels.left_hand_position, channels.right_hand_position]
	for i in 90:
		await step_physics(1)
		for side in 2:
			var limb := arms[side]
			var hand := channels.left_hand_position if side == 0 else channels.right_hand_position
			var above := hand.y - floor_under(hand)
			if crawl.is_grounded(limb):
				planted += 1
				assert_almost_eq(above, crawl.wrist_height, 0.02, "a planted hand is on the floor")
				var place := crawl.extremity_of(limb)
				assert_lt(
					Vector2(hand.x - place.x, hand.z - place.z).length(),
					0.01,
					"the hand's channel is the limb's place"
				)
			else:
				assert_lt(above, 0.15, "a stepping hand stays low")
			# The skeleton shows the previous frame's channels.
			farthest_wrist = maxf(farthest_wrist, hands[side].distance_to(previous[side]))
			previous[side] = hand
	assert_gt(planted, 90, "planted hands were checked")
	assert_lt(farthest_wrist, 0.02, "the arms reach the hands' places")
	assert_eq(state(), "Crawling", "still crawling")
	assert_all_finite()
	assert_no_engine_errors()


func test_a_limb_moves_only_when_its_neighbours_are_planted() -> void:
	level.add_floor()
	await spawn(Vector3.ZERO)
	hold(&"crouch")
	hold(&"move_forward")
	await until_state("Crawling", 10)
	var crawl := _crawling()
	var both_neighbours_up := false
	for i in 90:
		await step_physics(1)
		for limb: int in ParkourCrawling.Limb.values():
			var neighbours := NEIGHBOURS[limb] as Array
			if (
				not crawl.is_grounded(limb as ParkourCrawling.Limb)
				and not crawl.is_grounded(neighbours[0] as int as ParkourCrawling.Limb)
				and not crawl.is_grounded(neighbours[1] as int as ParkourCrawling.Limb)
			):
				both_neighbours_up = true
	assert_false(both_neighbours_up, "never a limb and both its neighbours in the air")
	assert_gt(crawl.touch_downs, 2, "the limbs stepped")


func test_walking_into_the_vent_is_stopped() -> void:
	level.add_floor()
	_vent()
	await spawn(Vector3.ZERO)
	hold(&"move_forward")
	await step_physics(150)
	assert_gt(player.global_position.z, VENT_NEAR, "the standing body stays out of the vent")


func test_crawling_through_a_vent_reaches_the_far_side_and_stands_up() -> void:
	level.add_floor()
	_vent()
	await spawn(Vector3.ZERO)
	hold(&"crouch")
	hold(&"move_forward")
	var inside := await step_until(
		func() -> bool: return player.global_position.z < VENT_NEAR - 0.5, 240
	)
	assert_true(inside, "crawled into the vent (%s)" % state())
	release(&"crouch")
	var stood_inside: Array[bool] = [false]
	var out := await step_until(
		func() -> bool:
			if player.global_position.z > VENT_FAR and state() != "Crawling":
				stood_inside[0] = true
			return player.global_position.z < VENT_FAR - 0.6,
		600
	)
	assert_true(out, "reached the far side (z %.2f)" % player.global_position.z)
	assert_false(stood_inside[0], "kept crawling under the slab")
	var stood := await until_state("Moving", 60)
	assert_true(stood, "stands up after the vent (%s)" % [states])
	assert_true(went_through(["Crawling", "Moving"]), "Crawling → Moving (%s)" % [states])
	assert_all_finite()
	assert_no_engine_errors()


func test_crawling_off_an_edge_falls() -> void:
	level.add_floor(Vector2(20, 40), -1.0)
	level.add_box(Vector3(4.0, 1.0, 4.0), Vector3(0.0, -0.5, 1.0))
	await spawn(Vector3(0.0, 0.0, 1.5))
	hold(&"crouch")
	hold(&"move_forward")
	await until_state("Crawling", 10)
	var fell := await until_state("Falling", 300)
	assert_true(fell, "nothing under the hands: Falling")
	assert_true(went_through(["Crawling", "Falling"]), "straight from Crawling (%s)" % [states])
	var down := await step_until(func() -> bool: return player.global_position.y < -0.9, 300)
	assert_true(down, "fell to the ground below (y %.2f)" % player.global_position.y)
	assert_all_finite()


func test_the_body_height_comes_from_the_detected_floor() -> void:
	var plane := ParkourCrawling.floor_plane(
		Vector3(-0.2, 1.0, -0.4), Vector3(0.15, 1.35, 0.35), Vector3.RIGHT, Plane(), PI / 4.0
	)
	var at := Vector3(0.0, 0.0, 0.0)
	var expected := 1.0 + 0.35 * (0.4 / 0.75)
	assert_almost_eq(ParkourCrawling.height_on(plane, at), expected, 0.0001, "on the plane")
	var flat := ParkourCrawling.floor_plane(
		Vector3(0, 2, 0), Vector3(0, 2, 1), Vector3.RIGHT, Plane(), PI / 4.0
	)
	assert_almost_eq(ParkourCrawling.height_on(flat, Vector3(5, 0, -3)), 2.0, 0.0001, "flat")
	var wall := ParkourCrawling.floor_plane(
		Vector3(0, 0, 0), Vector3(0, 2, 0), Vector3.RIGHT, Plane(Vector3.UP, 0.5), PI / 4.0
	)
	assert_eq(wall.d, 0.5, "a vertical plane is no floor: the old one stays")


func test_the_course_section_vent_is_crawled_through() -> void:
	var section := add_scene("res://scenes/levels/parkour_slide_crawl.tscn") as Node3D
	section.set(&"with_floor", true)
	var at: Vector3 = section.call(&"spawn_point", "Vent")
	await spawn(at)
	hold(&"crouch")
	hold(&"move_forward")
	var through := await step_until(
		func() -> bool: return player.global_position.z < at.z - 5.6, 600
	)
	assert_true(through, "crawled through the section's vent (z %.2f)" % player.global_position.z)
	assert_eq(state(), "Crawling")
	assert_no_engine_errors()
