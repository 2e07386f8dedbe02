#!/usr/bin/env python3
"""Chooses the test runner, checks the suites suit both, and runs them.

The suites extend ProjectTest (tests/framework/project_test.gd), which extends
ProjectTestBase. Which class that is gets decided here and written to the
git-ignored tests/framework/selected/project_test_base.gd:

- GUT 9.6 (tests/framework/runners/gut.gd, `extends GutTest`) when
  addons/gut holds GUT 9.6;
- gd-tools 0.9.0 (tests/framework/runners/gd_tools.gd, `extends GdToolsTest`)
  otherwise.

Before any choice (a fresh clone), tests/framework/no_runner/ holds a class of
the same name that extends Node, so the editor compiles every suite; a chosen
runner hides it with a git-ignored .gdignore.

Commands:
  select [--runner auto|gut|gd-tools]   write the choice (no download, no import)
  check                                 the suites' rules for both runners
  run [--runner auto|gut|gd-tools] [--junit-xml PATH] [gd-tools options...]
        check, choose (auto: GUT when installed, else try to download GUT
        9.6.0 into .cache/, else gd-tools), import when the choice changed,
        run, and print `runner: ...` and how many tests ran of how many found.
The environment variable ULTRAVERSAL_TEST_RUNNER sets --runner's default.
"""
from __future__ import annotations

import argparse
import os
import re
import subprocess
import sys
import threading
import urllib.request
import xml.etree.ElementTree as ET
import zipfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
GUT_VERSION = "9.6.0"
GUT_URL = f"https://github.com/bitwes/Gut/archive/refs/tags/v{GUT_VERSION}.zip"
GUT_TIMEOUT = 6.0
GUT_DEADLINE = 8.0
GD_TOOLS_VERSION = "0.9.0"
FRAMEWORK = ROOT / "tests" / "framework"
SELECTED = FRAMEWORK / "selected" / "project_test_base.gd"
FALLBACK_DIR = FRAMEWORK / "no_runner"
RUNNER_SCRIPTS = {
    "gut": "res://tests/framework/runners/gut.gd",
    "gd-tools": "res://tests/framework/runners/gd_tools.gd",
}
# The GutTest names a suite may call: the ones tests/framework/no_runner/ declares.
_API_CALL = re.compile(
    r"(?<![\w.])((?:assert|wait|get_signal|add_child_auto|autoq?free)\w*|watch_signals|pass_test"
    r"|fail_test|pending|double|partial_double|stub|simulate|use_parameters)\s*\("
)
_FUNC = re.compile(r"^([ \t]*)(?:static\s+)?func\s+(\w+)\s*\(([^)]*)\)", re.MULTILINE)
_CLASS = re.compile(r"^class_name\s+(\w+)", re.MULTILINE)
_EXTENDS = re.compile(r"^extends\s+(\S+)", re.MULTILINE)
_HOOKS = {"before_each", "after_each", "before_all", "after_all"}


def gut_version() -> str | None:
    """The version of the GUT in addons/gut, or None."""
    plugin = ROOT / "addons" / "gut" / "plugin.cfg"
    if not plugin.is_file():
        return None
    match = re.search(r'^version\s*=\s*"([^"]+)"', plugin.read_text(encoding="utf-8"), re.M)
    return match.group(1) if match else "unknown"


def _fetch(url: str, into: Path, failures: list[str]) -> None:
    try:
        with urllib.request.urlopen(url, timeout=GUT_TIMEOUT) as response:
            data = response.read()
        into.parent.mkdir(parents=True, exist_ok=True)
        partial = into.with_suffix(".part")
        partial.write_bytes(data)
        partial.replace(into)
    except Exception as error:  # noqa: BLE001 - any failure means "use the fallback"
        failures.append(str(getattr(error, "reason", error)))


def download_gut() -> str | None:
    """Fetches GUT's release into .cache/ and addons/gut; returns why not, or None."""
    archive = ROOT / ".cache" / "gut" / f"Gut-{GUT_VERSION}.zip"
    failed = f"no addons/gut, downloading {GUT_VERSION} failed"
    if not archive.is_file():
        # In a thread with a deadline: urlopen's timeout does not bound the name look-up.
        failures: list[str] = []
        fetch = threading.Thread(target=_fetch, args=(GUT_URL, archive, failures), daemon=True)
        fetch.start()
        fetch.join(GUT_DEADLINE)
        if fetch.is_alive():
            return f"{failed}: no answer within {GUT_DEADLINE:.0f} s"
        if failures:
            return f"{failed}: {failures[0]}"
    prefix = f"Gut-{GUT_VERSION}/addons/gut/"
    target = ROOT / "addons" / "gut"
    try:
        with zipfile.ZipFile(archive) as zipped:
            members = [m for m in zipped.namelist() if m.startswith(prefix) and m[-1] != "/"]
            if not members:
                return f"{failed}: {archive.name} holds no addons/gut"
            for member in members:
                path = target / member[len(prefix):]
                path.parent.mkdir(parents=True, exist_ok=True)
                path.write_bytes(zipped.read(member))
    except (OSError, zipfile.BadZipFile) as error:
        return f"{failed}: {archive.name}: {error}"
    return None


def select(runner: str) -> bool:
    """Makes ProjectTestBase the given runner's; returns whether anything changed."""
    text = (
        "class_name ProjectTestBase\n"
        f'extends "{RUNNER_SCRIPTS[runner]}"\n'
        "## The test runner ProjectTest extends, chosen by tools/test_runner.py (generated, ignored\n"
        "## by git; `make setup` or `make test` writes it again).\n"
    )
    changed = False
    if not SELECTED.is_file() or SELECTED.read_text(encoding="utf-8") != text:
        SELECTED.parent.mkdir(parents=True, exist_ok=True)
        SELECTED.write_text(text, encoding="utf-8")
        changed = True
    ignore = FALLBACK_DIR / ".gdignore"
    if not ignore.is_file():
        ignore.touch()
        changed = True
    return changed


def import_project() -> int:
    """Re-imports the project so Godot's class cache knows the chosen base."""
    log = ROOT / "out" / "import.log"
    log.parent.mkdir(exist_ok=True)
    with log.open("w", encoding="utf-8") as out:
        status = subprocess.call(
            [str(ROOT / "tools" / "godot.sh"), "--headless", "--path", str(ROOT), "--import"],
            stdout=out,
            stderr=subprocess.STDOUT,
        )
    if status != 0:
        print(log.read_text(encoding="utf-8", errors="replace")[-4000:])
    return status


def prepare(runner: str) -> int:
    """select() then import when it changed something."""
    if select(runner) and import_project() != 0:
        return 1
    return 0


# ---------------------------------------------------------------- the suites' rules


def _suite_sources() -> dict[Path, str]:
    skip = {FRAMEWORK / "runners", FALLBACK_DIR, SELECTED.parent}
    found = {}
    for path in sorted((ROOT / "tests").rglob("*.gd")):
        if any(folder in path.parents for folder in skip):
            continue
        found[path] = path.read_text(encoding="utf-8")
    return found


def _reaches_ultra_test(path: Path, sources: dict[Path, str], classes: dict[str, Path]) -> bool:
    seen = set()
    while path not in seen:
        seen.add(path)
        match = _EXTENDS.search(sources.get(path, ""))
        if not match:
            return False
        base = match.group(1)
        if base == "ProjectTest":
            return True
        if base.startswith('"'):
            path = (path.parent / base.strip('"')).resolve()
            if base.strip('"').startswith("res://"):
                path = ROOT / base.strip('"')[len("res://"):]
        elif base in classes:
            path = classes[base]
        else:
            return False
    return False


def check() -> tuple[set[tuple[str, str]], list[str]]:
    """The tests both runners find (suite file stem, test name), and the rules the suites break."""
    sources = _suite_sources()
    classes = {}
    for path, source in sources.items():
        match = _CLASS.search(source)
        if match:
            classes[match.group(1)] = path
    api = {m.group(2) for m in _FUNC.finditer((FALLBACK_DIR / "project_test_base.gd").read_text())}
    helpers = {m.group(2) for source in sources.values() for m in _FUNC.finditer(source)}
    problems: list[str] = []
    tests: set[tuple[str, str]] = set()
    for path, source in sources.items():
        name = path.relative_to(ROOT).as_posix()
        is_test = _reaches_ultra_test(path, sources, classes)
        is_suite = is_test and path.name.startswith("test_")
        for match in _FUNC.finditer(source):
            indent, func, params = match.group(1), match.group(2), match.group(3).strip()
            line = source.count("\n", 0, match.start()) + 1
            where = f"{name}:{line}"
            if func.startswith("test_") and (is_test or indent):
                if indent:
                    problems.append(f"{where}: {func} is in an inner class (only gd-tools runs it)")
                elif not is_suite:
                    problems.append(
                        f"{where}: {func} is in a base class or a file not named test_*.gd "
                        "(GUT runs it in every subclass or not at all)"
                    )
                elif params:
                    problems.append(f"{where}: {func} takes parameters (the runners differ)")
                else:
                    tests.add((path.stem, func))
            if is_test and not indent and func in api and func not in _HOOKS:
                problems.append(f"{where}: {func} redefines a runner method (use another name)")
        if is_test:
            for call in _API_CALL.finditer(source):
                if call.group(1) not in api and call.group(1) not in helpers:
                    line = source.count("\n", 0, call.start()) + 1
                    problems.append(
                        f"{name}:{line}: {call.group(1)} is not in the runner API both runners "
                        "share (tests/framework/no_runner/project_test_base.gd)"
                    )
    return tests, problems


# ---------------------------------------------------------------- running


def _junit_cases(path: Path) -> set[tuple[str, str]] | None:
    """The (suite file stem, test name) of every test case in a JUnit report (GUT names a case's
    class by the suite's path, gd-tools by its file stem)."""
    try:
        cases = ET.parse(path).getroot().iter("testcase")
        return {(Path(c.get("classname", "")).stem, c.get("name", "")) for c in cases}
    except (OSError, ET.ParseError):
        return None


def run_gut(junit: Path) -> int:
    log = ROOT / "out" / "gut.log"
    command = [
        str(ROOT / "tools" / "godot.sh"), "--fixed", "--headless", "--path", str(ROOT),
        "-s", "res://addons/gut/gut_cmdln.gd", "-gconfig=res://.gutconfig.json",
        f"-gjunit_xml_file={junit.resolve()}",
    ]  # fmt: skip
    with log.open("w", encoding="utf-8") as out:
        status = subprocess.call(command, stdout=out, stderr=subprocess.STDOUT)
    text = log.read_text(encoding="utf-8", errors="replace")
    totals = text.rfind("Totals")
    print(re.sub(r"\x1b\[[0-9;]*m", "", text[totals:] if totals >= 0 else text[-3000:]).strip())
    print(f"(GUT's full output: {log.relative_to(ROOT)})")
    return status


def run_gd_tools(junit: Path, extra: list[str]) -> int:
    command = [sys.executable, str(ROOT / "tools" / "run_tests.py"), "--junit-xml", str(junit)]
    return subprocess.call(command + extra)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    sub = parser.add_subparsers(dest="command", required=True)
    default = os.environ.get("ULTRAVERSAL_TEST_RUNNER", "") or "auto"
    for name in ("select", "run"):
        command = sub.add_parser(name)
        command.add_argument("--runner", choices=["auto", "gut", "gd-tools"], default=default)
    sub.add_parser("check")
    sub.choices["run"].add_argument("--junit-xml", default="out/junit.xml")
    args, extra = parser.parse_known_args()

    if args.command == "check":
        tests, problems = check()
        print("\n".join(problems) if problems else f"{len(tests)} tests, fit for both runners")
        return 1 if problems else 0

    version = gut_version()
    gut_ok = version is not None and version.startswith("9.6")
    why = f"addons/gut is GUT {version}, not 9.6" if version and not gut_ok else ""
    if args.command == "select":
        runner = args.runner if args.runner != "auto" else ("gut" if gut_ok else "gd-tools")
        select(runner)
        return 0

    tests, problems = check()
    if problems:
        print("\n".join(problems))
        return 1
    runner = args.runner
    if runner == "auto":
        if not gut_ok and not why:
            why = download_gut() or ""
            gut_ok = not why
        runner = "gut" if gut_ok else "gd-tools"
    elif runner == "gd-tools":
        why = "RUNNER=gd-tools chose the fallback"
    elif not gut_ok:
        print(f"runner: GUT requested, but {why or 'addons/gut is missing'}")
        return 1
    if prepare(runner) != 0:
        return 1
    junit = ROOT / args.junit_xml
    junit.parent.mkdir(parents=True, exist_ok=True)
    junit.unlink(missing_ok=True)
    if runner == "gut":
        print(f"runner: GUT {GUT_VERSION}")
        status = run_gut(junit)
    else:
        print(f"runner: gd-tools {GD_TOOLS_VERSION} (GUT not available: {why})")
        status = run_gd_tools(junit, extra)
    ran = _junit_cases(junit)
    print(f"tests: {'no report' if ran is None else len(ran)} run of {len(tests)} found")
    if ran is not None and ran != tests:
        for suite, name in sorted(tests - ran):
            print(f"FAILED {suite}.{name}: declared, not run")
        for suite, name in sorted(ran - tests):
            print(f"FAILED {suite}.{name}: run, not declared")
        status = status or 1
    return status


if __name__ == "__main__":
    sys.exit(main())
