@tool
class_name UltraReplayCamera
extends Camera3D
## The playback camera, in three modes: Orbit around the replay player, FreeFlight, and POV (the
## recorded camera of each frame).
##
## Orbit: drag with the right mouse button to turn, the wheel zooms. FreeFlight: hold the right
## mouse button to look, WASD to fly, Q/E down/up, Shift faster. POV: the recorded view.

## The camera modes.
enum Mode { ORBIT, FREE_FLIGHT, POV }

const UltraReplayFrame := preload("res://addons/ultraversal/replay/ultra_replay_frame.gd")

## The mode in use.
@export var mode := Mode.ORBIT:
	set(value):
		mode = value
		update_configuration_warnings()
		if mode == Mode.FREE_FLIGHT and is_inside_tree():
			_flight_yaw = global_rotation.y
			_flight_pitch = global_rotation.x
## What Orbit circles around (the replay player).
@export var target: Node3D:
	set(value):
		target = value
		update_configuration_warnings()
## Height above the target's origin that Orbit looks at, in metres.
@export var target_height := 1.2
## Orbit distance, in metres.
@export_range(0.5, 50.0, 0.1) var distance := 4.0
## Radians per pixel of mouse drag.
@export var mouse_sensitivity := 0.005
## FreeFlight speed, in m/s (Shift: ×4).
@export var flight_speed := 4.0

## Orbit yaw, in radians.
var orbit_yaw := 0.6
## Orbit pitch, in radians (negative: from above).
var orbit_pitch := -0.35

var _flight_yaw := 0.0
var _flight_pitch := 0.0
var _pov_transform := Transform3D.IDENTITY
var _pov_fov := 75.0
var _own_fov := 70.0


func _get_configuration_warnings() -> PackedStringArray:
	var warnings := PackedStringArray()
	if target == null and mode == Mode.ORBIT:
		warnings.append("Set Target: the Orbit mode circles around it (the replay player).")
	return warnings


func _ready() -> void:
	if Engine.is_editor_hint():
		return
	process_mode = Node.PROCESS_MODE_ALWAYS
	_own_fov = fov


## Uses the recorded view of [param frame] (shown in POV mode).
func follow_frame(frame: UltraReplayFrame) -> void:
	if frame != null and frame.camera_transform.is_finite() and is_finite(frame.camera_fov):
		_pov_transform = frame.camera_transform
		_pov_fov = clampf(frame.camera_fov, 1.0, 179.0)


## The next mode in order (Orbit → FreeFlight → POV → Orbit).
func cycle_mode() -> void:
	mode = ((mode + 1) % Mode.size()) as Mode


## The mode's name for the UI.
func mode_name() -> String:
	return ["Orbit", "FreeFlight", "POV"][mode]


func _unhandled_input(event: InputEvent) -> void:
	if Engine.is_editor_hint():
		return
	var motion := event as InputEventMouseMotion
	if motion != null and Input.is_mouse_button_pressed(MOUSE_BUTTON_RIGHT):
		if mode == Mode.ORBIT:
			orbit_yaw -= motion.relative.x * mouse_sensitivity
			orbit_pitch = clampf(orbit_pitch - motion.relative.y * mouse_sensitivity, -1.5, 1.5)
		elif mode == Mode.FREE_FLIGHT:
			_flight_yaw -= motion.relative.x * mouse_sensitivity
			_flight_pitch = clampf(_flight_pitch - motion.relative.y * mouse_sensitivity, -1.5, 1.5)
	var button := event as InputEventMouseButton
	if button != null and button.pressed and mode == Mode.ORBIT:
		if button.button_index == MOUSE_BUTTON_WHEEL_UP:
			distance = maxf(distance * 0.9, 0.5)
		elif button.button_index == MOUSE_BUTTON_WHEEL_DOWN:
			distance = minf(distance * 1.1, 50.0)


func _process(delta: float) -> void:
	if Engine.is_editor_hint():
		return
	match mode:
		Mode.ORBIT:
			var focus := Vector3.ZERO if target == null else target.global_position
			focus.y += target_height
			var offset := Basis.from_euler(Vector3(orbit_pitch, orbit_yaw, 0.0)) * Vector3.BACK
			look_at_from_position(focus + offset * distance, focus, Vector3.UP)
			fov = _own_fov
		Mode.FREE_FLIGHT:
			var basis := Basis.from_euler(Vector3(_flight_pitch, _flight_yaw, 0.0))
			var input := Vector3(_axis(KEY_D, KEY_A), _axis(KEY_E, KEY_Q), _axis(KEY_S, KEY_W))
			var speed := flight_speed * (4.0 if Input.is_key_pressed(KEY_SHIFT) else 1.0)
			global_transform = Transform3D(basis, global_position + basis * input * speed * delta)
			fov = _own_fov
		Mode.POV:
			global_transform = _pov_transform
			fov = _pov_fov


static func _axis(positive: Key, negative: Key) -> float:
	return float(Input.is_key_pressed(positive)) - float(Input.is_key_pressed(negative))
