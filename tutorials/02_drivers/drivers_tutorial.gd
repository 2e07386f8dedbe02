extends Node3D
## Tutorial 02 — drivers: one property, the sphere's height, driven by a chain you edit live.
##
## Every physics frame: [code]height = height_driver.drive(height, delta, context)[/code]. The
## driver is a preset ([code]sphere_height.tres[/code]): a function chain holding one Damping
## function. Space toggles its target from code; S changes the damping's smoothness the way the
## inspector does. Run the scene, open the Remote tree, select this node and edit
## Height Driver → Functions while it runs.

## The tutorial's own actions (registered by [method ensure_actions] when missing) and their keys.
const ACTIONS := {
	&"drivers_toggle_target": KEY_SPACE,
	&"drivers_cycle_smoothness": KEY_S,
}
## The two targets Space toggles between (metres).
const LOW_HEIGHT := 0.5
const HIGH_HEIGHT := 2.5
## The smoothness values S cycles through (halvings per second).
const SMOOTHNESS_STEPS: Array[float] = [4.0, 1.0, 20.0]

## The driver of the sphere's height: a preset, shared with the inspector.
@export var height_driver: UltraFloatDriver

## This scene's runtime values of the driver (its target, set from code).
var context := UltraDriverContext.new()

var _high := false
var _smoothness_step := 0

@onready var _sphere: Node3D = %Sphere
@onready var _marker: Node3D = %TargetMarker
@onready var _label: Label = %Explanation


## Adds the tutorial's actions to the InputMap when the project lacks them.
static func ensure_actions() -> void:
	UltraInputActions.ensure_registered()
	UltraInputActions.ensure_key_actions(ACTIONS)


func _ready() -> void:
	ensure_actions()
	if height_driver != null:
		height_driver.set_target(LOW_HEIGHT, context)


func _physics_process(delta: float) -> void:
	if height_driver == null:
		return
	if Input.is_action_just_pressed(&"drivers_toggle_target"):
		_high = not _high
		height_driver.set_target(HIGH_HEIGHT if _high else LOW_HEIGHT, context)
	if Input.is_action_just_pressed(&"drivers_cycle_smoothness"):
		_cycle_smoothness()
	_sphere.position.y = height_driver.drive(_sphere.position.y, delta, context)
	_marker.position.y = height_driver.get_target(context)
	_label.text = _explanation()


## The scripted steps the screenshot tool plays: waits, presses and pictures.
func tour_steps() -> Array[Dictionary]:
	return [
		{"wait": 30},
		{"shot": "02_drivers_at_rest", "picture": "res://tutorials/02_drivers/images/at_rest.jpg"},
		{"press": "drivers_toggle_target", "hold": ["drivers_toggle_target"], "frames": 2},
		{"wait": 28},
		{"shot": "02_drivers_rising", "picture": "res://tutorials/02_drivers/images/rising.jpg"},
		{"wait": 90},
		{"shot": "02_drivers_arrived", "picture": "res://tutorials/02_drivers/images/arrived.jpg"},
	]


## Changes the first damping function's smoothness, exactly as an inspector edit would.
func _cycle_smoothness() -> void:
	var damping := _first_damping()
	if damping == null:
		return
	_smoothness_step = (_smoothness_step + 1) % SMOOTHNESS_STEPS.size()
	damping.smoothness = SMOOTHNESS_STEPS[_smoothness_step]


func _first_damping() -> UltraFloatDampingFunction:
	for piece in UltraDriverResource.collect(height_driver):
		if piece is UltraFloatDampingFunction:
			return piece as UltraFloatDampingFunction
	return null


func _explanation() -> String:
	var damping := _first_damping()
	var smoothness := "—" if damping == null else "%.1f /s" % damping.smoothness
	return (
		"\n"
		. join(
			[
				"Tutorial 02 — Drivers",
				"The sphere's height is driven by sphere_height.tres, a function chain [Damping]:",
				"    height = driver.drive(height, Δt)        damping: lerp(a, b, 1 − 2^(−Δt·λ))",
				"",
				(
					"Space  toggle the target (set_target from code): %.1f m"
					% height_driver.get_target(context)
				),
				"S      change the damping's smoothness λ (halvings per second): %s" % smoothness,
				"",
				"Try: run the scene, Scene dock → Remote → Tutorial → Height Driver → Functions.",
				"Drag Smoothness, add a Constant function before the Damping, or put the chain",
				"inside a Fixed Time Interpolation Driver: the sphere follows on the next frame.",
				"height %.3f m" % _sphere.position.y,
			]
		)
	)
