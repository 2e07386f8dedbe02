extends ProjectTest
## NaturalBodyRotation: the pure rule (soft and hard thresholds, damping) and the helper turning a
## real player's body after its look.

const ProbeState := preload("res://tests/player/fixtures/probe_state.gd")
const SOFT := 0.5
const HARD := 1.2
## λ: halvings per second; one half-life is 1/λ seconds.
const SMOOTH := 10.0

var player: UltraPlayer
var idle: ProbeState
var turning: ProbeState
var helper: UltraNaturalBodyRotationHelper


func _follow(body: float, target: float, look: float, delta: float = 1.0 / 60.0) -> Vector2:
	return UltraNaturalBodyRotationConfig.follow(body, target, look, SOFT, HARD, SMOOTH, delta)


#region The rule
func test_no_turning_inside_the_soft_threshold() -> void:
	var result := _follow(0.0, 0.0, SOFT * 0.9)
	assert_eq(result.x, 0.0, "the head turns, the body stays")
	assert_eq(result.y, 0.0, "the target stays")


func test_past_the_soft_threshold_the_body_damps_towards_the_look() -> void:
	var result := _follow(0.0, 0.0, 1.0, 1.0 / SMOOTH)
	assert_almost_eq(result.y, 1.0, 1e-6, "the target becomes the look")
	assert_almost_eq(result.x, 0.5, 1e-6, "one half-life covers half the turn: 1 − 2^(−1)")
	var two := _follow(0.0, 0.0, 1.0, 2.0 / SMOOTH)
	assert_almost_eq(two.x, 0.75, 1e-6, "two half-lives: three quarters")


func test_damping_is_frame_rate_independent() -> void:
	var at_60 := 0.0
	for i in 6:
		at_60 = UltraNaturalBodyRotationConfig.damp_angle(at_60, 1.0, SMOOTH, 1.0 / 60.0)
	var at_20 := 0.0
	for i in 2:
		at_20 = UltraNaturalBodyRotationConfig.damp_angle(at_20, 1.0, SMOOTH, 1.0 / 20.0)
	assert_almost_eq(at_60, at_20, 1e-6)


func test_body_is_clamped_to_the_hard_threshold() -> void:
	var result := UltraNaturalBodyRotationConfig.follow(0.0, 0.0, 2.0, SOFT, HARD, 0.01, 1.0 / 60.0)
	assert_almost_eq(result.x, 2.0 - HARD, 1e-6, "dragged to the hard limit at once")
	var other_way := UltraNaturalBodyRotationConfig.follow(
		0.0, 0.0, -2.0, SOFT, HARD, 0.01, 1.0 / 60.0
	)
	assert_almost_eq(other_way.x, -2.0 + HARD, 1e-6)


func test_turns_the_short_way_across_the_seam() -> void:
	var inside := _follow(3.0, 3.0, -3.0)
	assert_eq(inside.x, 3.0, "0.28 rad apart across ±π: inside the soft threshold")
	var past := _follow(2.5, 2.5, -2.5, 1.0 / SMOOTH)
	assert_almost_eq(
		angle_difference(2.5, past.x), (TAU - 5.0) * 0.5, 1e-5, "half of the short way"
	)


func test_zero_smoothness_snaps() -> void:
	var snap := UltraNaturalBodyRotationConfig.follow(0.0, 0.0, 1.0, SOFT, HARD, 0.0, 1.0 / 60.0)
	assert_almost_eq(snap.x, 1.0, 1e-6)


#endregion


#region On a player
func _build() -> void:
	var level := add_node(LevelBuilder.new()) as LevelBuilder
	level.add_floor()
	idle = ProbeState.new()
	idle.name = "Idle"
	turning = ProbeState.new()
	turning.name = "Turning"
	helper = UltraNaturalBodyRotationHelper.new()
	helper.config = UltraNaturalBodyRotationConfig.new()
	helper.config.head_follow_angle_soft_threshold = SOFT
	helper.config.head_follow_angle_hard_threshold = HARD
	helper.config.rotation_smoothness = SMOOTH
	turning.add_child(helper)
	player = level.add_player(Vector3.ZERO, [idle, turning] as Array[UltraState])
	await step_physics(1)


func test_player_body_stays_while_the_look_is_within_the_soft_threshold() -> void:
	await _build()
	idle.switch_state(turning)
	player.look_angle.x = SOFT * 0.8
	await step_physics(30)
	assert_eq(player.body_y_rotation, 0.0)


func test_player_body_follows_past_the_soft_threshold_and_never_lags_past_the_hard() -> void:
	await _build()
	idle.switch_state(turning)
	player.look_angle.x = SOFT * 1.5
	await step_physics(60)
	assert_almost_eq(player.body_y_rotation, SOFT * 1.5, 0.01, "caught up with the look")
	var worst := 0.0
	for i in 40:
		player.look_angle.x += 0.15
		await step_physics(1)
		worst = maxf(worst, absf(angle_difference(player.body_y_rotation, player.look_angle.x)))
	assert_lte(worst, HARD + 1e-4, "never further than the hard threshold")
	assert_gt(worst, SOFT, "it did lag behind the fast look")


func test_enter_targets_the_look() -> void:
	await _build()
	player.look_angle.x = SOFT * 0.5
	idle.switch_state(turning)
	assert_almost_eq(helper.target_yaw, SOFT * 0.5, 1e-6)
	await step_physics(60)
	assert_almost_eq(player.body_y_rotation, SOFT * 0.5, 0.01, "turned to face the look on enter")


func test_inactive_state_does_not_turn_the_body() -> void:
	await _build()
	player.look_angle.x = 1.0
	await step_physics(20)
	assert_eq(player.body_y_rotation, 0.0, "the helper's state is not active")
#endregion
