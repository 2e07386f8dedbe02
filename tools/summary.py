#!/usr/bin/env python3
"""Prints the closing line of `make test`: `N passed, N failed`.

Usage: summary.py <junit.xml> <format_ok 0|1> <lint_ok 0|1> [more ...]
Each further argument is either another JUnit report (a path ending in .xml) or
a named check "<name>=0|1" (e.g. "editor play check=1"). The format check, the
lint and each named check count as one check; every test case of the JUnit
reports counts as one (a missing report counts as one failure). Exits non-zero
when anything failed or a report is missing.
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
    reports = [path]
    for extra in sys.argv[4:]:
        if extra.endswith(".xml"):
            reports.append(extra)
            continue
        name, _, ok = extra.rpartition("=")
        if ok == "1":
            passed += 1
        else:
            failed += 1
            print(f"FAILED {name or extra}")
    skipped = 0
    for report in reports:
        try:
            root = ET.parse(report).getroot()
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
