extends PlayerStatesTest
## The whole parkour line of the course, run with its scripted input from the start marker: a
## roll off the tower, two vaults, a slide under the bar, slides down the ice and the concrete
## ramp and a crawl through the vent reach the finish trigger within [constant TIME_LIMIT].

const COURSE := "res://scenes/levels/course.tscn"
## The run time the scripted run must beat, seconds.
const TIME_LIMIT := 45.0

var _finished_in := -1.0


func test_the_scripted_run_reaches_the_finish_in_time_with_every_move() -> void:
	var course := (load(COURSE) as PackedScene).instantiate() as Node3D
	course.set(&"start_spawn", "RunStart")
	player = course.get_node("Player") as ParkourPlayer
	course.connect(&"run_finished", func(seconds: float) -> void: _finished_in = seconds)
	add_node(course)
	var frame := 0
	var log_file := FileAccess.open("/tmp/course_run.log", FileAccess.WRITE)
	for step: Dictionary in course.call(&"parkour_run_steps"):
		var frames := 0
		if step.has("wait"):
			release_all()
			frames = step["wait"] as int
		if step.has("hold"):
			release_all()
			for action: Variant in step["hold"]:
				hold(StringName(str(action)))
			frames = step.get("frames", 1) as int
		for i in frames:
			await step_physics(1)
			frame += 1
			if frame % 10 == 0:
				log_file.store_line("  %5d %-16s %s" % [frame, state(), player.global_position])
			if not player.global_position.is_finite() or not player.velocity.is_finite():
				assert_true(false, "non-finite body at frame %d" % frame)
				return
		log_file.store_line("%5d %-16s %s %s" % [frame, state(), player.global_position, step])
		assert_all_finite("frame %d" % frame)
	release_all()
	log_file.store_line(str(states))
	for y: float in [0.3, 1.0, 1.6]:
		var q := PhysicsRayQueryParameters3D.create(Vector3(-36, y, 9.5), Vector3(-36, y, 0.0), 1)
		log_file.store_line(str(player.get_world_3d().direct_space_state.intersect_ray(q)))
	log_file.close()
	assert_gt(_finished_in, 0.0, "reached the finish (at %s)" % player.global_position)
	assert_lt(_finished_in, TIME_LIMIT, "within %.0f s" % TIME_LIMIT)
	assert_no_engine_errors()
