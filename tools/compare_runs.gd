extends SceneTree
## Records two runs of the course line's start for the Replay dock's comparison picture
## (README.md says how it is taken): the line's scripted input with the vault's hand rays
## reaching only [constant SHORT_REACH] m down (the box's top is below their reach: the vault
## onto it is refused), and the same input as the player is (the vault). A development tool,
## not part of the shipped plugin.
## [br]Writes [code]<out>/compare_refused.uvreplay[/code] and
## [code]<out>/compare_vaulted.uvreplay[/code] ([code]-- --out=<folder>[/code], default
## [code]out[/code]).

const COURSE := "res://scenes/levels/course.tscn"
## Steps of the course's parkour line run: the drop, the roll and both vaults.
const STEPS := 12
## How far down the hand rays reach in the refused run, metres (the player's reach 1.45 m).
const SHORT_REACH := 0.5


func _initialize() -> void:
	_run.call_deferred()


func _run() -> void:
	UltraInputActions.ensure_registered()
	var out := "out"
	for argument in OS.get_cmdline_user_args():
		if argument.begins_with("--out="):
			out = argument.trim_prefix("--out=")
	var folder := ProjectSettings.globalize_path(out) if out.begins_with("res://") else out
	if not folder.is_absolute_path():
		folder = ProjectSettings.globalize_path("res://").path_join(out)
	for short: bool in [true, false]:
		var name := "compare_refused" if short else "compare_vaulted"
		var path := folder.path_join(name + ".uvreplay")
		var saved := await _record(short, path)
		print("compare runs: %s %s" % [path, "saved" if saved else "NOT saved"])
	quit()


## Plays the line's start once (the hand rays' reach short when [param short]); saves its
## replay, from the first frame of the input on.
func _record(short: bool, path: String) -> bool:
	var course := (load(COURSE) as PackedScene).instantiate() as Node3D
	course.set(&"start_spawn", "RunStart")
	course.set(&"best_run_path", "")
	var player := course.get_node("Player") as ParkourPlayer
	var vault := player.find_children("*", "ParkourVault", true, false)[0]
	if short:
		for side: StringName in [&"left_hand_rays", &"right_hand_rays"]:
			var rays := vault.get(side) as UltraRayArrayConfig
			var copy := rays.duplicate(true) as UltraRayArrayConfig
			copy.length = SHORT_REACH
			vault.set(side, copy)
	root.add_child(course)
	await physics_frame
	var recorder := player.get_node("ReplayRecorder") as UltraReplayRecorder
	recorder.replay.clear()
	var steps: Array = course.call(&"parkour_run_steps")
	for step: Dictionary in steps.slice(0, STEPS):
		for action in InputMap.get_actions():
			Input.action_release(action)
		for action: Variant in step.get("hold", []):
			Input.action_press(StringName(str(action)))
		for i in step.get("wait", step.get("frames", 0)) as int:
			await physics_frame
	for action in InputMap.get_actions():
		Input.action_release(action)
	var saved := recorder.save_replay(path)
	root.remove_child(course)
	course.free()
	return not saved.is_empty()
