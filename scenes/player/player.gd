@tool
@icon("res://addons/ultraversal/icons/player.svg")
class_name ParkourPlayer
extends UltraPlayer
## The playable parkour player: an [UltraPlayer] with the mannequin, a first-person camera at the
## eyes, a third-person orbit camera (toggle with [code]toggle_view[/code], V) and a small HUD.
##
## Its states and abilities (children under States and Abilities) do the moving; this script
## only wires the parts together: the model's body-part transforms go to
## [method UltraPlayer.set_body_slots] (the colliders follow them), the head animator carries
## the first-person camera, and the orbit camera circles the body after the look.

@export_group("Model")
## The mannequin: its slots move the colliders, its head carries the first-person camera.
@export var player_model: UltraPlayerModel:
	set(value):
		player_model = value
		update_configuration_warnings()
@export_group("Cameras")
## The camera at the eyes (the head animator moves it).
@export var first_person_camera: Camera3D:
	set(value):
		first_person_camera = value
		update_configuration_warnings()
## The orbit camera of the third-person view.
@export var third_person_camera: Camera3D:
	set(value):
		third_person_camera = value
		update_configuration_warnings()
## Whether the third-person view is on.
@export var third_person := false:
	set(value):
		third_person = value
		if Engine.is_editor_hint():
			update_configuration_warnings()
			return
		_apply_view()
## The orbit camera's distance from the head, metres.
@export_range(0.5, 10.0, 0.1, "suffix:m") var orbit_distance := 3.2
## The height the orbit camera circles around, metres above the feet.
@export_range(0.0, 3.0, 0.05, "suffix:m") var orbit_height := 1.5
## Whether the cameras become current when the player is ready.
@export var take_camera := true
## The first-person camera's feel (speed FOV, landing dip, roll; optional): the View settings
## below go to it.
@export var camera_feel: UltraCameraFeel:
	set(value):
		camera_feel = value
		_apply_view_settings()
@export_group("View")
## The first-person field of view at rest, in degrees; the camera's feel widens it with speed.
## The options menu sets it.
@export_range(50.0, 120.0, 1.0, "suffix:°") var view_fov := 80.0:
	set(value):
		view_fov = value
		_apply_view_settings()
## How much of the camera's motion (speed FOV, landing dip, roll) is shown: 1 all, 0 none — for
## comfort. The options menu sets it.
@export_range(0.0, 1.0, 0.05) var camera_motion := 1.0:
	set(value):
		camera_motion = value
		_apply_view_settings()
## How much of the head bone's bob the first-person camera follows: 1 all, 0 a steady view.
## The options menu sets it.
@export_range(0.0, 1.0, 0.05) var head_bob := 1.0:
	set(value):
		head_bob = value
		_apply_view_settings()
@export_group("Options")
## The options menu (optional; Esc opens it): at start it reads the settings file over this
## player's own values, and every setting it changes is applied here ([method apply_settings]).
@export var options_menu: UltraOptionsMenu
@export_group("HUD")
## The label showing the state and the speed (optional).
@export var hud_label: Label
## How many times a second the HUD's text is refreshed.
@export_range(1.0, 60.0, 1.0, "suffix:Hz") var hud_rate := 10.0

var _hud_wait := 0.0
## Body-relative slot transforms, reused every skeleton update.
var _body_slots := {}


## The lengths the body fit scales ([UltraBodyFit]), each by the measure it follows.
static func body_fit_table() -> Dictionary:
	return {
		&"orbit_height": UltraBodyFit.Rule.HEIGHT,
		&"orbit_distance": UltraBodyFit.Rule.HEIGHT,
	}


func _ready() -> void:
	super()
	if Engine.is_editor_hint():
		set_process(false)
		return
	UltraInputActions.ensure_registered()
	if options_menu != null:
		options_menu.settings_applied.connect(apply_settings)
		options_menu.start(settings_from_scene())
	if player_model != null:
		player_model.slots_updated.connect(_publish_slots)
		if player_model.head != null:
			player_model.head.camera = first_person_camera
	_apply_view_settings()
	_apply_view()


func _process(delta: float) -> void:
	if Input.is_action_just_pressed(UltraInputActions.TOGGLE_VIEW):
		third_person = not third_person
	if third_person and third_person_camera != null:
		_place_orbit_camera()
	_hud_wait -= delta
	if hud_label != null and _hud_wait <= 0.0 and hud_label.is_visible_in_tree():
		_hud_wait = 1.0 / hud_rate
		hud_label.text = hud_text()


## This player's own values of everything the options menu sets (its look, input and View
## exports): the defaults a reset of the menu returns to.
func settings_from_scene() -> UltraSettings:
	var settings := UltraSettings.new()
	var look := _find_ability(ParkourLook) as ParkourLook
	if look != null:
		settings.mouse_sensitivity = look.mouse_sensitivity
		settings.invert_y = look.invert_y
		settings.stick_speed = look.stick_speed
		settings.stick_deadzone = look.stick_deadzone
	var input := _find_ability(ParkourReceiveInput) as ParkourReceiveInput
	if input != null:
		settings.toggle_crouch = input.toggle_crouch
		settings.toggle_run = input.toggle_run
	settings.field_of_view = view_fov
	settings.camera_motion = camera_motion
	settings.head_bob = head_bob
	return settings


## Applies [param settings]: the look's sensitivity, stick speed, dead zone and inverted Y
## ([ParkourLook]), hold or toggle for crouch and run ([ParkourReceiveInput]), and the View
## exports [member view_fov], [member camera_motion] and [member head_bob].
func apply_settings(settings: UltraSettings) -> void:
	var look := _find_ability(ParkourLook) as ParkourLook
	if look != null:
		look.mouse_sensitivity = settings.mouse_sensitivity
		look.invert_y = settings.invert_y
		look.stick_speed = settings.stick_speed
		look.stick_deadzone = settings.stick_deadzone
	var input := _find_ability(ParkourReceiveInput) as ParkourReceiveInput
	if input != null:
		input.toggle_crouch = settings.toggle_crouch
		input.toggle_run = settings.toggle_run
	view_fov = settings.field_of_view
	camera_motion = settings.camera_motion
	head_bob = settings.head_bob


## The HUD's text: the state, the speed and the view.
func hud_text() -> String:
	var server := get_node_or_null(^"/root/StateMachine") as UltraComponent.StateMachineScript
	var state := null if server == null else server.get_current_state(self)
	return (
		"%s   %.1f m/s   %s view (V)"
		% [
			"-" if state == null else String(state.name),
			velocity_h.length(),
			"third-person" if third_person else "first-person"
		]
	)


func _get_configuration_warnings() -> PackedStringArray:
	var warnings := super()
	if player_model == null:
		(
			warnings
			. append(
				"Set Player Model (Model): its slots move the colliders and its head carries the camera."
			)
		)
	if first_person_camera == null:
		warnings.append("Set First Person Camera (Cameras): the camera at the eyes.")
	if third_person_camera == null and third_person:
		warnings.append("Third Person is on but Third Person Camera (Cameras) is not set.")
	return warnings


## This player's ability of [param script] as the StateMachine knows it, or null.
func _find_ability(script: Script) -> UltraAbility:
	var server := get_node_or_null(^"/root/StateMachine") as UltraComponent.StateMachineScript
	return null if server == null else server.get_ability(self, script)


func _publish_slots() -> void:
	set_body_slots(player_model.get_slot_transforms_relative_to(self, _body_slots))
	if camera_feel != null:
		camera_feel.apply_to_camera()


## Hands the View settings to the camera's feel (or the field of view to the camera itself when
## there is no feel).
func _apply_view_settings() -> void:
	if camera_feel != null:
		camera_feel.base_fov = view_fov
		camera_feel.motion = camera_motion
		camera_feel.head_bob = head_bob
	elif first_person_camera != null:
		first_person_camera.fov = view_fov


func _place_orbit_camera() -> void:
	var pivot := global_position + Vector3.UP * orbit_height
	var turn := Basis(Vector3.UP, look_angle.x) * Basis(Vector3.RIGHT, look_angle.y)
	var eye := pivot + turn * Vector3(0.0, 0.0, orbit_distance)
	var query := PhysicsRayQueryParameters3D.create(pivot, eye, solid_ground_mask, [get_rid()])
	var hit := get_world_3d().direct_space_state.intersect_ray(query)
	if not hit.is_empty():
		var point: Vector3 = hit["position"]
		eye = point + (pivot - point).normalized() * 0.2
	third_person_camera.global_transform = Transform3D(turn, eye)


func _apply_view() -> void:
	if not is_inside_tree() or not take_camera:
		return
	var camera_now := third_person_camera if third_person else first_person_camera
	if camera_now != null:
		camera_now.make_current()
	if third_person and third_person_camera != null:
		_place_orbit_camera()
