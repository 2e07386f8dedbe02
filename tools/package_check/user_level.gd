extends SceneTree
## Test script of [code]make package-check[/code]: what a game developer does after installing
## the addon download and enabling the plugin, run headless at a fixed 60 Hz.
##
## Makes a level of their own (a floor and the addon's ready player instanced into it), saves
## it as a scene, plays it, holds W (a physical key event, through the player's default
## bindings) for 2 s and measures how far the player walked; pushes the gamepad's sticks (walk,
## look); then presses F3, F4 and F5 and checks the overlay, the live cast drawing and the
## replay answered, and that Esc opens the options menu (the game paused) and closes it. Then
## the plugin's player maker (what Project → Tools → "Ultraversal: Make a player from this scene"
## runs) makes a player from a character of the user's own — a bare skeleton of Godot's humanoid
## profile, saved as a scene — with its default template, the addon's ready player, and that
## player walks too.
## Prints [code]PACKAGE_CHECK …[/code] lines; exit code 1 when anything failed.
## [br]tools/package_check.py copies it to the checked project's root.

## Where the addon download puts the ready player.
const PLAYER := "res://addons/ultraversal/parkour/scenes/player/player.tscn"
## The user's level, saved like one made in the editor.
const LEVEL := "res://my_level.tscn"
## The plugin's player maker (the tool menu item's work).
const MAKER := "res://addons/ultraversal/editor/player_maker_menu.gd"
## The user's character, saved as a scene.
const CHARACTER := "res://my_character.tscn"
## How far forward held for 2 s must carry the player, metres.
const MIN_DISTANCE := 1.0

var _failures := 0


func _initialize() -> void:
	_run.call_deferred()


func _run() -> void:
	var error := ResourceSaver.save(_packed_level(), LEVEL)
	if error != OK:
		_fail("saving %s: %s" % [LEVEL, error_string(error)])
		quit(1)
		return
	var level := (load(LEVEL) as PackedScene).instantiate() as Node3D
	root.add_child(level)
	var player := level.get_node("Player") as CharacterBody3D
	await _physics_frames(30)
	var start := player.global_position
	_key(KEY_W, true)
	await _physics_frames(120)
	_key(KEY_W, false)
	var moved := Vector2(player.global_position.x - start.x, player.global_position.z - start.z)
	print("PACKAGE_CHECK moved %.2f m in 2 s with W held" % moved.length())
	if not moved.length() >= MIN_DISTANCE:
		_fail("the player moved %.2f m, less than %.1f m" % [moved.length(), MIN_DISTANCE])
	await _check_gamepad(player as UltraPlayer)
	await _check_debug_keys(player)
	await _check_options_menu(player)
	_check_preview_model()
	level.queue_free()
	await _physics_frames(2)
	await _check_player_maker()
	print("PACKAGE_CHECK %s" % ("passed" if _failures == 0 else "%d failed" % _failures))
	quit(0 if _failures == 0 else 1)


## A level as a user builds it: a root, a floor on the default physics layer, a light, the player
## ([param player_path]'s scene).
func _packed_level(player_path: String = PLAYER) -> PackedScene:
	var level := Node3D.new()
	level.name = "MyLevel"
	var floor_body := StaticBody3D.new()
	floor_body.name = "Floor"
	level.add_child(floor_body)
	var shape := CollisionShape3D.new()
	var box := BoxShape3D.new()
	box.size = Vector3(40, 1, 40)
	shape.shape = box
	shape.position.y = -0.5
	floor_body.add_child(shape)
	var light := DirectionalLight3D.new()
	level.add_child(light)
	var player := (load(player_path) as PackedScene).instantiate() as Node3D
	player.name = "Player"
	level.add_child(player)
	for node: Node in [floor_body, shape, light, player]:
		node.owner = level
	var packed := PackedScene.new()
	packed.pack(level)
	level.free()
	return packed


## The Replay dock's default preview model exists in a project that has only the addon.
func _check_preview_model() -> void:
	var plugin := load("res://addons/ultraversal/plugin.gd") as GDScript
	var path := str(plugin.get_script_constant_map().get("DEFAULT_PREVIEW_MODEL", ""))
	var scene := load(path) as PackedScene if ResourceLoader.exists(path) else null
	var model := scene.instantiate() if scene != null else null
	_expect(model is UltraPlayerModel, "the Replay dock's default preview model %s loads" % path)
	if model != null:
		model.free()


## The player maker, with its default template (the addon's ready player), makes a player from
## a skeleton of the user's own and writes it beside it; that player walks with W held.
func _check_player_maker() -> void:
	var maker_script := load(MAKER) as GDScript
	var template := str(maker_script.call("template_path"))
	_expect(template == PLAYER, "the player maker's template is the addon's player (%s)" % template)
	var error := ResourceSaver.save(_packed_character(), CHARACTER)
	if error != OK:
		_fail("saving %s: %s" % [CHARACTER, error_string(error)])
		return
	var maker := maker_script.new() as Node
	root.add_child(maker)
	maker.call("make_from_path", CHARACTER)
	var report := str(maker.get("last_report"))
	maker.free()
	print("PACKAGE_CHECK player maker: %s" % report.get_slice("\n", 0))
	var written := "res://my_character_player.tscn"
	_expect(report.begins_with("Written: " + written), "the player maker wrote %s" % written)
	if not ResourceLoader.exists(written):
		return
	var level := _packed_level(written).instantiate() as Node3D
	root.add_child(level)
	var player := level.get_node("Player") as CharacterBody3D
	await _physics_frames(30)
	var start := player.global_position
	_key(KEY_W, true)
	await _physics_frames(120)
	_key(KEY_W, false)
	var moved := Vector2(player.global_position.x - start.x, player.global_position.z - start.z)
	print("PACKAGE_CHECK the made player moved %.2f m in 2 s with W held" % moved.length())
	_expect(moved.length() >= MIN_DISTANCE, "the player made from the user's character walks")
	level.queue_free()
	await _physics_frames(2)


## A character as one arrives: a root and a skeleton of Godot's humanoid profile's reference
## poses (what a model retargeted at import has), no animators.
func _packed_character() -> PackedScene:
	var character := Node3D.new()
	character.name = "MyCharacter"
	var skeleton := Skeleton3D.new()
	skeleton.name = "Skeleton3D"
	var profile := SkeletonProfileHumanoid.new()
	for bone in profile.bone_size:
		skeleton.add_bone(profile.get_bone_name(bone))
	for bone in profile.bone_size:
		var parent := profile.get_bone_parent(bone)
		if parent != &"":
			skeleton.set_bone_parent(bone, skeleton.find_bone(parent))
		skeleton.set_bone_rest(bone, profile.get_reference_pose(bone))
	skeleton.reset_bone_poses()
	character.add_child(skeleton)
	skeleton.owner = character
	var packed := PackedScene.new()
	packed.pack(character)
	character.free()
	return packed


## The left stick walks the player too, the right stick turns its look.
func _check_gamepad(player: UltraPlayer) -> void:
	var start := player.global_position
	var look := player.look_angle
	_stick(JOY_AXIS_LEFT_Y, -1.0)
	_stick(JOY_AXIS_RIGHT_X, 1.0)
	await _physics_frames(60)
	_stick(JOY_AXIS_LEFT_Y, 0.0)
	_stick(JOY_AXIS_RIGHT_X, 0.0)
	var moved := (player.global_position - start) * Vector3(1, 0, 1)
	print("PACKAGE_CHECK left stick: moved %.2f m in 1 s" % moved.length())
	_expect(moved.length() >= MIN_DISTANCE / 2.0, "the left stick walks the player")
	_expect(not is_equal_approx(player.look_angle.x, look.x), "the right stick turns the look")


## Esc opens the options menu and pauses the game; Esc again closes it and the game runs.
func _check_options_menu(player: Node) -> void:
	var menu := player.get("options_menu") as UltraOptionsMenu
	_expect(menu != null, "the player has its options menu")
	if menu == null:
		return
	await _tap(KEY_ESCAPE)
	_expect(menu.is_open() and paused, "Esc opens the options menu and pauses the game")
	await _tap(KEY_ESCAPE)
	_expect(not menu.is_open() and not paused, "Esc again closes it and the game runs")


## F3 toggles the overlay, F4 the live cast drawing, F5 starts and ends the replay.
func _check_debug_keys(player: Node) -> void:
	var overlay := player.get_node("HUD/DebugOverlay") as UltraDebugOverlay
	var replay := player.get_node("DebugReplay") as UltraDebugReplay
	var was_visible := overlay.visible
	await _tap(KEY_F3)
	_expect(overlay.visible != was_visible, "F3 toggles the debug overlay")
	var was_drawing := overlay.draw_live
	await _tap(KEY_F4)
	_expect(overlay.draw_live != was_drawing, "F4 toggles the live cast drawing")
	await _tap(KEY_F5)
	_expect(replay.is_playing_back(), "F5 starts the replay")
	await _tap(KEY_F5)
	_expect(not replay.is_playing_back(), "F5 again ends the replay")


func _tap(key: Key) -> void:
	_key(key, true)
	await _physics_frames(2)
	_key(key, false)
	await _physics_frames(2)


func _key(key: Key, pressed: bool) -> void:
	var event := InputEventKey.new()
	event.physical_keycode = key
	event.keycode = key
	event.pressed = pressed
	Input.parse_input_event(event)


func _stick(axis: JoyAxis, value: float) -> void:
	var event := InputEventJoypadMotion.new()
	event.device = 0
	event.axis = axis
	event.axis_value = value
	Input.parse_input_event(event)


func _physics_frames(count: int) -> void:
	for i in count:
		await physics_frame


func _expect(condition: bool, what: String) -> void:
	print("PACKAGE_CHECK %s: %s" % [what, "yes" if condition else "NO"])
	if not condition:
		_failures += 1


func _fail(message: String) -> void:
	printerr("PACKAGE_CHECK failed: ", message)
	_failures += 1
