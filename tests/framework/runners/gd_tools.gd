extends GdToolsTest
## ProjectTest's parent when gd-tools runs the suites: GdToolsTest, speaking GUT 9's vocabulary.
##
## The suites are written against GUT's [code]GutTest[/code] API. gd-tools 0.9.0 shares most of
## it; this adapter adds the GUT names gd-tools lacks ([method assert_string_contains],
## [method assert_signal_emitted_with_parameters], [method assert_does_not_have],
## [method pass_test], [method fail_test], [method pending]), gives [method assert_is] GUT's
## meaning, and makes [method assert_eq] / [method assert_ne] refuse to compare different types
## as GUT does, so a suite that passes here passes under GUT. [code]make test[/code] points the
## generated [code]tests/framework/selected/project_test_base.gd[/code] here when GUT is not
## installed. Its folder holds a [code].gdignore[/code]: the editor does not compile it while
## gd-tools' addon is not deployed.

## The runner's name and version, as [code]make test[/code] prints it.
const RUNNER := "gd-tools 0.9.0"

#region GUT-named assertions, typed
# GdToolsTest declares these with untyped parameters, and Godot 4.6 then flags any Variant
# argument (a Dictionary element, a Callable's result) as an unsafe call. Declaring the same
# names with explicit Variant parameters keeps the suites strict and readable.


## Asserts [param actual] == [param expected] (values of different types are not compared: a
## failure, as in GUT; int and float, String and StringName compare).
func assert_eq(actual: Variant, expected: Variant, message: String = "") -> void:
	if _comparable(actual, expected, message):
		@warning_ignore("unsafe_call_argument")
		super(actual, expected, message)


## Asserts [param actual] != [param expected] (values of different types fail, as in GUT).
func assert_ne(actual: Variant, expected: Variant, message: String = "") -> void:
	if _comparable(actual, expected, message):
		@warning_ignore("unsafe_call_argument")
		super(actual, expected, message)


## Asserts |[param actual] − [param expected]| ≤ [param max_delta].
func assert_almost_eq(
	actual: Variant, expected: Variant, max_delta: Variant, message: String = ""
) -> void:
	@warning_ignore("unsafe_call_argument")
	super(actual, expected, max_delta, message)


## Asserts [param actual] > [param expected].
func assert_gt(actual: Variant, expected: Variant, message: String = "") -> void:
	@warning_ignore("unsafe_call_argument")
	super(actual, expected, message)


## Asserts [param actual] ≥ [param expected].
func assert_gte(actual: Variant, expected: Variant, message: String = "") -> void:
	@warning_ignore("unsafe_call_argument")
	super(actual, expected, message)


## Asserts [param actual] < [param expected].
func assert_lt(actual: Variant, expected: Variant, message: String = "") -> void:
	@warning_ignore("unsafe_call_argument")
	super(actual, expected, message)


## Asserts [param actual] ≤ [param expected].
func assert_lte(actual: Variant, expected: Variant, message: String = "") -> void:
	@warning_ignore("unsafe_call_argument")
	super(actual, expected, message)


## Asserts [param low] ≤ [param actual] ≤ [param high].
func assert_between(actual: Variant, low: Variant, high: Variant, message: String = "") -> void:
	@warning_ignore("unsafe_call_argument")
	super(actual, low, high, message)


## Asserts [param value] is null.
func assert_null(value: Variant, message: String = "") -> void:
	@warning_ignore("unsafe_call_argument")
	super(value, message)


## Asserts [param value] is not null.
func assert_not_null(value: Variant, message: String = "") -> void:
	@warning_ignore("unsafe_call_argument")
	super(value, message)


## Asserts [param container] has [param element].
func assert_has(container: Variant, element: Variant, message: String = "") -> void:
	@warning_ignore("unsafe_call_argument")
	super(container, element, message)


#endregion

#region GUT names gd-tools lacks


## Asserts [param container] does not have [param element] (GUT's name).
func assert_does_not_have(container: Variant, element: Variant, message: String = "") -> void:
	var has := false
	if container is Array or container is Dictionary or container is String:
		@warning_ignore("unsafe_method_access")
		has = container.has(element)
	elif container is PackedStringArray:
		has = (container as PackedStringArray).has(str(element))
	assert_false(has, _detail(message, "%s does not have %s" % [container, element]))


## Asserts [param object] is an instance of [param type] (GUT's meaning: a class, a script or a
## class name; gd-tools' own [code]assert_is[/code] compares identities).
func assert_is(actual: Variant, expected: Variant, message: String = "") -> void:
	var ok := false
	if actual is Object and is_instance_valid(actual):
		ok = is_instance_of(actual, expected)
	assert_true(ok, _detail(message, "%s is a %s" % [actual, expected]))


## Asserts [param text] contains [param search] (GUT's signature; [param match_case] false
## ignores case).
func assert_string_contains(text: Variant, search: Variant, match_case: Variant = true) -> void:
	var haystack := str(text)
	var needle := str(search)
	var found := haystack.contains(needle) if match_case else haystack.containsn(needle)
	assert_true(found, "'%s' contains '%s'" % [haystack, needle])


## Asserts [param object]'s watched [param signal_name] was emitted with exactly
## [param parameters] (as in GUT: emission [param index], the most recent one by default).
func assert_signal_emitted_with_parameters(
	object: Variant, signal_name: Variant, parameters: Variant, index: Variant = -1
) -> void:
	var target := object as Object
	var emissions := _gd_tools_signal_emissions(target, str(signal_name))
	var wanted: int = index
	var at := wanted if wanted >= 0 else emissions.size() - 1
	if at < 0 or at >= emissions.size():
		assert_true(
			false, "%s was emitted (emission %s of %d)" % [signal_name, index, emissions.size()]
		)
		return
	var emission: Dictionary = emissions[at]
	assert_eq(emission["args"], parameters, "the parameters of %s" % signal_name)


## Passes the test explicitly (GUT's name; gd-tools passes a test that recorded no failure).
func pass_test(_text: Variant) -> void:
	pass


## Fails the test with [param text] (GUT's name).
func fail_test(text: Variant) -> void:
	fail(str(text))


## Marks the test pending, reported as skipped (GUT's name).
func pending(text: Variant = "") -> void:
	pending_test(str(text))


#endregion


func _comparable(actual: Variant, expected: Variant, message: String) -> bool:
	var a := typeof(actual)
	var b := typeof(expected)
	if a == b or a == TYPE_NIL or b == TYPE_NIL:
		return true
	var numbers := [TYPE_INT, TYPE_FLOAT]
	var strings := [TYPE_STRING, TYPE_STRING_NAME]
	if (a in numbers and b in numbers) or (a in strings and b in strings):
		return true
	var detail := (
		"cannot compare %s[%s] to %s[%s]" % [type_string(a), actual, type_string(b), expected]
	)
	fail(_detail(message, detail))
	return false


static func _detail(message: String, detail: String) -> String:
	return detail if message.is_empty() else "%s: %s" % [message, detail]
