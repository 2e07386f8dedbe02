extends ProjectTest
## UltraPlayer's views and directions: velocity split, body yaw, look-relative movement, body
## space, the movement input's lifetime.

const UltraEntity := preload("res://addons/ultraversal/state_machine/ultra_entity.gd")
const ProbeState := preload("fixtures/probe_state.gd")

var level: LevelBuilder
var player: UltraPlayer
var state: ProbeState


func before_each() -> void:
	super()
	level = add_node(LevelBuilder.new()) as LevelBuilder
	level.add_floor()
	state = ProbeState.new()
	state.name = "Probe"
	player = level.add_player(Vector3(1.0, 0.0, 2.0), [state] as Array[UltraState])
	await step_physics(1)


func test_player_is_an_entity_and_runs_its_state() -> void:
	assert_true(UltraEntity.is_entity(player))
	assert_eq(StateMachine.get_current_state(player), state)
	assert_has(state.events, "physics")


func test_velocity_h_and_v_are_views_on_velocity() -> void:
	player.velocity = Vector3(1.0, 2.0, 3.0)
	assert_eq(player.velocity_h, Vector2(1.0, 3.0))
	assert_eq(player.velocity_v, 2.0)
	player.velocity_h = Vector2(-4.0, 5.0)
	player.velocity_v = -6.0
	assert_eq(player.velocity, Vector3(-4.0, -6.0, 5.0))


func test_direction_vector_is_forward_turned_by_body_yaw() -> void:
	assert_vector3_near(player.direction_vector, Vector3.FORWARD, 1e-6, "yaw 0 faces −Z")
	player.body_y_rotation = PI / 2.0
	assert_vector3_near(player.direction_vector, Vector3.LEFT, 1e-6, "a quarter turn left")
	assert_quaternion_near(player.direction_quaternion, Quaternion(Vector3.UP, PI / 2.0), 1e-6)


func test_body_transform_has_the_yaw_and_the_position() -> void:
	player.body_y_rotation = 0.3
	var frame := player.body_transform
	assert_vector3_near(frame.origin, player.global_position, 1e-6)
	assert_vector3_near(frame.basis * Vector3.FORWARD, player.direction_vector, 1e-6)


func test_forward_input_goes_to_minus_z_when_looking_ahead() -> void:
	var v := player.movement_to_velocity(Vector2(0.0, 1.0))
	assert_almost_eq(v.x, 0.0, 1e-6)
	assert_almost_eq(v.y, -1.0, 1e-6, "forward is −Z")
	var right := player.movement_to_velocity(Vector2(1.0, 0.0))
	assert_almost_eq(right.x, 1.0, 1e-6, "right is +X")
	assert_almost_eq(right.y, 0.0, 1e-6)


func test_movement_follows_the_look_yaw() -> void:
	player.look_angle = Vector2(PI / 2.0, 0.3)
	var v := player.movement_to_velocity(Vector2(0.0, 1.0))
	var camera_forward := Vector3.FORWARD.rotated(Vector3.UP, PI / 2.0)
	assert_almost_eq(v.x, camera_forward.x, 1e-6, "forward input goes where the camera looks")
	assert_almost_eq(v.y, camera_forward.z, 1e-6)
	assert_almost_eq(v.x, -1.0, 1e-6)


func test_movement_to_velocity_scalar_compares_input_with_velocity() -> void:
	player.velocity = Vector3(0.0, 0.0, -3.0)
	assert_almost_eq(player.movement_to_velocity_scalar(Vector2(0.0, 1.0)), 1.0, 1e-6)
	assert_almost_eq(player.movement_to_velocity_scalar(Vector2(0.0, -0.5)), -1.0, 1e-6)
	assert_almost_eq(player.movement_to_velocity_scalar(Vector2(1.0, 0.0)), 0.0, 1e-6)
	assert_eq(player.movement_to_velocity_scalar(Vector2.ZERO), 0.0, "no input")
	player.velocity = Vector3.ZERO
	assert_eq(player.movement_to_velocity_scalar(Vector2(0.0, 1.0)), 0.0, "no velocity")


func test_local_offsets_and_vectors_turn_with_the_body() -> void:
	player.body_y_rotation = PI / 2.0
	var ahead := player.local_offset_to_global_position(Vector3(0.0, 1.0, -2.0))
	assert_vector3_near(ahead, player.global_position + Vector3(-2.0, 1.0, 0.0), 1e-5)
	assert_vector3_near(player.rotate_vector_with_body(Vector3.RIGHT), Vector3.FORWARD, 1e-6)


func test_movement_is_cleared_each_process_frame() -> void:
	player.movement = Vector2(0.0, 1.0)
	await get_tree().process_frame
	await get_tree().process_frame
	assert_eq(player.movement, Vector2.ZERO, "a process frame clears it")


func test_model_turns_with_the_body() -> void:
	var model := Node3D.new()
	player.add_child(model)
	player.model = model
	player.body_y_rotation = 1.0
	assert_almost_eq(model.rotation.y, 1.0, 1e-6)
	player.rotate_model_with_body = false
	player.body_y_rotation = 0.5
	assert_almost_eq(model.rotation.y, 1.0, 1e-6, "left alone when turned off")


func test_body_slots_are_published_with_a_signal() -> void:
	watch_signals(player)
	var slots := {3: Transform3D(Basis.IDENTITY, Vector3.UP)}
	player.set_body_slots(slots)
	assert_signal_emitted(player, "body_slots_updated")
	assert_eq(player.body_slots, slots)
