class_name CourseSoakChecks
extends RefCounted
## The checks of a finished [CourseSoak], shared by `make soak` and the short soak test.


## What failed in [param soak] (empty: everything passed). Memory and nodes are compared from the
## first minute on (the replay's ring buffer fills in its first 30 s) by at most [param slack_mb];
## [param every_state] also asks for every state of the player visited.
static func failures(soak: CourseSoak, slack_mb: float, every_state: bool) -> PackedStringArray:
	var failed := PackedStringArray()
	if soak.error_count > 0:
		failed.append("%d engine or script errors: %s" % [soak.error_count, soak.error_messages])
	if soak.nan_frames > 0:
		failed.append("NaN on %d frames (first %d)" % [soak.nan_frames, soak.first_nan_frame])
	if soak.longest_below > CourseSoak.MOMENT_FRAMES:
		failed.append("%d frames in a row below the kill plane" % soak.longest_below)
	var after_a_minute := soak.sample_at(60.0)
	var last: Dictionary = soak.samples.back()
	if last["frame"] > after_a_minute["frame"]:
		if last["nodes"] != after_a_minute["nodes"]:
			failed.append("node count %d → %d" % [after_a_minute["nodes"], last["nodes"]])
		var grown: float = last["static_mb"] - after_a_minute["static_mb"]
		if grown > slack_mb:
			failed.append(
				(
					"static memory grew %.2f MB (%.2f → %.2f) after the first minute"
					% [grown, after_a_minute["static_mb"], last["static_mb"]]
				)
			)
	if every_state and not soak.unvisited().is_empty():
		failed.append("states never visited: %s" % ", ".join(soak.unvisited()))
	return failed
