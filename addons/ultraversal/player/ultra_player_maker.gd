class_name UltraPlayerMaker
extends RefCounted
## Makes a player scene from a scene that holds a [Skeleton3D] (an imported model, a saved
## character): guesses its bones ([UltraBoneGuesser]), gives it the six animators and writes
## [code]<name>_player.tscn[/code] beside it.
##
## The player is a copy of a template player scene (the project's [code]player.tscn[/code]) whose
## [UltraPlayerModel] is replaced by a new one over an instance of the character: the template
## model's six animators, with their settings, are copied under the character's skeleton, and
## the guessed [BoneMap] is set on the model when the bones are not named as Godot's humanoid
## profile names them. Every reference of the template to its old model, skeleton or model scene
## (the replay recorder's skeleton, the debug replay's model) points to the new ones. Nothing is
## written when a required bone is missing or a limb cannot be solved; the result says why. The
## result also lists the rig's measures and the body fit they imply ([UltraBodyFit]), which the
## player applies when ready ([member UltraPlayer.fit_to_rig]).
## [codeblock]
## var made := UltraPlayerMaker.make(character_scene_path, player_template_path)
## for line in made.describe():
##     print(line)   # guessed: LeftLowerArm ← mixamorig:LeftForeArm, …, body fit: …, written: …
## [/codeblock]


## What [method make] did.
class Result:
	extends RefCounted
	## The scene written ("" when nothing was).
	var path := ""
	## Why nothing was written ("" on success).
	var error := ""
	## The bone guess ([code]null[/code] when the character could not be read).
	var guess: UltraBoneGuesser.Result

	## The rig's measures in the made player ([code]null[/code] when no player was made).
	var proportions: UltraRigProportions
	## The body fit those measures imply ([UltraBodyFit]; the player applies it when ready).
	var fit: UltraBodyFit

	## What was guessed and could not be, the measures and their fit, what was written or why
	## not, as lines.
	func describe() -> PackedStringArray:
		var lines := PackedStringArray() if guess == null else guess.describe()
		if fit != null:
			lines.append_array(fit.describe())
		lines.append("error: %s" % error if path.is_empty() else "written: %s" % path)
		return lines


## Makes the player for the character scene at [param source_path] from the player scene at
## [param template_path], written to [param output_path] (empty: [code]<name>_player.tscn[/code]
## beside the source).
static func make(source_path: String, template_path: String, output_path: String = "") -> Result:
	var result := Result.new()
	var source := load(source_path) as PackedScene if ResourceLoader.exists(source_path) else null
	if source == null:
		result.error = "%s is not a scene" % source_path
		return result
	var template := (
		load(template_path) as PackedScene if ResourceLoader.exists(template_path) else null
	)
	if template == null:
		result.error = "the template %s is not a scene" % template_path
		return result
	var instance := source.instantiate()
	var character := instance as Node3D
	if character == null:
		if instance != null:
			instance.free()
		result.error = "%s: its root is not a Node3D" % source_path
		return result
	var skeleton := _first_skeleton(character)
	if skeleton == null:
		character.free()
		result.error = "%s holds no Skeleton3D" % source_path
		return result
	for child in skeleton.get_children():
		if child is UltraModelAnimator:
			character.free()
			result.error = (
				"%s already has animators: use it as the player's model as it is" % source_path
			)
			return result
	result.guess = UltraBoneGuesser.guess(skeleton)
	if not result.guess.is_complete():
		character.free()
		result.error = (
			"the animators need every required bone and limbs parented in a row"
			+ (
				"; missing: %s" % ", ".join(result.guess.missing)
				if not result.guess.missing.is_empty()
				else ""
			)
		)
		return result
	var player := template.instantiate()
	var error := _replace_model(player, character, skeleton, result.guess, source)
	if error.is_empty():
		var models := player.find_children("*", "UltraPlayerModel", true, false)
		result.proportions = UltraRigProportions.of_model(models[0] as UltraPlayerModel)
		result.fit = UltraBodyFit.of(result.proportions)
		var path := output_path
		if path.is_empty():
			var base := source_path.get_file().get_basename()
			path = source_path.get_base_dir().path_join(base + "_player.tscn")
		var packed := PackedScene.new()
		var saved := packed.pack(player)
		if saved == OK:
			saved = ResourceSaver.save(packed, path)
		if saved == OK:
			result.path = path
		else:
			error = "could not write %s (%s)" % [path, error_string(saved)]
	player.free()
	result.error = error
	return result


static func _first_skeleton(node: Node) -> Skeleton3D:
	if node is Skeleton3D:
		return node as Skeleton3D
	var found := node.find_children("*", "Skeleton3D", true, false)
	return null if found.is_empty() else found[0] as Skeleton3D


# Puts a model over [param character] where the template's model was; "" or what went wrong.
static func _replace_model(
	player: Node,
	character: Node3D,
	skeleton: Skeleton3D,
	guess: UltraBoneGuesser.Result,
	source: PackedScene
) -> String:
	var old_models := player.find_children("*", "UltraPlayerModel", true, false)
	if old_models.is_empty():
		character.free()
		return "the template has no UltraPlayerModel"
	var old := old_models[0] as UltraPlayerModel
	var model := UltraPlayerModel.new()
	model.name = old.name
	old.name = "Replaced" + old.name
	model.transform = old.transform
	old.get_parent().add_child(model)
	old.get_parent().move_child(model, old.get_index())
	model.owner = player
	model.add_child(character)
	character.owner = player
	# The animators go under the instance's skeleton: its children are editable in the player.
	player.set_editable_instance(character, true)
	var animators: Array[UltraModelAnimator] = []
	for animator in old.animators():
		var copy := animator.duplicate() as UltraModelAnimator
		skeleton.add_child(copy)
		copy.owner = player
		animators.append(copy)
	_relink(animators, old.animators())
	model.skeleton = skeleton
	model.torso = _copy_of(old.torso, old, animators) as UltraTorsoAnimator
	model.head = _copy_of(old.head, old, animators) as UltraHeadAnimator
	model.left_arm = _copy_of(old.left_arm, old, animators) as UltraLimbAnimator
	model.right_arm = _copy_of(old.right_arm, old, animators) as UltraLimbAnimator
	model.left_leg = _copy_of(old.left_leg, old, animators) as UltraLimbAnimator
	model.right_leg = _copy_of(old.right_leg, old, animators) as UltraLimbAnimator
	if guess.convention != "Godot humanoid":
		model.bone_map = guess.to_bone_map()
	var old_scene: Resource = (
		load(old.scene_file_path) if not old.scene_file_path.is_empty() else null
	)
	var replacements := {old: model, old.skeleton: skeleton}
	if old_scene != null:
		replacements[old_scene] = source
	_repoint(player, replacements)
	old.get_parent().remove_child(old)
	old.free()
	return ""


static func _copy_of(
	animator: UltraModelAnimator, old: UltraPlayerModel, copies: Array[UltraModelAnimator]
) -> UltraModelAnimator:
	var index := old.animators().find(animator)
	return copies[index] if index >= 0 else null


# The copies' references to the template's animators (a limb's torso) point to the copies.
static func _relink(
	copies: Array[UltraModelAnimator], originals: Array[UltraModelAnimator]
) -> void:
	var replacements := {}
	for i in originals.size():
		replacements[originals[i]] = copies[i]
	for copy in copies:
		_repoint_object(copy, replacements)


# Every stored object property of [param root] and the nodes it owns that holds a key of
# [param replacements] holds its value instead.
static func _repoint(root: Node, replacements: Dictionary) -> void:
	var nodes: Array[Node] = [root]
	for node in root.find_children("*", "", true, false):
		if node.owner == root:
			nodes.append(node)
	for node in nodes:
		_repoint_object(node, replacements)


static func _repoint_object(object: Object, replacements: Dictionary) -> void:
	for property in object.get_property_list():
		if property["type"] != TYPE_OBJECT or not (property["usage"] & PROPERTY_USAGE_STORAGE):
			continue
		var property_name := StringName(property["name"] as String)
		var value: Variant = object.get(property_name)
		if value != null and replacements.has(value):
			object.set(property_name, replacements[value])
