extends SceneTree
## Runs a scene's scripted tour (its root's [code]tour_steps()[/code]) and saves screenshots.
##
## [codeblock]
## tools/godot.sh --gfx --fixed --path . --rendering-driver opengl3 --script res://tools/tour.gd \
##     -- --scene=res://tutorials/01_state_machine/state_machine_tutorial.tscn --out=out --pictures
## [/codeblock]
## [code]--scene[/code] defaults to the project's main scene, [code]--out[/code] to
## [code]out[/code]. Every [code]shot[/code] step saves [code]<out>/<scene>_<shot>.png[/code];
## with [code]--pictures[/code] a step's [code]picture[/code] path (a README image) is written too,
## as JPEG, at most [constant PICTURE_WIDTH] pixels wide.
## [br]Steps: [code]{"wait": frames}[/code] (nothing held),
## [code]{"hold": [actions], "frames": n}[/code] (exactly these actions held for n frames: one
## held by two steps in a row stays pressed, a new one is seen as just pressed in its first
## frame; [code]"press"[/code] is the same with one action), [code]{"look": Vector2(pixels)}[/code]
## (mouse motion), [code]{"call": method}[/code] (calls the scene root's method, for a step a
## player would do with the mouse) and [code]{"shot": name}[/code].
## [br]Only the frames a picture needs are drawn: physics and scripts run every frame, but the
## render loop is off ([member RenderingServer.render_loop_enabled]) except for each shot's own
## frame (and [constant DRAWN_BEFORE_SHOT] frames before it). A software renderer takes ~140 ms
## a frame or more; a tour of thousands of frames then takes a minute, not half an hour, and the
## pictures are the same: checked byte for byte against a run that drew every frame.
## [code]--draw-every-frame[/code] draws them all, as a reference to compare the pictures with
## ([code]--drawn-before-shot=n[/code] sets how many frames before a shot are drawn;
## [code]--steps=n[/code] runs only the first n steps).
## [br]Progress goes to the output while it runs: a line per picture and one every
## [constant PROGRESS_SECONDS] s of wall time.
## [br]With [code]--replay=<path>[/code] the tour is also recorded (the scene's own
## [UltraReplayRecorder], or one added to its first entity) and saved there: a demo replay.

const UltraEntity := preload("res://addons/ultraversal/state_machine/ultra_entity.gd")

## Width of the README pictures, in pixels (height keeps the aspect).
const PICTURE_WIDTH := 960
## JPEG quality of the README pictures.
const PICTURE_QUALITY := 0.82
## How many frames before a shot are drawn too: none is needed (a picture drawn after hundreds
## of undrawn frames is byte for byte the one drawn after every frame), more can be asked for.
const DRAWN_BEFORE_SHOT := 0
## Wall-time seconds between two progress lines (besides the one per picture).
const PROGRESS_SECONDS := 5.0

var _options: Dictionary = {}
var _held: Array[StringName] = []
## Physics frames run since the tour started.
var _frame := 0
## The tour's frame of every shot, in order (see [method shot_frames]).
var _shot_at: PackedInt32Array = []
var _draw_all := false
var _drawn_before_shot := DRAWN_BEFORE_SHOT
var _started_msec := 0
var _last_progress_msec := 0
var _step_label := ""
var _saved := 0


func _init() -> void:
	for argument in OS.get_cmdline_user_args():
		var parts := argument.trim_prefix("--").split("=", true, 1)
		_options[parts[0]] = parts[1] if parts.size() > 1 else "true"
	_run.call_deferred()


func _run() -> void:
	var scene_path := str(
		_options.get("scene", ProjectSettings.get_setting("application/run/main_scene", ""))
	)
	var out_dir := str(_options.get("out", "out"))
	var packed := load(scene_path) as PackedScene
	if packed == null:
		printerr("tour: cannot load scene '%s'" % scene_path)
		quit(1)
		return
	# The pictures show the scenes' own settings, not the options this machine saved.
	ProjectSettings.set_setting(UltraSettings.FILE_SETTING, "")
	var scene := packed.instantiate()
	root.add_child(scene)
	current_scene = scene
	if not scene.has_method("tour_steps"):
		printerr("tour: %s has no tour_steps(); nothing to do" % scene_path)
		quit(1)
		return
	DirAccess.make_dir_recursive_absolute(ProjectSettings.globalize_path(out_dir))
	var recorder: UltraReplayRecorder = _recorder_for(scene) if _options.has("replay") else null
	var steps: Array = scene.call("tour_steps")
	if _options.has("steps"):
		steps = steps.slice(0, str(_options["steps"]).to_int())
	_draw_all = _options.has("draw-every-frame")
	_drawn_before_shot = str(_options.get("drawn-before-shot", DRAWN_BEFORE_SHOT)).to_int()
	_shot_at = shot_frames(steps)
	_started_msec = Time.get_ticks_msec()
	_last_progress_msec = _started_msec
	print(
		(
			"tour: %s: %d steps, %d frames, %d pictures (%s)"
			% [
				scene_path,
				steps.size(),
				total_frames(steps),
				_shot_at.size(),
				"every frame drawn" if _draw_all else "drawing only the frames before a picture"
			]
		)
	)
	physics_frame.connect(_on_physics_frame)
	_update_drawing()
	var index := 0
	for step: Dictionary in steps:
		index += 1
		_step_label = "step %d/%d" % [index, steps.size()]
		if step.has("wait"):
			_set_held([])
			await _frames(step["wait"] as int)
		if step.has("hold") or step.has("press"):
			var held: Variant = step.get("hold", step.get("press"))
			_set_held(held as Array if held is Array else [held])
			await _frames(step.get("frames", 1) as int)
		if step.has("call"):
			scene.call(str(step["call"]))
			await process_frame
		if step.has("look"):
			var motion := InputEventMouseMotion.new()
			motion.relative = step["look"] as Vector2
			Input.parse_input_event(motion)
		if step.has("shot"):
			await _shot(scene_path, out_dir, step)
		_progress(false)
	physics_frame.disconnect(_on_physics_frame)
	RenderingServer.render_loop_enabled = true
	print(
		(
			"tour: %s ran %d steps (%d frames) in %.1f s, saved %d screenshots to %s"
			% [
				scene_path,
				steps.size(),
				_frame,
				(Time.get_ticks_msec() - _started_msec) / 1000.0,
				_saved,
				out_dir
			]
		)
	)
	if recorder != null:
		var saved := recorder.save_replay(str(_options["replay"]))
		print("tour: replay of %d frames saved to %s" % [recorder.replay.frame_count(), saved])
		if saved.is_empty():
			quit(1)
			return
	quit(0)


## How many physics frames [param step] runs ([code]call[/code] waits one frame).
static func frames_of(step: Dictionary) -> int:
	var count := 0
	if step.has("wait"):
		count += maxi(step["wait"] as int, 0)
	if step.has("hold") or step.has("press"):
		count += maxi(step.get("frames", 1) as int, 0)
	if step.has("call"):
		count += 1
	return count


## The tour frame (physics frames run before it) at which each shot of [param steps] is taken.
static func shot_frames(steps: Array) -> PackedInt32Array:
	var at: PackedInt32Array = []
	var frame := 0
	for step: Dictionary in steps:
		frame += frames_of(step)
		if step.has("shot"):
			at.append(frame)
	return at


## How many physics frames the whole tour [param steps] runs.
static func total_frames(steps: Array) -> int:
	var total := 0
	for step: Dictionary in steps:
		total += frames_of(step)
	return total


## The scene's recorder, or a new unbounded one on its first entity.
func _recorder_for(scene: Node) -> UltraReplayRecorder:
	var found := scene.find_children("*", "UltraReplayRecorder", true, false)
	if not found.is_empty():
		var own := found[0] as UltraReplayRecorder
		own.capacity = 0
		return own
	var entities := get_nodes_in_group(UltraEntity.GROUP)
	if entities.is_empty() or not entities[0] is Node3D:
		printerr("tour: no entity to record")
		return null
	var recorder := UltraReplayRecorder.new()
	recorder.entity = entities[0] as Node3D
	var skeletons := recorder.entity.find_children("*", "Skeleton3D", true, false)
	recorder.skeleton = skeletons[0] as Skeleton3D if not skeletons.is_empty() else null
	recorder.capacity = 0
	scene.add_child(recorder)
	return recorder


## Waits until [param count] more physics frames have fully run.
func _frames(count: int) -> void:
	for i in count:
		await physics_frame
	await process_frame


## Counts the tour's frames and turns drawing on for the frames before the next shot.
func _on_physics_frame() -> void:
	_frame += 1
	_update_drawing()
	_progress(false)


## Draws this frame when it is one a picture needs (or every frame with
## [code]--draw-every-frame[/code]); a shot itself turns drawing on for its frame.
func _update_drawing() -> void:
	var drawn := _draw_all
	for at in _shot_at:
		if _frame <= at and _frame >= at - _drawn_before_shot:
			drawn = true
			break
	if RenderingServer.render_loop_enabled != drawn:
		RenderingServer.render_loop_enabled = drawn


## Prints where the tour is, at most every [constant PROGRESS_SECONDS] s unless [param now].
func _progress(now: bool) -> void:
	var msec := Time.get_ticks_msec()
	if not now and msec - _last_progress_msec < PROGRESS_SECONDS * 1000.0:
		return
	_last_progress_msec = msec
	print(
		(
			"tour: %s, frame %d, %d pictures saved, %.1f s"
			% [_step_label, _frame, _saved, (msec - _started_msec) / 1000.0]
		)
	)


func _set_held(actions: Array) -> void:
	var wanted: Array[StringName] = []
	for action: Variant in actions:
		wanted.append(StringName(str(action)))
	for action in _held:
		if not wanted.has(action):
			Input.action_release(action)
	for action in wanted:
		if not _held.has(action):
			Input.action_press(action)
	_held = wanted


func _shot(scene_path: String, out_dir: String, step: Dictionary) -> void:
	if DisplayServer.get_name() == "headless":
		return  # Nothing is drawn headless (and frame_post_draw never comes): no picture.
	RenderingServer.render_loop_enabled = true
	await RenderingServer.frame_post_draw
	_update_drawing()
	var image := root.get_texture().get_image()
	if image == null or image.is_empty():
		printerr("tour: no image to save (is a display or --gfx missing?)")
		return
	var file := "%s_%s.png" % [scene_path.get_file().get_basename(), step["shot"]]
	image.save_png(out_dir.path_join(file))
	_saved += 1
	print("tour: %s, frame %d: %s (%d saved)" % [_step_label, _frame, file, _saved])
	if _options.has("pictures") and step.has("picture"):
		var picture := image.duplicate() as Image
		if picture.get_width() > PICTURE_WIDTH:
			var height := roundi(picture.get_height() * float(PICTURE_WIDTH) / picture.get_width())
			picture.resize(PICTURE_WIDTH, height, Image.INTERPOLATE_LANCZOS)
		var path := str(step["picture"])
		DirAccess.make_dir_recursive_absolute(ProjectSettings.globalize_path(path.get_base_dir()))
		var error := picture.save_jpg(path, PICTURE_QUALITY)
		print("tour: picture %s (%s)" % [path, error_string(error)])
