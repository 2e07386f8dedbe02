extends PlayerStatesTest
## Crouching: the shorter collider, head room, standing up.


func test_the_collider_is_shorter_while_crouched() -> void:
	level.add_floor()
	await spawn(Vector3.ZERO)
	var standing := collider_top()
	hold(&"crouch")
	await step_physics(5)
	assert_eq(state(), "Crouching")
	assert_almost_eq(standing, 1.8, 0.01, "standing collider 1.8 m")
	assert_almost_eq(collider_top(), 1.2, 0.01, "crouched collider 1.2 m")
	release(&"crouch")
	var stood := await until_state("Default", 10)
	assert_true(stood, "stands up when crouch is released")
	assert_almost_eq(collider_top(), 1.8, 0.01)


func test_under_a_low_ceiling_the_player_stays_crouched_until_there_is_room() -> void:
	level.add_floor()
	await spawn(Vector3.ZERO)
	hold(&"crouch")
	await step_physics(5)
	var ceiling := level.add_ceiling(1.4, Vector3.ZERO, Vector2(3, 3))
	await step_physics(2)
	release(&"crouch")
	await step_physics(60)
	assert_eq(state(), "Crouching", "no head room: stays crouched")
	ceiling.get_parent().remove_child(ceiling)
	ceiling.free()
	var stood := await until_state("Default", 5)
	assert_true(stood, "room again: stands up")
	assert_no_engine_errors()
