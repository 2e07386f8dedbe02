extends SceneTree
## Benchmarks of the limb IK and the player model's animators.
##
## Prints [code]BENCH <name> <value> <unit>[/code] lines (and [code]#[/code] notes):
## [br]- [code]ik_solve_gdscript[/code]: one UltraLimbIK.solve() call, pure math.
## [br]- [code]ik_solve_native_twoboneik3d[/code]: one skeleton update by Godot's native
## [TwoBoneIK3D] on the mannequin's left arm. A native solve cannot be called on its own, so
## this is timed inside the skeleton update: from a marker modifier placed first to the IK's
## [signal SkeletonModifier3D.modification_processed]. [code]ik_update_gdscript_limb_animator
## [/code] is the same measurement with [UltraLimbAnimator] in its place, and the ratio compares
## those two (like with like).
## [br]- [code]anim_update_per_character_N[/code]: torso + head + four limbs on N mannequins,
## parameters changing every frame, timed per skeleton update from the marker to the end of
## [UltraPlayerModel]'s slot publishing on [signal Skeleton3D.skeleton_updated] (meshes
## removed: the animators are timed, not the bone attachments).
## [br]Every figure is the best of [constant ROUNDS] runs (the machines are shared).
## [br]Run: [code]make bench[/code] (or [code]tools/godot.sh --fixed --headless --path .
## --script res://tests/bench/bench_ik.gd[/code]).

const UltraLimbIK := preload("res://addons/ultraversal/ik/ultra_limb_ik.gd")
const UltraLimbPose := preload("res://addons/ultraversal/ik/ultra_limb_pose.gd")
const MANNEQUIN := preload("res://scenes/mannequin/mannequin.tscn")
const SOLVES := 50000
const IK_SKELETONS := 64
const IK_FRAMES := 200
const ANIM_FRAMES := 120
const WARMUP_FRAMES := 10
## Each figure is the best of this many runs.
const ROUNDS := 3

var _elapsed_usec := 0
var _samples := 0
var _counting := false


## Records when the skeleton update reaches it (put first among the modifiers).
class StartMarker:
	extends SkeletonModifier3D
	var started_usec := 0

	func _process_modification_with_delta(_delta: float) -> void:
		started_usec = Time.get_ticks_usec()


func _initialize() -> void:
	_run.call_deferred()


func _run() -> void:
	print("# Godot %s, %s" % [Engine.get_version_info()["string"], OS.get_processor_name()])
	# The best of ROUNDS interleaved runs: this machine is shared, and noise only adds time.
	var gdscript_solve := INF
	var native := INF
	var ours := INF
	for round in ROUNDS:
		gdscript_solve = minf(gdscript_solve, _bench_solver())
		native = minf(native, await _bench_limb_update(true, round == 0))
		ours = minf(ours, await _bench_limb_update(false, round == 0))
	print("BENCH ik_solve_gdscript %.3f us" % gdscript_solve)
	print("BENCH ik_solve_native_twoboneik3d %.3f us" % native)
	print("BENCH ik_update_gdscript_limb_animator %.3f us" % ours)
	print("BENCH ik_ratio_gdscript_vs_native %.2f x" % (ours / maxf(native, 1e-6)))
	print(
		(
			"# native TwoBoneIK3D is timed per skeleton update (one arm), the same way as"
			+ " ik_update_gdscript_limb_animator; the ratio compares those two"
		)
	)
	for n: int in [1, 50, 200]:
		var per_character := INF
		for round in ROUNDS:
			per_character = minf(per_character, await _bench_characters(n))
		print("BENCH anim_update_per_character_%d %.3f us" % [n, per_character])
	quit(0)


#region Pure solver
func _bench_solver() -> float:
	var rng := RandomNumberGenerator.new()
	rng.seed = 1
	var targets := PackedVector3Array()
	for i in 1024:
		var dir := Vector3(rng.randf_range(-1, 1), rng.randf_range(-1, 1), rng.randf_range(-1, 1))
		targets.append(dir.normalized() * rng.randf_range(0.1, 0.6))
	var pose := UltraLimbPose.new()
	var bend := Vector3(-0.3, 0.0, 1.0)
	# Warm up, then time.
	for i in 1000:
		UltraLimbIK.solve(Vector3.ZERO, targets[i & 1023], 0.28, 0.26, bend, 0.1, 0.2, pose)
	var start := Time.get_ticks_usec()
	for i in SOLVES:
		UltraLimbIK.solve(Vector3.ZERO, targets[i & 1023], 0.28, 0.26, bend, 0.1, 0.2, pose)
	# Loop overhead (a few per cent) is included: the figure errs on the slow side.
	return float(Time.get_ticks_usec() - start) / SOLVES


#endregion


#region One limb: native TwoBoneIK3D vs UltraLimbAnimator
func _bench_limb_update(native: bool, report: bool) -> float:
	var holder := Node3D.new()
	root.add_child(holder)
	var targets: Array[Node3D] = []
	var markers: Array[StartMarker] = []
	var max_miss := 0.0
	for i in IK_SKELETONS:
		var skeleton := _bare_skeleton()
		skeleton.position = Vector3(i * 2.0, 0, 0)
		holder.add_child(skeleton)
		var target := Node3D.new()
		holder.add_child(target)
		targets.append(target)
		var marker := StartMarker.new()
		skeleton.add_child(marker)
		markers.append(marker)
		var last: SkeletonModifier3D
		if native:
			var pole := Node3D.new()
			holder.add_child(pole)
			pole.global_position = skeleton.global_position + Vector3(-0.6, 1.4, 0.8)
			var ik := TwoBoneIK3D.new()
			skeleton.add_child(ik)
			ik.setting_count = 1
			ik.set_root_bone_name(0, "LeftUpperArm")
			ik.set_middle_bone_name(0, "LeftLowerArm")
			ik.set_end_bone_name(0, "LeftHand")
			ik.set_target_node(0, ik.get_path_to(target))
			ik.set_pole_node(0, ik.get_path_to(pole))
			last = ik
		else:
			var limb := UltraLimbAnimator.new()
			limb.limb = UltraLimbAnimator.Limb.LEFT_ARM
			limb.bend_vector = Vector3(-0.3, 0.0, 1.0)
			skeleton.add_child(limb)
			limb.target_node = target
			last = limb
		last.modification_processed.connect(_on_update_done.bind(marker))
		if i == 0:
			skeleton.skeleton_updated.connect(
				func() -> void:
					var hand := (
						skeleton.global_transform
						* (skeleton.get_bone_global_pose(skeleton.find_bone("LeftHand")).origin)
					)
					max_miss = maxf(max_miss, hand.distance_to(target.global_position))
			)
	var usec := await _time_frames(
		IK_FRAMES,
		func(frame: int) -> void:
			for i in targets.size():
				var s := float(frame + i) * 0.05
				targets[i].global_position = Vector3(
					i * 2.0 - 0.3 - 0.15 * sin(s), 1.2 + 0.15 * cos(s * 0.7), -0.25 - 0.1 * sin(s)
				)
	)
	if report:
		print(
			(
				"# %s: largest hand-to-target distance %.6f m"
				% ["TwoBoneIK3D" if native else "UltraLimbAnimator", max_miss]
			)
		)
	holder.free()
	return usec


#endregion


#region Whole characters
func _bench_characters(count: int) -> float:
	var holder := Node3D.new()
	root.add_child(holder)
	var models: Array[UltraPlayerModel] = []
	for i in count:
		var model := MANNEQUIN.instantiate() as UltraPlayerModel
		for child in model.skeleton.get_children():
			if child is BoneAttachment3D:
				child.free()
		var marker := StartMarker.new()
		model.skeleton.add_child(marker)
		model.skeleton.move_child(marker, 0)
		model.position = Vector3(float(i % 20) * 2.0, 0.0, float(i / 20) * 2.0)
		holder.add_child(model)
		# Ends after the model published its slots (it connected first, on entering the tree).
		model.skeleton.skeleton_updated.connect(_on_update_done.bind(marker))
		models.append(model)
	var usec := await _time_frames(
		ANIM_FRAMES,
		func(frame: int) -> void:
			for i in models.size():
				_drive(models[i], float(frame) / 60.0 + i * 0.1)
	)
	holder.free()
	return usec


## Changes every animator's parameters, as drivers would.
static func _drive(model: UltraPlayerModel, t: float) -> void:
	var torso := model.torso
	torso.core_y_offset = -0.05 - 0.05 * sin(t * 6.0)
	torso.core_x_offset = 0.02 * sin(t * 3.0)
	torso.core_yaw = 0.3 * sin(t)
	torso.core_tilt = 0.1 * sin(t * 2.0)
	torso.core_lean = 0.05 * cos(t * 3.0)
	torso.spine_twist = 0.2 * sin(t * 3.0)
	torso.spine_curl = -0.1 + 0.1 * sin(t)
	model.head.look_angle = Vector2(0.4 * sin(t), 0.5 * cos(t * 0.5))
	var swing := sin(t * 6.0)
	model.left_arm.target_position = Vector3(-0.3, 1.0 + 0.05 * swing, -0.15 * swing)
	model.right_arm.target_position = Vector3(0.3, 1.0 - 0.05 * swing, 0.15 * swing)
	model.left_leg.target_position = Vector3(-0.1, 0.1 + 0.08 * maxf(swing, 0.0), -0.3 * swing)
	model.right_leg.target_position = Vector3(0.1, 0.1 + 0.08 * maxf(-swing, 0.0), 0.3 * swing)
	model.left_leg.joint_spin_angle = 0.1 * swing


#endregion


## Runs [param frames] frames, calling [param drive] before each; returns the mean time of one
## timed skeleton update (microseconds), warm-up frames excluded.
func _time_frames(frames: int, drive: Callable) -> float:
	_elapsed_usec = 0
	_samples = 0
	for frame in frames + WARMUP_FRAMES:
		_counting = frame >= WARMUP_FRAMES
		drive.call(frame)
		await process_frame
	_counting = false
	return float(_elapsed_usec) / maxi(_samples, 1)


func _on_update_done(marker: StartMarker) -> void:
	if _counting:
		_elapsed_usec += Time.get_ticks_usec() - marker.started_usec
		_samples += 1


## A skeleton with the mannequin's bones and nothing else.
func _bare_skeleton() -> Skeleton3D:
	var model := MANNEQUIN.instantiate() as UltraPlayerModel
	var source := model.skeleton
	var skeleton := Skeleton3D.new()
	for bone in source.get_bone_count():
		skeleton.add_bone(source.get_bone_name(bone))
	for bone in source.get_bone_count():
		skeleton.set_bone_parent(bone, source.get_bone_parent(bone))
		skeleton.set_bone_rest(bone, source.get_bone_rest(bone))
	skeleton.reset_bone_poses()
	model.free()
	return skeleton
