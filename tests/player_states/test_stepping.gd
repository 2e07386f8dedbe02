extends PlayerStatesTest
## Stepping onto a small obstacle.


func test_a_20_cm_step_is_stepped_onto() -> void:
	level.add_floor()
	level.add_step(0.2, Vector3(0, 0, -3.0), Vector2(2.0, 2.0))
	await spawn(Vector3.ZERO)
	hold(&"move_forward")
	var stepped := await until_state("Stepping", 120)
	assert_true(stepped, "the step triggers Stepping")
	var done := await step_until(func() -> bool: return state() != "Stepping", 60)
	assert_true(done, "the step ends")
	assert_eq(state(), "Moving", "walking on")
	await step_physics(10)
	assert_almost_eq(player.global_position.y, 0.2, 0.01, "on top of the step")
	assert_lt(player.global_position.z, -2.0, "over the step")
	assert_no_engine_errors()
