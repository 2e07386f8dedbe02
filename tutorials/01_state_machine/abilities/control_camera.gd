@tool
extends UltraAbility
## Orbits the camera around the capsule with the mouse (click to capture, Esc to release) or the
## right stick, and tells the capsule which way is forward.

const Capsule := preload("../capsule.gd")

## Radians turned per pixel of mouse motion.
@export_range(0.0005, 0.02, 0.0005) var mouse_sensitivity := 0.004
## Radians per second at full right-stick deflection.
@export_range(0.5, 8.0, 0.1, "suffix:rad/s") var stick_speed := 3.0
## The lowest and highest camera pitch.
@export_range(-89.0, 0.0, 1.0, "radians_as_degrees") var min_pitch := deg_to_rad(-70.0)
## The highest camera pitch.
@export_range(0.0, 89.0, 1.0, "radians_as_degrees") var max_pitch := deg_to_rad(30.0)
## The node turned for yaw; its child [member pitch_node] is turned for pitch.
@export var yaw_node: Node3D
## The node turned for pitch (holds the camera).
@export var pitch_node: Node3D

@onready var _capsule := entity as Capsule


func _component_ready() -> void:
	if yaw_node != null:
		_capsule.camera_yaw = yaw_node.rotation.y


func _unhandled_input(event: InputEvent) -> void:
	var motion := event as InputEventMouseMotion
	if motion != null and Input.mouse_mode == Input.MOUSE_MODE_CAPTURED:
		_turn(-motion.relative.x * mouse_sensitivity, -motion.relative.y * mouse_sensitivity)
	var button := event as InputEventMouseButton
	if button != null and button.pressed and button.button_index == MOUSE_BUTTON_LEFT:
		Input.mouse_mode = Input.MOUSE_MODE_CAPTURED
	if event.is_action_pressed(&"ui_cancel"):
		Input.mouse_mode = Input.MOUSE_MODE_VISIBLE


func _component_process(delta: float) -> void:
	var stick := Input.get_vector(
		UltraInputActions.LOOK_LEFT,
		UltraInputActions.LOOK_RIGHT,
		UltraInputActions.LOOK_UP,
		UltraInputActions.LOOK_DOWN
	)
	if stick != Vector2.ZERO:
		_turn(-stick.x * stick_speed * delta, -stick.y * stick_speed * delta)


func _turn(yaw_delta: float, pitch_delta: float) -> void:
	yaw_node.rotation.y = wrapf(yaw_node.rotation.y + yaw_delta, -PI, PI)
	pitch_node.rotation.x = clampf(pitch_node.rotation.x + pitch_delta, min_pitch, max_pitch)
	_capsule.camera_yaw = yaw_node.rotation.y


func _get_configuration_warnings() -> PackedStringArray:
	var warnings := super()
	if yaw_node == null or pitch_node == null:
		warnings.append("Set Yaw Node and Pitch Node (the camera rig this ability turns).")
	return warnings
