extends GutTest
## ProjectTest's parent when GUT runs the suites: GUT's own [code]GutTest[/code], unchanged.
##
## [code]make test[/code] (tools/test_runner.py) points the generated
## [code]tests/framework/selected/project_test_base.gd[/code] here when [code]addons/gut[/code] is
## installed, so a suite is a plain GutTest: GUT's assertions, doubles, error tracking and
## editor panel, plus ProjectTest's helpers. Its folder holds a [code].gdignore[/code]: the editor
## does not compile it while GUT is not installed.

## The runner's name and version, as [code]make test[/code] prints it.
const RUNNER := "GUT 9.6"

#region GUT's assertions, typed
# GutTest declares these with untyped parameters, and Godot 4.6 then flags some Variant arguments
# (a Dictionary element, a Callable's result) as unsafe calls. The same names with explicit
# Variant parameters keep the suites strict and readable; GUT's own code does the checking.


## Asserts [param got] == [param expected] (GUT's [code]assert_eq[/code]).
func assert_eq(got: Variant, expected: Variant, text: Variant = "") -> Variant:
	@warning_ignore("unsafe_call_argument")
	return super(got, expected, text)


## Asserts [param got] != [param not_expected] (GUT's [code]assert_ne[/code]).
func assert_ne(got: Variant, not_expected: Variant, text: Variant = "") -> Variant:
	@warning_ignore("unsafe_call_argument")
	return super(got, not_expected, text)


## Asserts |[param got] − [param expected]| ≤ [param error_interval] (GUT's
## [code]assert_almost_eq[/code]).
func assert_almost_eq(
	got: Variant, expected: Variant, error_interval: Variant, text: Variant = ""
) -> Variant:
	@warning_ignore("unsafe_call_argument")
	return super(got, expected, error_interval, text)


## Asserts [param got] > [param expected] (GUT's [code]assert_gt[/code]).
func assert_gt(got: Variant, expected: Variant, text: Variant = "") -> Variant:
	@warning_ignore("unsafe_call_argument")
	return super(got, expected, text)


## Asserts [param got] < [param expected] (GUT's [code]assert_lt[/code]).
func assert_lt(got: Variant, expected: Variant, text: Variant = "") -> Variant:
	@warning_ignore("unsafe_call_argument")
	return super(got, expected, text)


## Asserts [param got] is null (GUT's [code]assert_null[/code]).
func assert_null(got: Variant, text: Variant = "") -> Variant:
	@warning_ignore("unsafe_call_argument")
	return super(got, text)


## Asserts [param got] is not null (GUT's [code]assert_not_null[/code]).
func assert_not_null(got: Variant, text: Variant = "") -> Variant:
	@warning_ignore("unsafe_call_argument")
	return super(got, text)


## Asserts [param obj] has [param element] (GUT's [code]assert_has[/code]).
func assert_has(obj: Variant, element: Variant, text: Variant = "") -> Variant:
	@warning_ignore("unsafe_call_argument")
	return super(obj, element, text)

#endregion
