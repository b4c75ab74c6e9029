#!/usr/bin/env python3
"""Count the JUnit results catkin left under a test_results folder.

Prints one line per failing test case, then the closing line `N passed, N failed`.
Exit code 1 when anything failed or when no test ran at all (a silent suite is a failure).
"""
import pathlib
import sys
import xml.etree.ElementTree as ET


def count(folder):
    passed, failed, names = 0, 0, []
    for path in sorted(pathlib.Path(folder).rglob("*.xml")):
        try:
            root = ET.parse(path).getroot()
        except ET.ParseError as err:
            failed += 1
            names.append(f"{path.relative_to(folder)}: unreadable result file ({err})")
            continue
        for case in root.iter("testcase"):
            if case.find("skipped") is not None:
                continue
            bad = case.find("failure") is not None or case.find("error") is not None
            if bad:
                failed += 1
                names.append(f"{path.relative_to(folder)}: {case.get('classname')}.{case.get('name')}")
            else:
                passed += 1
    return passed, failed, names


def main():
    folder = sys.argv[1] if len(sys.argv) > 1 else "build/build/test_results"
    passed, failed, names = count(folder)
    for name in names:
        print(f"FAILED: {name}")
    if passed + failed == 0:
        print(f"no test results found under {folder}")
    print(f"{passed} passed, {failed} failed")
    return 0 if failed == 0 and passed > 0 else 1


if __name__ == "__main__":
    sys.exit(main())
