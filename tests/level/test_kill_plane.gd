extends PlayerStatesTest
## The kill plane ([UltraKillPlane]): a body below it is put back at its checkpoint or spawn,
## still, in its initial state, with an event in its replay; the course's run timer starts over
## instead of counting a fall; a spawn under the plane is a configuration warning.

const UltraEntity := preload("res://addons/ultraversal/state_machine/ultra_entity.gd")
const UltraTimelineModel := preload("res://addons/ultraversal/replay/ultra_timeline_model.gd")
const COURSE := "res://scenes/levels/course.tscn"

var _respawns: Array[Vector3] = []


func before_each() -> void:
	super()
	_respawns.clear()


func test_walking_off_the_course_edge_puts_the_player_back_on_its_spawn() -> void:
	var course := (load(COURSE) as PackedScene).instantiate() as Node3D
	course.set(&"best_run_path", "")  # no best-run file read or written by a test
	player = course.get_node("Player") as ParkourPlayer
	add_node(course)
	var plane := course.get(&"kill_plane") as UltraKillPlane
	assert_not_null(plane, "the course has a kill plane")
	if plane == null:
		return
	plane.respawned.connect(_on_respawned)
	await step_physics(5)
	var spawn_at := player.global_position
	# Near the floor's east edge (the course floor is 80 m square), walking east off it.
	player.global_position = Vector3(38.0, 0.1, 10.0)
	player.look_angle = Vector2(-PI / 2.0, 0.0)
	player.body_y_rotation = -PI / 2.0
	await step_physics(5)
	hold(&"move_forward")
	var fell := await step_until(func() -> bool: return not _respawns.is_empty(), 400)
	release_all()
	assert_true(fell, "walked off and fell through the plane (at %s)" % player.global_position)
	if not fell:
		return
	assert_lt(_respawns[0].y, plane.global_position.y, "it fell below the plane first")
	assert_gt(_respawns[0].y, plane.global_position.y - 1.0, "put back within a moment")
	assert_vector3_near(player.global_position, spawn_at, 0.05, "back on the spawn")
	assert_vector3_near(player.velocity, Vector3.ZERO, 1e-4, "standing still")
	assert_eq(state(), "Default", "back in the standing state")
	assert_eq(plane.respawn_count, 1)
	await step_physics(30)
	assert_vector3_near(player.global_position, spawn_at, 0.2, "stays on the spawn")
	var recorder := player.get_node("ReplayRecorder") as UltraReplayRecorder
	var model := UltraTimelineModel.from_replay(recorder.replay)
	var events := model.markers_of("event")
	assert_eq(events.size(), 1, "one event on the replay's timeline")
	if events.size() == 1:
		assert_true(events[0].text.begins_with(UltraKillPlane.EVENT_PREFIX), events[0].text)
		var frame := recorder.replay.get_frame(events[0].frame)
		assert_lt(frame.position.distance_to(spawn_at), 0.05, "the marked frame is the respawn")
	assert_no_engine_errors()


func test_a_fall_during_a_run_starts_the_run_over_and_never_finishes_it() -> void:
	var course := (load(COURSE) as PackedScene).instantiate() as Node3D
	course.set(&"best_run_path", "")  # no best-run file read or written by a test
	course.set(&"start_spawn", "RunStart")
	player = course.get_node("Player") as ParkourPlayer
	add_node(course)
	var finished: Array[float] = []
	course.connect(&"run_finished", func(seconds: float) -> void: finished.append(seconds))
	var plane := course.get(&"kill_plane") as UltraKillPlane
	await step_physics(5)
	var run_start := (course.get(&"run_start") as Node3D).global_position
	# The timer starts when the player leaves the start's area (1.3 m ahead at a walk).
	await hold_for(&"move_forward", 100)
	assert_eq(course.get(&"run_phase"), 2, "the run is timed (RUNNING)")
	assert_gt(course.get(&"run_time") as float, 0.3, "time runs")
	player.global_position = Vector3(player.global_position.x, -11.0, player.global_position.z)
	await step_physics(2)
	assert_vector3_near(player.global_position, run_start, 0.05, "back on the run's start")
	assert_eq(course.get(&"run_phase"), 1, "the run waits on the start again (READY)")
	assert_eq(course.get(&"run_time") as float, 0.0, "its time is reset")
	assert_eq(finished.size(), 0, "a fall is no finish")
	assert_eq(plane.respawn_count, 1)
	assert_no_engine_errors()


func test_a_body_goes_back_to_its_checkpoint_then_to_the_spawn_without_one() -> void:
	var plane := _plane_level(Vector3(0.0, 1.0, 0.0))
	var capsule := _capsule(Vector3(4.0, 1.0, 0.0))
	await step_physics(2)
	var checkpoint := Marker3D.new()
	checkpoint.position = Vector3(-3.0, 2.0, 1.0)
	level.add_child(checkpoint)
	plane.set_checkpoint(checkpoint)
	capsule.global_position = Vector3(4.0, -6.0, 0.0)
	capsule.velocity = Vector3(1.0, -20.0, 0.0)
	await step_physics(1)
	assert_vector3_near(capsule.global_position, checkpoint.global_position, 1e-4, "checkpoint")
	assert_vector3_near(capsule.velocity, Vector3.ZERO, 1e-4, "velocity cleared")
	plane.set_checkpoint(null)
	capsule.global_position = Vector3(4.0, -6.0, 0.0)
	await step_physics(1)
	assert_vector3_near(capsule.global_position, plane.spawn.global_position, 1e-4, "spawn")
	assert_eq(plane.respawn_count, 2)
	assert_eq(_respawns.size(), 2, "one signal per respawn")


func test_a_body_stays_below_for_the_grace_time_only() -> void:
	var plane := _plane_level(Vector3(0.0, 1.0, 0.0))
	plane.grace_time = 0.25
	var capsule := _capsule(Vector3(0.0, 1.0, 0.0))
	await step_physics(2)
	capsule.global_position = Vector3(0.0, -100.0, 0.0)
	await step_physics(10)
	assert_eq(plane.respawn_count, 0, "still below within the grace time")
	await step_physics(10)
	assert_eq(plane.respawn_count, 1, "put back after it")


func test_an_inactive_plane_lets_bodies_fall() -> void:
	var plane := _plane_level(Vector3(0.0, 1.0, 0.0))
	plane.active = false
	var capsule := _capsule(Vector3(0.0, 1.0, 0.0))
	await step_physics(2)
	capsule.global_position = Vector3(0.0, -100.0, 0.0)
	await step_physics(3)
	assert_eq(plane.respawn_count, 0)
	assert_lt(capsule.global_position.y, -99.0)


func test_a_spawn_below_the_plane_is_a_configuration_warning() -> void:
	var plane := _plane_level(Vector3(0.0, 1.0, 0.0))
	assert_eq(plane._get_configuration_warnings().size(), 0, "a spawn above: no warning")
	plane.spawn.global_position = Vector3(0.0, -20.0, 0.0)
	var warnings := plane._get_configuration_warnings()
	assert_eq(warnings.size(), 1, "a spawn below: %s" % [warnings])
	if warnings.size() == 1:
		assert_true(warnings[0].contains("below the kill plane"), warnings[0])


## A kill plane at y = −5 watching every entity, with a spawn at [param spawn_at].
func _plane_level(spawn_at: Vector3) -> UltraKillPlane:
	var spawn := Marker3D.new()
	spawn.name = "Spawn"
	spawn.position = spawn_at
	level.add_child(spawn)
	var plane := UltraKillPlane.new()
	plane.position = Vector3(0.0, -5.0, 0.0)
	plane.spawn = spawn
	plane.respawned.connect(_on_respawned)
	level.add_child(plane)
	return plane


## A plain character body entity (no states) at [param at], gravity-free.
func _capsule(at: Vector3) -> CharacterBody3D:
	var capsule := CharacterBody3D.new()
	capsule.position = at
	UltraEntity.mark(capsule)
	level.add_child(capsule)
	return capsule


func _on_respawned(_body: Node3D, fell_at: Vector3) -> void:
	_respawns.append(fell_at)
