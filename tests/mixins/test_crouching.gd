extends ProjectTest
## The Crouching helper: stays crouched under a low ceiling or while crouch is held, stands up when
## there is room.

const ProbeState := preload("res://tests/player/fixtures/probe_state.gd")
const HoldCrouch := preload("fixtures/hold_crouch_ability.gd")

var level: LevelBuilder
var player: UltraPlayer
var crouched: ProbeState
var crouching: UltraCrouchingHelper
var holder: HoldCrouch


func before_each() -> void:
	super()
	level = add_node(LevelBuilder.new()) as LevelBuilder
	level.add_floor()
	level.add_ceiling(1.2, Vector3(0, 0, -5), Vector2(3.0, 3.0))


func _build(at: Vector3, holding: bool = false) -> void:
	crouched = ProbeState.new()
	crouched.name = "Crouched"
	crouching = UltraCrouchingHelper.new()
	var sphere := SphereShape3D.new()
	sphere.radius = 0.25
	crouching.stand_up_check_shape = sphere
	crouching.stand_up_check_transform = Transform3D(Basis.IDENTITY, Vector3(0, 0.6, 0))
	crouching.stand_up_check_motion = Vector3(0, 1.0, 0)
	crouched.add_child(crouching)
	holder = HoldCrouch.new()
	holder.name = "HoldCrouch"
	holder.holding = holding
	holder.enabled_on_start = true
	player = level.add_player(at, [crouched] as Array[UltraState])
	player.add_child(holder)
	await step_physics(1)


func test_stays_crouched_under_a_low_ceiling() -> void:
	await _build(Vector3(0, 0, -5))
	await step_physics(20)
	assert_eq(crouched.uncrouch_count, 0)
	assert_false(crouching.has_room, "the ceiling is 1.2 m up")
	var checks := player.get_last_frame_casts().filter(
		func(c: UltraCastRecord) -> bool: return c.id == "crouching/stand_up"
	)
	assert_eq(checks.size(), 1, "one head-room check per frame, recorded")
	var check: UltraCastRecord = checks[0]
	assert_true(check.hit)
	assert_false(check.success, "no hit was intended")


func test_uncrouches_when_there_is_room_but_not_on_the_entry_frame() -> void:
	await _build(Vector3(0, 0, 3))
	assert_eq(crouched.uncrouch_count, 0, "should_uncrouch is false on the first frame")
	assert_true(crouching.has_room)
	await step_physics(1)
	assert_eq(crouched.uncrouch_count, 1, "the second frame stands up")
	assert_eq(
		crouched.events.slice(0, 4),
		["enter", "physics", "physics", "uncrouch"] as Array[String],
		"after the state's own logic"
	)


func test_held_crouch_keeps_crouching_with_room() -> void:
	await _build(Vector3(0, 0, 3), true)
	await step_physics(20)
	assert_eq(crouched.uncrouch_count, 0, "crouch held")
	assert_true(crouching.has_room)
	holder.holding = false
	await step_physics(2)
	assert_gt(crouched.uncrouch_count, 0, "released: stands up")


func test_uncrouches_after_leaving_the_ceiling() -> void:
	await _build(Vector3(0, 0, -5))
	await step_physics(5)
	assert_eq(crouched.uncrouch_count, 0)
	player.global_position = Vector3(0, 0, 0)
	await step_physics(2)
	assert_gt(crouched.uncrouch_count, 0, "room once out from under it")


func test_find_on_and_warnings() -> void:
	await _build(Vector3(0, 0, 3))
	assert_eq(UltraCrouchingHelper.find_on(crouched), crouching)
	var bare := UltraCrouchingHelper.new()
	crouched.add_child(bare)
	var warnings := " ".join(bare._get_helper_warnings(crouched))
	assert_true(warnings.contains("Stand Up Check Shape"), warnings)
	crouched.remove_child(bare)
	bare.free()
