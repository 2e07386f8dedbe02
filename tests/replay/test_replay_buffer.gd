extends ProjectTest
## UltraReplay as the debug replay's ring buffer: bounded, oldest dropped, order kept.

const UltraReplay := preload("res://addons/ultraversal/replay/ultra_replay.gd")
const UltraReplayFrame := preload("res://addons/ultraversal/replay/ultra_replay_frame.gd")


func _frame(number: int) -> UltraReplayFrame:
	var frame := UltraReplayFrame.new()
	frame.game = {"physics_frame": number}
	return frame


func _number(frame: UltraReplayFrame) -> int:
	return frame.game["physics_frame"] as int


func test_the_ring_buffer_never_exceeds_its_capacity() -> void:
	var replay := UltraReplay.new()
	replay.capacity = 1800
	for i in 5000:
		replay.push_frame(_frame(i))
		assert_true(replay.frame_count() <= 1800)
	assert_eq(replay.frame_count(), 1800)
	assert_eq(replay.dropped_frames, 3200)
	assert_eq(_number(replay.get_frame(0)), 3200, "the oldest kept")
	assert_eq(_number(replay.get_frame(1799)), 4999, "the newest")
	assert_almost_eq(replay.duration(), 30.0, 1e-6)


func test_frames_stay_in_order_across_the_wrap() -> void:
	var replay := UltraReplay.new()
	replay.capacity = 5
	for i in 13:
		replay.push_frame(_frame(i))
	var numbers: Array[int] = []
	for frame in replay.frames():
		numbers.append(_number(frame))
	assert_eq(numbers, [8, 9, 10, 11, 12] as Array[int])
	assert_null(replay.get_frame(5))
	assert_null(replay.get_frame(-1))


func test_a_snapshot_is_unbounded_and_unaffected_by_later_frames() -> void:
	var replay := UltraReplay.new()
	replay.capacity = 3
	for i in 4:
		replay.push_frame(_frame(i))
	var snapshot := replay.snapshot()
	replay.push_frame(_frame(99))
	assert_eq(snapshot.frame_count(), 3)
	assert_eq(snapshot.capacity, 0)
	assert_eq(_number(snapshot.get_frame(0)), 1)


func test_lowering_the_capacity_keeps_the_newest_frames() -> void:
	var replay := UltraReplay.new()
	for i in 10:
		replay.push_frame(_frame(i))
	replay.capacity = 4
	assert_eq(replay.frame_count(), 4)
	assert_eq(_number(replay.get_frame(0)), 6)


func test_clear_forgets_the_frames() -> void:
	var replay := UltraReplay.new()
	replay.capacity = 2
	for i in 3:
		replay.push_frame(_frame(i))
	replay.clear()
	assert_eq(replay.frame_count(), 0)
	replay.push_frame(_frame(7))
	assert_eq(_number(replay.get_frame(0)), 7)
