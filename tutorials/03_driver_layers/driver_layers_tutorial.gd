extends Node3D
## Tutorial 03 — driver layers: stack, toggle, choose.
##
## The mannequin is an entity with one state, [code]Posing[/code], whose animator helper drives
## the layer set [code]posing_layers.tres[/code]: [code][Base, Pose, Balancing][/code]. For each
## channel the last layer with an override wins. B toggles the Balancing layer (a toggleable
## layer, off at start), C chooses the Pose (a binary choice: arms up or crouch). This script
## only reads the animation channels and places simple shapes where the model's bones would go.

## The tutorial's own actions (registered by [method ensure_actions] when missing) and their keys.
const ACTIONS := {
	&"layers_toggle_balancing": KEY_B,
	&"layers_choose_pose": KEY_C,
}
## How fast the mannequin turns (radians per second), to show the local-space hands follow.
const TURN_SPEED := 0.35

var _balancing: UltraToggleableDriverLayer
var _pose: UltraBinaryChoiceDriverLayer

@onready var _mannequin: Node3D = %Mannequin
@onready var _animator: UltraAnimatorHelper = %Animator
@onready var _torso: Node3D = %Torso
@onready var _left_hand: Node3D = %LeftHand
@onready var _right_hand: Node3D = %RightHand
@onready var _left_foot: Node3D = %LeftFoot
@onready var _right_foot: Node3D = %RightFoot
@onready var _label: Label = %Explanation


## Adds the tutorial's actions to the InputMap when the project lacks them.
static func ensure_actions() -> void:
	UltraInputActions.ensure_registered()
	UltraInputActions.ensure_key_actions(ACTIONS)


func _ready() -> void:
	ensure_actions()
	var layers := UltraDriverResource.collect(_animator.driver_layer)
	for piece in layers:
		if piece is UltraToggleableDriverLayer and _balancing == null:
			_balancing = piece as UltraToggleableDriverLayer
		elif piece is UltraBinaryChoiceDriverLayer and _pose == null:
			_pose = piece as UltraBinaryChoiceDriverLayer


func _physics_process(delta: float) -> void:
	if Input.is_action_just_pressed(&"layers_toggle_balancing") and _balancing != null:
		_animator.set_layer_enabled(_balancing, not is_balancing())
	if Input.is_action_just_pressed(&"layers_choose_pose") and _pose != null:
		_animator.select_layer(_pose, not is_crouch_chosen())
	_mannequin.rotate_y(TURN_SPEED * delta)


func _process(_delta: float) -> void:
	var channels := _animator.get_channels()
	var body := _animator.get_body_transform()
	var core := (
		Basis(Vector3.UP, _mannequin.rotation.y)
		* Basis(Vector3.RIGHT, -channels.core_tilt)
		* Basis(Vector3.BACK, channels.core_lean)
	)
	_torso.global_transform = Transform3D(core, body * Vector3(0, 1.0 + channels.core_y_offset, 0))
	_left_hand.global_position = channels.left_hand_position
	_right_hand.global_position = channels.right_hand_position
	_left_foot.global_position = channels.left_foot_position
	_right_foot.global_position = channels.right_foot_position
	_label.text = _explanation()


## Whether the Balancing layer is on for the mannequin.
func is_balancing() -> bool:
	return _balancing != null and _balancing.get_enabled(_animator.context)


## Whether the Pose layer uses its layer B (crouch) for the mannequin.
func is_crouch_chosen() -> bool:
	return _pose != null and _pose.get_selected(_animator.context)


## The scripted steps the screenshot tool plays: waits, presses and pictures.
func tour_steps() -> Array[Dictionary]:
	return [
		{"wait": 45},
		{
			"shot": "03_layers_arms_up",
			"picture": "res://tutorials/03_driver_layers/images/arms_up.jpg"
		},
		{"press": "layers_toggle_balancing", "hold": ["layers_toggle_balancing"], "frames": 2},
		{"wait": 45},
		{
			"shot": "03_layers_balancing",
			"picture": "res://tutorials/03_driver_layers/images/balancing.jpg"
		},
		{"press": "layers_choose_pose", "hold": ["layers_choose_pose"], "frames": 2},
		{"wait": 45},
		{
			"shot": "03_layers_balancing_crouch",
			"picture": "res://tutorials/03_driver_layers/images/balancing_crouch.jpg"
		},
		{"press": "layers_toggle_balancing", "hold": ["layers_toggle_balancing"], "frames": 2},
		{"wait": 45},
		{
			"shot": "03_layers_crouch",
			"picture": "res://tutorials/03_driver_layers/images/crouch.jpg"
		},
	]


func _explanation() -> String:
	return (
		"\n"
		. join(
			[
				"Tutorial 03 — Driver layers",
				"posing_layers.tres is a DriverLayerSet [Base, Pose, Balancing]:",
				"for each channel the LAST layer with an override wins; no override → damp to zero.",
				"",
				(
					"B  toggle Balancing (ToggleableDriverLayer): %s"
					% ("on" if is_balancing() else "off")
				),
				(
					"C  choose the Pose (BinaryChoiceDriverLayer): %s"
					% ("B, crouch" if is_crouch_chosen() else "A, arms up")
				),
				"",
				"Balancing overrides the hands, left foot and lean; Pose the hands (and core in B);",
				"Base the feet and hands. Hands and feet are LocalSpaceTransformers: offsets from",
				"the body, so they turn with it. Edit the layers in the Remote inspector while it runs.",
			]
		)
	)
