extends ProjectTest
## Tutorial 07 played headless at 60 Hz: keys 1–4 switch the player's state, each state enables
## its own shape owners and disables the others, the colliders are lower while crouched,
## sliding and crawling (measured with rays against the player's physics body), and the
## colliders on a slot sit where the model's body part is.

const SCENE := "res://tutorials/07_dynamic_colliders/dynamic_colliders_tutorial.tscn"
const Tutorial := preload("res://tutorials/07_dynamic_colliders/dynamic_colliders_tutorial.gd")
## Frames for a pose to settle (damping 8 halvings per second: 1/4096 of the change left).
const SETTLE_FRAMES := 90
## The player's physics layer ("player").
const PLAYER_LAYER := 2

var level: Node3D
var player: UltraPlayer
var model: UltraPlayerModel


func before_each() -> void:
	super()
	level = add_scene(SCENE) as Node3D
	player = level.get_node("%Player") as UltraPlayer
	model = level.get_node("%Mannequin") as UltraPlayerModel
	await step_physics(2)


func after_each() -> void:
	super()


func _state(state_name: String) -> UltraState:
	return level.get_node("Player/States/" + state_name) as UltraState


func _enabled_owners() -> Array[int]:
	var enabled: Array[int] = []
	for owner_id in player.get_shape_owners():
		if not player.is_shape_owner_disabled(owner_id):
			enabled.append(owner_id)
	return enabled


func _owners_of(state_name: String) -> Array[int]:
	var helper := Tutorial.colliders_helper(_state(state_name))
	var ids: Array[int] = []
	for owner_id in helper.registration.owner_ids():
		ids.append(owner_id)
	return ids


## The highest point of the player's enabled shapes, found by rays shot down at it from above
## over a small grid around the body (only the player's layer is hit).
func _collider_top() -> float:
	var space := player.get_world_3d().direct_space_state
	var top := -INF
	for ix in range(-3, 4):
		for iz in range(-8, 9):
			var at := player.global_position + Vector3(ix * 0.1, 0.0, iz * 0.1)
			var query := PhysicsRayQueryParameters3D.create(
				at + Vector3.UP * 3.0, at + Vector3.DOWN * 0.5, PLAYER_LAYER
			)
			var hit := space.intersect_ray(query)
			if not hit.is_empty():
				var point: Vector3 = hit["position"]
				top = maxf(top, point.y)
	return top


func _switch(action: StringName) -> void:
	await tap(action)
	await step_physics(SETTLE_FRAMES)


func test_starts_standing_with_only_the_standing_colliders_on() -> void:
	assert_eq(String(StateMachine.get_current_state(player).name), "Standing")
	var standing := _owners_of("Standing")
	assert_eq(standing.size(), 3, "legs, torso and head")
	assert_eq(_enabled_owners(), standing, "only Standing's shape owners are enabled")
	assert_eq(player.get_shape_owners().size(), 3 + 3 + 1 + 3, "every state registered its set")
	assert_no_engine_errors()


func test_each_key_enables_its_states_shape_owners_only() -> void:
	var keys := {
		&"colliders_crouched": "Crouched",
		&"colliders_sliding": "Sliding",
		&"colliders_crawling": "Crawling",
		&"colliders_standing": "Standing",
	}
	for action: StringName in keys:
		var state_name: String = keys[action]
		await tap(action)
		assert_eq(String(StateMachine.get_current_state(player).name), state_name, str(action))
		assert_eq(_enabled_owners(), _owners_of(state_name), "%s's owners only" % state_name)
	assert_no_engine_errors()


func test_colliders_are_lower_when_crouched_sliding_and_crawling() -> void:
	await step_physics(SETTLE_FRAMES)
	var standing := _collider_top()
	assert_gt(standing, 1.7, "standing: the head sphere is the top")
	await _switch(&"colliders_crouched")
	var crouched := _collider_top()
	await _switch(&"colliders_sliding")
	var sliding := _collider_top()
	await _switch(&"colliders_crawling")
	var crawling := _collider_top()
	assert_lt(crouched, standing - 0.3, "crouched is lower")
	assert_lt(sliding, 0.7, "sliding: one low capsule")
	assert_lt(crawling, standing - 0.6, "crawling is lower")
	await _switch(&"colliders_standing")
	assert_almost_eq(_collider_top(), standing, 0.02, "standing again: as tall as before")
	assert_no_engine_errors()


func test_slot_colliders_sit_on_their_body_parts() -> void:
	for action: StringName in [&"colliders_standing", &"colliders_crouched", &"colliders_crawling"]:
		if action != &"colliders_standing":
			await tap(action)
		await step_physics(SETTLE_FRAMES)
		await get_tree().process_frame
		var state := StateMachine.get_current_state(player)
		var registration := Tutorial.colliders_helper(state).registration
		var ids := registration.owner_ids()
		var colliders := registration.colliders()
		for i in ids.size():
			var collider := colliders[i]
			if collider.slot == UltraPlayerCollider.Slot.NONE:
				continue
			var expected := (
				model.get_slot_global_transform(collider.slot as UltraModelAnimator.Slot)
				* collider.local_transform()
			)
			var actual := player.global_transform * player.shape_owner_get_transform(ids[i])
			assert_transform_near(
				actual, expected, 0.01, 0.02, "%s: %s" % [state.name, collider.resource_name]
			)


func test_head_collider_moves_down_with_the_head_when_crouching() -> void:
	await step_physics(SETTLE_FRAMES)
	var head_standing := model.get_slot_global_transform(UltraModelAnimator.Slot.HEAD).origin
	await _switch(&"colliders_crouched")
	var registration := Tutorial.colliders_helper(_state("Crouched")).registration
	var head_owner := registration.owner_ids()[2]
	var head_shape := player.global_transform * player.shape_owner_get_transform(head_owner)
	var head_crouched := model.get_slot_global_transform(UltraModelAnimator.Slot.HEAD).origin
	assert_lt(head_crouched.y, head_standing.y - 0.3, "the head went down")
	assert_almost_eq(head_shape.origin.y, head_crouched.y + 0.1, 0.03, "the head sphere with it")


func test_turning_the_body_turns_the_slot_colliders() -> void:
	await tap(&"colliders_turn")
	await step_physics(60)
	await get_tree().process_frame
	assert_gt(absf(player.body_y_rotation), 0.3, "the body turned")
	var registration := Tutorial.colliders_helper(_state("Standing")).registration
	var torso := player.shape_owner_get_transform(registration.owner_ids()[1])
	var yaw := UltraPlayerModel.yaw_of(torso.basis)
	assert_almost_eq(
		wrapf(yaw - player.body_y_rotation, -PI, PI), 0.0, 0.05, "torso capsule turned too"
	)
	assert_no_engine_errors()


func test_the_status_lists_every_state_and_its_colliders() -> void:
	await step_physics(1)
	await get_tree().process_frame
	var status := level.get_node("%Status") as RichTextLabel
	for state_name: String in ["Standing", "Crouched", "Sliding", "Crawling"]:
		assert_true(status.text.contains(state_name), state_name)
	assert_true(status.text.contains("Head"), status.text)
