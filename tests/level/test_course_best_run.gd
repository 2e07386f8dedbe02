extends PlayerStatesTest
## The course's best run and its ghost: the first finish of the line becomes the best run (a
## model-only replay file), the next attempt races its ghost in step with the run timer and gets
## a split at every checkpoint, a faster finish replaces it and a slower one does not, G hides
## and shows the ghost, and a missing or damaged file gives no ghost and a warning.

const COURSE := "res://scenes/levels/course.tscn"
const BEST := "user://test_course_best_run.uvreplay"
const BestRun := preload("res://scenes/levels/best_run.gd")
const UltraReplay := preload("res://addons/ultraversal/replay/ultra_replay.gd")
const UltraReplayFile := preload("res://addons/ultraversal/replay/ultra_replay_file.gd")
const UltraReplayFrame := preload("res://addons/ultraversal/replay/ultra_replay_frame.gd")
## One physics frame, seconds.
const FRAME := 1.0 / 60.0
## Frames of walking forward that take the player out of the start area, still on the tower
## (the timer starts on leaving it, after about 65 frames).
const WALK_OFF := 80

var course: Node3D
var finished: Array[float] = []
var passed: Array[Array] = []
var replaced: Array[float] = []
## Frames the ghost's clock was checked on, and the worst gap seen, seconds.
var clock_checks := 0
var clock_gap := 0.0
var ghost_gaps: Array[float] = []


func before_each() -> void:
	super()
	course = null
	finished = []
	passed = []
	replaced = []
	clock_checks = 0
	clock_gap = 0.0
	ghost_gaps = []
	_remove_best()


func after_each() -> void:
	_remove_best()
	course = null
	super()


func _remove_best() -> void:
	if FileAccess.file_exists(BEST):
		DirAccess.remove_absolute(BEST)


## The course on the line's start, keeping its best run at [param path].
func _course(path: String = BEST) -> Node3D:
	course = (load(COURSE) as PackedScene).instantiate() as Node3D
	course.set(&"start_spawn", "RunStart")
	course.set(&"best_run_path", path)
	player = course.get_node("Player") as ParkourPlayer
	course.connect(&"run_finished", func(seconds: float) -> void: finished.append(seconds))
	course.connect(
		&"checkpoint_passed",
		func(index: int, seconds: float, split: float) -> void:
			passed.append([index, seconds, split])
	)
	course.connect(&"best_run_replaced", func(seconds: float) -> void: replaced.append(seconds))
	add_node(course)
	return course


func _ghost() -> UltraReplayGhost:
	return course.get(&"ghost") as UltraReplayGhost


func _best() -> BestRun:
	return course.get(&"best_run") as BestRun


## A best run of [param seconds] written to [param path]: model frames 1 cm apart along −X from
## the line's start, the mannequin's rest pose, and a time at each of the five checkpoints.
func _write_best(seconds: float, path: String = BEST) -> BestRun:
	var probe := (load(COURSE) as PackedScene).instantiate() as Node3D
	var skeleton := (probe.get_node("Player") as ParkourPlayer).player_model.skeleton
	var poses: Array[Transform3D] = []
	var best := BestRun.new()
	for i in skeleton.get_bone_count():
		poses.append(skeleton.get_bone_rest(i))
		best.replay.bone_names.append(skeleton.get_bone_name(i))
	probe.free()
	best.time = seconds
	best.start_time = FRAME
	for k in 5:
		best.splits.append(seconds * (k + 1) / 6.0)
	for i in roundi(seconds * 60.0):
		var frame := UltraReplayFrame.new()
		frame.has_model = true
		frame.position = Vector3(-36.0 - 0.01 * i, 6.0, 36.9)
		frame.model_transform = Transform3D(Basis.IDENTITY, frame.position)
		frame.bone_poses = poses
		best.replay.push_frame(frame)
	assert_eq(best.save(path), OK)
	return best


## Runs the course's scripted line; [param each_frame] is called after every physics frame.
func _run_line(each_frame: Callable) -> void:
	for step: Dictionary in course.call(&"parkour_run_steps"):
		var actions: Array = step.get("hold", [])
		var frames: int = step.get("wait", step.get("frames", 1))
		release_all()
		for action: Variant in actions:
			hold(StringName(str(action)))
		for i in frames:
			await step_physics(1)
			each_frame.call()
	release_all()


## Walks off the start for [param frames] frames, then steps into the finish trigger.
func _short_run(frames: int) -> void:
	await hold_for(UltraInputActions.MOVE_FORWARD, frames)
	var finish := course.get(&"finish_area") as Area3D
	player.global_position = finish.global_position + Vector3(0.0, 0.05, 0.0)
	player.previous_position = player.global_position
	player.velocity = Vector3.ZERO
	await step_physics(3)


func _nothing() -> void:
	pass


## Checks the ghost's frame against the run timer (while the best run lasts).
func _check_clock() -> void:
	var ghost := _ghost()
	var phase: int = course.get(&"run_phase")
	if phase != 2 or not ghost.visible:  # RunPhase.RUNNING
		return
	var run_time: float = course.get(&"run_time")
	var last := ghost.time_of_frame(ghost.replay.frame_count() - 1)
	if run_time > last:
		return
	clock_checks += 1
	clock_gap = maxf(clock_gap, absf(ghost.time_of_frame(ghost.playback.current_frame) - run_time))
	var ghost_at := ghost.player.skeleton.global_position
	ghost_gaps.append(ghost_at.distance_to(player.player_model.skeleton.global_position))


func test_the_ghost_keeps_to_the_best_runs_clock_over_a_full_line() -> void:
	_course()
	assert_string_contains(course.get(&"best_run_warning") as String, "no best run")
	await _run_line(_nothing)
	assert_eq(finished.size(), 1, "the first run finished")
	assert_eq(replaced, finished, "the first finish is the best run")
	assert_eq(passed.size(), 5, "five checkpoints: %s" % [passed])
	for entry in passed:
		assert_true(is_nan(entry[2] as float), "no split without a best run")
	var saved := BestRun.read(BEST, [] as Array[String])
	assert_not_null(saved, "kept in its file")
	assert_almost_eq(saved.time, finished[0], 1e-9)
	var frames := saved.replay.frame_count()
	assert_almost_eq(float(frames), (saved.time - saved.start_time) * 60.0 + 1.0, 1.01)
	assert_eq(saved.splits.size(), 5)
	# The next attempt races the ghost: same input, same line.
	course.call(&"place_on_run_start")
	passed.clear()
	await step_physics(1)
	assert_true(_ghost().visible, "the ghost waits on the start")
	await _run_line(_check_clock)
	print(
		(
			"ghost: %d frames checked, clock gap %.4f s, body gap max %.3f m"
			% [clock_checks, clock_gap, ghost_gaps.max()]
		)
	)
	assert_gt(clock_checks, frames - 10, "checked over the whole best run")
	assert_lte(clock_gap, FRAME + 1e-6, "within one frame of the run timer")
	assert_lt(ghost_gaps.max(), 0.05, "the same input: the ghost runs the line with the player")
	assert_eq(passed.size(), 5, "five splits")
	for entry in passed:
		assert_false(is_nan(entry[2] as float), "a split at checkpoint %d" % entry[0])
	var shown := (course.get(&"split_label") as Label).text
	assert_true(shown.contains("Finish"), "the HUD's split at the finish: %s" % shown)
	assert_no_engine_errors()


func test_beating_the_best_replaces_it() -> void:
	_write_best(30.0)
	_course()
	assert_not_null(_best(), "the file's best run is loaded")
	assert_eq(_ghost().replay.frame_count(), 1800)
	await _short_run(WALK_OFF)
	assert_eq(finished.size(), 1)
	assert_lt(finished[0], 30.0)
	assert_eq(replaced, finished, "replaced")
	var saved := BestRun.read(BEST, [] as Array[String])
	assert_almost_eq(saved.time, finished[0], 1e-9, "the file holds the new best")
	assert_lt(saved.replay.frame_count(), 100)
	assert_eq(_ghost().replay, _best().replay, "the ghost races the new best next")
	assert_string_contains((course.get(&"split_label") as Label).text, "ahead")
	assert_no_engine_errors()


func test_a_slower_run_keeps_the_best() -> void:
	_write_best(0.05)
	_course()
	await _short_run(WALK_OFF)
	assert_eq(finished.size(), 1, "finished, slower than 0.05 s")
	assert_gt(finished[0], 0.05)
	assert_eq(replaced.size(), 0, "not replaced")
	var saved := BestRun.read(BEST, [] as Array[String])
	assert_almost_eq(saved.time, 0.05, 1e-9, "the file keeps the best")
	assert_eq(saved.replay.frame_count(), 3)
	assert_string_contains((course.get(&"split_label") as Label).text, "behind")


func test_a_damaged_best_run_file_gives_no_ghost_and_a_warning() -> void:
	var file := FileAccess.open(BEST, FileAccess.WRITE)
	file.store_string("ULTRAVRP and then nothing a replay holds")
	file.close()
	_course()
	await step_physics(5)
	assert_null(_best(), "no best run")
	assert_false(_ghost().visible, "no ghost")
	assert_string_contains(course.get(&"best_run_warning") as String, "damaged")
	assert_no_engine_errors()
	# Control: the same course with a sound file shows the ghost.
	_write_best(2.0)
	assert_true(course.call(&"load_best_run") as bool)
	await step_physics(1)
	assert_true(_ghost().visible, "a sound file gives a ghost")
	assert_eq(course.get(&"best_run_warning"), "")


func test_a_replay_that_is_not_a_best_run_or_is_cut_short_is_refused() -> void:
	var other := UltraReplay.new()
	var frame := UltraReplayFrame.new()
	frame.has_model = true
	other.push_frame(frame)
	UltraReplayFile.save(other, BEST)
	var problem: Array[String] = []
	assert_null(BestRun.read(BEST, problem))
	assert_string_contains(problem[0], "not a best-run replay")
	_write_best(1.0)
	var bytes := FileAccess.get_file_as_bytes(BEST)
	var cut := FileAccess.open(BEST, FileAccess.WRITE)
	cut.store_buffer(bytes.slice(0, bytes.size() / 2))
	cut.close()
	assert_null(BestRun.read(BEST, problem))
	assert_string_contains(problem[0], "damaged")
	_remove_best()
	assert_null(BestRun.read(BEST, problem))
	assert_string_contains(problem[0], "no best run")
	assert_no_engine_errors()


func test_the_ghost_key_hides_and_shows_the_ghost() -> void:
	_write_best(3.0)
	_course()
	await step_physics(2)
	assert_true(_ghost().visible)
	await tap(&"toggle_ghost")
	assert_false(_ghost().visible, "G hides it")
	await tap(&"toggle_ghost")
	assert_true(_ghost().visible, "G shows it again")


func test_the_ghost_is_posed_as_the_best_run_at_the_run_time() -> void:
	var best := _write_best(3.0)
	_course()
	await hold_for(UltraInputActions.MOVE_FORWARD, WALK_OFF)
	var ghost := _ghost()
	var run_time: float = course.get(&"run_time")
	assert_gt(run_time, 0.2, "the run is on")
	var index := ghost.playback.current_frame
	assert_almost_eq(ghost.time_of_frame(index), run_time, FRAME + 1e-6)
	var recorded := best.replay.get_frame(index).model_transform.origin
	assert_vector3_near(ghost.player.skeleton.global_position, recorded, 1e-4)
	assert_eq(ghost.player.skeleton.get_bone_pose(3), best.replay.get_frame(index).bone_poses[3])


func test_splits_read_ahead_or_behind() -> void:
	assert_eq(BestRun.split_text(-0.421), "−0.42 s ahead")
	assert_eq(BestRun.split_text(0.31), "+0.31 s behind")
	assert_eq(BestRun.split_text(0.002), "even")
	assert_eq(BestRun.split_text(NAN), "")
	var best := BestRun.new()
	best.splits = PackedFloat64Array([5.0, NAN])
	assert_almost_eq(best.split_at(0, 4.5), -0.5, 1e-9)
	assert_true(is_nan(best.split_at(1, 9.0)), "the best run missed that checkpoint")
	assert_true(is_nan(best.split_at(7, 9.0)))
	best.time = 10.0
	assert_true(best.beaten_by(9.9))
	assert_false(best.beaten_by(10.0))
	assert_false(best.beaten_by(NAN))
