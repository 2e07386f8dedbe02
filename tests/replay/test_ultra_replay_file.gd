extends ProjectTest
## UltraReplayFile: saving and loading keep every field; bad files are refused with a message.

const UltraReplay := preload("res://addons/ultraversal/replay/ultra_replay.gd")
const UltraReplayFile := preload("res://addons/ultraversal/replay/ultra_replay_file.gd")
const UltraReplayFrame := preload("res://addons/ultraversal/replay/ultra_replay_frame.gd")
const RandomFrames := preload("test_ultra_replay_frame.gd")
const DIR := "user://test_replays"

var path := ""


func before_each() -> void:
	super()
	DirAccess.make_dir_recursive_absolute(DIR)
	path = DIR.path_join("t_%d.uvreplay" % Time.get_ticks_usec())


func after_each() -> void:
	for file in DirAccess.get_files_at(DIR):
		DirAccess.remove_absolute(DIR.path_join(file))
	super()


func _replay(frames: int, bones: int = 4) -> UltraReplay:
	var rng := RandomNumberGenerator.new()
	rng.seed = 11
	var replay := UltraReplay.new()
	replay.frame_rate = 60.0
	for i in bones:
		replay.bone_names.append("Bone%d" % i)
	replay.metadata = {"scene": "res://x.tscn"}
	for i in frames:
		var frame := RandomFrames.random_frame(rng, bones)
		frame.player = {"state": "Moving" if i % 2 else "Default", "abilities": ["Jump"]}
		frame.game = {"physics_frame": i, "actions": ["jump"] if i == 1 else [], "errors": []}
		replay.push_frame(frame)
	return replay


func _payload_of(file_path: String) -> PackedByteArray:
	var file := FileAccess.open_compressed(file_path, FileAccess.READ, FileAccess.COMPRESSION_ZSTD)
	return file.get_buffer(file.get_length())


func _write_payload(file_path: String, payload: PackedByteArray) -> void:
	var file := FileAccess.open_compressed(file_path, FileAccess.WRITE, FileAccess.COMPRESSION_ZSTD)
	file.store_buffer(payload)
	file.close()


func _write_raw(file_path: String, bytes: PackedByteArray) -> void:
	var file := FileAccess.open(file_path, FileAccess.WRITE)
	file.store_buffer(bytes)
	file.close()


func _refused(file_path: String, fragment: String = "") -> void:
	var result := UltraReplayFile.load_file(file_path)
	assert_null(result.replay, "refused: %s" % file_path)
	assert_false(result.error.is_empty(), "with a message")
	if not fragment.is_empty():
		assert_true(
			result.error.contains(fragment), "'%s' mentions '%s'" % [result.error, fragment]
		)


func test_a_file_round_trip_keeps_every_field() -> void:
	var replay := _replay(20)
	assert_eq(UltraReplayFile.save(replay, path), OK)
	var result := UltraReplayFile.load_file(path)
	assert_eq(result.error, "")
	var loaded := result.replay
	assert_not_null(loaded)
	assert_eq(loaded.frame_count(), 20)
	assert_eq(loaded.frame_rate, 60.0)
	assert_eq(loaded.bone_names, replay.bone_names)
	assert_eq(loaded.metadata, replay.metadata)
	for i in 20:
		var a := replay.get_frame(i)
		var b := loaded.get_frame(i)
		assert_eq(b.position, a.position)
		assert_transform_near(b.camera_transform, a.camera_transform, 1e-5, 1e-5)
		assert_eq(b.camera_fov, a.camera_fov)
		assert_eq(b.bone_poses.size(), a.bone_poses.size())
		for bone in a.bone_poses.size():
			assert_eq(b.bone_poses[bone].origin, a.bone_poses[bone].origin)
			assert_quaternion_near(
				b.bone_poses[bone].basis.get_rotation_quaternion(),
				a.bone_poses[bone].basis.get_rotation_quaternion(),
				deg_to_rad(UltraReplayFrame.ROTATION_TOLERANCE_DEGREES)
			)
		assert_eq(b.player, a.player)
		assert_eq(b.game["physics_frame"] as int, i)
		assert_eq(b.game["actions"], a.game["actions"])


func test_the_file_is_compressed() -> void:
	var replay := _replay(300, 20)
	for i in replay.frame_count():
		replay.get_frame(i).player = {}
		replay.get_frame(i).game = {}
	UltraReplayFile.save(replay, path)
	var on_disk := FileAccess.get_file_as_bytes(path).size()
	assert_lt(on_disk, _payload_of(path).size(), "smaller than the raw payload")


func test_an_empty_or_missing_file_is_refused() -> void:
	_write_raw(path, PackedByteArray())
	_refused(path, "not a replay")
	_refused(DIR.path_join("missing.uvreplay"), "no such file")


func test_random_bytes_are_refused() -> void:
	var rng := RandomNumberGenerator.new()
	rng.seed = 3
	for n in 20:
		var bytes := PackedByteArray()
		bytes.resize(rng.randi_range(1, 4000))
		for i in bytes.size():
			bytes[i] = rng.randi() & 0xff
		_write_raw(path, bytes)
		_refused(path)


func test_random_payloads_in_a_valid_container_are_refused() -> void:
	var rng := RandomNumberGenerator.new()
	rng.seed = 5
	for n in 20:
		var bytes := PackedByteArray()
		bytes.resize(rng.randi_range(0, 3000))
		for i in bytes.size():
			bytes[i] = rng.randi() & 0xff
		_write_payload(path, bytes)
		_refused(path)


func test_a_compressed_file_cut_anywhere_is_refused() -> void:
	UltraReplayFile.save(_replay(40), path)
	var bytes := FileAccess.get_file_as_bytes(path)
	for cut: int in [1, 4, 8, 15, 16, 20, bytes.size() / 2, bytes.size() - 1]:
		_write_raw(path + ".cut", bytes.slice(0, cut))
		_refused(path + ".cut")


func test_a_payload_truncated_at_every_byte_is_refused() -> void:
	UltraReplayFile.save(_replay(2, 2), path)
	var payload := _payload_of(path)
	for cut in payload.size():
		_write_payload(path, payload.slice(0, cut))
		var result := UltraReplayFile.load_file(path)
		assert_null(result.replay, "cut at %d of %d" % [cut, payload.size()])
		assert_false(result.error.is_empty())


func test_wrong_magic_is_refused() -> void:
	UltraReplayFile.save(_replay(2), path)
	var payload := _payload_of(path)
	payload[0] = ord("X")
	_write_payload(path, payload)
	_refused(path, "wrong magic")


func test_a_future_version_is_refused() -> void:
	UltraReplayFile.save(_replay(2), path)
	var payload := _payload_of(path)
	payload.encode_u32(8, UltraReplayFile.FORMAT_VERSION + 1)
	_write_payload(path, payload)
	_refused(path, "newer")


func test_huge_declared_lengths_are_refused() -> void:
	UltraReplayFile.save(_replay(2), path)
	var payload := _payload_of(path)
	var header_length := payload.decode_u32(12)
	var count_at := 16 + header_length
	var cases := {"header length": 12, "frame count": count_at, "record length": count_at + 4}
	for what: String in cases:
		var broken := payload.duplicate()
		broken.encode_u32(cases[what] as int, 0xFFFFFFF0)
		_write_payload(path, broken)
		_refused(path)


func test_an_embedded_object_is_never_decoded() -> void:
	UltraReplayFile.save(_replay(1), path)
	var payload := _payload_of(path)
	var header_length := payload.decode_u32(12)
	var record_at := 16 + header_length + 4
	var node := Node.new()
	var object := var_to_bytes_with_objects(node)
	node.free()
	var broken := payload.slice(0, record_at)
	var length := PackedByteArray()
	length.resize(4)
	length.encode_u32(0, object.size())
	broken += length + object + UltraReplayFile.END_MAGIC.to_ascii_buffer()
	_write_payload(path, broken)
	_refused(path, "frame 0")


func test_summary_describes_a_good_file_and_names_the_problem_of_a_bad_one() -> void:
	UltraReplayFile.save(_replay(30), path)
	var line := UltraReplayFile.summary(path)
	assert_true(line.contains("30 frames"), line)
	assert_true(line.contains("0.50 s"), line)
	_write_raw(path, PackedByteArray([1, 2, 3]))
	assert_true(UltraReplayFile.summary(path).begins_with("error: "))
