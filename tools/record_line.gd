extends SceneTree
## Records the course's parkour line (its scripted run from the start marker) into a replay that
## can be re-run ([code]make rerun REPLAY=<path>[/code]): [code]-- <path> [frames][/code]
## (default [code]user://line.uvreplay[/code], the whole line). Prints the path and the frames.

const COURSE := "res://scenes/levels/course.tscn"
const START_CHANGE := 'res://scenes/levels/course.tscn:.:start_spawn="RunStart"'


func _init() -> void:
	_run.call_deferred()


func _run() -> void:
	var arguments := OS.get_cmdline_user_args()
	var path := arguments[0] if not arguments.is_empty() else "user://line.uvreplay"
	var limit := arguments[1].to_int() if arguments.size() > 1 else -1
	var course := (load(COURSE) as PackedScene).instantiate()
	course.set(&"start_spawn", "RunStart")
	var player := course.get(&"player") as Node
	var recorder := UltraReplayRecorder.find_below(course, player)
	recorder.rerun_changes = PackedStringArray([START_CHANGE])
	root.add_child(course)
	var frames := 0
	for step: Dictionary in course.call(&"parkour_run_steps"):
		var held: Array = step.get("hold", [])
		var count: int = step.get("wait", step.get("frames", 0))
		for action in InputMap.get_actions():
			if not String(action).begins_with("ui_"):
				if held.has(String(action)):
					Input.action_press(action)
				else:
					Input.action_release(action)
		for i in count:
			await physics_frame
			frames += 1
			if limit > 0 and frames >= limit:
				break
		await process_frame
		if limit > 0 and frames >= limit:
			break
	print(recorder.save_replay(path), " ", frames, " ", recorder.rerun_unavailable)
	quit()
