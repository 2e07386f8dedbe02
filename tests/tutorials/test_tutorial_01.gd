extends ProjectTest
## Tutorial 01 played headless with scripted input at 60 Hz: the capsule walks, jumps, falls and
## lands, and the state machine goes through the states the tutorial describes.

const SCENE := "res://tutorials/01_state_machine/state_machine_tutorial.tscn"

var level: Node3D
var capsule: CharacterBody3D
var states: Array[String] = []


func before_each() -> void:
	super()
	states.clear()
	StateMachine.state_switched.connect(_on_switched)
	level = add_scene(SCENE) as Node3D
	capsule = level.get_node("%Capsule") as CharacterBody3D
	await step_physics(5)


func after_each() -> void:
	StateMachine.state_switched.disconnect(_on_switched)
	super()


func _on_switched(entity: Node, switch: UltraStateSwitch) -> void:
	if entity.name == &"Capsule":
		states.append(String(switch.to_state.name))


func _state() -> String:
	return String(StateMachine.get_current_state(capsule).name)


func test_capsule_starts_idling_on_the_ledge() -> void:
	assert_eq(_state(), "Idling")
	assert_eq(states, ["Idling"] as Array[String], "no spurious fall at spawn")
	assert_true(capsule.is_on_floor())
	assert_almost_eq(capsule.global_position.y, 2.1, 0.02, "standing on the ledge top")


func test_walk_jump_fall_and_land_in_order() -> void:
	var start := capsule.global_position
	hold(&"move_forward")
	var moving := await step_until(func() -> bool: return _state() == "Moving", 10)
	assert_true(moving, "input starts Moving")
	await step_physics(15)
	await tap(&"jump")
	assert_eq(_state(), "Jumping", "jump pressed on the floor")
	var peak := capsule.global_position.y
	var falling := await step_until(func() -> bool: return _state() == "Falling", 60)
	assert_true(falling, "the jump tops out")
	peak = maxf(peak, capsule.global_position.y)
	release(&"move_forward")
	var landed := await step_until(func() -> bool: return _state() == "Idling", 120)
	assert_true(landed, "lands")
	assert_eq(
		states,
		["Idling", "Moving", "Jumping", "Falling", "Idling"] as Array[String],
		"the state sequence"
	)
	assert_gt(peak - start.y, 0.6, "the jump went up")
	assert_true(capsule.is_on_floor(), "on the floor after landing")
	assert_lt(capsule.global_position.z, start.z - 2.0, "moved forward (−Z)")
	assert_no_engine_errors()


func test_walking_off_the_ledge_falls_to_the_floor_below() -> void:
	hold(&"move_forward")
	var fell := await step_until(func() -> bool: return _state() == "Falling", 240)
	assert_true(fell, "walking off the ledge falls")
	var landed := await step_until(func() -> bool: return _state() == "Idling", 240)
	release(&"move_forward")
	await step_physics(1)
	assert_true(landed or _state() == "Moving", "landed")
	assert_has(states, "Falling")
	assert_almost_eq(capsule.global_position.y, 0.9, 0.05, "on the lower floor")


func test_disabling_move_keeps_the_capsule_in_place() -> void:
	var move := StateMachine.get_abilities(capsule)[1]
	assert_eq(String(move.name), "Move")
	StateMachine.disable_ability(capsule, move)
	var start := capsule.global_position
	await hold_for(&"move_forward", 30)
	assert_eq(_state(), "Moving", "the input still switches to Moving")
	await step_physics(1)
	assert_eq(_state(), "Idling", "released: back to Idling")
	assert_lt(
		Vector2(capsule.global_position.x, capsule.global_position.z).distance_to(
			Vector2(start.x, start.z)
		),
		0.01,
		"did not move horizontally"
	)


func test_hud_shows_the_current_state() -> void:
	await step_physics(1)
	await get_tree().process_frame
	var status := level.get_node("%Status") as RichTextLabel
	assert_true(status.text.contains("Idling"), status.text)
	assert_true(status.text.contains("ReceiveInput"))
