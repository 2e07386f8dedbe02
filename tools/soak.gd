extends SceneTree
## `make soak`: the course played with seeded random input ([CourseSoak]) for ten minutes of game
## time, then its figures and a verdict; exit code 1 when a check fails.
##
## [codeblock]
## tools/godot.sh --fixed --headless --path . --script res://tools/soak.gd -- --seed=1 --minutes=10
## [/codeblock]
## [code]--sample=s[/code]: seconds of game time between two samples (default 60);
## [code]--capacity=n[/code]: the replay recorder keeps n frames (0: recording off), to tell its
## memory from the rest's.
## Checks: no engine or script error, no NaN in the body or any bone, never below the kill plane
## for more than a moment, the node count constant and the static memory within
## [constant MEMORY_SLACK_MB] after the first minute, every state of the player visited.

## How much the static memory may grow after the first minute, MB.
const MEMORY_SLACK_MB := 1.0


func _init() -> void:
	_run.call_deferred()


func _run() -> void:
	# Played with the scenes' own settings, not the options this machine saved.
	ProjectSettings.set_setting(UltraSettings.FILE_SETTING, "")
	var options := {}
	for argument in OS.get_cmdline_user_args():
		var parts := argument.trim_prefix("--").split("=", true, 1)
		options[parts[0]] = parts[1] if parts.size() > 1 else "true"
	var minutes := str(options.get("minutes", "10")).to_float()
	var soak := CourseSoak.new(
		str(options.get("seed", "1")).to_int(),
		roundi(minutes * 60.0 * Engine.physics_ticks_per_second)
	)
	soak.sample_seconds = str(options.get("sample", "60")).to_float()
	soak.verbose = true
	if options.has("capacity"):
		soak.recorder_capacity = str(options["capacity"]).to_int()
	var started := Time.get_ticks_msec()
	root.add_child(soak)
	await soak.finished
	for line in soak.report():
		print(line)
	var failures := CourseSoakChecks.failures(soak, MEMORY_SLACK_MB, true)
	print(
		(
			"soak: %d s of game time in %.0f s of wall time"
			% [roundi(minutes * 60.0), (Time.get_ticks_msec() - started) / 1000.0]
		)
	)
	for failure in failures:
		print("soak: FAILED: " + failure)
	print("soak: %s" % ("passed" if failures.is_empty() else "%d checks failed" % failures.size()))
	soak.queue_free()
	await process_frame
	quit(0 if failures.is_empty() else 1)
