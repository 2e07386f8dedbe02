extends ProjectTest
## The Physics and RecordPlayerProperties helpers: the body slides after the state's logic, and
## the next frame reads where it was.

const UltraEntity := preload("res://addons/ultraversal/state_machine/ultra_entity.gd")
const ProbeState := preload("res://tests/player/fixtures/probe_state.gd")

var level: LevelBuilder


func before_each() -> void:
	super()
	level = add_node(LevelBuilder.new()) as LevelBuilder
	level.add_floor()


func _state(helpers: Array[UltraComponentHelper]) -> ProbeState:
	var state := ProbeState.new()
	state.name = "Probe"
	for helper in helpers:
		state.add_child(helper, true)
	return state


func test_physics_moves_the_body_after_the_state_logic() -> void:
	var state := _state([UltraPhysicsHelper.new()] as Array[UltraComponentHelper])
	var seen: Array[float] = []
	var player := level.add_player(Vector3(0, 0.05, 0), [state] as Array[UltraState])
	await step_physics(2)
	var start_x := player.global_position.x
	state.on_physics = func(_s: ProbeState, _d: float) -> void:
		seen.append(player.global_position.x)
		player.velocity = Vector3(6.0, 0.0, 0.0)
	await step_physics(1)
	assert_almost_eq(seen[0], start_x, 1e-6, "the state's logic ran before the move")
	assert_almost_eq(player.global_position.x - start_x, 0.1, 0.005, "6 m/s for 1/60 s, same frame")
	await step_physics(1)
	assert_almost_eq(seen[1], start_x + 0.1, 0.005)


func test_without_physics_the_body_stays() -> void:
	var state := _state([] as Array[UltraComponentHelper])
	var player := level.add_player(Vector3(0, 0.05, 0), [state] as Array[UltraState])
	state.on_physics = func(_s: ProbeState, _d: float) -> void:
		player.velocity = Vector3(6.0, 0.0, 0.0)
	await step_physics(5)
	assert_almost_eq(player.global_position.x, 0.0, 1e-6)


func test_physics_slides_on_the_floor() -> void:
	var state := _state([UltraPhysicsHelper.new()] as Array[UltraComponentHelper])
	var player := level.add_player(Vector3(0, 0.5, 0), [state] as Array[UltraState])
	state.on_physics = func(_s: ProbeState, delta: float) -> void: player.velocity_v -= 9.8 * delta
	await step_physics(40)
	assert_true(player.is_on_floor())
	assert_almost_eq(player.global_position.y, 0.0, 0.03)


func test_record_player_properties_stores_the_previous_frame() -> void:
	var helpers: Array[UltraComponentHelper] = [
		UltraPhysicsHelper.new(), UltraRecordPlayerPropertiesHelper.new()
	]
	var state := _state(helpers)
	var player := level.add_player(Vector3(0, 0.05, 0), [state] as Array[UltraState])
	await step_physics(2)
	var previous: Array[Vector3] = []
	var ended: Array[Vector3] = []
	var speeds: Array[Vector3] = []
	state.on_physics = func(_s: ProbeState, _d: float) -> void:
		previous.append(player.previous_position)
		speeds.append(player.previous_velocity)
		player.velocity = Vector3(0.0, 0.0, -3.0 * previous.size())
	for i in 3:
		await step_physics(1)
		ended.append(player.global_position)
	assert_vector3_near(previous[1], ended[0], 1e-6, "frame 2 reads where frame 1 ended")
	assert_vector3_near(previous[2], ended[1], 1e-6)
	assert_almost_eq(speeds[1].z, -3.0, 1e-4, "and the velocity it ended with")
	assert_almost_eq(speeds[2].z, -6.0, 1e-4)
	assert_false(previous[2].is_equal_approx(ended[2]), "not the current position")


func test_physics_warns_on_a_body_that_cannot_slide() -> void:
	var entity := Node3D.new()
	UltraEntity.mark(entity)
	var state := ProbeState.new()
	entity.add_child(state)
	var helper := UltraPhysicsHelper.new()
	state.add_child(helper)
	assert_eq(helper._get_helper_warnings(state).size(), 1)
	var player := LevelBuilder.make_player([] as Array[UltraState])
	var other := ProbeState.new()
	player.add_child(other)
	var fine := UltraPhysicsHelper.new()
	other.add_child(fine)
	assert_eq(fine._get_helper_warnings(other).size(), 0)
	entity.free()
	player.free()


func test_player_helpers_warn_on_other_entities() -> void:
	var entity := CharacterBody3D.new()
	UltraEntity.mark(entity)
	var state := ProbeState.new()
	entity.add_child(state)
	var record := UltraRecordPlayerPropertiesHelper.new()
	state.add_child(record)
	assert_eq(record._get_helper_warnings(state).size(), 1, "needs an UltraPlayer")
	entity.free()
