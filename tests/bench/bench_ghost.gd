extends SceneTree
## Benchmark of the course's ghost: what racing a best run's ghost adds to a player's frame.
##
## Prints [code]BENCH <name> <value> <unit>[/code] lines:
## [br]- [code]player_frame[/code]: one full player frame, microseconds, measured as
## [code]bench_player.gd[/code] does (a crowd of [constant CROWD] running players, minus the
## same level without them, over the crowd).
## [br]- [code]ghost_frame[/code]: what one ghost adds to a frame, microseconds: an
## [UltraReplayGhost] (the mannequin with its meshes, translucent) posed every physics frame
## from a model-only replay at the run time, as the course does — the frame time of
## [constant CROWD] ghosts posed every frame minus that of the same ghosts left still, over the
## crowd.
## [br]- [code]player_frame_with_ghost[/code]: [code]player_frame[/code] +
## [code]ghost_frame[/code], a player racing its ghost.
## [br]- [code]ghost_share_of_player_frame[/code]: [code]ghost_frame[/code] in percent of
## [code]player_frame[/code] (the goal: at most 15 %).
## [br]The ghosts' replay is 3 s of a real player's run (its pose every frame). Each figure is
## the best of [constant ROUNDS] rounds, all in the same run (the ghost measured on its own: a
## difference of two crowds of players is too noisy on a shared machine). Run:
## [code]make bench[/code].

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
	var ghost_cost := INF
	for round in ROUNDS:
		var empty := await _frame_usec(0)
		alone = minf(alone, maxf(await _frame_usec(CROWD) - empty, 0.0) / CROWD)
		ghost_cost = minf(ghost_cost, await _ghost_usec(best_run))
	print("BENCH player_frame %.1f us" % alone)
	print("BENCH ghost_frame %.1f us" % ghost_cost)
	print("BENCH player_frame_with_ghost %.1f us" % (alone + ghost_cost))
	print("BENCH ghost_share_of_player_frame %.1f %%" % (ghost_cost / maxf(alone, 0.01) * 100.0))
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


## The mean frame time, microseconds, of a level with [param count] running players.
func _frame_usec(count: int) -> float:
	var level := Node3D.new()
	root.add_child(level)
	CourseGeometry.flat_floor(level, Vector2(400.0, 400.0))
	for i in count:
		level.add_child(BenchPlayer.simulated_player(i, count))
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


## What one ghost of [param ghost_run] posed every physics frame adds to a frame, microseconds:
## [constant CROWD] ghosts, the frame time while a [GhostRace] poses them minus the frame time
## while they stand still, over the crowd.
func _ghost_usec(ghost_run: UltraReplay) -> float:
	var level := Node3D.new()
	root.add_child(level)
	var race := GhostRace.new()
	for i in CROWD:
		var ghost := UltraReplayGhost.new()
		ghost.model_scene = MANNEQUIN
		ghost.position = Vector3((i - CROWD * 0.5) * 3.0, 0.0, 150.0)
		level.add_child(ghost)
		ghost.replay = ghost_run
		race.ghosts.append(ghost)
	for i in WARMUP_FRAMES:
		await physics_frame
	var start := Time.get_ticks_usec()
	for i in FRAMES:
		await process_frame
	var still := float(Time.get_ticks_usec() - start) / FRAMES
	level.add_child(race)
	for i in WARMUP_FRAMES:
		await physics_frame
	start = Time.get_ticks_usec()
	for i in FRAMES:
		await process_frame
	var posed := float(Time.get_ticks_usec() - start) / FRAMES
	root.remove_child(level)
	level.free()
	return maxf(posed - still, 0.0) / CROWD
