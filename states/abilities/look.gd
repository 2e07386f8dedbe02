@tool
@icon("res://addons/ultraversal/icons/ability.svg")
class_name ParkourLook
extends UltraAbility
## Turns the player's look ([member UltraPlayer.look_angle]) with the mouse (click to capture,
## Esc to release) and the right stick.
##
## The options menu ([UltraOptionsMenu], through [method ParkourPlayer.apply_settings]) sets its
## sensitivity, stick speed, dead zone and inverted Y.

const AbilityWarnings := preload("ability_warnings.gd")

@export_group("Sensitivity")
## Radians of look per pixel of mouse motion.
@export_range(0.0002, 0.02, 0.0001) var mouse_sensitivity := 0.003
## Radians per second at full right-stick deflection.
@export_range(0.5, 10.0, 0.1, "suffix:rad/s") var stick_speed := 3.0
## How far the right stick must move before the look turns (0..1).
@export_range(0.0, 0.95, 0.01) var stick_deadzone := 0.2
## Whether moving the mouse or the right stick up looks down.
@export var invert_y := false
@export_group("Limits")
## The lowest look pitch.
@export_range(-89.0, 0.0, 1.0, "radians_as_degrees") var min_pitch := deg_to_rad(-80.0)
## The highest look pitch.
@export_range(0.0, 89.0, 1.0, "radians_as_degrees") var max_pitch := deg_to_rad(80.0)
@export_group("Mouse")
## Whether a left click captures the mouse.
@export var capture_on_click := true


## Turns the look by [param yaw_delta] (positive: left) and [param pitch_delta] (positive: up).
func turn(yaw_delta: float, pitch_delta: float) -> void:
	var player := entity as UltraPlayer
	if player == null or not is_finite(yaw_delta) or not is_finite(pitch_delta):
		return
	player.look_angle = Vector2(
		wrapf(player.look_angle.x + yaw_delta, -PI, PI),
		clampf(player.look_angle.y + pitch_delta, min_pitch, max_pitch)
	)


func _unhandled_input(event: InputEvent) -> void:
	if Engine.is_editor_hint() or not is_enabled():
		return
	var motion := event as InputEventMouseMotion
	if motion != null and Input.mouse_mode == Input.MOUSE_MODE_CAPTURED:
		var y_sign := 1.0 if invert_y else -1.0
		turn(-motion.relative.x * mouse_sensitivity, y_sign * motion.relative.y * mouse_sensitivity)
	var button := event as InputEventMouseButton
	if (
		capture_on_click
		and button != null
		and button.pressed
		and button.button_index == MOUSE_BUTTON_LEFT
	):
		Input.mouse_mode = Input.MOUSE_MODE_CAPTURED
	if event.is_action_pressed(&"ui_cancel"):
		Input.mouse_mode = Input.MOUSE_MODE_VISIBLE


func _component_physics_process(delta: float) -> void:
	var stick := Input.get_vector(
		UltraInputActions.LOOK_LEFT,
		UltraInputActions.LOOK_RIGHT,
		UltraInputActions.LOOK_DOWN,
		UltraInputActions.LOOK_UP,
		stick_deadzone
	)
	if stick != Vector2.ZERO:
		var y_sign := -1.0 if invert_y else 1.0
		turn(-stick.x * stick_speed * delta, y_sign * stick.y * stick_speed * delta)


func _get_configuration_warnings() -> PackedStringArray:
	return super() + AbilityWarnings.of(self, false)
