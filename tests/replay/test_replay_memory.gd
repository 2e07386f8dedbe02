extends ProjectTest
## The debug replay's memory: a full ring buffer's size must not follow how many casts its frames
## made (the cause of the static memory creeping up during long play: every cast was kept as an
## object of ~1.7 KB for 30 s, so a cast-heavy half minute took megabytes more).

const UltraReplay := preload("res://addons/ultraversal/replay/ultra_replay.gd")
const UltraReplayFrame := preload("res://addons/ultraversal/replay/ultra_replay_frame.gd")

## Frames in the ring buffer of the test.
const FRAMES := 300
## Casts per frame.
const CASTS := 20


func test_a_recorded_cast_takes_a_few_hundred_bytes_in_the_ring_buffer() -> void:
	var replay := UltraReplay.new()
	replay.capacity = FRAMES
	var empty := _fill(replay, 0)
	var full := _fill(replay, CASTS)
	var per_cast := (full - empty) / float(FRAMES * CASTS)
	print("replay memory: %.0f bytes per recorded cast" % per_cast)
	assert_lt(per_cast, 400.0, "bytes per cast held by the ring buffer")
	var frame := replay.get_frame(FRAMES - 1)
	var casts: Array = frame.player.get("casts", [])
	assert_eq(casts.size(), CASTS, "the casts are all there when read")


func test_packed_casts_read_back_as_the_records_plain_data() -> void:
	var records := _casts(3)
	var frame := UltraReplayFrame.new()
	frame.defer_casts(records)
	var casts: Array = frame.player["casts"]
	assert_eq(casts.size(), 3)
	for i in casts.size():
		assert_eq(casts[i], (records[i] as UltraCastRecord).to_plain(), "cast %d" % i)


## Pushes FRAMES frames with [param casts] casts each into the (full-size) ring buffer; returns
## the static memory afterwards, every frame pushed before dropped.
func _fill(replay: UltraReplay, casts: int) -> float:
	for i in FRAMES:
		var frame := UltraReplayFrame.new()
		frame.player = {"state": "Moving"}
		frame.defer_casts(_casts(casts))
		replay.push_frame(frame)
	return Performance.get_monitor(Performance.MEMORY_STATIC)


## [param count] casts as the player makes them: rays, shapes and motions, each with its own id.
func _casts(count: int) -> Array:
	var records: Array = []
	var box := BoxShape3D.new()
	for i in count:
		var record := UltraCastRecord.ray(
			"floor_matrix/%d" % i, Vector3(i, 1, 2), Vector3(i, -1, 2), true, Vector3(i, 0, 2)
		)
		if i % 3 > 0:
			record.kind = UltraCastRecord.Kind.SHAPE if i % 3 == 1 else UltraCastRecord.Kind.MOTION
			record.shape = box
			record.transform = Transform3D(Basis(Vector3.UP, 0.1 * i), Vector3(i, 0.5, -i))
			record.motion = Vector3(0, 0, -0.5)
			record.safe_fraction = 0.25 + 0.01 * i
			record.unsafe_fraction = 0.3 + 0.01 * i
			record.hit_intended = i % 2 == 0
		record.physics_frame = 1000 + i
		records.append(record)
	return records
