extends SceneTree
## Benchmark of the course's ghost: what racing a best run's ghost adds to a player's frame.
##
## Prints [code]BENCH <name> <value> <unit>[/code] lines:
## [br]- [code]player_frame[/code]: one full player frame, microseconds, measured as
## [code]bench_player.gd[/code] does (a crowd of [constant CROWD] running players, minus the
## same level without them, over the crowd).
## [br]- [code]player_frame_with_ghost[/code]: the same crowd, each player racing its own ghost:
## an [UltraReplayGhost] (the mannequin with its meshes, translucent) posed every physics frame
## from a model-only replay at the run time, as the course does.
## [br]- [code]ghost_share_of_player_frame[/code]: what the ghost adds, in percent of
## [code]player_frame[/code] (the goal: at most 15 %).
## [br]The ghosts' replay is 3 s of a real player's run (its pose every frame). Each figure is
## the best of [constant ROUNDS] rounds, both in the same run. Run: [code]make bench[/code].

const BenchPlayer := preload("res://tests/bench/bench_player.gd")
const BestRun := preload("res://scenes/levels/best_run.gd")
const UltraReplay := preload("res://addons/ultraversal/replay/ultra_replay.gd")
const UltraReplayFrame := preload("res://addons/ultraversal/replay/ultra_replay_frame.gd")
const MANNEQUIN := preload("res://scenes/mannequin/mannequin.tscn")
const CROWD := 24
const FRAMES := 120
const WARMUP_FRAMES := 20
const ROUNDS := 9
const GHOST_SECONDS := 3.0


## Poses every ghost at the level's run time, each physics frame (the course's part of it).
class GhostRace:
	extends Node

	var ghosts: Array[UltraReplayGhost] = []
	var run_time := 0.0

	func _physics_process(delta: float) -> void:
		run_time += delta
		for ghost in ghosts:
			ghost.show_time(run_time)


func _initialize() -> void:
	_run.call_deferred()


func _run() -> void:
	print("# Godot %s, %s" % [Engine.get_version_info()["string"], OS.get_processor_name()])
	var loadavg := FileAccess.open("/proc/loadavg", FileAccess.READ)
	if loadavg != null:
		# The two figures are differences of frame times: a busy machine makes them noisy.
		print("# load average: %s" % loadavg.get_line().strip_edges())
	UltraInputActions.ensure_registered()
	var best_run := await _record_run()
	print(
		(
			"# the ghosts' run: %d frames, %d bones"
			% [best_run.frame_count(), best_run.bone_names.size()]
		)
	)
	var alone := INF
	var raced := INF
	for round in ROUNDS:
		var empty := await _frame_usec(0, null)
		alone = minf(alone, maxf(await _frame_usec(CROWD, null) - empty, 0.0) / CROWD)
		raced = minf(raced, maxf(await _frame_usec(CROWD, best_run) - empty, 0.0) / CROWD)
	print("BENCH player_frame %.1f us" % alone)
	print("BENCH player_frame_with_ghost %.1f us" % raced)
	print(
		"BENCH ghost_share_of_player_frame %.1f %%" % ((raced - alone) / maxf(alone, 0.01) * 100.0)
	)
	quit()


## [constant GHOST_SECONDS] of one running player's model frames (what a best run holds).
func _record_run() -> UltraReplay:
	var level := Node3D.new()
	root.add_child(level)
	CourseGeometry.flat_floor(level, Vector2(400.0, 400.0))
	var player := BenchPlayer.simulated_player(0, 1)
	level.add_child(player)
	var recorder := player.get_node("ReplayRecorder") as UltraReplayRecorder
	var run := UltraReplay.new()
	run.bone_names = recorder.replay.bone_names
	var keep := func(frame: UltraReplayFrame) -> void: run.push_frame(BestRun.model_frame(frame))
	recorder.frame_recorded.connect(keep)
	Input.action_press(UltraInputActions.MOVE_FORWARD)
	Input.action_press(UltraInputActions.RUN)
	for i in roundi(GHOST_SECONDS * 60.0):
		await physics_frame
	Input.action_release(UltraInputActions.MOVE_FORWARD)
	Input.action_release(UltraInputActions.RUN)
	recorder.frame_recorded.disconnect(keep)
	root.remove_child(level)
	level.free()
	return run


## The mean frame time, microseconds, of a level with [param count] running players, each racing
## a ghost of [param ghost_run] (none when [code]null[/code]).
func _frame_usec(count: int, ghost_run: UltraReplay) -> float:
	var level := Node3D.new()
	root.add_child(level)
	CourseGeometry.flat_floor(level, Vector2(400.0, 400.0))
	var race := GhostRace.new()
	level.add_child(race)
	for i in count:
		level.add_child(BenchPlayer.simulated_player(i, count))
		if ghost_run != null:
			var ghost := UltraReplayGhost.new()
			ghost.model_scene = MANNEQUIN
			ghost.position = Vector3((i - count * 0.5) * 3.0, 0.0, 150.0)
			level.add_child(ghost)
			ghost.replay = ghost_run
			race.ghosts.append(ghost)
	Input.action_press(UltraInputActions.MOVE_FORWARD)
	Input.action_press(UltraInputActions.RUN)
	for i in WARMUP_FRAMES:
		await physics_frame
	var start := Time.get_ticks_usec()
	for i in FRAMES:
		await process_frame
	var elapsed := Time.get_ticks_usec() - start
	Input.action_release(UltraInputActions.MOVE_FORWARD)
	Input.action_release(UltraInputActions.RUN)
	root.remove_child(level)
	level.free()
	return float(elapsed) / FRAMES
