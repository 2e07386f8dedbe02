extends ProjectTest
## Tutorial 06 played headless at 60 Hz: the walker's gait advances with its speed, faster when
## running, and the mannequin's feet follow the gait — the stance foot on the belt, the swing
## foot lifted mid-step. Feet are read during [signal Skeleton3D.skeleton_updated], when the
## modified pose exists.

const SCENE := "res://tutorials/06_gait/gait_tutorial.tscn"
const Walker := preload("res://tutorials/06_gait/walker.gd")
## Physics frames for the speed to settle after a key (smoothness 3: 1/256 of the change left).
const SETTLE_FRAMES := 160

var level: Node3D
var walker: Walker
var model: UltraPlayerModel
## The last skeleton update: ankle heights (world y) and the gait at that moment.
var left_ankle_y := NAN
var right_ankle_y := NAN
var captured_progress := NAN
var captured_phase := true
var captures := 0


func before_each() -> void:
	super()
	captures = 0
	left_ankle_y = NAN
	right_ankle_y = NAN
	captured_progress = NAN
	captured_phase = true
	level = add_scene(SCENE) as Node3D
	walker = level.get_node("%Walker") as Walker
	model = level.get_node("%Mannequin") as UltraPlayerModel
	model.skeleton.skeleton_updated.connect(_capture)
	await step_physics(2)


func after_each() -> void:
	super()


func _capture() -> void:
	var skeleton := model.skeleton
	left_ankle_y = (
		(skeleton.global_transform * skeleton.get_bone_global_pose(skeleton.find_bone("LeftFoot")))
		. origin
		. y
	)
	right_ankle_y = (
		(skeleton.global_transform * skeleton.get_bone_global_pose(skeleton.find_bone("RightFoot")))
		. origin
		. y
	)
	captured_progress = walker.gait.step_progress
	captured_phase = walker.gait.phase
	captures += 1


## The stance switches and cycles completed over [param frames] frames at the current speed.
func _count_over(frames: int) -> Vector2i:
	var steps := walker.gait.stance_switch_count
	var cycles := walker.gait.cycle_count
	await step_physics(frames)
	return Vector2i(walker.gait.stance_switch_count - steps, walker.gait.cycle_count - cycles)


func test_the_scene_starts_walking_and_the_gait_advances() -> void:
	var start_steps := walker.gait.stance_switch_count
	await step_physics(90)
	assert_gt(walker.speed, 0.5, "the slider's start speed is reached")
	assert_gt(walker.gait.stance_switch_count, start_steps, "steps were taken")
	assert_gt(captures, 0, "the mannequin's skeleton updated")
	assert_no_engine_errors()


func test_running_completes_cycles_faster_than_walking() -> void:
	await tap(&"gait_speed_walk")
	await step_physics(SETTLE_FRAMES)
	assert_almost_eq(walker.speed, walker.walk_top_speed, 0.02, "walking at the walk top speed")
	assert_almost_eq(walker.weight, 0.0, 1e-6, "pure walk")
	var walking := await _count_over(180)
	await tap(&"gait_speed_run")
	await step_physics(SETTLE_FRAMES)
	assert_almost_eq(walker.speed, walker.run_top_speed, 0.05, "running at the run top speed")
	assert_gt(walker.weight, 0.98, "(almost) pure run")
	var running := await _count_over(180)
	assert_gt(walking.x, 3, "walking takes steps")
	assert_gt(running.y, walking.y, "more cycles in the same time when running")
	assert_gt(running.x, walking.x + 2, "more steps in the same time when running")
	assert_no_engine_errors()


func test_stopping_freezes_the_cycle() -> void:
	await tap(&"gait_speed_stop")
	await step_physics(SETTLE_FRAMES * 2)
	var cycle := walker.gait.cycle
	await step_physics(30)
	assert_almost_eq(walker.gait.cycle, cycle, 0.01, "the cycle hardly moves at speed ~0")


func test_stance_foot_is_on_the_belt_and_swing_foot_lifted_mid_step() -> void:
	await tap(&"gait_speed_walk")
	await step_physics(SETTLE_FRAMES)
	var checked := 0
	for i in 240:
		await step_physics(1)
		await get_tree().process_frame
		if captured_progress < 0.4 or captured_progress > 0.6:
			continue
		var stance_y := left_ankle_y if captured_phase else right_ankle_y
		var swing_y := right_ankle_y if captured_phase else left_ankle_y
		# The ankle is ankle_height above the sole; the belt's top is y = 0.
		assert_almost_eq(stance_y - walker.ankle_height, 0.0, 0.01, "stance sole on the belt")
		assert_gt(swing_y - walker.ankle_height, 0.06, "swing foot lifted mid-step")
		checked += 1
	assert_gt(checked, 4, "several mid-step frames checked")
	assert_no_engine_errors()


func test_editing_the_walk_preset_changes_the_next_frame() -> void:
	await tap(&"gait_speed_walk")
	await step_physics(SETTLE_FRAMES)
	var curve := walker.walk_animation.swing_foot_y_offset_curve
	var peak_before := _peak(curve)
	await tap(&"gait_high_steps")
	assert_almost_eq(_peak(curve), peak_before * 2.0, 1e-5, "H doubled the preset's swing curve")
	await step_physics(1)
	var pose := walker.pose
	var swing := pose.right_foot if walker.gait.phase else pose.left_foot
	assert_almost_eq(
		swing.y, curve.sample(walker.gait.step_progress), 1e-5, "the pose samples the edited curve"
	)
	await tap(&"gait_high_steps")
	assert_almost_eq(_peak(curve), peak_before, 1e-5, "H again restores the preset")


func test_the_read_outs_show_the_speed_and_the_pose() -> void:
	await step_physics(1)
	await get_tree().process_frame
	var speed_label := level.get_node("%SpeedLabel") as Label
	var pose_label := level.get_node("%PoseLabel") as Label
	assert_true(speed_label.text.contains("blend weight"), speed_label.text)
	assert_true(pose_label.text.contains("left foot"), pose_label.text)


static func _peak(curve: Curve) -> float:
	var peak := -INF
	for i in curve.point_count:
		peak = maxf(peak, curve.get_point_position(i).y)
	return peak
