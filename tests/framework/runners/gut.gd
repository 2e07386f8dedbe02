extends GutTest
## UltraTest's parent when GUT runs the suites: GUT's own [code]GutTest[/code], unchanged.
##
## [code]make test[/code] (tools/test_runner.py) points the generated
## [code]tests/framework/selected/ultra_test_base.gd[/code] here when [code]addons/gut[/code] is
## installed, so a suite is a plain GutTest: GUT's assertions, doubles, error tracking and
## editor panel, plus UltraTest's helpers. Its folder holds a [code].gdignore[/code]: the editor
## does not compile it while GUT is not installed.

## The runner's name and version, as [code]make test[/code] prints it.
const RUNNER := "GUT 9.6"
