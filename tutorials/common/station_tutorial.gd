extends Node3D
## The scaffolding the station tutorials share (08 parkour, 10 ledges and walls, 11 your own
## character): one station per idea, each with a sign, a number key that teleports the player to
## it, and the panel — the station's press and rule, the state, the last switches and the
## player's casts, drawn live.
##
## A tutorial extends this script ([code]extends "res://tutorials/common/station_tutorial.gd"
## [/code]), fills [member stations], [member station_actions] and [member station_keys] (and
## [member help], [member moves], [member look_pitch], [member sign_offset]) in its
## [code]_init()[/code], and says where each station starts ([method spawn_point]). Its scene has
## a [ParkourPlayer] named [code]%Player[/code] and a [RichTextLabel] named [code]%Status[/code].
## [br]Every physics frame the player's casts ([method UltraPlayer.get_last_frame_casts], sent by
## [signal UltraPlayer.frame_casts_finished]) are drawn with UltraFrameDrawer.draw_cast(): green
## when a cast did what it was meant to (hit when a hit was intended, miss otherwise), red when
## not. When a state of [member moves] starts or ends, the casts of the deciding frame stay drawn
## for [constant DECISION_SECONDS], so you can look at why it happened.

const UltraFrameDrawer := preload("res://addons/ultraversal/debug_draw/ultra_frame_drawer.gd")

## Seconds the casts of a deciding frame stay drawn.
const DECISION_SECONDS := 2.0
## How many of the last switches the panel lists.
const HISTORY_LENGTH := 5

## The stations, in key order: each a Dictionary with at least [code]"name"[/code] (its sign is
## the node [code]<name>Sign[/code]), [code]"press"[/code] (what to do) and [code]"rule"[/code]
## (why it happens); [code]"casts"[/code] (which casts decide it) when it has them.
var stations: Array[Dictionary] = []
## The teleport actions, one a station, registered by [method ensure_station_actions] when the
## project lacks them.
var station_actions: Array[StringName] = []
## The keys of [member station_actions], in the same order.
var station_keys: Array[Key] = []
## The panel's first lines (BBCode): the tutorial's title and its keys.
var help := ""
## The states whose start or end keeps the deciding frame's casts drawn.
var moves: Array[String] = []
## The look pitch after a teleport, radians.
var look_pitch := 0.0
## Where a station's sign stands from its spawn point, metres (world axes).
var sign_offset := Vector3(2.3, 1.6, -2.5)
## Whether the panel shows the horizontal speed (true) or the whole velocity's.
var horizontal_speed := false
## The station the player was last sent to (an index into [member stations]).
var station := 0
## The casts of the frame that last started or ended a move (drawn for
## [constant DECISION_SECONDS]).
var decision_casts: Array[UltraCastRecord] = []

var _history: Array[String] = []

@onready var _player: ParkourPlayer = %Player
@onready var _status: RichTextLabel = %Status


## Adds the player's actions and [param actions] on [param keys] (in order) to the InputMap when
## the project lacks them.
static func ensure_station_actions(actions: Array[StringName], keys: Array[Key]) -> void:
	UltraInputActions.ensure_registered()
	var by_action: Dictionary[StringName, Key] = {}
	for i in mini(actions.size(), keys.size()):
		by_action[actions[i]] = keys[i]
	UltraInputActions.ensure_key_actions(by_action)


## Groups a cast id by what made it: [code]vault/left_hand/2,0[/code] →
## [code]vault/left_hand[/code] (the index of a ray in its array is dropped).
static func cast_group(id: String) -> String:
	var last := id.get_file()
	if id.contains("/") and not last.is_empty() and last[0] >= "0" and last[0] <= "9":
		return id.get_base_dir()
	return id


## [param records] by group: [code]vault/left_hand 2/5[/code] (succeeded / made), coloured
## green when all succeeded, red when none did.
static func summarize(records: Array[UltraCastRecord]) -> String:
	var made: Dictionary[String, int] = {}
	var good: Dictionary[String, int] = {}
	for record in records:
		var group := cast_group(record.id)
		made[group] = made.get(group, 0) + 1
		good[group] = good.get(group, 0) + (1 if record.success else 0)
	var parts: Array[String] = []
	for group: String in made:
		var colour := "#4dff66" if good[group] == made[group] else "#ffca5f"
		if good[group] == 0:
			colour = "#ff4d4d"
		parts.append("[color=%s]%s %d/%d[/color]" % [colour, group, good[group], made[group]])
	return "-" if parts.is_empty() else "  ".join(parts)


## Draws [param records] with UltraFrameDrawer for [param duration] seconds (0: one frame).
## [br]The frame drawer keeps a sweep (a motion cast) at least half a second, so its travelling
## copy can be seen; drawn live, one a frame, they would pile up behind the body (the crawl's
## stand-up sweep), so a live sweep is drawn for this frame only, start, end and path.
static func draw_casts(records: Array[UltraCastRecord], duration: float = 0.0) -> void:
	for record in records:
		var cast := record.to_dictionary()
		if duration > 0.0 or not cast.has("motion"):
			UltraFrameDrawer.draw_cast(cast, duration)
			continue
		var shape := UltraFrameDrawer.shape_from(
			cast.get("shape") as Dictionary if cast.get("shape") is Dictionary else {}
		)
		var colour := (
			UltraFrameDrawer.SUCCESS_COLOR if record.success else UltraFrameDrawer.FAILURE_COLOR
		)
		UltraDebugDraw.motion(
			UltraFrameDrawer.transform(cast.get("transform")),
			shape,
			UltraFrameDrawer.vector(cast.get("motion"), Vector3.ZERO),
			colour,
			0.0
		)


## [param steps] (of [code]tools/tour.gd[/code]) without their [code]shot[/code] steps: the same
## input, for a test to play.
static func without_shots(steps: Array[Dictionary]) -> Array[Dictionary]:
	var moves: Array[Dictionary] = []
	for step in steps:
		if not step.has("shot"):
			moves.append(step)
	return moves


func _ready() -> void:
	ensure_station_actions(station_actions, station_keys)
	add_signs()
	_player.third_person = true
	if _player.hud_label != null:
		_player.hud_label.hide()  # The panel shows the state and the speed.
	_player.frame_casts_finished.connect(_on_frame_casts_finished)
	StateMachine.state_switched.connect(_on_state_switched)
	teleport(0)


func _physics_process(_delta: float) -> void:
	for i in station_actions.size():
		if Input.is_action_just_pressed(station_actions[i]):
			teleport(i)


func _process(_delta: float) -> void:
	_status.text = describe()


## Where station [param index] starts (feet, global). Each tutorial says where; the default is
## the scene's origin.
func spawn_point(_index: int) -> Vector3:
	return Vector3.ZERO


## Sends the player to station [param index]: standing at its spawn, looking down its lane (−Z).
func teleport(index: int) -> void:
	station = clampi(index, 0, stations.size() - 1)
	var at := spawn_point(station)
	_player.velocity = Vector3.ZERO
	_player.global_position = at
	_player.previous_position = at
	_player.previous_velocity = Vector3.ZERO
	_player.look_angle = Vector2(0.0, look_pitch)
	_player.body_y_rotation = 0.0
	var current := StateMachine.get_current_state(_player)
	if current != null and not current is ParkourDefault:
		StateMachine.switch_state(_player, ParkourDefault, self)
	decision_casts.clear()


## The panel's text: [member help], the station's press and rule, the state, the last switches,
## the tutorial's own lines ([method status_lines]) and this frame's casts by group (how many
## succeeded).
func describe() -> String:
	var info: Dictionary = stations[station] if station < stations.size() else {}
	var lines: Array[String] = [help, ""]
	lines.append("[b]%d %s[/b] — %s" % [station + 1, info.get("name", ""), info.get("press", "")])
	lines.append("[i]%s[/i]" % info.get("rule", ""))
	var state := StateMachine.get_current_state(_player)
	var speed := _player.velocity_h.length() if horizontal_speed else _player.velocity.length()
	lines.append(
		(
			"State: [color=#8eef97][b]%s[/b][/color]   %.1f m/s   last: %s"
			% ["-" if state == null else String(state.name), speed, " → ".join(_history)]
		)
	)
	lines.append_array(status_lines())
	lines.append("Casts this frame: " + summarize(_player.get_last_frame_casts()))
	if not decision_casts.is_empty():
		lines.append("Deciding frame: " + summarize(decision_casts))
	return "\n".join(lines)


## The tutorial's own panel lines, between the state and the casts (none by default).
func status_lines() -> Array[String]:
	return []


## A sign for every station, [member sign_offset] from its spawn point: its number, name, what
## to press and (when it has them) which casts decide it.
func add_signs() -> void:
	for i in stations.size():
		var info: Dictionary = stations[i]
		var label := Label3D.new()
		label.name = "%sSign" % info["name"]
		label.text = "%d  %s\n%s" % [i + 1, info["name"], info.get("press", "")]
		if info.has("casts"):
			label.text += "\ncasts: %s" % info["casts"]
		label.billboard = BaseMaterial3D.BILLBOARD_ENABLED
		label.pixel_size = 0.004
		label.font_size = 32
		label.outline_size = 8
		label.width = 600.0
		label.autowrap_mode = TextServer.AUTOWRAP_WORD_SMART
		label.position = spawn_point(i) + sign_offset
		add_child(label)


func _on_frame_casts_finished(records: Array[UltraCastRecord]) -> void:
	draw_casts(records)


func _on_state_switched(entity: Node, switch: UltraStateSwitch) -> void:
	if entity != _player:
		return
	var to := String(switch.to_state.name)
	var from := "" if switch.from_state == null else String(switch.from_state.name)
	_history.append(to)
	if _history.size() > HISTORY_LENGTH:
		_history.pop_front()
	if moves.has(to) or moves.has(from):
		# The switch is applied before the player closes the frame's cast list: these are the
		# casts that decided it.
		decision_casts = _player.get_frame_casts()
		if decision_casts.is_empty():
			# A state that casts nothing (LandingContact) decided on the frame before's casts.
			decision_casts = _player.get_last_frame_casts()
		draw_casts(decision_casts, DECISION_SECONDS)
