extends RefCounted
## Re-runs a recording through the real player: the recorded input fed frame by frame, at the
## recorded rate, to a fresh instance of its scene — with changes, if asked — recording a new
## replay and comparing the two runs' fingerprints.
##
## [codeblock]
## var result: UltraRerun.Result = await UltraRerun.run(get_tree(), replay, [
##     "res://scenes/player/player.tscn:States/Jumping:jump_strength=5.5",
## ])
## print(result.line())   # RERUN frames=1800 max_deviation=0.731 first_divergence=212
## [/codeblock]
## Only a recording that holds a re-run track (UltraRerunTrack: recorded from its scene's start)
## can be re-run; any other is refused with the reason ([member Result.error]). A change is
## [code]res://<file>.tres:<property>=<value>[/code] (a resource's property: loaded, set, and
## set back after the run) or [code]res://<file>.tscn:<Node/Path>:<property>=<value>[/code] (a
## node's property in the scene run, or in every instance of that scene in it: [code].[/code] is
## its root; a node the scene adds when it is ready is changed then); the
## property may be an indexed path ([code]left_hand_rays:position:y[/code]). The value is a
## GDScript literal ([code]5.5[/code], [code]true[/code], [code]Vector3(0, 1.6, 0)[/code],
## [code]"text"[/code]; a bare word is text), converted to the property's type.
## [br][br]The re-run's track starts where the recording's did, or the re-run is refused: a
## recording that does not begin at its scene's start cannot be re-run (the scene starts the
## body elsewhere). Its first divergence is the first frame whose position (beyond
## [constant UltraRerunTrack.POSITION_TOLERANCE]), velocity or state differs.
## The command-line form is [code]ultra_rerun_main.gd[/code] ([code]make rerun[/code]).

const UltraReplay := preload("res://addons/ultraversal/replay/ultra_replay.gd")
const UltraReplayData := preload("res://addons/ultraversal/replay/ultra_replay_data.gd")
const UltraReplayFile := preload("res://addons/ultraversal/replay/ultra_replay_file.gd")
const UltraRerunTrack := preload("res://addons/ultraversal/replay/ultra_rerun_track.gd")

## The file name a re-run's replay gets beside the recording: [code]<name>_rerun.uvreplay[/code].
const SUFFIX := "_rerun"


## One change of a re-run ([method parse_change]).
class Change:
	extends RefCounted
	## The change as written.
	var text := ""
	## The resource or scene file it changes.
	var file := ""
	## The node in the scene ([code]""[/code] for a resource's property).
	var node := NodePath()
	## The property (an indexed path: [code]a:b[/code]).
	var property := NodePath()
	## The new value (before conversion to the property's type).
	var value: Variant


## What a re-run did.
class Result:
	extends RefCounted
	## Why the re-run was refused or failed ("" on success).
	var error := ""
	## Frames re-run.
	var frames := 0
	## The largest distance between the two runs' positions in a frame, metres.
	var max_deviation := 0.0
	## The first frame where the runs differ, −1: none.
	var first_divergence := -1
	## Every frame's distance between the two runs' positions, metres.
	var deviations := PackedFloat32Array()
	## The re-run's replay (its frames, and its own re-run track).
	var replay: UltraReplay

	## The re-run's summary line:
	## [code]RERUN frames=<n> max_deviation=<metres> first_divergence=<frame or none>[/code].
	func line() -> String:
		return (
			"RERUN frames=%d max_deviation=%s first_divergence=%s"
			% [
				frames,
				String.num(max_deviation, 6),
				"none" if first_divergence < 0 else str(first_divergence)
			]
		)


## Emits [signal frame_done] at the very end of every physics frame (after the recorder).
class FrameEnd:
	extends Node
	signal frame_done

	func _ready() -> void:
		process_physics_priority = (1 << 31) - 2

	func _physics_process(_delta: float) -> void:
		frame_done.emit()


## A resource property set by a change, and its value before.
class _Restore:
	extends RefCounted
	var target: Object
	var property: NodePath
	var value: Variant


## Re-runs [param replay] in [param tree] (a fresh instance of its scene in a viewport of its
## own world under the root, removed afterwards) with [param changes] on top of those it was
## recorded with; a coroutine: await it.
static func run(tree: SceneTree, replay: UltraReplay, changes: Array = []) -> Result:
	var result := Result.new()
	if replay == null or replay.rerun == null:
		result.error = (
			"cannot be re-run: " + (replay.rerun_unavailable if replay != null else "no replay")
		)
		return result
	var track := replay.rerun
	if not is_equal_approx(replay.frame_rate, Engine.physics_ticks_per_second):
		result.error = (
			"recorded at %.0f Hz, this game runs physics at %d Hz"
			% [replay.frame_rate, Engine.physics_ticks_per_second]
		)
		return result
	var parsed: Array[Change] = []
	for text: Variant in Array(track.changes) + changes:
		var problem: Array[String] = []
		var change := parse_change(str(text), problem)
		if change == null:
			result.error = problem[0]
			return result
		parsed.append(change)
	if not ResourceLoader.exists(track.scene, "PackedScene"):
		result.error = "its scene %s does not exist" % track.scene
		return result
	var packed := load(track.scene) as PackedScene
	if packed == null:
		result.error = "its scene %s does not load" % track.scene
		return result
	var restores: Array[_Restore] = []
	var scene := packed.instantiate()
	# Nodes a scene adds when it is ready (a tutorial adds its player) are changed after it is;
	# the others before, as an edited scene file would have them.
	var later: Array[Change] = []
	result.error = _apply_changes(parsed, track.scene, scene, restores, later)
	if not result.error.is_empty():
		scene.free()
		_restore(restores)
		return result
	var clock := FrameEnd.new()
	tree.root.add_child(clock)
	# A world of its own: whatever else is in the tree (a game, the editor) does not touch it.
	var world := SubViewport.new()
	world.name = "Rerun"
	world.own_world_3d = true
	world.render_target_update_mode = SubViewport.UPDATE_DISABLED
	tree.root.add_child(world)
	_release(track)
	UltraReplayRecorder.rerun_seed = track.random_seed
	seed(track.random_seed)
	world.add_child(scene)
	UltraReplayRecorder.rerun_seed = 0
	result.error = _apply_changes(later, track.scene, scene, restores)
	var entity := scene.get_node_or_null(track.entity) as Node3D
	if result.error.is_empty() and entity == null:
		result.error = "its body %s is not in %s" % [track.entity, track.scene]
	if not result.error.is_empty():
		tree.root.remove_child(world)
		world.free()
		clock.free()
		_restore(restores)
		return result
	var recorder := _recorder_for(scene, entity)
	recorder.capacity = 0
	recorder.rerun_capacity = 0
	recorder.record_rerun = true
	recorder.recording = true
	var all_changes := PackedStringArray()
	for change in parsed:
		all_changes.append(change.text)
	recorder.rerun_changes = all_changes
	var count := track.frame_count()
	if count > 0:
		_feed(track, 0, entity)
	for i in count:
		await clock.frame_done
		if i == 0:
			result.error = _check_start(track, recorder)
			if not result.error.is_empty():
				break
		if i + 1 < count:
			_feed(track, i + 1, entity)
	_release(track)
	# Out of the physics step (the loop resumed inside the clock's signal) before freeing.
	await tree.process_frame
	var rerun_track := recorder.get_rerun_track()
	if result.error.is_empty() and rerun_track == null:
		result.error = "the re-run could not be recorded: " + recorder.rerun_unavailable
	if result.error.is_empty():
		var comparison := track.compare(rerun_track)
		result.frames = comparison.frames
		result.max_deviation = comparison.max_deviation
		result.first_divergence = comparison.first_divergence
		result.deviations = comparison.deviations
		var snapshot := recorder.replay.snapshot()
		snapshot.rerun = rerun_track.duplicate_track()
		snapshot.rerun_unavailable = ""
		snapshot.metadata = {
			"scene": track.scene,
			"entity": String(track.entity),
			"rerun_of": replay.metadata.get("scene", track.scene),
			"changes": Array(all_changes),
		}
		result.replay = snapshot
	tree.root.remove_child(world)
	world.free()
	clock.free()
	_restore(restores)
	return result


## Where a re-run of the replay at [param path] is saved: beside it,
## [code]<name>_rerun.uvreplay[/code] (a re-run of a re-run overwrites its own).
static func output_path(path: String) -> String:
	var base := path.get_basename().trim_suffix(SUFFIX)
	return "%s%s.%s" % [base, SUFFIX, UltraReplayFile.EXTENSION]


## The change [param text] describes, or [code]null[/code] with [param error][0] saying why.
static func parse_change(text: String, error: Array[String] = []) -> Change:
	var equals := text.find("=")
	if not text.begins_with("res://") or equals < 0:
		return _fail(error, "change '%s': expected res://<file>:<property>=<value>" % text)
	var target := text.substr(0, equals)
	var parts := target.trim_prefix("res://").split(":")
	var change := Change.new()
	change.text = text
	change.file = "res://" + parts[0]
	var is_scene := change.file.get_extension() in ["tscn", "scn"]
	if parts.size() < (3 if is_scene else 2) or parts.has(""):
		return _fail(
			error,
			(
				"change '%s': expected %s"
				% [
					text,
					(
						"res://<file>.tscn:<Node/Path>:<property>=<value>"
						if is_scene
						else "res://<file>.tres:<property>=<value>"
					)
				]
			)
		)
	var first_property := 2 if is_scene else 1
	if is_scene:
		change.node = NodePath(parts[1])
	change.property = NodePath(":".join(parts.slice(first_property)))
	change.value = _parse_value(text.substr(equals + 1).strip_edges())
	return change


## The change's value: a GDScript literal (no calls but constructors), else the text itself.
static func _parse_value(text: String) -> Variant:
	var expression := Expression.new()
	if expression.parse(text) != OK:
		return text
	var value: Variant = expression.execute([], null, false)
	if expression.has_execute_failed() or value is Object:
		return text
	return value


## Applies [param changes] to the resources and to [param scene]'s nodes; with [param later],
## the changes of nodes not there yet go into it instead of failing.
static func _apply_changes(
	changes: Array[Change],
	scene_path: String,
	scene: Node,
	restores: Array[_Restore],
	later: Variant = null
) -> String:
	for change in changes:
		var targets: Array[Object] = []
		if change.node.is_empty():
			if not ResourceLoader.exists(change.file):
				return "change '%s': %s does not exist" % [change.text, change.file]
			var resource := load(change.file)
			if resource == null:
				return "change '%s': %s does not load" % [change.text, change.file]
			targets.append(resource)
		else:
			var roots: Array[Node] = []
			if change.file == scene_path:
				roots.append(scene)
			else:
				for node in scene.find_children("*", "", true, false):
					if node.scene_file_path == change.file:
						roots.append(node)
			for root in roots:
				var node := root.get_node_or_null(change.node)
				if node == null:
					roots.clear()
					break
				targets.append(node)
			if roots.is_empty() and later is Array:
				(later as Array).append(change)
				continue
			if roots.is_empty():
				return (
					"change '%s': no node %s in %s (in %s)"
					% [change.text, change.node, change.file, scene_path]
				)
		for target in targets:
			var problem := _set_property(target, change, restores)
			if not problem.is_empty():
				return "change '%s': %s" % [change.text, problem]
	return ""


## Sets the change's property of [param target], converted to its type; remembers a resource's
## value before (resources are shared: the scene's file and other instances keep theirs).
static func _set_property(target: Object, change: Change, restores: Array[_Restore]) -> String:
	var holder := target
	var rest := change.property
	# The deepest object on the path holds the value (a sub-resource is shared by the scene).
	while rest.get_name_count() + rest.get_subname_count() > 1:
		var first := _first_name(rest)
		if not first in holder:
			return "%s has no property %s" % [_describe(holder), first]
		var inner: Variant = holder.get(first)
		if not inner is Object or inner == null:
			break
		holder = inner as Object
		rest = _rest_of(rest)
	var first_name := _first_name(rest)
	if not first_name in holder:
		return "%s has no property %s" % [_describe(holder), first_name]
	var current: Variant = holder.get_indexed(rest)
	var value: Variant = _converted(change.value, current)
	if value == null:
		return (
			"%s is %s, %s is not"
			% [change.property, type_string(typeof(current)), str(change.value)]
		)
	if holder is Resource:
		var restore := _Restore.new()
		restore.target = holder
		restore.property = rest
		restore.value = current
		restores.append(restore)
	holder.set_indexed(rest, value)
	return ""


static func _converted(value: Variant, current: Variant) -> Variant:
	var want := typeof(current)
	if typeof(value) == want:
		return value
	match want:
		TYPE_FLOAT:
			return float(value as int) if value is int else null
		TYPE_INT:
			if value is float and value as float == floorf(value as float):
				return int(value as float)
			return null
		TYPE_STRING:
			return str(value)
		TYPE_STRING_NAME:
			return StringName(str(value))
		TYPE_NODE_PATH:
			return NodePath(str(value))
	return null


static func _first_name(path: NodePath) -> String:
	return path.get_name(0) if path.get_name_count() > 0 else path.get_subname(0)


static func _rest_of(path: NodePath) -> NodePath:
	var names: PackedStringArray = []
	for i in path.get_name_count():
		names.append(path.get_name(i))
	for i in path.get_subname_count():
		names.append(path.get_subname(i))
	return NodePath(":".join(names.slice(1)))


static func _describe(object: Object) -> String:
	var resource := object as Resource
	if resource != null and not resource.resource_path.is_empty():
		return resource.resource_path
	var node := object as Node
	return str(node.name) if node != null else object.get_class()


static func _restore(restores: Array[_Restore]) -> void:
	restores.reverse()
	for restore in restores:
		if is_instance_valid(restore.target):
			restore.target.set_indexed(restore.property, restore.value)


## The scene's recorder of [param entity], or a new one added to the scene.
static func _recorder_for(scene: Node, entity: Node3D) -> UltraReplayRecorder:
	var own := UltraReplayRecorder.find_below(scene, entity)
	if own != null:
		return own
	var recorder := UltraReplayRecorder.new()
	recorder.name = "RerunRecorder"
	recorder.entity = entity
	var skeletons := entity.find_children("*", "Skeleton3D", true, false)
	recorder.skeleton = skeletons[0] as Skeleton3D if not skeletons.is_empty() else null
	scene.add_child(recorder)
	return recorder


## Holds frame [param index]'s actions and turns the look it turned, before that frame runs.
static func _feed(track: UltraRerunTrack, index: int, entity: Node3D) -> void:
	var mask := track.held_mask(index)
	var before := track.held_mask(index - 1) if index > 0 else 0
	for i in track.actions.size():
		var bit := 1 << i
		if mask & bit and not before & bit:
			Input.action_press(StringName(track.actions[i]))
		elif before & bit and not mask & bit:
			Input.action_release(StringName(track.actions[i]))
	var turn := track.look_turn(index)
	if turn != Vector2.ZERO:
		var look: Variant = entity.get(&"look_angle")
		if look is Vector2:
			var angle := look as Vector2
			entity.set(&"look_angle", Vector2(wrapf(angle.x + turn.x, -PI, PI), angle.y + turn.y))


static func _release(track: UltraRerunTrack) -> void:
	for action in track.actions:
		if InputMap.has_action(action):
			Input.action_release(StringName(action))


## Why the re-run's start is not the recording's ("" when it is).
static func _check_start(track: UltraRerunTrack, recorder: UltraReplayRecorder) -> String:
	var fresh := recorder.get_rerun_track()
	if fresh == null:
		return "the re-run could not be recorded: " + recorder.rerun_unavailable
	var was := UltraReplayData.transform(track.start.get("transform")).origin
	var now := UltraReplayData.transform(fresh.start.get("transform")).origin
	var state_was := UltraReplayData.text(track.start.get("state"))
	var state_now := UltraReplayData.text(fresh.start.get("state"))
	var velocity_was := UltraReplayData.vector3(track.start.get("velocity"))
	var velocity_now := UltraReplayData.vector3(fresh.start.get("velocity"))
	if (
		was.distance_to(now) <= UltraRerunTrack.POSITION_TOLERANCE
		and velocity_was.distance_to(velocity_now) <= UltraRerunTrack.VELOCITY_TOLERANCE
		and state_was == state_now
	):
		return ""
	return (
		(
			"the recording does not begin at its scene's start (%s starts at %s in %s, the "
			+ "recording at %s in %s): only a recording from the scene's start can be re-run"
		)
		% [track.scene.get_file(), now, state_now, was, state_was]
	)


static func _fail(error: Array[String], message: String) -> Change:
	error.clear()
	error.append(message)
	return null
