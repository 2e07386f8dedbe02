extends PlayerStatesTest
## The playable course for about a minute: its scripted tour, then a scripted wander (runs,
## jumps, crouches, turns), with no engine error and no NaN in the body, the channels or a bone.
## [br]Each run lasts [constant FRAMES] frames (60 s of game time; the runner's per-test
## timeout, which counts game time, is 120 s) or, for the tour, as long as its steps (about 74 s
## with the parkour line's climbing section; then it does not wander); a second run wanders from
## the rubble.

const COURSE := "res://scenes/levels/course.tscn"
const FRAMES := 3600

var _bad_bones := 0
var _frames := 0


func before_each() -> void:
	super()
	_bad_bones = 0
	_frames = 0


func test_a_minute_of_the_course_tour_has_no_error_and_no_nan() -> void:
	var course := _course("Drop3")
	var steps: Array = course.call(&"tour_steps")
	for step: Dictionary in steps:
		if step.has("wait"):
			await _run([], step["wait"] as int)
		if step.has("hold"):
			await _run(step["hold"] as Array, step.get("frames", 1) as int)
	await _wander(4)
	for expected: String in ["Falling", "LandingContact", "Moving", "Grinding", "Crouching"]:
		assert_has(states, expected)


func test_a_minute_of_wandering_over_the_rubble_has_no_error_and_no_nan() -> void:
	_course("Rubble")
	await _wander(11)
	assert_has(states, "Moving")


func _course(spawn: String) -> Node3D:
	var packed := load(COURSE) as PackedScene
	var course := packed.instantiate() as Node3D
	course.set(&"start_spawn", spawn)
	course.set(&"best_run_path", "")  # no best-run file read or written by a test
	player = course.get_node("Player") as ParkourPlayer
	player.player_model.skeleton.skeleton_updated.connect(_check_bones)
	add_node(course)
	return course


func _wander(seed_value: int) -> void:
	var random := RandomNumberGenerator.new()
	random.seed = seed_value
	var moves: Array[Array] = [
		["move_forward"],
		["move_forward", "run"],
		["move_forward", "run", "look_left"],
		["move_forward", "look_right"],
		["move_forward", "jump"],
		["crouch"],
		["move_back"],
		["move_left"],
		[],
	]
	while _frames < FRAMES:
		var frames := mini(random.randi_range(10, 90), FRAMES - _frames)
		await _run(moves[random.randi_range(0, moves.size() - 1)], frames)
	assert_eq(_bad_bones, 0, "no bone ever got a non-finite pose")
	assert_gt(states.size(), 8, "the run went through many states: %s" % [states])
	assert_no_engine_errors()


func _run(actions: Array, frames: int) -> void:
	release_all()
	for action: Variant in actions:
		hold(StringName(str(action)))
	for i in frames:
		await step_physics(1)
		_frames += 1
		if not player.global_position.is_finite() or not player.velocity.is_finite():
			assert_true(false, "non-finite body at frame %d" % _frames)
			return
	assert_all_finite("frame %d" % _frames)


func _check_bones() -> void:
	var skeleton := player.player_model.skeleton
	for bone in skeleton.get_bone_count():
		var pose := skeleton.get_bone_global_pose(bone)
		if not pose.is_finite():
			_bad_bones += 1
