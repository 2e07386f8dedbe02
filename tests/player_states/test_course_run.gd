extends PlayerStatesTest
## The course's whole parkour line, run with its scripted input from the start marker: a roll off
## the tower, two vaults, a slide under the bar, slides down the ice and the concrete ramp, a
## crawl through the vent, then the climbing section — cling to the 1.6 m wall and top out, hang
## from the overhang and muscle up, wall-jump up the shaft and climb out — reach the finish
## trigger on the shaft's top within [constant TIME_LIMIT] seconds of run time, with no engine
## error and no NaN in the body or the channels on any frame.

const COURSE := "res://scenes/levels/course.tscn"
## The run time the scripted run must beat, seconds (it takes about 55 s: 36 s to the vent's
## exit, 19 s through the climbing section).
const TIME_LIMIT := 65.0

var _finished_in := -1.0
var _frame := 0


func before_each() -> void:
	super()
	_finished_in = -1.0
	_frame = 0


func test_the_scripted_run_reaches_the_finish_in_time_through_every_move() -> void:
	var course := (load(COURSE) as PackedScene).instantiate() as Node3D
	course.set(&"start_spawn", "RunStart")
	course.set(&"best_run_path", "")  # no best-run file read or written by a test
	player = course.get_node("Player") as ParkourPlayer
	course.connect(&"run_finished", _on_run_finished)
	add_node(course)
	for step: Dictionary in course.call(&"parkour_run_steps"):
		if step.has("wait"):
			if not await _run([], step["wait"] as int):
				return
		if step.has("hold"):
			if not await _run(step["hold"] as Array, step.get("frames", 1) as int):
				return
	release_all()
	assert_true(went_through(["Falling", "LandingContact", "Rolling"]), "rolled: %s" % [states])
	assert_false(states.has("LandingHarshly"), "the roll saved the landing")
	assert_true(went_through(["Vaulting", "Crouching"]), "onto the box: %s" % [states])
	assert_true(went_through(["Vaulting", "Falling"]), "over the wall: %s" % [states])
	assert_eq(states.count("Sliding"), 3, "three slides (bar, ice, concrete): %s" % [states])
	assert_true(went_through(["Crawling", "Moving"]), "crawled out of the vent: %s" % [states])
	var clung := ["CatchingLedge", "Clinging", "ClimbingUpTopOut"] as Array[String]
	assert_true(went_through(clung), "clung to the 1.6 m wall, topped out: %s" % [states])
	var hung := ["CatchingLedge", "Hanging", "ClimbingUpMuscleUp"] as Array[String]
	assert_true(went_through(hung), "hung from the overhang, muscled up: %s" % [states])
	var shaft := ["WallJumping", "Falling", "WallJumping", "CatchingLedge"] as Array[String]
	assert_true(went_through(shaft), "wall to wall up the shaft: %s" % [states])
	assert_gt(player.global_position.y, 5.9, "out on the shaft's top")
	assert_gt(_finished_in, 0.0, "reached the finish (at %s)" % player.global_position)
	assert_lt(
		_finished_in, TIME_LIMIT, "run time %.1f s within %.0f s" % [_finished_in, TIME_LIMIT]
	)
	assert_no_engine_errors()


## Holds [param actions] for [param frames] frames; false (and a failure) on a non-finite body.
func _run(actions: Array, frames: int) -> bool:
	release_all()
	for action: Variant in actions:
		hold(StringName(str(action)))
	for i in frames:
		await step_physics(1)
		_frame += 1
		if not player.global_position.is_finite() or not player.velocity.is_finite():
			assert_true(false, "non-finite body at frame %d" % _frame)
			return false
	assert_all_finite("frame %d" % _frame)
	return true


func _on_run_finished(seconds: float) -> void:
	_finished_in = seconds
	print("course run: finished in %.2f s at frame %d" % [seconds, _frame])
