extends ProjectTest
## tools/tour.gd's schedule: how many physics frames each step runs and on which frame of the
## tour each shot is taken (the frames it draws), for any scene's tour steps.

const TOUR := preload("res://tools/tour.gd")


func test_each_kind_of_step_runs_its_frames() -> void:
	assert_eq(TOUR.frames_of({"wait": 30}), 30)
	assert_eq(TOUR.frames_of({"hold": ["move_forward"], "frames": 12}), 12)
	assert_eq(TOUR.frames_of({"press": "jump"}), 1, "a press without frames lasts one")
	assert_eq(TOUR.frames_of({"call": "save_replay"}), 1, "a call waits one frame")
	assert_eq(TOUR.frames_of({"look": Vector2(10, 0)}), 0)
	assert_eq(TOUR.frames_of({"shot": "x"}), 0)
	assert_eq(TOUR.frames_of({"wait": -5}), 0, "a negative wait runs nothing")


func test_shots_are_scheduled_on_the_frame_after_the_steps_before_them() -> void:
	var steps: Array = [
		{"wait": 30},
		{"hold": ["toggle_view"], "frames": 1},
		{"wait": 20},
		{"shot": "standing"},
		{"look": Vector2(5, 0)},
		{"call": "draw_casts_on"},
		{"shot": "after_call"},
		{"hold": ["move_forward"], "frames": 62, "shot": "walking"},
	]
	assert_eq(TOUR.shot_frames(steps), PackedInt32Array([51, 52, 114]))
	assert_eq(TOUR.total_frames(steps), 114)


func test_every_scene_tour_schedules_one_frame_per_shot() -> void:
	for path: String in [
		"res://scenes/levels/course.tscn",
		"res://tutorials/01_state_machine/state_machine_tutorial.tscn",
	]:
		var scene := (load(path) as PackedScene).instantiate()
		var steps: Array = scene.call(&"tour_steps")
		var shots := 0
		for step: Dictionary in steps:
			shots += 1 if step.has("shot") else 0
		var at := TOUR.shot_frames(steps)
		assert_eq(at.size(), shots, "%s: a frame per shot" % path)
		for i in range(1, at.size()):
			assert_true(at[i] >= at[i - 1], "%s: shots in order" % path)
		scene.free()
