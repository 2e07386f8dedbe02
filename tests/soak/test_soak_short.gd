extends ProjectTest
## The short soak of `make test`: 36 s of seeded random play on the course ([CourseSoak]; `make
## soak` plays ten minutes). No engine or script error, no NaN in the body or a bone, never below
## the kill plane for more than a moment, the node count constant, the static memory flat once
## the replay's 30-s ring buffer is full; the climbing section visited (a ledge caught); and the
## same seed plays the same run.

## Game seconds of the short soak (the ring buffer is full after 30).
const SECONDS := 36
## How much the static memory may change from 30 s (the buffer just full) to the end, MB.
const MEMORY_SLACK_MB := 0.5


func test_thirty_six_seconds_of_random_play_stay_clean_and_flat() -> void:
	var soak := CourseSoak.new(11, SECONDS * 60)
	soak.sample_seconds = 6.0
	add_node(soak)
	await soak.finished
	await step_physics(1)  # Let the soak finish emitting before anything of it is freed.
	var report := soak.report()
	print("\n".join(report))
	assert_eq(soak.error_count, 0, "errors: %s" % [soak.error_messages])
	assert_eq(soak.nan_frames, 0, "NaN frames (first %d)" % soak.first_nan_frame)
	assert_lt(soak.longest_below, CourseSoak.MOMENT_FRAMES + 1, "frames below the kill plane")
	# The second sample is the first after start-up: the first may still count nodes a runner
	# frees from an earlier test (GUT runs every suite in one process).
	var first: Dictionary = soak.samples[1] if soak.samples.size() > 1 else soak.samples.front()
	var full := soak.sample_at(30.0)
	var last: Dictionary = soak.samples.back()
	assert_eq(last["nodes"], first["nodes"], "node count")
	var change := absf((last["static_mb"] as float) - (full["static_mb"] as float))
	assert_lt(change, MEMORY_SLACK_MB, "static memory change after the buffer is full, MB")
	assert_gt(soak.visited.size(), 5, "random play gets around: %s" % [soak.visited])
	assert_true(soak.visited.has("CatchingLedge"), "a ledge caught: %s" % [soak.visited])
	assert_no_engine_errors()


func test_the_same_seed_plays_the_same_run() -> void:
	var runs: Array[int] = []
	for seed_value: int in [5, 5, 6]:
		var soak := CourseSoak.new(seed_value, 360)
		add_node(soak)
		await soak.finished
		runs.append(soak.run_hash)
		soak.get_parent().remove_child(soak)
		soak.queue_free()
		await step_physics(1)
	assert_eq(runs[0], runs[1], "seed 5 twice")
	assert_ne(runs[0], runs[2], "seed 6 plays another run")
