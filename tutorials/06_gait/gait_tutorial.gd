extends Node3D
## Tutorial 06 — the gait: a walk/run cycle on the mannequin, on a treadmill.
##
## The slider (or keys 1–4) sets the walker's speed; the walker advances its [UltraGaitState],
## samples the walk and run [UltraGaitAnimation] presets blended by speed and writes the pose
## to the mannequin's channels. This script only runs the treadmill belt, the slider and the
## read-outs: the dial (the gait state) and the pose's numbers.

const UltraGaitPose := preload("res://addons/ultraversal/gait/ultra_gait_pose.gd")
const Walker := preload("walker.gd")
const GaitDial := preload("gait_dial.gd")

## The tutorial's own actions (registered by [method ensure_actions] when missing), their keys
## and the speed each sets, as a fraction of the run top speed (negative: the walk top speed).
const SPEED_ACTIONS := {
	&"gait_speed_stop": [KEY_1, 0.0],
	&"gait_speed_walk": [KEY_2, -1.0],
	&"gait_speed_jog": [KEY_3, 0.7],
	&"gait_speed_run": [KEY_4, 1.0],
}
## Toggles high steps: doubles the walk preset's swing-foot lift curve (a live edit of the .tres).
const HIGH_STEPS_ACTION := &"gait_high_steps"
## The key of [constant HIGH_STEPS_ACTION].
const HIGH_STEPS_KEY := KEY_H
## The speed the scene starts with, in m/s.
const START_SPEED := 1.2

## Whether the walk preset's swing curve is doubled now (key H).
var high_steps := false

var _belt_scroll := 0.0
var _swing_values: PackedFloat32Array = PackedFloat32Array()
var _swing_max := 0.0

@onready var _walker: Walker = %Walker
@onready var _treadmill: MeshInstance3D = %Treadmill
@onready var _slider: HSlider = %SpeedSlider
@onready var _speed_label: Label = %SpeedLabel
@onready var _dial: GaitDial = %Dial
@onready var _pose_label: Label = %PoseLabel
@onready var _explanation: RichTextLabel = %Explanation


## Adds the tutorial's actions to the InputMap when the project lacks them.
static func ensure_actions() -> void:
	UltraInputActions.ensure_registered()
	var keys: Dictionary[StringName, Key] = {HIGH_STEPS_ACTION: HIGH_STEPS_KEY}
	for action: StringName in SPEED_ACTIONS:
		keys[action] = SPEED_ACTIONS[action][0]
	UltraInputActions.ensure_key_actions(keys)


func _ready() -> void:
	ensure_actions()
	_dial.gait = _walker.gait
	_slider.min_value = 0.0
	_slider.max_value = _walker.run_top_speed
	_slider.step = 0.05
	_slider.value_changed.connect(_on_speed_changed)
	_slider.value = START_SPEED
	_walker.target_speed = START_SPEED
	_explanation.text = _explanation_text()


func _exit_tree() -> void:
	# The presets are shared resources: leave them as they were loaded.
	if high_steps:
		toggle_high_steps()


func _physics_process(delta: float) -> void:
	for action: StringName in SPEED_ACTIONS:
		if Input.is_action_just_pressed(action):
			_slider.value = speed_for_action(action)
	if Input.is_action_just_pressed(HIGH_STEPS_ACTION):
		toggle_high_steps()
	# The belt runs backwards at the walker's speed: the stance foot stays on one slat.
	_belt_scroll = fposmod(_belt_scroll + _walker.speed * delta, 100.0)
	var belt := _treadmill.get_surface_override_material(0) as ShaderMaterial
	if belt != null:
		belt.set_shader_parameter(&"scroll", _belt_scroll)


func _process(_delta: float) -> void:
	_speed_label.text = (
		"speed %.2f m/s (slider %.2f)   blend weight %.2f  (walk ≤ %.1f m/s, run ≥ %.1f m/s)"
		% [
			_walker.speed,
			_walker.target_speed,
			_walker.weight,
			_walker.walk_top_speed,
			_walker.run_top_speed
		]
	)
	_pose_label.text = _pose_text(_walker.pose)


## The speed (m/s) key [param action] sets.
func speed_for_action(action: StringName) -> float:
	var fraction: float = SPEED_ACTIONS[action][1]
	if fraction < 0.0:
		return _walker.walk_top_speed
	return fraction * _walker.run_top_speed


## Doubles (or restores) every point of the walk preset's swing-foot lift curve — what dragging
## the curve's points in the inspector does. The next physics frame samples the new curve.
func toggle_high_steps() -> void:
	var curve := _walker.walk_animation.swing_foot_y_offset_curve
	if curve == null:
		return
	if not high_steps:
		_swing_values.clear()
		for i in curve.point_count:
			_swing_values.append(curve.get_point_position(i).y)
		_swing_max = curve.max_value
		curve.max_value = _swing_max * 2.0
		for i in curve.point_count:
			curve.set_point_value(i, _swing_values[i] * 2.0)
	else:
		for i in mini(curve.point_count, _swing_values.size()):
			curve.set_point_value(i, _swing_values[i])
		curve.max_value = _swing_max
	high_steps = not high_steps
	_explanation.text = _explanation_text()


## The scripted steps `make shots` plays: waits, key presses and pictures.
func tour_steps() -> Array[Dictionary]:
	var images := "res://tutorials/06_gait/images/"
	return [
		{"wait": 40},
		{"shot": "walk", "picture": images + "walk.jpg"},
		{"hold": ["gait_speed_run"], "frames": 1},
		{"wait": 100},
		{"shot": "run", "picture": images + "run.jpg"},
		{"hold": ["gait_speed_walk"], "frames": 1},
		{"hold": ["gait_high_steps"], "frames": 1},
		{"wait": 90},
		{"shot": "high_steps", "picture": images + "high_steps.jpg"},
	]


func _on_speed_changed(value: float) -> void:
	_walker.target_speed = value


func _explanation_text() -> String:
	return (
		"\n"
		. join(
			[
				"[b]Tutorial 06 — the gait[/b]",
				"The walker stays in place; the treadmill belt runs at its speed.",
				"Each physics frame it advances its [b]UltraGaitState[/b] by v / step length × Δt",
				"steps, blends the [b]walk[/b] and [b]run[/b] UltraGaitAnimation presets by",
				"weight = inverse_lerp(walk top, run top, clamp(v, walk top, run top)), and",
				"writes the pose (body-local) to the mannequin's channels (global).",
				"",
				"Slider or keys  1 stop   2 walk top   3 jog (blend)   4 run top",
				(
					"H  high steps: double the walk preset's swing-foot curve (%s)"
					% ("on" if high_steps else "off")
				),
				"Edit drivers/gait/*.tres while it runs: the next frame uses the curves.",
			]
		)
	)


static func _pose_text(pose: UltraGaitPose) -> String:
	return (
		"\n"
		. join(
			[
				"UltraGaitPose (body-local, m and °)",
				(
					"core  x %+.3f  y %+.3f  tilt %+.1f°  twist %+.1f°"
					% [
						pose.core_x_offset,
						pose.core_y_offset,
						rad_to_deg(pose.core_tilt),
						rad_to_deg(pose.spine_twist)
					]
				),
				"left foot   %s" % _vector(pose.left_foot),
				"right foot  %s" % _vector(pose.right_foot),
				"left hand   %s" % _vector(pose.left_hand),
				"right hand  %s" % _vector(pose.right_hand),
			]
		)
	)


static func _vector(v: Vector3) -> String:
	return "(%+.2f, %+.2f, %+.2f)" % [v.x, v.y, v.z]
