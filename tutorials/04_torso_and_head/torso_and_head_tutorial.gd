extends Node3D
## Tutorial 04 — the torso and head animators: ten sliders on the real mannequin.
##
## The mannequin's [UltraTorsoAnimator] takes eight parameters (core offsets, yaw, tilt, lean,
## spine twist and curl), its [UltraHeadAnimator] the look angle (yaw, pitch). Each slider row
## of [code]%Sliders[/code] is named after its parameter; moving it sets that parameter's
## target, and every frame the parameters damp towards their targets and go to the animators.
## The preset buttons (keys 1–7, 0 for rest) set all ten targets to a pose of the thesis'
## figures 2.5 and 2.7. The mannequin is not in an entity, so it applies no animation channels:
## this script poses its animators directly.

const UltraDamping := preload("res://addons/ultraversal/drivers/interpolation/ultra_damping.gd")
const ThesisPoses := preload("thesis_poses.gd")

## The tutorial's own actions (registered by [method ensure_actions] when missing) and their
## keys: the seven thesis poses, then rest.
const ACTIONS := {
	&"torso_head_pose_1": KEY_1,
	&"torso_head_pose_2": KEY_2,
	&"torso_head_pose_3": KEY_3,
	&"torso_head_pose_4": KEY_4,
	&"torso_head_pose_5": KEY_5,
	&"torso_head_pose_6": KEY_6,
	&"torso_head_pose_7": KEY_7,
	&"torso_head_rest": KEY_0,
}

## How fast the parameters follow their targets (halvings per second; 0 snaps).
@export_range(0.0, 30.0, 0.1, "or_greater") var smoothness := 10.0

## The parameters' current values (metres, radians), what the animators get.
var current: Dictionary[StringName, float] = {}
## The values the parameters damp towards (set by the sliders and the presets).
var target: Dictionary[StringName, float] = {}
## The title of the last preset chosen ("" after a slider moved).
var pose_title := "Rest"

var _poses: Array[ThesisPoses.Pose] = ThesisPoses.all_poses()
var _sliders: Dictionary[StringName, HSlider] = {}
var _value_labels: Dictionary[StringName, Label] = {}

@onready var _mannequin: UltraPlayerModel = %Mannequin
@onready var _rows: VBoxContainer = %Sliders
@onready var _presets: Container = %Presets
@onready var _label: Label = %Explanation


## Adds the tutorial's actions to the InputMap when the project lacks them.
static func ensure_actions() -> void:
	UltraInputActions.ensure_registered()
	UltraInputActions.ensure_key_actions(ACTIONS)


func _ready() -> void:
	ensure_actions()
	for parameter in ThesisPoses.PARAMETERS:
		current[parameter] = 0.0
		target[parameter] = 0.0
	for row in _rows.get_children():
		var slider := row.get_node_or_null(^"Slider") as HSlider
		var value := row.get_node_or_null(^"Value") as Label
		var parameter := StringName(row.name)
		if slider == null or value == null or not ThesisPoses.PARAMETERS.has(parameter):
			continue
		_sliders[parameter] = slider
		_value_labels[parameter] = value
		slider.value_changed.connect(_on_slider_changed.bind(parameter))
	var buttons := _presets.get_children()
	for i in buttons.size():
		var button := buttons[i] as Button
		if button != null:
			button.pressed.connect(choose_pose.bind(i))
	_label.text = _explanation()


func _physics_process(_delta: float) -> void:
	for i in _poses.size():
		if Input.is_action_just_pressed(StringName("torso_head_pose_%d" % (i + 1))):
			choose_pose(i)
	if Input.is_action_just_pressed(&"torso_head_rest"):
		choose_pose(_poses.size())


func _process(delta: float) -> void:
	for parameter in ThesisPoses.PARAMETERS:
		current[parameter] = UltraDamping.damp(
			current[parameter], target[parameter], smoothness, delta
		)
		if _value_labels.has(parameter):
			_value_labels[parameter].text = _format(parameter, current[parameter])
	ThesisPoses.apply(_mannequin, current)
	ThesisPoses.hang_arms(_mannequin)


## Sets every target to pose [param index] of [method ThesisPoses.all_poses] (an index past
## the last one: the rest pose) and moves the sliders to it.
func choose_pose(index: int) -> void:
	var pose: ThesisPoses.Pose = _poses[index] if index < _poses.size() else null
	pose_title = "Rest" if pose == null else "%s: %s" % [pose.title, pose.caption]
	for parameter in ThesisPoses.PARAMETERS:
		target[parameter] = 0.0 if pose == null else pose.value(parameter)
		if _sliders.has(parameter):
			var shown := target[parameter]
			if ThesisPoses.is_angle(parameter):
				shown = rad_to_deg(shown)
			_sliders[parameter].set_value_no_signal(shown)
	_label.text = _explanation()


## The scripted steps the screenshot tool plays: presets by their keys, and pictures.
func tour_steps() -> Array[Dictionary]:
	var folder := "res://tutorials/04_torso_and_head/images/"
	return [
		{"wait": 20},
		{"shot": "04_rest"},
		{"hold": ["torso_head_pose_1"], "frames": 2},
		{"wait": 45},
		{"shot": "04_fig_2_5_a", "picture": folder + "fig_2_5_a.jpg"},
		{"hold": ["torso_head_pose_2"], "frames": 2},
		{"wait": 45},
		{"shot": "04_fig_2_5_b", "picture": folder + "fig_2_5_b.jpg"},
		{"hold": ["torso_head_pose_7"], "frames": 2},
		{"wait": 45},
		{"shot": "04_fig_2_7_d", "picture": folder + "fig_2_7_d.jpg"},
	]


func _on_slider_changed(value: float, parameter: StringName) -> void:
	target[parameter] = deg_to_rad(value) if ThesisPoses.is_angle(parameter) else value
	pose_title = "(sliders)"
	_label.text = _explanation()


static func _format(parameter: StringName, value: float) -> String:
	if ThesisPoses.is_angle(parameter):
		var degrees := rad_to_deg(value)
		return "%+.0f°" % (0.0 if absf(degrees) < 0.5 else degrees)
	return "%+.2f m" % (0.0 if absf(value) < 0.005 else value)


func _explanation() -> String:
	return (
		"\n"
		. join(
			[
				"Tutorial 04 — Torso and head animators",
				"UltraTorsoAnimator poses the core (Hips) and the three spine bones:",
				"   y_rot = Quaternion(UP, core_yaw)",
				"   core rotation = y_rot * (tilt * lean)",
				"   core offset = y_rot * (x, y + default_y, z)",
				"   spine bone i = twist(twist · twist_influence_i) * curl(curl · curl_influence_i)",
				"UltraHeadAnimator turns neck and head to look (yaw, pitch):",
				"   diff = pitch − torso bend (tilt + curl share)",
				"   neck = yaw * pitch · neck_curve(diff)",
				"   head = pitch · head_curve(diff)",
				"",
				"Keys 1–3: fig. 2.5 torso poses   4–7: fig. 2.7 looks",
				"0: rest      or drag the sliders on the right",
				"Pose: %s" % pose_title,
			]
		)
	)
