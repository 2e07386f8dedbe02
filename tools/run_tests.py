#!/usr/bin/env python3
"""Runs `gd-tools test`, accepting suites that extend our own test base class.

gd-tools 0.9.0 discovers a suite only when its file says `extends GdToolsTest`
word for word. Ultraversal's suites extend `ProjectTest` (tests/framework/), whose
parent ProjectTestBase this wrapper first makes gd-tools' (tools/test_runner.py
select; GdToolsTest through tests/framework/runners/gd_tools.gd, re-importing
when that changed the choice). The GDScript runner runs the suites as they are,
only the discovery's pattern is too narrow: this wrapper widens it to every
class whose `extends` chain, read from the project's test scripts, reaches
ProjectTest, then hands over to the unchanged `gd-tools` command line.

Usage: run_tests.py [gd-tools test options...]
"""
import os
import re
import sys
from pathlib import Path

from gd_tools.cli import cli
from gd_tools.native_test import discovery

sys.path.insert(0, str(Path(__file__).resolve().parent))
import test_runner  # noqa: E402

_CLASS = re.compile(r"^\s*class_name\s+(\w+)", re.MULTILINE)
_EXTENDS = re.compile(r"^\s*extends\s+(\w+)", re.MULTILINE)


def test_base_classes(root: Path) -> list[str]:
    """Class names under tests/ whose extends chain reaches ProjectTest."""
    parents: dict[str, str] = {}
    for path in (root / "tests").rglob("*.gd"):
        source = path.read_text(encoding="utf-8")
        name, base = _CLASS.search(source), _EXTENDS.search(source)
        if name and base:
            parents[name.group(1)] = base.group(1)
    found = []
    for name in parents:
        seen, current = set(), name
        while current in parents and current not in seen and current != "ProjectTest":
            seen.add(current)
            current = parents[current]
        if current == "ProjectTest":
            found.append(name)
    return sorted(found)


def main() -> int:
    root = Path(__file__).resolve().parent.parent
    os.environ.setdefault("GODOT_BIN", str(root / "tools" / "godot_fixed.sh"))
    if test_runner.prepare("gd-tools") != 0:
        return 1
    names = "|".join(["GdToolsTest", "ProjectTest", *map(re.escape, test_base_classes(root))])
    discovery._EXTENDS_RE = re.compile(rf"^\s*extends\s+(?:{names})(?:\s|$)", re.MULTILINE)
    # Folders holding a .gdignore are not part of the project for Godot (the adapter of the runner
    # not in use, tests/framework/runners/): not for the discovery either.
    iter_files = discovery._iter_test_files
    discovery._iter_test_files = lambda project, dirs: [
        path
        for path in iter_files(project, dirs)
        if not any((folder / ".gdignore").is_file() for folder in path.parents)
    ]
    return cli(["--project", str(root), "test", *sys.argv[1:]], standalone_mode=True)


if __name__ == "__main__":
    sys.exit(main())
