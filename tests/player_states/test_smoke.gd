extends PlayerStatesTest


func test_smoke() -> void:
	level.add_floor()
	await spawn(Vector3(0, 0.0, 0))
	print("state ", state(), " pos ", player.global_position)
	hold(&"move_forward")
	for i in 12:
		await step_physics(10)
		print(state(), " ", player.global_position, " v ", player.velocity, " ", feet)
	release(&"move_forward")
	await step_physics(60)
	print(states, " ", player.global_position)
	assert_no_engine_errors()
