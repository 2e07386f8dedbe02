extends SceneTree
## Writes the walk and run gait presets (drivers/gait/*.tres) with their starting curves.
##
## Run once to (re)create them:
## [code]tools/godot.sh --headless -s tools/make_gait_presets.gd[/code].
## After that the .tres files are the source: tweak them in the inspector, live.

const OUT := "res://drivers/gait/"


func _init() -> void:
	var failed := 0
	failed += _save(_walk(), OUT + "walk_animation.tres")
	failed += _save(_run(), OUT + "run_animation.tres")
	quit(failed)


func _walk() -> UltraGaitAnimation:
	var a := UltraGaitAnimation.new()
	a.resource_name = "Walk"
	# The core is highest mid-stance (a walk vaults over the stance leg) and sways to it.
	a.core_y_offset_curve = _damped(_points([[0.0, -0.03], [0.5, 0.01], [1.0, -0.03]], 0, 1), 25)
	a.core_x_offset_curve = _damped(_points([[-1.0, 0.0], [0.0, -0.025], [1.0, 0.0]]), 12.5)
	a.spine_twist_curve = _damped(_points([[-1.0, 0.14], [1.0, -0.14]]), 16.7)
	a.core_tilt = deg_to_rad(-3.0)
	a.stance_half_width = 0.1
	a.stance_foot_y_offset_curve = _points([[0.0, 0.0], [1.0, 0.0]], 0, 1)
	a.swing_foot_y_offset_curve = _points([[0.0, 0.0], [0.45, 0.11], [1.0, 0.0]], 0, 1)
	a.foot_z_curve = _points([[-1.0, -1.0], [1.0, 1.0]])
	a.hand_rest = Vector3(-0.24, 0.92, -0.02)
	a.hand_x_offset_curve = _points([[-1.0, 0.0], [1.0, 0.0]])
	a.hand_y_offset_curve = _points([[0.0, 0.0], [0.5, 0.02], [1.0, 0.0]], 0, 1)
	a.hand_z_offset_curve = _points([[-1.0, 0.16], [1.0, -0.16]])
	return a


func _run() -> UltraGaitAnimation:
	var a := UltraGaitAnimation.new()
	a.resource_name = "Run"
	# A run drops into the stance leg and flies between steps: lowest mid-stance.
	a.core_y_offset_curve = _damped(_points([[0.0, 0.02], [0.4, -0.07], [1.0, 0.02]], 0, 1), 33.3)
	a.core_x_offset_curve = _damped(_points([[-1.0, 0.0], [0.0, -0.015], [1.0, 0.0]]), 16.7)
	a.spine_twist_curve = _damped(_points([[-1.0, 0.26], [1.0, -0.26]]), 25)
	a.core_tilt = deg_to_rad(-9.0)
	a.stance_half_width = 0.07
	a.stance_foot_y_offset_curve = _points([[0.0, 0.0], [1.0, 0.0]], 0, 1)
	a.swing_foot_y_offset_curve = _points([[0.0, 0.02], [0.5, 0.3], [1.0, 0.02]], 0, 1)
	a.foot_z_curve = _points([[-1.0, -1.0], [1.0, 1.0]])
	a.hand_rest = Vector3(-0.22, 1.08, -0.08)
	a.hand_x_offset_curve = _points([[-1.0, 0.03], [0.0, 0.0], [1.0, 0.03]])
	a.hand_y_offset_curve = _points([[0.0, 0.0], [0.5, 0.06], [1.0, 0.0]], 0, 1)
	a.hand_z_offset_curve = _points([[-1.0, 0.3], [1.0, -0.3]])
	return a


## A curve through [param pairs] ([x, y]) on the domain [x0, x1], smooth between the points.
func _points(pairs: Array, x0: float = -1.0, x1: float = 1.0) -> Curve:
	var curve := Curve.new()
	curve.min_domain = x0
	curve.max_domain = x1
	var low := 0.0
	var high := 0.0
	for pair: Array in pairs:
		low = minf(low, pair[1] as float)
		high = maxf(high, pair[1] as float)
	curve.min_value = low - 0.05
	curve.max_value = high + 0.05
	for pair: Array in pairs:
		curve.add_point(Vector2(pair[0] as float, pair[1] as float))
	curve.bake()
	return curve


func _damped(curve: Curve, smoothness: float) -> UltraDampingCurve:
	var damping := UltraDampingCurve.new()
	damping.curve = curve
	damping.smoothness = smoothness
	return damping


func _save(resource: Resource, path: String) -> int:
	DirAccess.make_dir_recursive_absolute(ProjectSettings.globalize_path(path.get_base_dir()))
	var error := ResourceSaver.save(resource, path)
	print("%s: %s" % [path, error_string(error)])
	return 0 if error == OK else 1
