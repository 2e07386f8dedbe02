extends ProjectTest
## UltraReplayFrame: the frame record round trip, its tolerance, and plain debug data.

const UltraReplayFrame := preload("res://addons/ultraversal/replay/ultra_replay_frame.gd")
const ROTATION_TOLERANCE := deg_to_rad(UltraReplayFrame.ROTATION_TOLERANCE_DEGREES)


static func random_frame(rng: RandomNumberGenerator, bones: int) -> UltraReplayFrame:
	var frame := UltraReplayFrame.new()
	frame.has_model = true
	frame.position = Vector3(
		rng.randf_range(-50, 50), rng.randf_range(0, 10), rng.randf_range(-50, 50)
	)
	frame.camera_transform = Transform3D(
		Basis(Quaternion.from_euler(Vector3(rng.randf(), rng.randf() * TAU, 0.0))),
		frame.position + Vector3(0, 1.7, 0)
	)
	frame.camera_fov = rng.randf_range(60, 90)
	frame.model_transform = Transform3D(Basis(Vector3.UP, rng.randf_range(-PI, PI)), frame.position)
	for i in bones:
		var axis := Vector3(rng.randf_range(-1, 1), rng.randf_range(-1, 1), rng.randf_range(-1, 1))
		var rotation := Quaternion(
			axis.normalized() if axis.length() > 0.01 else Vector3.UP, rng.randf_range(-PI, PI)
		)
		var origin := Vector3(
			rng.randf_range(-0.3, 0.3), rng.randf_range(0, 0.5), rng.randf_range(-0.1, 0.1)
		)
		frame.bone_poses.append(Transform3D(Basis(rotation), origin))
	return frame


func test_model_data_round_trips_within_the_documented_tolerance() -> void:
	var rng := RandomNumberGenerator.new()
	rng.seed = 7
	var worst := 0.0
	for n in 200:
		var frame := random_frame(rng, 18)
		var decoded := UltraReplayFrame.decode(frame.encode())
		assert_not_null(decoded)
		assert_eq(decoded.position, frame.position, "position exact")
		assert_transform_near(
			decoded.camera_transform, frame.camera_transform, 1e-5, ROTATION_TOLERANCE, "camera"
		)
		assert_eq(decoded.camera_fov, frame.camera_fov)
		assert_transform_near(
			decoded.model_transform, frame.model_transform, 1e-5, ROTATION_TOLERANCE, "model"
		)
		for i in frame.bone_poses.size():
			assert_eq(decoded.bone_poses[i].origin, frame.bone_poses[i].origin, "bone origin exact")
			var angle := rotation_between(
				decoded.bone_poses[i].basis.get_rotation_quaternion(),
				frame.bone_poses[i].basis.get_rotation_quaternion()
			)
			worst = maxf(worst, angle)
	assert_lt(worst, ROTATION_TOLERANCE, "worst rotation error %f°" % rad_to_deg(worst))


func test_model_data_of_the_mannequins_bones_fits_in_six_hundred_bytes() -> void:
	var frame := random_frame(RandomNumberGenerator.new(), 18)
	assert_lt(frame.encode().size(), 600)


func test_debug_data_round_trips_as_plain_data() -> void:
	var frame := UltraReplayFrame.new()
	frame.player = {"state": "Moving", "abilities": ["Jump", "Run"], "velocity": [1.5, 0.0, -2.0]}
	frame.game = {"physics_frame": 120, "errors": []}
	var decoded := UltraReplayFrame.decode(frame.encode())
	assert_not_null(decoded)
	assert_false(decoded.has_model)
	assert_eq(decoded.player["state"], "Moving")
	assert_eq(decoded.player["abilities"], ["Jump", "Run"])
	assert_eq(decoded.game["physics_frame"] as int, 120)


func test_deferred_casts_become_plain_data_when_the_player_data_is_first_read() -> void:
	var ray := UltraCastRecord.ray(
		"floor", Vector3(0, 1, 0), Vector3(0, -1, 0), true, Vector3.ZERO, Vector3.UP
	)
	var frame := UltraReplayFrame.new()
	frame.player = {"state": "Moving"}
	frame.defer_casts([ray])
	assert_true(frame.has_deferred_casts(), "kept as objects until read")
	var casts: Array = frame.player["casts"]
	assert_false(frame.has_deferred_casts())
	assert_eq(casts, [ray.to_plain()])
	assert_eq(frame.player["state"], "Moving", "the rest of the player data is kept")
	var decoded := UltraReplayFrame.decode(frame.encode())
	assert_eq((decoded.player["casts"] as Array).size(), 1, "the file holds them")
	assert_eq((decoded.player["casts"] as Array)[0]["id"], "floor")


func test_reading_other_entries_and_the_live_message_leave_the_casts_deferred() -> void:
	var frame := UltraReplayFrame.new()
	frame.player = {"state": "Moving", "abilities": ["Jump"]}
	frame.game = {"physics_frame": 7, "actions": [], "errors": []}
	frame.defer_casts([UltraCastRecord.miss("floor")])
	assert_eq(frame.player_value("state"), "Moving")
	var message := UltraReplayRecorder.live_message(frame)
	assert_eq(message[2], "Moving")
	assert_eq(message[3], ["Jump"])
	assert_true(frame.has_deferred_casts(), "the timeline's message needs no casts")
	assert_eq((frame.player_value("casts") as Array).size(), 1, "asked for: turned into data")
	assert_false(frame.has_deferred_casts())


func test_new_player_data_drops_casts_still_deferred() -> void:
	var frame := UltraReplayFrame.new()
	frame.player = {"state": "Moving"}
	frame.defer_casts([UltraCastRecord.miss("old")])
	frame.player = {"state": "Falling"}
	assert_false(frame.has_deferred_casts())
	assert_false(frame.player.has("casts"))
	frame.defer_casts([])
	assert_eq(frame.player["casts"], [], "no casts: an empty list")


func test_plain_turns_engine_types_into_numbers_and_text() -> void:
	var plain: Variant = UltraReplayFrame.plain(
		{&"v": Vector3(1, 2, 3), "q": Quaternion.IDENTITY, "list": [Vector2(4, 5)], "n": null}
	)
	assert_eq(
		plain, {"v": [1.0, 2.0, 3.0], "q": [0.0, 0.0, 0.0, 1.0], "list": [[4.0, 5.0]], "n": null}
	)
	assert_eq(UltraReplayFrame.plain(Node) is String, true, "an object becomes its text")


func test_every_truncation_of_a_record_is_refused() -> void:
	var frame := random_frame(RandomNumberGenerator.new(), 3)
	frame.player = {"state": "Falling"}
	var bytes := frame.encode()
	var error: Array[String] = []
	for cut in bytes.size():
		assert_null(UltraReplayFrame.decode(bytes.slice(0, cut), error), "cut at %d" % cut)
		assert_false(error.is_empty(), "a reason for cut %d" % cut)


func test_bad_records_are_refused_with_a_reason() -> void:
	var error: Array[String] = []
	var cases := {
		"unknown flags": PackedByteArray([0x80]),
		"huge bone count": _with_bone_count(60000),
		"trailing bytes":
		random_frame(RandomNumberGenerator.new(), 1).encode() + PackedByteArray([1]),
		"an encoded object":
		(
			PackedByteArray([UltraReplayFrame.HAS_DEBUG])
			+ _length_prefixed(var_to_bytes_with_objects(Resource.new()))
		),
	}
	for reason: String in cases:
		assert_null(UltraReplayFrame.decode(cases[reason] as PackedByteArray, error), reason)
		assert_false(error.is_empty(), reason)


func test_non_finite_numbers_are_refused() -> void:
	var frame := random_frame(RandomNumberGenerator.new(), 2)
	frame.position = Vector3(NAN, 0, 0)
	var error: Array[String] = []
	assert_null(UltraReplayFrame.decode(frame.encode(), error))
	assert_string_contains(error[0], "non-finite")


func _with_bone_count(count: int) -> PackedByteArray:
	var frame := random_frame(RandomNumberGenerator.new(), 0)
	var bytes := frame.encode()
	bytes.encode_u16(1 + UltraReplayFrame.BONE_COUNT_OFFSET, count)
	return bytes


func _length_prefixed(payload: PackedByteArray) -> PackedByteArray:
	var bytes := PackedByteArray()
	bytes.resize(4)
	bytes.encode_u32(0, payload.size())
	return bytes + payload
