extends Node3D
## Tutorial 05 — limb IK: the mannequin's left arm reaches for a target you drag.
##
## The arm is the mannequin's [UltraLimbAnimator] (left arm), whose target node is
## [code]%Target[/code] ([code]ik_target.gd[/code]); [code]%SolveLines[/code]
## ([code]limb_debug_draw.gd[/code]) draws its solve. Both work in the editor too: move the
## target with the gizmo and the arm follows. At runtime drag the target with the left mouse
## button (on the plane through it that faces the camera) or move it with the keys; Q/E spin
## the elbow about the limb ([member UltraLimbAnimator.joint_spin_angle]).

## The tutorial's own actions (registered by [method ensure_actions] when missing) and keys.
const ACTIONS := {
	&"limb_ik_left": KEY_LEFT,
	&"limb_ik_right": KEY_RIGHT,
	&"limb_ik_up": KEY_UP,
	&"limb_ik_down": KEY_DOWN,
	&"limb_ik_near": KEY_PAGEDOWN,
	&"limb_ik_far": KEY_PAGEUP,
	&"limb_ik_spin_left": KEY_Q,
	&"limb_ik_spin_right": KEY_E,
	&"limb_ik_reset": KEY_R,
}

## How fast the keys move the target (metres per second).
@export_range(0.0, 3.0, 0.05, "or_greater", "suffix:m/s") var move_speed := 0.5
## How fast Q/E spin the elbow (radians per second).
@export_range(0.0, 6.0, 0.05, "or_greater", "radians_as_degrees") var spin_speed := 1.5

var _start := Vector3.ZERO
var _dragging := false

@onready var _mannequin: UltraPlayerModel = %Mannequin
@onready var _target: Node3D = %Target
@onready var _camera: Camera3D = %Camera
@onready var _label: Label = %Explanation


## Adds the tutorial's actions to the InputMap when the project lacks them.
static func ensure_actions() -> void:
	UltraInputActions.ensure_registered()
	UltraInputActions.ensure_key_actions(ACTIONS)


func _ready() -> void:
	ensure_actions()
	_start = _target.global_position


func _physics_process(delta: float) -> void:
	var basis := _camera.global_transform.basis
	var move := Vector3.ZERO
	move += basis.x * Input.get_axis(&"limb_ik_left", &"limb_ik_right")
	move += basis.y * Input.get_axis(&"limb_ik_down", &"limb_ik_up")
	move += basis.z * Input.get_axis(&"limb_ik_far", &"limb_ik_near")
	_target.global_position += move * move_speed * delta
	var arm := _mannequin.left_arm
	arm.joint_spin_angle += (
		Input.get_axis(&"limb_ik_spin_left", &"limb_ik_spin_right") * (spin_speed * delta)
	)
	if Input.is_action_just_pressed(&"limb_ik_reset"):
		_target.global_position = _start
		arm.joint_spin_angle = 0.0


func _process(_delta: float) -> void:
	_label.text = _explanation()


func _unhandled_input(event: InputEvent) -> void:
	var button := event as InputEventMouseButton
	if button != null and button.button_index == MOUSE_BUTTON_LEFT:
		_dragging = button.pressed
		if _dragging:
			_drag_to(button.position)
	var motion := event as InputEventMouseMotion
	if motion != null and _dragging:
		_drag_to(motion.position)


## Moves the target under [param screen_position], on the plane through the target that faces
## the camera.
func _drag_to(screen_position: Vector2) -> void:
	var plane := Plane(_camera.global_transform.basis.z, _target.global_position)
	var from := _camera.project_ray_origin(screen_position)
	var hit: Variant = plane.intersects_ray(from, _camera.project_ray_normal(screen_position))
	if hit is Vector3:
		_target.global_position = hit as Vector3


## The scripted steps the screenshot tool plays: move the target with the keys, take pictures.
func tour_steps() -> Array[Dictionary]:
	var folder := "res://tutorials/05_limb_ik/images/"
	return [
		{"wait": 10},
		{"shot": "05_reach", "picture": folder + "reach.jpg"},
		{"hold": ["limb_ik_spin_right"], "frames": 40},
		{"wait": 2},
		{"shot": "05_spin", "picture": folder + "spin.jpg"},
		{"hold": ["limb_ik_reset"], "frames": 1},
		{"hold": ["limb_ik_left", "limb_ik_down"], "frames": 45},
		{"wait": 2},
		{"shot": "05_out_of_reach", "picture": folder + "out_of_reach.jpg"},
	]


func _explanation() -> String:
	var arm := _mannequin.left_arm
	var pose := arm.pose
	var lengths := arm.bone_lengths()
	var a := lengths.x
	var b := lengths.y
	var c := pose.limb_length
	var p := (a + b + c) * 0.5
	var area := sqrt(maxf(p * (p - a) * (p - b) * (p - c), 0.0))
	var h := 2.0 * area / c if c > 0.0 else 0.0
	var weight := sqrt(maxf(a * a - h * h, 0.0)) / c if c > 0.0 else 0.0
	return (
		"\n"
		. join(
			[
				"Tutorial 05 — Limb IK: UltraLimbAnimator → UltraLimbIK.solve()",
				"Drag the orange target (left mouse button), or arrows + PgUp/PgDn;",
				"Q/E spin the elbow about the limb; R resets.",
				"",
				"1  v_limb = target − root, |v_limb| clamped to [|a − b| + ε, a + b]",
				(
					"     a = %.3f   b = %.3f   c = %.3f   reached: %s"
					% [a, b, c, "yes" if pose.reached else "no (stretched)"]
				),
				"2  Heron: p = (a+b+c)/2,  S = √(p(p−a)(p−b)(p−c)),  h = 2S/c = %.3f" % h,
				"     weight = √(a² − h²)/c = %.3f,  elbow_base = lerp(root, end, weight)" % weight,
				"     elbow = elbow_base + h · (Q_spin · Q_limb · Q_root_twist⁻¹ · bend_vector)",
				"     joint_spin_angle (Q_spin) = %.0f°" % rad_to_deg(arm.joint_spin_angle),
				"3  roll, swing, twist, fold → the upper and lower bones' rotations",
				"",
				"yellow: triangle root–elbow–end    white: limb vector",
				"cyan: elbow base    magenta: bend vector (length h)",
			]
		)
	)
