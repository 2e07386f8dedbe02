extends LedgeStatesTest
## The body fit (UltraBodyFit, UltraPlayer.fit_to_rig): its factors against their formulas, the
## mannequin fitted as identity (nothing changes), bad measures refused, and the real player
## with rigs 1.5 m and 2.0 m tall (RigBuilder) on the parkour line by scripted input at 60 Hz —
## standing with the ankles at the rig's own ankle height, the camera at the eyes, vaulting a
## 1 m box, catching the 1.6 m ledge with the hands on the edge and climbing up, the body never
## in a wall. The control: the same 1.5 m rig without the fit leaves the ledge's edge or the
## floor. Poses are read when final (on [signal Skeleton3D.skeleton_updated]).

## The standing colliders every walking state shares.
const STANDING_COLLIDERS := "res://scenes/player/standing_colliders.tres"
## The vault's box: its near face (the player starts at the origin looking along −Z).
const BOX_Z := -1.4
## The feet stand within this of the rig's rest ankle height above the floor, metres.
const ANKLE_TOLERANCE := 0.01
## The camera is within this of the eyes, metres.
const EYE_TOLERANCE := 0.05
## The ledge the rigs catch, its top above the floor, metres.
const LEDGE_TOP := 1.6

## The eye bones' middle (global) at the last skeleton update.
var eyes := Vector3.ZERO
## The first-person camera's position at the last skeleton update.
var camera_at := Vector3.ZERO
## The deepest overlap of the player's colliders with the watched wall so far, metres.
var deepest_overlap := 0.0
## The wall [method _watch_overlap] checks every physics frame (null: none).
var watched_wall: CollisionObject3D


func before_each() -> void:
	super()
	eyes = Vector3.ZERO
	camera_at = Vector3.ZERO
	deepest_overlap = 0.0
	watched_wall = null


func after_each() -> void:
	watched_wall = null
	if get_tree().physics_frame.is_connected(_watch_overlap):
		get_tree().physics_frame.disconnect(_watch_overlap)
	super()


## The real player with a humanoid rig [param height] metres tall (RigBuilder, T rest, facing
## +Z, in metres) at the origin looking along [param look_yaw], fitted or not ([param fit]);
## settles 20 frames.
func spawn_rig(height: float, fit: bool = true, look_yaw: float = 0.0) -> ParkourPlayer:
	var rig := RigBuilder.humanoid_skeleton(
		RigBuilder.Rest.T, true, 1.0, RigBuilder.size_for(height)
	)
	player = RigBuilder.player_with(rig)
	player.fit_to_rig = fit
	player.look_angle = Vector2(look_yaw, 0.0)
	player.body_y_rotation = look_yaw
	var jumping := player.get_node_or_null(^"States/Jumping") as ParkourJumping
	if jumping != null:
		jumping.tap_height_share = 1.0
	level.add_child(player)
	var skeleton := player.player_model.skeleton
	skeleton.skeleton_updated.connect(_capture_extremities.bind(skeleton))
	get_tree().physics_frame.connect(_watch_overlap)
	await step_physics(20)
	return player


func _capture_extremities(skeleton: Skeleton3D) -> void:
	super(skeleton)
	var middle := Vector3.ZERO
	for eye: String in ["LeftEye", "RightEye"]:
		middle += skeleton.get_bone_global_pose(skeleton.find_bone(eye)).origin * 0.5
	eyes = skeleton.global_transform * middle
	camera_at = player.first_person_camera.global_position


func _watch_overlap() -> void:
	if watched_wall != null and is_instance_valid(player) and player.is_inside_tree():
		deepest_overlap = maxf(deepest_overlap, overlap_depth(watched_wall))


## How far the ankles (the feet bones) are from the rig's rest ankle height above the floor at
## [param floor_y], the worse of the two, metres.
func ankle_error(floor_y: float = 0.0) -> float:
	var ankle := floor_y + UltraRigProportions.of_model(player.player_model).ankle_height
	return maxf(absf(feet[0].y - ankle), absf(feet[1].y - ankle))


## How far the hands are from the edge's grip points, the worse of the two, metres.
func hand_error() -> float:
	return maxf(hands[0].distance_to(posed_grips[0]), hands[1].distance_to(posed_grips[1]))


## Standing: the ankles at the rig's ankle height, the camera at the eyes.
func _check_standing(height: float) -> void:
	assert_eq(state(), "Default", "stands: %s" % [states])
	assert_lt(ankle_error(), ANKLE_TOLERANCE, "%.1f m: the ankles %s at the rig's" % [height, feet])
	assert_lt(
		camera_at.distance_to(eyes),
		EYE_TOLERANCE,
		"%.1f m: the camera %s at the eyes %s" % [height, camera_at, eyes]
	)


## Runs at a 1 m box and vaults onto it, the body never in the box.
func _vault_onto_box(height: float) -> void:
	watched_wall = level.add_box(Vector3(2, 1, 1.5), Vector3(0, 0.5, BOX_Z - 0.75))
	hold(&"move_forward")
	await step_physics(14)
	await tap(&"jump")
	await step_until(func() -> bool: return went_through(["Vaulting", "Crouching"]), 90)
	release_all()
	await step_physics(10)
	assert_true(
		went_through(["Jumping", "Vaulting", "Crouching"]), "%.1f m vaults: %s" % [height, states]
	)
	assert_almost_eq(
		player.global_position.y, 1.0, 0.05, "%.1f m: on the box %s" % [height, states]
	)
	assert_lt(deepest_overlap, 0.005, "%.1f m: the body never in the box" % height)


## Catches the 1.6 m ledge (hands on the edge) and climbs up onto it, never in the wall.
func _catch_and_climb(height: float) -> void:
	var wall := add_wall(LEDGE_TOP)
	watched_wall = wall
	assert_true(await jump_and_catch(), "%.1f m catches: %s" % [height, states])
	assert_almost_eq(ledge().top_height, LEDGE_TOP, 0.01, "the 1.6 m top")
	await step_physics(10)
	assert_true(on_ledge(), "%.1f m holds on: %s" % [height, states])
	assert_lt(hand_error(), HAND_TOLERANCE, "%.1f m: hands %s on the edge" % [height, hands])
	hold(&"move_forward")
	await tap(&"jump")
	await step_until(func() -> bool: return state() == "Default", 120)
	release_all()
	assert_true(
		went_through(["ClimbingUpTopOut"]) or went_through(["ClimbingUpMuscleUp"]),
		"%.1f m climbs: %s" % [height, states]
	)
	assert_eq(state(), "Default", "%.1f m stands on the top: %s" % [height, states])
	assert_almost_eq(player.global_position.y, LEDGE_TOP, 0.02, "%.1f m: on the top" % height)
	assert_lt(player.global_position.z, FACE_Z - 0.3, "beyond the edge")
	assert_lt(deepest_overlap, 0.005, "%.1f m: the body never in the wall" % height)
	await step_physics(20)
	assert_lt(
		ankle_error(LEDGE_TOP),
		ANKLE_TOLERANCE,
		"%.1f m: standing on the top, the ankles %s at the rig's" % [height, feet]
	)


func _parkour_line(height: float) -> void:
	level.add_floor()
	await spawn_rig(height)
	assert_not_null(player.body_fit, "fitted")
	assert_true(player.body_fit.is_valid(), "a valid fit: %s" % player.body_fit.error)
	assert_almost_eq(player.body_fit.proportions.height, height, 0.005, "the rig's height")
	_check_standing(height)
	await _vault_onto_box(height)
	assert_all_finite()
	assert_no_engine_errors()


func _ledge_line(height: float) -> void:
	level.add_floor()
	await spawn_rig(height)
	_check_standing(height)
	await _catch_and_climb(height)
	assert_bones_finite()
	assert_all_finite()
	assert_no_engine_errors()


func test_a_1_5_m_rig_stands_on_its_ankles_sees_from_its_eyes_and_vaults() -> void:
	await _parkour_line(1.5)


func test_a_2_0_m_rig_stands_on_its_ankles_sees_from_its_eyes_and_vaults() -> void:
	await _parkour_line(2.0)


func test_a_1_5_m_rig_catches_the_1_6_m_ledge_and_climbs_up() -> void:
	await _ledge_line(1.5)


func test_a_2_0_m_rig_catches_the_1_6_m_ledge_and_climbs_up() -> void:
	await _ledge_line(2.0)


func test_without_the_fit_a_1_5_m_rig_misses_the_floor_or_the_edge() -> void:
	level.add_floor()
	await spawn_rig(1.5, false)
	assert_null(player.body_fit, "not fitted")
	var standing := ankle_error()
	add_wall(LEDGE_TOP)
	var caught := await jump_and_catch()
	await step_physics(10)
	var hanging := hand_error() if caught else INF
	assert_true(
		standing > ANKLE_TOLERANCE or hanging > HAND_TOLERANCE,
		"unfitted: ankles %.3f m off the rig's, hands %.3f m off the edge" % [standing, hanging]
	)


func test_the_reference_is_the_mannequins_own_measures() -> void:
	var mannequin := add_scene("res://scenes/mannequin/mannequin.tscn") as UltraPlayerModel
	var rig := UltraRigProportions.of_model(mannequin)
	assert_true(rig.missing.is_empty(), "every bone found")
	var pairs := [
		[rig.height, UltraBodyFit.REFERENCE_HEIGHT, "height"],
		[rig.eye_height, UltraBodyFit.REFERENCE_EYE_HEIGHT, "eye height"],
		[rig.leg_length, UltraBodyFit.REFERENCE_LEG_LENGTH, "leg"],
		[rig.arm_length, UltraBodyFit.REFERENCE_ARM_LENGTH, "arm"],
		[rig.ankle_height, UltraBodyFit.REFERENCE_ANKLE_HEIGHT, "ankle"],
		[rig.hip_height, UltraBodyFit.REFERENCE_HIP_HEIGHT, "hip"],
		[rig.shoulder_height, UltraBodyFit.REFERENCE_SHOULDER_HEIGHT, "shoulder"],
	]
	for pair: Array in pairs:
		assert_almost_eq(pair[0] as float, pair[1] as float, 1e-5, "the mannequin's %s" % pair[2])
	var fit := UltraBodyFit.of(rig)
	assert_true(fit.is_valid() and fit.is_identity(), "the mannequin fits as identity")


func test_the_mannequin_player_is_fitted_as_identity_and_changes_nothing() -> void:
	level.add_floor()
	var fitted := (load(PLAYER_SCENE) as PackedScene).instantiate() as ParkourPlayer
	var plain := (load(PLAYER_SCENE) as PackedScene).instantiate() as ParkourPlayer
	plain.fit_to_rig = false
	level.add_child(fitted)
	level.add_child(plain)
	assert_true(fitted.body_fit.is_identity(), "identity")
	assert_eq(fitted.body_fit.changes.size(), 0, "no value changed")
	assert_null(plain.body_fit, "the plain one is not fitted")
	var vault := fitted.get_node("Abilities/Vault") as ParkourVault
	var plain_vault := plain.get_node("Abilities/Vault") as ParkourVault
	assert_eq(vault.check_height, plain_vault.check_height, "the vault's height as tuned")
	var standing := fitted.get_node("States/Default/Colliders") as UltraCollidersHelper
	assert_true(
		standing.collider_set == load(STANDING_COLLIDERS), "the shared collider set, not a copy"
	)
	# The control: a 1.5 m rig's player in the same level is fitted.
	var small := await _fitted_vault(1.5)
	assert_lt(small.x, plain_vault.check_height - 0.1, "a 1.5 m rig's vault height is fitted")
	assert_no_engine_errors()


func test_factors_follow_their_formulas() -> void:
	var rig := _proportions(1.5, 1.4, 0.7, 0.45, 0.07, 0.8, 1.2)
	var fit := UltraBodyFit.of(rig)
	assert_true(fit.is_valid(), fit.error)
	assert_false(fit.is_identity(), "not the mannequin")
	assert_almost_eq(fit.factor(UltraBodyFit.Rule.HEIGHT), 1.5 / 1.82, 1e-9, "height / 1.82")
	assert_almost_eq(fit.factor(UltraBodyFit.Rule.LEG), 0.7 / 0.87, 1e-9, "leg / 0.87")
	assert_almost_eq(fit.factor(UltraBodyFit.Rule.ARM), 0.45 / 0.54, 1e-9, "arm / 0.54")
	assert_almost_eq(
		fit.factor(UltraBodyFit.Rule.REACH), (1.2 + 0.45) / (1.46 + 0.54), 1e-9, "reach"
	)
	assert_almost_eq(fit.factor(UltraBodyFit.Rule.ANKLE), 0.07 / 0.08, 1e-9, "ankle / 0.08")
	assert_almost_eq(fit.factor(UltraBodyFit.Rule.HIP), 0.8 / 0.95, 1e-9, "hip / 0.95")
	assert_eq(fit.factor(UltraBodyFit.Rule.NONE), 1.0, "none: 1")
	assert_almost_eq(
		fit.fit_value(0.08, UltraBodyFit.Rule.ANKLE) as float, 0.07, 1e-9, "the ankle target"
	)
	var k := 1.5 / 1.82
	assert_vector3_near(
		fit.fit_value(Vector3(1, 2, 3), UltraBodyFit.Rule.HEIGHT) as Vector3,
		Vector3(1, 2, 3) * k,
		1e-9
	)
	var moved: Transform3D = fit.fit_value(
		Transform3D(Basis(Vector3.UP, 1.0), Vector3(0, 1, 0)), UltraBodyFit.Rule.LEG
	)
	assert_almost_eq(moved.origin.y, 0.7 / 0.87, 1e-6, "a transform's origin")
	assert_eq(moved.basis, Basis(Vector3.UP, 1.0), "its basis kept")
	assert_eq(fit.fit_value("text", UltraBodyFit.Rule.HEIGHT), "text", "not a length: unchanged")
	var sole := UltraBodyFit.of(_proportions(1.82, 1.72, 0.87, 0.54, 0.0, 0.95, 1.46))
	assert_true(sole.is_valid(), "a foot bone at the sole is a rig's convention: %s" % sole.error)
	assert_eq(sole.factor(UltraBodyFit.Rule.ANKLE), 0.0, "the ankles' targets on the floor")


func test_apply_fits_a_copy_and_leaves_the_shared_resources_alone() -> void:
	var fit := UltraBodyFit.of(_proportions(2.0, 1.9, 0.95, 0.6, 0.09, 1.05, 1.6))
	var shared := load(STANDING_COLLIDERS) as UltraPlayerColliderSet
	var capsule := shared.colliders[0].shape as CapsuleShape3D
	var height_before := capsule.height
	var root := Node.new()
	var first := UltraCollidersHelper.new()
	var second := UltraCollidersHelper.new()
	first.collider_set = shared
	second.collider_set = shared
	root.add_child(first)
	root.add_child(second)
	var changed := fit.apply(root)
	var k := fit.factor(UltraBodyFit.Rule.HEIGHT)
	assert_gt(changed, 0, "values changed: %s" % [fit.changes])
	assert_eq(capsule.height, height_before, "the .tres's capsule untouched")
	assert_ne(first.collider_set, shared, "a copy")
	assert_true(first.collider_set == second.collider_set, "one copy for the two users")
	var fitted := first.collider_set.colliders[0]
	assert_almost_eq((fitted.shape as CapsuleShape3D).height, height_before * k, 1e-6, "scaled")
	assert_vector3_near(fitted.offset, shared.colliders[0].offset * k, 1e-6, "its offset too")
	root.free()


func test_bad_measures_are_refused_and_nothing_is_fitted() -> void:
	var cases := [
		_proportions(0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0),
		_proportions(NAN, 1.7, 0.87, 0.54, 0.08, 0.95, 1.46),
		_proportions(10.0, 9.5, 4.8, 3.0, 0.4, 5.2, 8.0),
		_proportions(1.8, 1.7, 0.87, 0.01, 0.08, 0.95, 1.46),
	]
	var missing := _proportions(1.8, 1.7, 0.87, 0.54, 0.08, 0.95, 1.46)
	missing.missing.append("LeftFoot")
	cases.append(missing)
	for rig: UltraRigProportions in cases:
		var fit := UltraBodyFit.of(rig)
		assert_false(fit.is_valid(), "refused: %.2f m, missing %s" % [rig.height, rig.missing])
		assert_ne(fit.error, "", "says why")
		assert_eq(fit.factor(UltraBodyFit.Rule.HEIGHT), 1.0, "no factor")
		var root := Node.new()
		var helper := UltraCollidersHelper.new()
		var shared := load(STANDING_COLLIDERS) as UltraPlayerColliderSet
		helper.collider_set = shared
		root.add_child(helper)
		assert_eq(fit.apply(root), 0, "applies nothing")
		assert_true(helper.collider_set == shared, "the set kept")
		root.free()


func test_a_10_m_rig_is_reported_and_not_fitted() -> void:
	level.add_floor()
	var rig := RigBuilder.humanoid_skeleton(RigBuilder.Rest.T, true, 1.0, RigBuilder.size_for(10.0))
	player = RigBuilder.player_with(rig)
	var vault := player.get_node("Abilities/Vault") as ParkourVault
	var tuned := vault.check_height
	level.add_child(player)
	await step_physics(5)
	assert_error_reported("no body fit")
	assert_false(player.body_fit.is_valid(), "invalid")
	assert_eq(vault.check_height, tuned, "nothing fitted")
	assert_true(player.global_position.is_finite(), "the player still runs")
	# The control: the same player on a 1.5 m rig has its vault height fitted.
	var small := await _fitted_vault(1.5)
	assert_almost_eq(small.x, tuned * small.y / UltraBodyFit.REFERENCE_HEIGHT, 0.005, "fitted")
	assert_lt(small.x, tuned - 0.1, "lower than the mannequin's")


## The vault's check height of a player on a rig [param height] metres tall once it is ready
## (x), and the height the rig measured (y).
func _fitted_vault(height: float) -> Vector2:
	var rig := RigBuilder.humanoid_skeleton(
		RigBuilder.Rest.T, true, 1.0, RigBuilder.size_for(height)
	)
	var fitted := RigBuilder.player_with(rig)
	fitted.position = Vector3(5.0, 0.0, 0.0)
	level.add_child(fitted)
	await step_physics(2)
	var vault := fitted.get_node("Abilities/Vault") as ParkourVault
	return Vector2(vault.check_height, fitted.body_fit.proportions.height)


func test_the_fit_describes_the_rig_and_the_factors() -> void:
	var fit := UltraBodyFit.of(_proportions(1.5, 1.4, 0.7, 0.45, 0.07, 0.8, 1.2))
	var text := "\n".join(fit.describe())
	assert_string_contains(text, "1.50 m tall")
	assert_string_contains(text, "height ×0.824")
	var bad := UltraBodyFit.of(_proportions(10.0, 9.5, 4.8, 3.0, 0.4, 5.2, 8.0))
	assert_string_contains("\n".join(bad.describe()), "body fit: none")


static func _proportions(
	height: float,
	eye_height: float,
	leg: float,
	arm: float,
	ankle: float,
	hip: float,
	shoulder: float
) -> UltraRigProportions:
	var rig := UltraRigProportions.new()
	rig.height = height
	rig.eye_height = eye_height
	rig.leg_length = leg
	rig.arm_length = arm
	rig.ankle_height = ankle
	rig.hip_height = hip
	rig.shoulder_height = shoulder
	return rig


func test_a_class_table_merges_its_base_classes() -> void:
	var hanging := ParkourHanging.new()
	var table := UltraBodyFit.table_of(hanging)
	assert_eq(table.get(&"sway_amplitude"), UltraBodyFit.Rule.HEIGHT, "its own length")
	assert_eq(table.get(&"brace_height"), UltraBodyFit.Rule.LEG, "its base's length")
	assert_eq(table.get(&"ledge_data"), UltraBodyFit.Rule.OWN, "its base's resource")
	var plain := Node.new()
	assert_eq(UltraBodyFit.table_of(plain), {}, "no script: no table")
	plain.free()
	hanging.free()


func test_curves_in_metres_are_scaled_in_a_copy() -> void:
	var fit := UltraBodyFit.of(_proportions(2.0, 1.9, 0.95, 0.6, 0.09, 1.05, 1.6))
	var curve := Curve.new()
	curve.min_value = -0.05
	curve.max_value = 0.07
	curve.add_point(Vector2(0.0, 0.0))
	curve.add_point(Vector2(0.5, 0.07), 0.1, -0.1)
	curve.add_point(Vector2(1.0, -0.05))
	var walk := UltraGaitAnimation.new()
	walk.hand_y_offset_curve = curve
	walk.foot_z_curve = curve
	var gait := UltraGaitHelper.new()
	gait.walk_animation = walk
	fit.apply(gait)
	var k := fit.factor(UltraBodyFit.Rule.ARM)
	var fitted := gait.walk_animation.hand_y_offset_curve
	assert_true(fitted != curve, "a copy")
	assert_almost_eq(curve.get_point_position(1).y, 0.07, 1e-7, "the original untouched")
	assert_almost_eq(fitted.get_point_position(1).y, 0.07 * k, 1e-6, "a value × the arm factor")
	assert_almost_eq(fitted.get_point_position(2).y, -0.05 * k, 1e-6, "below zero too")
	assert_almost_eq(fitted.get_point_left_tangent(1), 0.1 * k, 1e-6, "its tangents")
	assert_almost_eq(fitted.max_value, 0.07 * k, 1e-6, "its range widened")
	assert_true(gait.walk_animation.foot_z_curve == curve, "a curve of no length kept")
	gait.free()


func test_a_node_that_holds_a_fitted_resource_unlisted_gets_the_copy_too() -> void:
	var fit := UltraBodyFit.of(_proportions(2.0, 1.9, 0.95, 0.6, 0.09, 1.05, 1.6))
	var holder_script := GDScript.new()
	holder_script.source_code = "extends Node\n@export var held: Resource\n"
	assert_eq(holder_script.reload(), OK, "the holder compiles")
	var shared := load(STANDING_COLLIDERS) as UltraPlayerColliderSet
	var root := Node.new()
	var helper := UltraCollidersHelper.new()
	helper.collider_set = shared
	root.add_child(helper)
	var holder := Node.new()
	holder.set_script(holder_script)
	holder.set(&"held", shared)
	root.add_child(holder)
	fit.apply(root)
	assert_true(helper.collider_set != shared, "the helper fits a copy")
	var held: Resource = holder.get(&"held")
	assert_true(held == helper.collider_set, "the unlisted holder shares it")
	root.free()


func test_a_measure_within_2_percent_of_the_mannequins_keeps_the_tuned_values() -> void:
	var near := UltraBodyFit.of(_proportions(1.79, 1.70, 0.87, 0.55, 0.09, 0.96, 1.47))
	assert_true(near.is_valid(), near.error)
	assert_eq(near.factor(UltraBodyFit.Rule.HEIGHT), 1.0, "1.79 m: within 2 %, ×1")
	assert_eq(near.factor(UltraBodyFit.Rule.ARM), 1.0, "0.55 m arms: ×1")
	assert_almost_eq(near.factor(UltraBodyFit.Rule.ANKLE), 0.09 / 0.08, 1e-9, "the ankles: ×1.125")
	assert_false(near.is_identity(), "the ankles still fitted")
	var far := UltraBodyFit.of(_proportions(1.75, 1.65, 0.87, 0.54, 0.08, 0.95, 1.46))
	assert_almost_eq(far.factor(UltraBodyFit.Rule.HEIGHT), 1.75 / 1.82, 1e-9, "3.8 % off: fitted")


func _crawl(height: float) -> void:
	level.add_floor()
	await spawn_rig(height)
	hold(&"crouch")
	hold(&"move_forward")
	assert_true(await until_state("Crawling", 10), "%.1f m crawls: %s" % [height, states])
	await step_physics(120)
	release_all()
	var crawling := player.get_node("States/Crawling") as ParkourCrawling
	assert_gt(crawling.touch_downs, 4, "%.1f m: the limbs step" % height)
	assert_lt(player.global_position.z, -1.0, "%.1f m: went forward" % height)
	assert_almost_eq(player.global_position.y, 0.0, 0.02, "%.1f m: on the floor" % height)
	assert_lt(
		collider_top(),
		0.6 * player.body_fit.factor(UltraBodyFit.Rule.HEIGHT),
		"%.1f m: the crawl's collider fits a vent of its size" % height
	)
	assert_bones_finite()
	assert_all_finite()
	assert_no_engine_errors()


func test_a_1_5_m_rig_crawls() -> void:
	await _crawl(1.5)


func test_a_2_0_m_rig_crawls() -> void:
	await _crawl(2.0)


## Climbs a 1.5 m wide shaft (tests/player_states/test_wall_jump.gd's, turned to run along X:
## the walls' normals are not the ledge data's default) by wall jumps to its 6 m top and out,
## the body never in a wall.
func _shaft(height: float) -> void:
	level.add_floor()
	var near := level.add_box(Vector3(1.0, 6.0, 3.0), Vector3(-0.95, 3.0, 0.0))
	level.add_box(Vector3(1.0, 6.0, 3.0), Vector3(1.55, 3.0, 0.0))
	watched_wall = near
	await spawn_rig(height, true, PI * 0.5)
	var caught := false
	for i in 60:
		await tap(&"jump")
		await step_physics(3)
		if states.has("CatchingLedge"):
			caught = await step_until(on_ledge, 30)
			break
	assert_true(caught, "%.1f m catches the top: %s" % [height, states])
	assert_gt(states.count("WallJumping"), 1, "%.1f m: wall to wall: %s" % [height, states])
	await step_physics(10)
	assert_lt(hand_error(), HAND_TOLERANCE, "%.1f m: hands %s on the edge" % [height, hands])
	hold(&"move_forward")
	await tap(&"jump")
	release_all()
	await step_physics(70)
	assert_almost_eq(player.global_position.y, 6.0, 0.02, "%.1f m climbed out" % height)
	assert_lt(deepest_overlap, 0.005, "%.1f m: the body never in the near wall" % height)
	assert_bones_finite()
	assert_no_engine_errors()


func test_a_1_5_m_rig_wall_jumps_up_a_shaft() -> void:
	await _shaft(1.5)


func test_a_2_0_m_rig_wall_jumps_up_a_shaft() -> void:
	await _shaft(2.0)
