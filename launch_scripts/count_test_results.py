#!/usr/bin/env python3
"""Count the JUnit XML results under a folder and print 'N passed, N failed' as the last line.

Each <testcase> is one test; it failed when it holds a <failure> or <error>. A result file with no
test case at all (a test binary that crashed before writing any) counts as one failure, so a crash
can never pass for an empty success. rostest writes a wrapper file (rostest-*.xml) with one case per
launch beside the real cases (rosunit-*.xml): a wrapper counts only when it failed (a launch that
never ran its tests), so passing tests are not counted twice. Exit status 1 when anything failed or
nothing ran.
"""
import pathlib
import sys
import xml.etree.ElementTree as ET


def count(folder):
    passed, failed, broken = 0, [], []
    for path in sorted(pathlib.Path(folder).rglob("*.xml")):
        try:
            root = ET.parse(path).getroot()
        except ET.ParseError as err:
            broken.append(f"{path.name}: unreadable ({err})")
            continue
        cases = list(root.iter("testcase"))
        if not cases:
            broken.append(f"{path.name}: no test case recorded")
        wrapper = path.name.startswith("rostest-")
        for case in cases:
            if case.find("failure") is not None or case.find("error") is not None:
                failed.append(f"{path.name}: {case.get('classname', '')}.{case.get('name', '')}")
            elif case.find("skipped") is None and not wrapper:
                passed += 1
    return passed, failed + broken


def main():
    if len(sys.argv) < 2:
        print("usage: count_test_results.py RESULTS_DIR [--passed-only]", file=sys.stderr)
        return 2
    passed, failed = count(sys.argv[1])
    if "--passed-only" in sys.argv:
        print(passed)
        return 0
    for name in failed:
        print(f"FAILED: {name}")
    if passed == 0 and not failed:
        print("no test results found", file=sys.stderr)
        failed = ["(no tests ran)"]
    print(f"{passed} passed, {len(failed)} failed")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
