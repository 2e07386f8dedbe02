extends ProjectTest
## Dynamic colliders [2.3.3]: the slot formula, shape owners per body, and a state's colliders
## registered disabled, enabled on enter, disabled on exit.

const UltraColliderRegistration := preload(
	"res://addons/ultraversal/colliders/ultra_collider_registration.gd"
)
const ProbeState := preload("res://tests/player/fixtures/probe_state.gd")

var level: LevelBuilder


func before_each() -> void:
	super()
	level = add_node(LevelBuilder.new()) as LevelBuilder
	level.add_floor()


func _sphere(radius: float) -> SphereShape3D:
	var sphere := SphereShape3D.new()
	sphere.radius = radius
	return sphere


func _capsule_set() -> UltraPlayerColliderSet:
	var capsule := CapsuleShape3D.new()
	capsule.radius = 0.3
	capsule.height = 1.8
	var body := UltraPlayerCollider.create(
		capsule, UltraPlayerCollider.Slot.NONE, Vector3(0, 0.9, 0)
	)
	return UltraPlayerColliderSet.create([body] as Array[UltraPlayerCollider])


## A state with an UltraCollidersHelper for [param colliders].
func _state_with(
	state_name: String, colliders: UltraPlayerColliderSet, initial: bool
) -> ProbeState:
	var state := ProbeState.new()
	state.name = state_name
	state.initial_state = initial
	var helper := UltraCollidersHelper.new()
	helper.name = "Colliders"
	helper.collider_set = colliders
	state.add_child(helper)
	return state


func _helper(state: ProbeState) -> UltraCollidersHelper:
	return state.get_node("Colliders") as UltraCollidersHelper


func _owner_disabled(body: CollisionObject3D, registration: UltraColliderRegistration) -> bool:
	return body.is_shape_owner_disabled(registration.owner_ids()[0])


#region The formula
func test_transform_follows_the_slot_formula() -> void:
	var collider := UltraPlayerCollider.create(_sphere(0.2), UltraPlayerCollider.Slot.HEAD)
	collider.offset = Vector3(0.0, 0.1, -0.05)
	collider.rotation = Vector3(0.0, PI / 2.0, 0.0)
	collider.scale = Vector3.ONE * 2.0
	var head := Transform3D(Basis(Vector3.RIGHT, 0.3), Vector3(0.0, 1.6, 0.0))
	var slots := {UltraPlayerCollider.Slot.HEAD: head}
	var expected := (
		head
		* Transform3D(Basis.from_euler(collider.rotation).scaled(collider.scale), collider.offset)
	)
	assert_transform_near(collider.transform_for(slots), expected, 1e-6, 1e-6)
	var origin := collider.transform_for(slots).origin
	assert_vector3_near(origin, head * Vector3(0.0, 0.1, -0.05), 1e-6, "offset in the head's space")
	assert_almost_eq(collider.transform_for(slots).basis.get_scale().x, 2.0, 1e-6, "scaled")


func test_slot_none_or_missing_is_the_body_origin() -> void:
	var collider := UltraPlayerCollider.create(
		_sphere(0.2), UltraPlayerCollider.Slot.NONE, Vector3(0, 1, 0)
	)
	var slots := {UltraPlayerCollider.Slot.HEAD: Transform3D(Basis.IDENTITY, Vector3(5, 5, 5))}
	assert_vector3_near(collider.transform_for(slots).origin, Vector3(0, 1, 0), 1e-6)
	collider.slot = UltraPlayerCollider.Slot.FOOT_L
	assert_vector3_near(collider.transform_for(slots).origin, Vector3(0, 1, 0), 1e-6, "unpublished")


func test_slot_values_match_the_model_slots() -> void:
	assert_eq(UltraPlayerCollider.Slot.NONE, -1)
	assert_eq(UltraPlayerCollider.Slot.PELVIS, 0)
	assert_eq(UltraPlayerCollider.Slot.HEAD, 4)
	assert_eq(UltraPlayerCollider.Slot.FOOT_R, 17)


func test_to_body_space_uses_the_body_inverse() -> void:
	var body := Node3D.new()
	level.add_child(body)
	body.global_transform = Transform3D(Basis(Vector3.UP, PI / 2.0), Vector3(1, 0, 0))
	var global := Transform3D(Basis.IDENTITY, Vector3(1, 1.6, -1))
	var relative := UltraPlayerColliderSet.to_body_space(body, {4: global})
	var head: Transform3D = relative[4]
	assert_vector3_near(body.global_transform * head.origin, global.origin, 1e-6)
	assert_vector3_near(head.origin, Vector3(1, 1.6, 0), 1e-6)


#endregion


#region Registration
func test_register_creates_a_disabled_owner_with_the_shape() -> void:
	var body := StaticBody3D.new()
	level.add_child(body)
	var sphere := _sphere(0.25)
	var registration := UltraPlayerCollider.create(sphere, UltraPlayerCollider.Slot.NONE).register(
		body
	)
	var owners := registration.owner_ids()
	assert_eq(owners.size(), 1)
	assert_eq(body.shape_owner_get_shape_count(owners[0]), 1)
	assert_eq(body.shape_owner_get_shape(owners[0], 0), sphere)
	assert_true(body.is_shape_owner_disabled(owners[0]), "disabled at first")
	registration.enable()
	assert_false(body.is_shape_owner_disabled(owners[0]))
	assert_true(registration.is_enabled())
	registration.update({})
	registration.unregister()
	assert_eq(body.get_shape_owners().size(), 0, "removed again")


func test_update_moves_the_owner_to_the_slot() -> void:
	var body := StaticBody3D.new()
	level.add_child(body)
	var collider := UltraPlayerCollider.create(
		_sphere(0.2), UltraPlayerCollider.Slot.HAND_R, Vector3(0, 0, 0.1)
	)
	var colliders := UltraPlayerColliderSet.create([collider] as Array[UltraPlayerCollider])
	var registration := colliders.register(body)
	var hand := Transform3D(Basis(Vector3.UP, 1.0), Vector3(0.3, 1.0, -0.2))
	registration.update({UltraPlayerCollider.Slot.HAND_R: hand})
	var actual := body.shape_owner_get_transform(registration.owner_ids()[0])
	assert_transform_near(actual, hand * collider.local_transform(), 1e-6, 1e-6)


#endregion


#region The helper on states
func test_state_colliders_are_disabled_until_their_state_enters() -> void:
	var standing := _capsule_set()
	var crouching := UltraPlayerColliderSet.create(
		(
			[
				UltraPlayerCollider.create(
					_sphere(0.4), UltraPlayerCollider.Slot.NONE, Vector3(0, 0.4, 0)
				)
			]
			as Array[UltraPlayerCollider]
		)
	)
	var a := _state_with("Standing", standing, true)
	var b := _state_with("Crouching", crouching, false)
	var player := level.add_player(Vector3.ZERO, [a, b] as Array[UltraState], false)
	await step_physics(1)
	var reg_a := _helper(a).registration
	var reg_b := _helper(b).registration
	assert_not_null(reg_a)
	assert_false(_owner_disabled(player, reg_a), "the initial state's colliders are on")
	assert_true(_owner_disabled(player, reg_b), "registered and disabled on ready")
	a.switch_state(b)
	assert_true(_owner_disabled(player, reg_a), "disabled on exit")
	assert_false(_owner_disabled(player, reg_b), "enabled on enter")
	b.switch_state(a)
	assert_false(_owner_disabled(player, reg_a))
	assert_true(_owner_disabled(player, reg_b))


func test_a_capsule_on_slot_none_carries_the_player() -> void:
	var state := _state_with("Falling", _capsule_set(), true)
	state.on_physics = func(s: ProbeState, delta: float) -> void:
		var body := s.entity as UltraPlayer
		body.velocity_v -= 9.8 * delta
		body.move_and_slide()
	var player := level.add_player(Vector3(0, 1.0, 0), [state] as Array[UltraState], false)
	await step_physics(60)
	assert_true(player.is_on_floor(), "landed on its collider")
	assert_almost_eq(player.global_position.y, 0.0, 0.05, "the capsule's bottom is at the feet")


func test_colliders_follow_the_published_body_slots() -> void:
	var collider := UltraPlayerCollider.create(
		_sphere(0.15), UltraPlayerCollider.Slot.HEAD, Vector3(0, 0.1, 0)
	)
	var state := _state_with(
		"Idle", UltraPlayerColliderSet.create([collider] as Array[UltraPlayerCollider]), true
	)
	var player := level.add_player(Vector3(0, 0, 0), [state] as Array[UltraState])
	await step_physics(1)
	var head := Transform3D(Basis.IDENTITY, Vector3(0, 1.6, -0.1))
	player.set_body_slots({UltraPlayerCollider.Slot.HEAD: head})
	var owner_id := _helper(state).registration.owner_ids()[0]
	assert_vector3_near(
		player.shape_owner_get_transform(owner_id).origin, Vector3(0, 1.7, -0.1), 1e-6
	)
	_helper(state).update_slots({UltraPlayerCollider.Slot.HEAD: Transform3D.IDENTITY})
	assert_vector3_near(player.shape_owner_get_transform(owner_id).origin, Vector3(0, 0.1, 0), 1e-6)


func test_two_players_sharing_one_set_keep_separate_shape_owners() -> void:
	var shared := UltraPlayerColliderSet.create(
		(
			[UltraPlayerCollider.create(_sphere(0.2), UltraPlayerCollider.Slot.HEAD)]
			as Array[UltraPlayerCollider]
		)
	)
	var a := _state_with("A", shared, true)
	var a_off := _state_with("AOff", UltraPlayerColliderSet.new(), false)
	var b := _state_with("B", shared, true)
	var first := level.add_player(Vector3(-3, 0, 0), [a, a_off] as Array[UltraState])
	var second := level.add_player(Vector3(3, 0, 0), [b] as Array[UltraState])
	await step_physics(1)
	var reg_a := _helper(a).registration
	var reg_b := _helper(b).registration
	assert_ne(reg_a, reg_b, "one registration per body")
	assert_eq(reg_a.body, first)
	assert_eq(reg_b.body, second)
	first.set_body_slots({UltraPlayerCollider.Slot.HEAD: Transform3D(Basis.IDENTITY, Vector3.UP)})
	second.set_body_slots(
		{UltraPlayerCollider.Slot.HEAD: Transform3D(Basis.IDENTITY, Vector3.UP * 2.0)}
	)
	assert_almost_eq(first.shape_owner_get_transform(reg_a.owner_ids()[0]).origin.y, 1.0, 1e-6)
	assert_almost_eq(second.shape_owner_get_transform(reg_b.owner_ids()[0]).origin.y, 2.0, 1e-6)
	a.switch_state(a_off)
	assert_true(_owner_disabled(first, reg_a), "the first player's state exited")
	assert_false(_owner_disabled(second, reg_b), "the second player's colliders stay on")
	assert_eq(shared.colliders.size(), 1, "the shared resource is unchanged")


func _head_set(radius: float) -> UltraPlayerColliderSet:
	return UltraPlayerColliderSet.create(
		(
			[UltraPlayerCollider.create(_sphere(radius), UltraPlayerCollider.Slot.HEAD)]
			as Array[UltraPlayerCollider]
		)
	)


func test_a_disabled_collider_set_is_not_moved_by_new_slots() -> void:
	var a := _state_with("Standing", _head_set(0.2), true)
	var b := _state_with("Crouching", _head_set(0.3), false)
	var player := level.add_player(Vector3.ZERO, [a, b] as Array[UltraState], false)
	await step_physics(1)
	var reg_b := _helper(b).registration
	var updates_before := reg_b.updates
	var reg_a_before := _helper(a).registration.updates
	player.set_body_slots({UltraPlayerCollider.Slot.HEAD: Transform3D(Basis.IDENTITY, Vector3.UP)})
	assert_eq(reg_b.updates, updates_before, "the inactive state's shapes stay where they were")
	assert_eq(_helper(a).registration.updates, reg_a_before + 1, "the active state's shapes move")
	assert_true(player.body_slots_updated.is_connected(_helper(a).update_slots))
	assert_false(
		player.body_slots_updated.is_connected(_helper(b).update_slots),
		"an inactive state's helper does not even listen"
	)
	a.switch_state(b)
	assert_false(player.body_slots_updated.is_connected(_helper(a).update_slots), "after exit")
	assert_true(player.body_slots_updated.is_connected(_helper(b).update_slots), "after enter")


func test_a_shape_is_passed_to_the_body_only_when_its_place_changes() -> void:
	var fixed := _state_with("Standing", _capsule_set(), true)
	var head := _state_with("Crouching", _head_set(0.2), false)
	var player := level.add_player(Vector3.ZERO, [fixed, head] as Array[UltraState], false)
	await step_physics(1)
	var registration := _helper(fixed).registration
	var moves := registration.moves
	var updates := registration.updates
	for i in 5:
		player.set_body_slots(
			{UltraPlayerCollider.Slot.HEAD: Transform3D(Basis.IDENTITY, i * Vector3.UP)}
		)
	assert_eq(registration.updates, updates + 5, "updated on every publish")
	assert_eq(registration.moves, moves, "a capsule fixed to the body stays put")
	fixed.switch_state(head)
	var following := _helper(head).registration
	var before := following.moves
	player.set_body_slots({UltraPlayerCollider.Slot.HEAD: Transform3D(Basis.IDENTITY, Vector3.UP)})
	assert_eq(following.moves, before + 1, "a moved slot moves the shape")
	player.set_body_slots({UltraPlayerCollider.Slot.HEAD: Transform3D(Basis.IDENTITY, Vector3.UP)})
	assert_eq(following.moves, before + 1, "the same slot again: nothing to pass on")
	player.set_body_slots({UltraPlayerCollider.Slot.HEAD: Transform3D(Basis.IDENTITY, Vector3.ONE)})
	assert_eq(following.moves, before + 2)
	var owner_id := following.owner_ids()[0]
	assert_vector3_near(player.shape_owner_get_transform(owner_id).origin, Vector3.ONE, 1e-6)


func test_a_newly_enabled_collider_set_matches_the_slots_at_once() -> void:
	var a := _state_with("Standing", _head_set(0.2), true)
	var b := _state_with("Crouching", _head_set(0.3), false)
	var player := level.add_player(Vector3.ZERO, [a, b] as Array[UltraState], false)
	await step_physics(1)
	var head := Transform3D(Basis(Vector3.UP, 0.5), Vector3(0.1, 1.4, -0.2))
	player.set_body_slots({UltraPlayerCollider.Slot.HEAD: head})
	a.switch_state(b)
	var owner_id := _helper(b).registration.owner_ids()[0]
	assert_false(player.is_shape_owner_disabled(owner_id), "enabled on enter")
	var placed := player.shape_owner_get_transform(owner_id)
	assert_vector3_near(placed.origin, head.origin, 1e-6, "at the slots published while disabled")
	assert_quaternion_near(
		placed.basis.get_rotation_quaternion(), head.basis.get_rotation_quaternion(), 1e-6
	)


func test_helper_removes_its_owners_when_it_leaves() -> void:
	var state := _state_with("Idle", _capsule_set(), true)
	var player := level.add_player(Vector3.ZERO, [state] as Array[UltraState], false)
	await step_physics(1)
	assert_eq(player.get_shape_owners().size(), 1)
	var helper := _helper(state)
	state.remove_child(helper)
	helper.free()
	assert_eq(player.get_shape_owners().size(), 0)


func test_helper_warns_when_misplaced() -> void:
	var helper := UltraCollidersHelper.new()
	var ability := UltraAbility.new()
	var warnings := helper._get_helper_warnings(ability)
	assert_gt(warnings.size(), 0)
	var joined := " ".join(warnings)
	assert_true(joined.contains("under a state"), joined)
	assert_true(joined.contains("Collider Set"), joined)
	helper.free()
	ability.free()
#endregion
