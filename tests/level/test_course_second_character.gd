extends ProjectTest
## The course's K key ([code]swap_character[/code]): the mannequin player is swapped for the
## second character's player at the same place, looking the same way, which then walks; K again
## brings the mannequin back. The best run's ghost is the mannequin's and hides meanwhile.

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
