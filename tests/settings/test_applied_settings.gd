extends PlayerStatesTest
## What the options menu's settings do to the real player: crouch and run as toggles, the
## right stick's dead zone and inverted Y, the View exports.


func before_each() -> void:
	super()
	level.add_floor(Vector2(80, 80))


func test_toggle_crouch_stays_crouched_until_the_next_press() -> void:
	await spawn(Vector3.ZERO)
	player.options_menu.set_setting("toggle_crouch", true)
	await tap(UltraInputActions.CROUCH)
	await step_physics(30)
	assert_eq(state(), "Crouching", "released, still crouched")
	await tap(UltraInputActions.CROUCH)
	assert_true(await until_state("Default", 10), "the next press stands up")
	# Control: held (the default), releasing stands up.
	player.options_menu.set_setting("toggle_crouch", false)
	await hold_for(UltraInputActions.CROUCH, 5)
	assert_eq(state(), "Crouching", "held: crouched")
	assert_true(await until_state("Default", 10), "released: stands up")


func test_toggle_run_keeps_running_until_the_movement_stops() -> void:
	await spawn(Vector3.ZERO)
	var walk_top := _run_top_speeds().x
	var run_top := _run_top_speeds().y
	player.options_menu.set_setting("toggle_run", true)
	hold(UltraInputActions.MOVE_FORWARD)
	await tap(UltraInputActions.RUN)
	await step_physics(120)
	assert_almost_eq(player.velocity_h.length(), run_top, 0.1, "run released, still running")
	release(UltraInputActions.MOVE_FORWARD)
	await step_physics(60)
	hold(UltraInputActions.MOVE_FORWARD)
	await step_physics(120)
	assert_almost_eq(player.velocity_h.length(), walk_top, 0.1, "stopping ended the run")
	# Control: held (the default), a tap of run does not keep it.
	release(UltraInputActions.MOVE_FORWARD)
	player.options_menu.set_setting("toggle_run", false)
	await step_physics(60)
	hold(UltraInputActions.MOVE_FORWARD)
	await tap(UltraInputActions.RUN)
	await step_physics(120)
	assert_almost_eq(player.velocity_h.length(), walk_top, 0.1, "held: a tap is no run")


func test_the_stick_dead_zone_and_inverted_y_turn_the_look() -> void:
	await spawn(Vector3.ZERO)
	var menu := player.options_menu
	menu.set_setting("stick_deadzone", 0.4)
	var look := player.look_angle
	hold(UltraInputActions.LOOK_RIGHT, 0.3)
	await step_physics(10)
	release(UltraInputActions.LOOK_RIGHT)
	assert_almost_eq(player.look_angle.x, look.x, 1e-6, "inside the dead zone: no turn")
	menu.set_setting("stick_deadzone", 0.1)
	hold(UltraInputActions.LOOK_RIGHT, 0.3)
	await step_physics(10)
	release(UltraInputActions.LOOK_RIGHT)
	assert_lt(player.look_angle.x, look.x - 0.01, "outside it: turns right")
	var pitch := player.look_angle.y
	hold(UltraInputActions.LOOK_UP)
	await step_physics(5)
	release(UltraInputActions.LOOK_UP)
	assert_gt(player.look_angle.y, pitch, "stick up looks up")
	menu.set_setting("invert_y", true)
	pitch = player.look_angle.y
	hold(UltraInputActions.LOOK_UP)
	await step_physics(5)
	release(UltraInputActions.LOOK_UP)
	assert_lt(player.look_angle.y, pitch, "inverted: stick up looks down")


func test_the_view_settings_set_the_players_view_exports() -> void:
	await spawn(Vector3.ZERO)
	var menu := player.options_menu
	assert_eq(menu.defaults.field_of_view, player.view_fov, "the scene's FOV is the default")
	menu.set_setting("field_of_view", 104.0)
	menu.set_setting("camera_motion", 0.0)
	menu.set_setting("head_bob", 0.5)
	assert_eq(player.view_fov, 104.0)
	assert_eq(player.camera_motion, 0.0)
	assert_eq(player.head_bob, 0.5)
	menu.reset_to_defaults()
	assert_eq(player.view_fov, menu.defaults.field_of_view, "reset: the scene's FOV")
	assert_eq(player.camera_motion, 1.0, "reset: all camera motion")


## The walk's and the run's top speeds (x, y), m/s.
func _run_top_speeds() -> Vector2:
	for node in player.find_children("*", "", true, false):
		var moving := node as ParkourMoving
		if moving != null:
			return Vector2(moving.walk_configuration.top_speed, moving.run_configuration.top_speed)
	return Vector2.ZERO
