extends Node3D
## Tutorial 07 — dynamic colliders: each state of the player enables its own set of collision
## shapes, and the shapes follow the body parts they are attached to.
##
## The player ([UltraPlayer], the mannequin as its model) has four [code]posed_state.gd[/code]
## states — Standing, Crouched, Sliding, Crawling — each with an [UltraCollidersHelper] and its
## own [UltraPlayerColliderSet]. Keys 1–4 switch the state. After every skeleton update this
## script publishes the model's body parts to the player ([method UltraPlayer.set_body_slots]),
## which moves the colliders; every frame it draws the body's enabled shape owners.

## The tutorial's actions (registered by [method ensure_actions] when missing), their keys and
## the state each switches to.
const STATE_ACTIONS := {
	&"colliders_standing": [KEY_1, ^"Player/States/Standing"],
	&"colliders_crouched": [KEY_2, ^"Player/States/Crouched"],
	&"colliders_sliding": [KEY_3, ^"Player/States/Sliding"],
	&"colliders_crawling": [KEY_4, ^"Player/States/Crawling"],
}
## Turns the player's body on and off (key T), to show the colliders turn with the body parts.
const TURN_ACTION := &"colliders_turn"
## The key of [constant TURN_ACTION].
const TURN_KEY := KEY_T
## Colours of the enabled shapes, by their index in the state's collider set.
const SHAPE_COLOURS: Array[Color] = [
	Color(0.3, 1.0, 0.45), Color(1.0, 0.85, 0.2), Color(0.3, 0.8, 1.0)
]
## How fast the body turns while turning is on (radians per second).
const TURN_SPEED := 0.6

## Whether the player's body turns (key T).
var turning := false

@onready var _player: UltraPlayer = %Player
@onready var _model: UltraPlayerModel = %Mannequin
@onready var _status: RichTextLabel = %Status


## Adds the tutorial's actions to the InputMap when the project lacks them.
static func ensure_actions() -> void:
	UltraInputActions.ensure_registered()
	var keys: Dictionary[StringName, Key] = {TURN_ACTION: TURN_KEY}
	for action: StringName in STATE_ACTIONS:
		keys[action] = STATE_ACTIONS[action][0]
	UltraInputActions.ensure_key_actions(keys)


## The body parts of [param model] relative to [param body]: slot → [Transform3D], what
## [method UltraPlayer.set_body_slots] takes ([code]body⁻¹ · slot_global[/code]).
static func body_slots(body: Node3D, model: UltraPlayerModel) -> Dictionary:
	var global_slots := {}
	for slot: int in model.slot_transforms:
		global_slots[slot] = model.get_slot_global_transform(slot as UltraModelAnimator.Slot)
	return UltraPlayerColliderSet.to_body_space(body, global_slots)


func _ready() -> void:
	ensure_actions()
	# The one line a player model needs for dynamic colliders: publish the body parts.
	_model.slots_updated.connect(
		func() -> void: _player.set_body_slots(body_slots(_player, _model))
	)


func _physics_process(delta: float) -> void:
	for action: StringName in STATE_ACTIONS:
		if Input.is_action_just_pressed(action):
			switch_to(get_node(STATE_ACTIONS[action][1] as NodePath) as UltraState)
	if Input.is_action_just_pressed(TURN_ACTION):
		turning = not turning
	if turning:
		_player.body_y_rotation = wrapf(_player.body_y_rotation + TURN_SPEED * delta, -PI, PI)


func _process(_delta: float) -> void:
	draw_colliders(_player)
	_status.text = _describe()


## Switches the player to [param state] unless it is active already.
func switch_to(state: UltraState) -> void:
	if state != null and StateMachine.get_current_state(_player) != state:
		StateMachine.switch_state(_player, state, self)


## Draws every enabled shape of [param body] where the physics engine has it: the shape
## owner's transform on the body, for this frame.
static func draw_colliders(body: CollisionObject3D) -> void:
	var index := 0
	for owner_id in body.get_shape_owners():
		if body.is_shape_owner_disabled(owner_id):
			continue
		var at := body.global_transform * body.shape_owner_get_transform(owner_id)
		for shape_index in body.shape_owner_get_shape_count(owner_id):
			var colour := SHAPE_COLOURS[index % SHAPE_COLOURS.size()]
			UltraDebugDraw.shape(at, body.shape_owner_get_shape(owner_id, shape_index), colour)
		index += 1


## The scripted steps `make shots` plays: key presses, waits and pictures.
func tour_steps() -> Array[Dictionary]:
	var images := "res://tutorials/07_dynamic_colliders/images/"
	return [
		{"wait": 30},
		{"shot": "standing", "picture": images + "standing.jpg"},
		{"hold": ["colliders_crouched"], "frames": 1},
		{"wait": 45},
		{"shot": "crouched", "picture": images + "crouched.jpg"},
		{"hold": ["colliders_sliding"], "frames": 1},
		{"wait": 45},
		{"shot": "sliding", "picture": images + "sliding.jpg"},
		{"hold": ["colliders_crawling"], "frames": 1},
		{"wait": 45},
		{"shot": "crawling", "picture": images + "crawling.jpg"},
	]


func _describe() -> String:
	var lines: Array[String] = [
		"[b]Tutorial 07 — dynamic colliders[/b]",
		"Each state has an UltraCollidersHelper with its own UltraPlayerColliderSet:",
		"registered and disabled when ready, enabled on enter, disabled on exit.",
		"Colliders on a slot follow that body part (the model publishes its slots",
		"after every skeleton update); the wireframes are the body's enabled shapes.",
		"",
		"Keys  1 Standing   2 Crouched   3 Sliding   4 Crawling   T turn the body",
		"",
	]
	var current := StateMachine.get_current_state(_player)
	lines.append(
		"State: [color=#8eef97][b]%s[/b][/color]" % ("-" if current == null else current.name)
	)
	for state in StateMachine.get_states(_player):
		var helper := colliders_helper(state)
		if helper == null or helper.registration == null:
			continue
		var on := helper.registration.is_enabled()
		var names: Array[String] = []
		for collider in helper.registration.colliders():
			names.append(collider.resource_name)
		var ids: Array[String] = []
		for owner_id in helper.registration.owner_ids():
			ids.append(str(owner_id))
		(
			lines
			. append(
				(
					"[color=%s]%s: %s (shape owners %s) %s[/color]"
					% [
						"#ffca5f" if on else "#8a8a8a",
						state.name,
						", ".join(names),
						", ".join(ids),
						"on" if on else "off",
					]
				)
			)
		)
	return "\n".join(lines)


## The [UltraCollidersHelper] of [param state], or [code]null[/code].
static func colliders_helper(state: UltraState) -> UltraCollidersHelper:
	for helper in state.helpers:
		if helper is UltraCollidersHelper:
			return helper as UltraCollidersHelper
	return null
