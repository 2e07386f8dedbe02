extends SceneTree
## Benchmark of the player in the air and on a ledge: what the ledge abilities cost.
##
## Prints [code]BENCH <name> <value> <unit>[/code] lines, each one full player frame in
## microseconds, measured as in bench_player.gd (the frame time with [constant CROWD] players
## minus the frame time of the same level without them, divided by [constant CROWD]; the best of
## [constant ROUNDS]):
## [br]- [code]player_frame_falling[/code]: falling in open air (CatchLedge casts its forward
## rays and finds nothing).
## [br]- [code]player_frame_airborne_near_wall[/code]: falling with forward held against a wall
## too tall to catch: every ledge check runs every frame (the forward rays hit, the top rays
## start inside the wall and are refused).
## [br]- [code]player_frame_hanging[/code]: hanging on a ledge (Hanging: the body placed at the
## hang, the feet rays, the hands on the edge; ClimbUp, Shimmy, WallJump and Drop idle).
## Run: [code]make bench[/code].

## What the crowd does.
enum Setup { FALLING, NEAR_WALL, HANGING }

const BenchPlayer := preload("bench_player.gd")
const CROWD := 24
const FRAMES := 120
const WARMUP_FRAMES := 20
const ROUNDS := 5
## Where the players start falling, metres above the floor.
const AIR_HEIGHT := 300.0
## How far in front of the players the wall's face is, metres.
const WALL_GAP := 0.45


func _initialize() -> void:
	_run.call_deferred()


func _run() -> void:
	# Measured with the scenes' own settings, not the options this machine saved.
	ProjectSettings.set_setting(UltraSettings.FILE_SETTING, "")
	print("# Godot %s, %s" % [Engine.get_version_info()["string"], OS.get_processor_name()])
	UltraInputActions.ensure_registered()
	var best: Array[float] = [INF, INF, INF]
	for round in ROUNDS:
		for setup: Setup in [Setup.FALLING, Setup.NEAR_WALL, Setup.HANGING]:
			var empty := await _frame_usec(0, setup)
			var crowd := await _frame_usec(CROWD, setup)
			best[setup] = minf(best[setup], maxf(crowd - empty, 0.0) / CROWD)
	print("BENCH player_frame_falling %.1f us" % best[Setup.FALLING])
	print("BENCH player_frame_airborne_near_wall %.1f us" % best[Setup.NEAR_WALL])
	print("BENCH player_frame_hanging %.1f us" % best[Setup.HANGING])
	quit()


## The mean frame time, microseconds, of a level with [param count] players in [param setup].
func _frame_usec(count: int, setup: Setup) -> float:
	var level := Node3D.new()
	root.add_child(level)
	CourseGeometry.flat_floor(level, Vector2(400.0, 400.0))
	var face_z := 150.0 - WALL_GAP
	var wall_top := AIR_HEIGHT + 100.0 if setup == Setup.NEAR_WALL else 3.0
	if setup != Setup.FALLING:
		CourseGeometry.box(
			level,
			Vector3(CROWD * 3.0 + 10.0, wall_top, 2.0),
			Transform3D(Basis.IDENTITY, Vector3(0.0, wall_top * 0.5, face_z - 1.0))
		)
	var players: Array[ParkourPlayer] = []
	for i in count:
		var player := BenchPlayer.simulated_player(i, count)
		if setup != Setup.HANGING:
			player.position.y = AIR_HEIGHT
		level.add_child(player)
		players.append(player)
	if setup == Setup.NEAR_WALL:
		Input.action_press(UltraInputActions.MOVE_FORWARD)
	await physics_frame
	if setup == Setup.HANGING:
		for player in players:
			_hang(player, face_z, wall_top)
	for i in WARMUP_FRAMES:
		await physics_frame
	var start := Time.get_ticks_usec()
	for i in FRAMES:
		await process_frame
	var elapsed := Time.get_ticks_usec() - start
	Input.action_release(UltraInputActions.MOVE_FORWARD)
	root.remove_child(level)
	level.free()
	return float(elapsed) / FRAMES


## Puts [param player] on the ledge at [param top] of the wall whose face is at
## [param face_z], in Hanging.
func _hang(player: ParkourPlayer, face_z: float, top: float) -> void:
	var data := (player.get_node("Abilities/CatchLedge") as ParkourCatchLedge).ledge_data
	var x := player.global_position.x
	var grip_z := face_z - data.grip_inset
	data.set_hands(
		Vector3(x - data.hand_half_spacing, top, grip_z),
		Vector3(x + data.hand_half_spacing, top, grip_z),
		Vector3.BACK
	)
	data.hang_floor = -INF
	var server := root.get_node(^"StateMachine") as UltraComponent.StateMachineScript
	server.switch_state(player, ParkourHanging)
