extends SceneTree
## Re-run benchmark: 30 s of the course's parkour line recorded, then re-run headless through
## the real player (UltraRerun, as `make rerun` does); prints its time and its speed against real
## time. Run with `make bench`.

const UltraReplay := preload("res://addons/ultraversal/replay/ultra_replay.gd")
const UltraRerun := preload("res://addons/ultraversal/replay/ultra_rerun.gd")
const UltraRerunTrack := preload("res://addons/ultraversal/replay/ultra_rerun_track.gd")
const COURSE := "res://scenes/levels/course.tscn"
const ON_THE_LINE := 'res://scenes/levels/course.tscn:.:start_spawn="RunStart"'
const SECONDS := 30


func _init() -> void:
	_run.call_deferred()


func _run() -> void:
	var replay: UltraReplay = await _record(SECONDS * 60)
	if replay == null or replay.rerun == null:
		print("# the recording cannot be re-run")
		quit(1)
		return
	var t0 := Time.get_ticks_usec()
	var cpu0 := _cpu_seconds()
	var result: UltraRerun.Result = await UltraRerun.run(self, replay)
	var seconds := float(Time.get_ticks_usec() - t0) / 1e6
	var cpu := _cpu_seconds() - cpu0
	if not result.error.is_empty():
		print("# re-run refused: " + result.error)
		quit(1)
		return
	var played := result.frames / replay.frame_rate
	print("BENCH rerun_30s %.2f s" % seconds)
	print("BENCH rerun_30s_faster_than_real_time %.1f x" % (played / seconds))
	if cpu0 >= 0.0:
		# On a machine shared with other work the wall time waits for the CPU; this is the
		# process's own CPU time for the same re-run (Linux: /proc/self/stat).
		print("BENCH rerun_30s_cpu %.2f s" % cpu)
	print("# %s" % result.line())
	_bench_track()
	quit(0)


## What keeping the re-run track adds to a recorded frame: the held mask and one push.
func _bench_track() -> void:
	var track := UltraRerunTrack.new()
	track.set_actions(PackedStringArray(["move_forward", "run", "jump", "crouch", "slide"]))
	var held: Array = ["move_forward", "run"]
	var frames := 36000
	var t0 := Time.get_ticks_usec()
	for i in frames:
		track.push(track.mask_of(held), Vector2.ZERO, Vector3(i, 0, 0), Vector3.ONE, "Moving")
	print("BENCH rerun_track_push_per_frame %.2f us" % (float(Time.get_ticks_usec() - t0) / frames))


## This process's CPU time (user + system) in seconds, or −1 where /proc is missing.
static func _cpu_seconds() -> float:
	var file := FileAccess.open("/proc/self/stat", FileAccess.READ)
	if file == null:
		return -1.0
	var stat := file.get_line()
	if stat.is_empty():
		return -1.0
	# The fields after the command name (in parentheses, which may hold spaces).
	var fields := stat.substr(stat.rfind(")") + 2).split(" ")
	if fields.size() < 13:
		return -1.0
	return (fields[11].to_float() + fields[12].to_float()) / 100.0


## Records [param frames] of the line (its scripted input) with the course's own recorder.
func _record(frames: int) -> UltraReplay:
	var course := (load(COURSE) as PackedScene).instantiate()
	course.set(&"start_spawn", "RunStart")
	var player := course.get(&"player") as Node
	var recorder := UltraReplayRecorder.find_below(course, player)
	recorder.rerun_changes = PackedStringArray([ON_THE_LINE])
	root.add_child(course)
	var played := 0
	for step: Dictionary in course.call(&"parkour_run_steps"):
		var held: Array = step.get("hold", [])
		for action in InputMap.get_actions():
			if String(action).begins_with("ui_"):
				continue
			if held.has(String(action)):
				Input.action_press(action)
			else:
				Input.action_release(action)
		var count := mini(step.get("wait", step.get("frames", 0)) as int, frames - played)
		for i in count:
			await physics_frame
		# The next step's input between two frames, as a player's keys come.
		await process_frame
		played += count
		if played >= frames:
			break
	for action in InputMap.get_actions():
		Input.action_release(action)
	var replay := recorder.replay.snapshot()
	var track := recorder.get_rerun_track()
	replay.rerun = track.duplicate_track() if track != null else null
	root.remove_child(course)
	course.free()
	return replay
