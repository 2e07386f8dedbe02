extends ProjectTest
## The options menu opens (Esc, the pause action) in the course and in every tutorial that has
## the ready player, pausing the game, and closes again.

## Every scene with the ready player: the course and the tutorials that use it.
const SCENES := [
	"res://scenes/levels/course.tscn",
	"res://tutorials/08_parkour/parkour_tutorial.tscn",
	"res://tutorials/09_replay_and_debugging/replay_tutorial.tscn",
	"res://tutorials/10_ledges_and_walls/ledges_tutorial.tscn",
	"res://tutorials/11_your_own_character/your_own_character_tutorial.tscn",
]
## Where a scene or its script names the ready player.
const PLAYER_PATH := "res://scenes/player/player.tscn"


func after_each() -> void:
	get_tree().paused = false
	super()


func test_the_list_holds_every_tutorial_with_the_player() -> void:
	var found: Array[String] = []
	for folder in DirAccess.get_directories_at("res://tutorials"):
		var path := "res://tutorials/%s/" % folder
		var uses_player := false
		for file in DirAccess.get_files_at(path):
			if file.get_extension() in ["tscn", "gd"]:
				uses_player = (
					uses_player or FileAccess.get_file_as_string(path + file).contains(PLAYER_PATH)
				)
		if uses_player:
			for file in DirAccess.get_files_at(path):
				if file.get_extension() == "tscn":
					found.append(path + file)
	assert_gt(found.size(), 2, "tutorials with the player: %s" % [found])
	for scene in found:
		assert_has(SCENES, scene, "%s is checked" % scene)


func test_the_menu_opens_in_the_course() -> void:
	await _check_menu_opens(SCENES[0])


func test_the_menu_opens_in_tutorial_08() -> void:
	await _check_menu_opens(SCENES[1])


func test_the_menu_opens_in_tutorial_09() -> void:
	await _check_menu_opens(SCENES[2])


func test_the_menu_opens_in_tutorial_10() -> void:
	await _check_menu_opens(SCENES[3])


func test_the_menu_opens_in_tutorial_11() -> void:
	await _check_menu_opens(SCENES[4])


func _check_menu_opens(path: String) -> void:
	var scene := add_scene(path)
	await step_physics(5)
	var players := scene.find_children("*", "CharacterBody3D", true, false).filter(
		func(node: Node) -> bool: return node is ParkourPlayer
	)
	assert_eq(players.size(), 1, "%s has the ready player" % path)
	if players.is_empty():
		return
	var menu := (players[0] as ParkourPlayer).options_menu
	assert_not_null(menu, "its options menu")
	assert_false(menu.is_open(), "closed at start")
	await tap(UltraInputActions.PAUSE)
	await step_physics(1)
	assert_true(menu.is_open(), "pause opened it in %s" % path)
	assert_true(get_tree().paused, "the game is paused")
	await tap(UltraInputActions.PAUSE)
	await step_physics(1)
	assert_false(menu.is_open(), "pause closed it")
	assert_false(get_tree().paused, "the game runs again")
	assert_no_engine_errors()
