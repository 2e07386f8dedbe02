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
## as JPEG, at most [constant PICTURE_WIDTH] pixels wide; only the shots' frames are drawn then.
## [br]Steps: [code]{"wait": frames}[/code] (nothing held),
## [code]{"hold": [actions], "frames": n}[/code] (exactly these actions held for n frames: one
## held by two steps in a row stays pressed, a new one is seen as just pressed in its first
## frame; [code]"press"[/code] is the same with one action), [code]{"look": Vector2(pixels)}[/code]
## (mouse motion), [code]{"call": method}[/code] (calls the scene root's method, for a step a
## player would do with the mouse) and [code]{"shot": name}[/code].
## [br]With [code]--replay=<path>[/code] the tour is also recorded (the scene's own
## [UltraReplayRecorder], or one added to its first entity) and saved there: a demo replay.

## Width of the README pictures, in pixels (height keeps the aspect).
const PICTURE_WIDTH := 960
## JPEG quality of the README pictures.
const PICTURE_QUALITY := 0.82

var _options: Dictionary = {}
var _held: Array[StringName] = []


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
	var shots := 0
	# Taking pictures, only the shots' frames are drawn (software rendering is most of a tour's
	# time); the game runs the same frames either way.
	RenderingServer.render_loop_enabled = not _options.has("pictures")
	for step: Dictionary in steps:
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
			shots += 1
	print(
		(
			"tour: %s ran %d steps, saved %d screenshots to %s"
			% [scene_path, steps.size(), shots, out_dir]
		)
	)
	if recorder != null:
		var saved := recorder.save_replay(str(_options["replay"]))
		print("tour: replay of %d frames saved to %s" % [recorder.replay.frame_count(), saved])
		if saved.is_empty():
			quit(1)
			return
	quit(0)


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
	var drawing := RenderingServer.render_loop_enabled
	RenderingServer.render_loop_enabled = true
	await RenderingServer.frame_post_draw
	RenderingServer.render_loop_enabled = drawing
	var image := root.get_texture().get_image()
	if image == null or image.is_empty():
		printerr("tour: no image to save (is a display or --gfx missing?)")
		return
	var file := "%s_%s.png" % [scene_path.get_file().get_basename(), step["shot"]]
	image.save_png(out_dir.path_join(file))
	if _options.has("pictures") and step.has("picture"):
		var picture := image.duplicate() as Image
		if picture.get_width() > PICTURE_WIDTH:
			var height := roundi(picture.get_height() * float(PICTURE_WIDTH) / picture.get_width())
			picture.resize(PICTURE_WIDTH, height, Image.INTERPOLATE_LANCZOS)
		var path := str(step["picture"])
		DirAccess.make_dir_recursive_absolute(ProjectSettings.globalize_path(path.get_base_dir()))
		var error := picture.save_jpg(path, PICTURE_QUALITY)
		print("tour: picture %s (%s)" % [path, error_string(error)])
