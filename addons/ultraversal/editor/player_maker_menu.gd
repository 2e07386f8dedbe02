@tool
extends Node
## Makes a player from a character's scene in the editor: Project → Tools → "Ultraversal: Make a
## player from this scene" ([method make_from_edited_scene]) and the "Make a player from this
## model" button of an [UltraPlayerModel]'s inspector ([method make_from_model]).
##
## The character is the edited scene (saved, holding a [Skeleton3D]: an imported
## [code].glb[/code] or [code].fbx[/code] opened as a scene, a scene inheriting one, a saved
## character) or, for a model, the scene its skeleton comes from. [UltraPlayerMaker] makes the
## player from the project's template player (Project Settings → Ultraversal → Player Maker →
## Template) and writes [code]<name>_player.tscn[/code] beside the character, after asking when
## that file exists (nothing is overwritten unasked). The FileSystem dock is refreshed and a
## dialog lists what was written (or why nothing was), the bones guessed, those that could not be
## mapped and the rig's measures; its "Open the Player" button opens the written scene, its
## "Choose a File…" button makes a player from another scene ([EditorFileDialog]).
## [br]The work — which scene, where the player goes, the making, the dialog's text — is in
## static functions that run outside the editor too ([method source_of_edited_scene],
## [method source_of_model], [method output_path_for], [method describe]).

## The tool menu item's text (Project → Tools).
const MENU_ITEM := "Ultraversal: Make a player from this scene"
## Project setting (Project Settings → Ultraversal → Player Maker): the player scene copied.
const TEMPLATE_SETTING := "ultraversal/player_maker/template"
## Its default: the ready parkour player. The addon download carries it under
## [code]res://addons/ultraversal/parkour/[/code], and `make package` rewrites this path to
## there (docs/PACKAGING.md).
const DEFAULT_TEMPLATE := "res://scenes/player/player.tscn"
## What the file dialog offers: saved scenes and the model formats Godot imports as scenes.
const FILE_FILTERS: PackedStringArray = [
	"*.tscn, *.scn ; Scenes",
	"*.glb, *.gltf, *.fbx, *.blend, *.dae ; Imported models",
]
## The report dialog's custom actions.
const ACTION_OPEN := &"open"
const ACTION_CHOOSE := &"choose"

## The last player made or refused ([code]null[/code] before the first).
var last_result: UltraPlayerMaker.Result
## The report dialog's text as last shown (plain text, the lines of [method describe]).
var last_report := ""

var _report: AcceptDialog
var _report_text: RichTextLabel
var _open_button: Button
var _overwrite: ConfirmationDialog
var _file_dialog: EditorFileDialog
# [source, output] waiting for the overwrite question's answer.
var _pending: PackedStringArray = []


## Which scene a player is made from, or why there is none.
class Source:
	extends RefCounted
	## The character's scene (a [code]res://[/code] path; "" when there is none).
	var path := ""
	## Why there is none, as a sentence for the dialog ("" when [member path] is set).
	var error := ""

	## A source at [param scene_path].
	static func found(scene_path: String) -> Source:
		var source := Source.new()
		source.path = scene_path
		return source

	## No source, for [param reason].
	static func refused(reason: String) -> Source:
		var source := Source.new()
		source.error = reason
		return source


func _init() -> void:
	name = "UltraversalPlayerMaker"
	_report = AcceptDialog.new()
	_report.title = "Ultraversal: Make a Player"
	_report.ok_button_text = "Close"
	_report_text = RichTextLabel.new()
	_report_text.bbcode_enabled = true
	_report_text.selection_enabled = true
	_report_text.fit_content = true
	_report_text.custom_minimum_size = Vector2(640, 0)
	_report.add_child(_report_text)
	_open_button = _report.add_button("Open the Player", true, ACTION_OPEN)
	_report.add_button("Choose a File…", false, ACTION_CHOOSE)
	_report.custom_action.connect(_on_report_action)
	add_child(_report)
	_overwrite = ConfirmationDialog.new()
	_overwrite.title = "Ultraversal: Overwrite the Player?"
	_overwrite.ok_button_text = "Overwrite"
	_overwrite.confirmed.connect(_on_overwrite_confirmed)
	_overwrite.canceled.connect(func() -> void: _pending = [])
	add_child(_overwrite)


#region Editor actions
## The tool menu item: makes a player from the edited scene, or says why it cannot.
func make_from_edited_scene() -> void:
	var root := EditorInterface.get_edited_scene_root() if Engine.is_editor_hint() else null
	start(source_of_edited_scene(root))


## The inspector button: makes a player from the scene [param model]'s skeleton comes from.
func make_from_model(model: UltraPlayerModel) -> void:
	start(source_of_model(model))


## Makes a player from [param source], or shows why there is none.
func start(source: Source) -> void:
	if not source.error.is_empty():
		var refused := UltraPlayerMaker.Result.new()
		refused.error = source.error
		_show_report(refused, "")
		return
	make_from_path(source.path)


## Makes the player for the character scene at [param source_path], written to
## [param output_path] (empty: [method output_path_for]); asks first when that file exists.
func make_from_path(source_path: String, output_path: String = "") -> void:
	var output := output_path_for(source_path) if output_path.is_empty() else output_path
	if ResourceLoader.exists(source_path) and FileAccess.file_exists(output):
		_pending = [source_path, output]
		_overwrite.dialog_text = (
			"%s exists.\nOverwrite it with a new player made from %s?" % [output, source_path]
		)
		_overwrite.popup_centered()
		return
	_make(source_path, output)


## Whether the overwrite question is waiting for an answer.
func is_asking_to_overwrite() -> bool:
	return _overwrite.visible


## Answers the overwrite question: [code]true[/code] overwrites, [code]false[/code] leaves the
## file as it is.
func answer_overwrite(overwrite: bool) -> void:
	_overwrite.hide()
	if overwrite:
		_on_overwrite_confirmed()
	else:
		_pending = []


## The report dialog (for checks and pictures).
func report_dialog() -> AcceptDialog:
	return _report


## Whether the report dialog offers to open a written scene.
func offers_to_open() -> bool:
	return _open_button.visible


## The template player: [constant TEMPLATE_SETTING], or [constant DEFAULT_TEMPLATE] when unset.
static func template_path() -> String:
	var path := str(ProjectSettings.get_setting(TEMPLATE_SETTING, DEFAULT_TEMPLATE))
	return DEFAULT_TEMPLATE if path.is_empty() else path


func _make(source_path: String, output: String) -> void:
	var made := UltraPlayerMaker.make(source_path, template_path(), output)
	if not made.path.is_empty() and Engine.is_editor_hint():
		EditorInterface.get_resource_filesystem().update_file(made.path)
		if made.path in EditorInterface.get_open_scenes():
			EditorInterface.reload_scene_from_path(made.path)
	_show_report(made, source_path)


func _show_report(made: UltraPlayerMaker.Result, source_path: String) -> void:
	last_result = made
	var lines := describe(made, source_path, template_path())
	last_report = "\n".join(lines)
	_report.title = "Ultraversal: %s" % ("Player Made" if made.error.is_empty() else "No Player")
	_report_text.text = _bbcode(lines)
	_open_button.visible = not made.path.is_empty()
	_report.reset_size()
	_report.popup_centered_clamped(Vector2i(680, 0), 0.85)


func _on_overwrite_confirmed() -> void:
	if _pending.size() == 2:
		var pending := _pending
		_pending = []
		_make(pending[0], pending[1])


func _on_report_action(action: StringName) -> void:
	_report.hide()
	if action == ACTION_OPEN and last_result != null and not last_result.path.is_empty():
		if Engine.is_editor_hint():
			EditorInterface.open_scene_from_path(last_result.path)
	elif action == ACTION_CHOOSE:
		_choose_file()


func _choose_file() -> void:
	if not Engine.is_editor_hint():
		return
	if _file_dialog == null:
		_file_dialog = EditorFileDialog.new()
		_file_dialog.title = "Make a Player From a Scene Holding a Skeleton3D"
		_file_dialog.file_mode = EditorFileDialog.FILE_MODE_OPEN_FILE
		_file_dialog.access = EditorFileDialog.ACCESS_RESOURCES
		_file_dialog.filters = FILE_FILTERS
		_file_dialog.file_selected.connect(func(path: String) -> void: make_from_path(path))
		add_child(_file_dialog)
	_file_dialog.popup_file_dialog()


#endregion


#region The work (runs outside the editor too)
## The character scene for the edited scene [param root] (what the tool menu item takes): its
## file (an imported model opened as a scene, a saved scene inheriting one, a saved character),
## or why there is none (no scene, not saved, no [Skeleton3D] in it).
static func source_of_edited_scene(root: Node) -> Source:
	if root == null:
		return Source.refused(
			(
				"No scene is open. Open a character's scene (an imported .glb or .fbx, or a saved"
				+ " scene holding a Skeleton3D), or choose a file."
			)
		)
	var path := scene_path_of(root)
	if path.is_empty():
		return Source.refused(
			(
				"The edited scene is not saved. Save it (Scene → Save Scene; a new inherited scene"
				+ " of an imported model too), or choose a file."
			)
		)
	if _first_skeleton(root) == null:
		return Source.refused(
			"%s holds no Skeleton3D. Open a character's scene, or choose a file." % path
		)
	return Source.found(path)


## The scene [param model]'s skeleton comes from: the first scene file found from the skeleton
## up — the character's scene the skeleton is instanced from, else the model's own scene file,
## else the scene the model is edited in; or why there is none.
static func source_of_model(model: UltraPlayerModel) -> Source:
	if model == null:
		return Source.refused("No UltraPlayerModel is selected.")
	var skeleton: Node = model.skeleton
	if skeleton == null:
		skeleton = _first_skeleton(model)
	if skeleton == null:
		return Source.refused(
			(
				"%s has no Skeleton3D: set its skeleton, or put a character's scene under it."
				% model.name
			)
		)
	var node := skeleton
	while node != null:
		var path := scene_path_of(node)
		if not path.is_empty():
			return Source.found(path)
		node = node.get_parent()
	return Source.refused(
		"The scene of %s's skeleton is not saved. Save it, or choose a file." % model.name
	)


## The scene file [param node] is the root of ("" for none: a node inside a scene, an unsaved
## scene — a new inherited scene of an imported model too, until it is saved).
static func scene_path_of(node: Node) -> String:
	return node.scene_file_path


## Where the player made from [param source_path] is written: [code]<name>_player.tscn[/code]
## beside it ([code]hero.glb[/code] → [code]hero_player.tscn[/code]).
static func output_path_for(source_path: String) -> String:
	var base := source_path.get_file().get_basename()
	return source_path.get_base_dir().path_join(base + "_player.tscn")


## The report of [param made] (made from [param source_path] with the template player at
## [param template_path]) as lines: what was written or why nothing was, the bones guessed, what
## could not be mapped, choices worth a look, and the rig's measures. A heading line ends with
## [code]:[/code]; its items follow, indented by two spaces.
static func describe(
	made: UltraPlayerMaker.Result, source_path: String, template_path: String
) -> PackedStringArray:
	var lines := PackedStringArray()
	if made.error.is_empty():
		lines.append("Written: %s" % made.path)
		lines.append("  made from %s on a copy of %s" % [source_path, template_path])
	else:
		lines.append("Nothing was written:")
		lines.append("  %s" % _sentence(made.error))
	var guess := made.guess
	if guess == null:
		return lines
	var needs_map := guess.convention != "Godot humanoid"
	lines.append(
		(
			"Guessed (%s names; %s):"
			% [
				guess.convention,
				"the model maps them with a BoneMap" if needs_map else "no bone map needed"
			]
		)
	)
	var same := PackedStringArray()
	for profile_name: StringName in UltraBoneGuesser.REQUIRED + UltraBoneGuesser.OPTIONAL:
		if not guess.bones.has(profile_name):
			continue
		if guess.bones[profile_name] == profile_name:
			same.append(profile_name)
		else:
			lines.append("  %s ← %s" % [profile_name, guess.bones[profile_name]])
	if not same.is_empty():
		lines.append("  named as Godot's humanoid profile: %s" % ", ".join(same))
	lines.append("Could not map:")
	if guess.missing.is_empty() and guess.missing_optional.is_empty() and guess.problems.is_empty():
		lines.append("  nothing: every bone was found")
	if not guess.missing.is_empty():
		lines.append("  required, missing: %s" % ", ".join(guess.missing))
	if not guess.missing_optional.is_empty():
		lines.append("  optional, left out: %s" % ", ".join(guess.missing_optional))
	for problem in guess.problems:
		lines.append("  %s" % _sentence(problem))
	if not guess.choices.is_empty():
		lines.append("Worth a look:")
		for choice in guess.choices:
			lines.append("  %s" % _sentence(choice))
	if made.error.is_empty():
		lines.append_array(_describe_measures(made.proportions))
		if made.fit != null and made.fit.is_valid():
			var fit_lines := made.fit.describe()
			lines.append("  %s" % fit_lines[fit_lines.size() - 1])
	return lines


static func _describe_measures(rig: UltraRigProportions) -> PackedStringArray:
	if rig == null or not rig.missing.is_empty():
		return PackedStringArray()
	var units := "%s skeleton units a metre" % String.num(rig.units_per_metre, 2)
	if is_equal_approx(rig.units_per_metre, 1.0):
		units = "a skeleton in metres"
	elif is_equal_approx(rig.units_per_metre, 100.0):
		units = "a skeleton in centimetres"
	return PackedStringArray(
		[
			"Measured from the rest pose (the player is sized by these):",
			(
				"  %.2f m tall, eyes at %.2f m, hips at %.2f m, ankles at %.2f m"
				% [rig.height, rig.eye_height, rig.hip_height, rig.ankle_height]
			),
			(
				"  legs %.2f m, arms %.2f m; faces %s; %s"
				% [rig.leg_length, rig.arm_length, "+Z" if rig.forward.z > 0.0 else "−Z", units]
			),
		]
	)


# The report's lines as BBCode: headings bold, the rest as written.
static func _bbcode(lines: PackedStringArray) -> String:
	var out := PackedStringArray()
	for line in lines:
		var escaped := line.replace("[", "[lb]")
		out.append(escaped if line.begins_with("  ") else "[b]%s[/b]" % escaped)
	return "\n".join(out)


# [param text] with a full stop, and a capital first letter unless it starts with a path.
static func _sentence(text: String) -> String:
	if text.is_empty():
		return text
	var first_word := text.get_slice(" ", 0)
	var sentence := text
	if not first_word.contains("/") and not first_word.contains(":"):
		sentence = text[0].to_upper() + text.substr(1)
	return sentence if sentence.ends_with(".") else sentence + "."


static func _first_skeleton(node: Node) -> Skeleton3D:
	if node is Skeleton3D:
		return node as Skeleton3D
	var found := node.find_children("*", "Skeleton3D", true, false)
	return null if found.is_empty() else found[0] as Skeleton3D
#endregion
