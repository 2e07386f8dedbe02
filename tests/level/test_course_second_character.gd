extends ProjectTest
## The course's K key ([code]swap_character[/code]): the mannequin player is swapped for the
## second character's player at the same place, looking the same way, which then walks; K again
## brings the mannequin back. The best run's ghost is the mannequin's and hides meanwhile. Swapped
## in on the parkour line's start, the second character runs the whole line by the course's
## scripted input to the finish (its time is not kept as the best run).

const COURSE := "res://scenes/levels/course.tscn"
const SECOND := "res://scenes/second_character/second_character_player.tscn"
const MANNEQUIN := "res://scenes/player/player.tscn"

var course: Node3D


func before_each() -> void:
	super()
	course = null


func after_each() -> void:
	course = null
	super()


func _player() -> ParkourPlayer:
	return course.get(&"player") as ParkourPlayer


func test_the_swap_key_puts_the_second_character_in_the_players_place_and_back() -> void:
	course = (load(COURSE) as PackedScene).instantiate() as Node3D
	course.set(&"best_run_path", "")
	add_node(course)
	await step_physics(30)
	var first := _player()
	assert_eq(first.scene_file_path, MANNEQUIN, "the course starts with the mannequin")
	# Control: without the key nothing changes.
	await step_physics(5)
	assert_eq(_player(), first)
	first.look_angle = Vector2(0.7, 0.0)
	first.body_y_rotation = 0.7
	await step_physics(2)
	var at := first.global_position
	await tap(UltraInputActions.MOVE_FORWARD)
	await tap(&"swap_character")
	var second := _player()
	assert_ne(second, first, "K swapped the player")
	assert_eq(second.scene_file_path, SECOND, "for the second character's player")
	assert_true(course.get(&"second_character_on") as bool)
	assert_eq(second.get_parent(), course)
	assert_eq(str(second.name), "Player")
	assert_lt(second.global_position.distance_to(at), 0.2, "at the same place")
	assert_almost_eq(second.look_angle.x, 0.7, 1e-4, "looking the same way")
	assert_true(second.first_person_camera.current, "its camera is the view")
	await step_physics(2)
	assert_false(is_instance_valid(first), "the mannequin player is gone")
	assert_eq(get_tree().get_nodes_in_group(&"ultra_entity").size(), 1, "one player on the course")
	var start := second.global_position
	await hold_for(UltraInputActions.MOVE_FORWARD, 120)
	var forward := Vector3(-sin(0.7), 0.0, -cos(0.7))
	assert_gt((second.global_position - start).dot(forward), 1.0, "the second character walks")
	var ghost := course.get(&"ghost") as UltraReplayGhost
	assert_false(ghost.visible, "no mannequin ghost for the second character")
	var there := second.global_position
	await tap(&"swap_character")
	var back := _player()
	assert_eq(back.scene_file_path, MANNEQUIN, "K again: the mannequin")
	assert_false(course.get(&"second_character_on") as bool)
	assert_lt(back.global_position.distance_to(there), 0.2, "where the second character was")
	await step_physics(2)
	assert_false(is_instance_valid(second), "the second character's player is gone")
	await hold_for(UltraInputActions.MOVE_FORWARD, 60)
	assert_gt((back.global_position - there).dot(forward), 0.3, "the mannequin walks on")
	assert_no_engine_errors()


func test_the_second_character_runs_the_parkour_line_to_the_finish() -> void:
	course = (load(COURSE) as PackedScene).instantiate() as Node3D
	course.set(&"start_spawn", "RunStart")
	course.set(&"best_run_path", "")
	add_node(course)
	await step_physics(3)
	assert_true(course.call(&"swap_character") as bool)
	course.call(&"place_on_run_start")
	await step_physics(3)
	var finished: Array[float] = []
	course.connect(&"run_finished", func(seconds: float) -> void: finished.append(seconds))
	var visited: Dictionary[String, bool] = {}
	var nan_frames := [0]
	for step: Dictionary in course.call(&"parkour_run_steps"):
		var actions: Array = step.get("hold", [])
		var frames: int = step.get("wait", step.get("frames", 1))
		release_all()
		for action: Variant in actions:
			hold(StringName(str(action)))
		for i in frames:
			await step_physics(1)
			var runner := _player()
			var state := StateMachine.get_current_state(runner)
			if state != null:
				visited[str(state.name)] = true
			var skeleton := runner.player_model.skeleton
			for bone in skeleton.get_bone_count():
				var pose := skeleton.get_bone_pose(bone)
				if not (pose.origin.is_finite() and pose.basis.is_finite()):
					nan_frames[0] += 1
	release_all()
	assert_eq(_player().scene_file_path, SECOND, "the second character ran it")
	for state_name: String in [
		"Rolling",
		"Vaulting",
		"Sliding",
		"Crawling",
		"CatchingLedge",
		"Clinging",
		"ClimbingUpTopOut",
		"Hanging",
		"ClimbingUpMuscleUp",
		"WallJumping",
	]:
		assert_true(visited.has(state_name), "%s on the way" % state_name)
	assert_eq(finished.size(), 1, "it reached the finish")
	assert_null(course.get(&"best_run"), "its time is not kept as the mannequin's best run")
	assert_eq(nan_frames[0], 0, "no NaN in its bones")
	assert_no_engine_errors()


func test_without_a_second_player_scene_the_key_does_nothing() -> void:
	course = (load(COURSE) as PackedScene).instantiate() as Node3D
	course.set(&"best_run_path", "")
	course.set(&"second_player_scene", null)
	add_node(course)
	await step_physics(5)
	var first := _player()
	await tap(&"swap_character")
	assert_eq(_player(), first, "no swap")
	assert_false(course.call(&"swap_character") as bool)
	assert_no_engine_errors()
