#!/usr/bin/env python3
"""Prints the closing line of `make test`: `N passed, N failed`.

Usage: summary.py <junit.xml> <format_ok 0|1> <lint_ok 0|1> [more junit.xml ...]
The format check and the lint each count as one check; every test case of the
JUnit reports counts as one (a missing report counts as one failure). Exits non-zero when anything failed or the report
is missing.
"""
import sys
import xml.etree.ElementTree as ET


def main() -> int:
    path, fmt_ok, lint_ok = sys.argv[1], sys.argv[2] == "1", sys.argv[3] == "1"
    passed = int(fmt_ok) + int(lint_ok)
    failed = int(not fmt_ok) + int(not lint_ok)
    if not fmt_ok:
        print("FAILED gdformat --check (run `make format`)")
    if not lint_ok:
        print("FAILED gdlint")
    skipped = 0
    for path in [path, *sys.argv[4:]]:
        try:
            root = ET.parse(path).getroot()
        except (OSError, ET.ParseError) as error:
            print(f"no test report ({error})")
            failed += 1
            continue
        for case in root.iter("testcase"):
            if case.find("failure") is not None or case.find("error") is not None:
                failed += 1
                name = f"{case.get('classname', '')}.{case.get('name', '')}"
                print(f"FAILED {name}")
            elif case.find("skipped") is not None:
                skipped += 1
            else:
                passed += 1
    if skipped:
        print(f"{skipped} skipped")
    print(f"{passed} passed, {failed} failed")
    return 0 if failed == 0 else 1


if __name__ == "__main__":
    sys.exit(main())
