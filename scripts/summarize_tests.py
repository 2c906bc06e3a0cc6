#!/usr/bin/env python3
"""Summarises the JUnit XML files that `colcon test` left, and fails the run when a suite
is missing, ran no test, or had a failure. Skipped tests are counted apart, never as passed.

The suites expected are the ones CMake registered: every result file named in the build's
CTestTestfile.cmake (gtest, pytest, each add_rostest) must exist, so a rostest that never
started (a launch error, a node missing) is a failure, not an absence.
"""

import re
import sys
import xml.etree.ElementTree as ET
from pathlib import Path


def suite_counts(path, leave_out=()):
    """Totals of a JUnit file; test cases named in `leave_out` are not counted (then the
    totals come from the test cases themselves)."""
    root = ET.parse(path).getroot()
    suites = [root] if root.tag == "testsuite" else root.findall("testsuite")
    totals = {"tests": 0, "failures": 0, "errors": 0, "skipped": 0}
    if leave_out:
        for case in root.iter("testcase"):
            if case.get("name") in leave_out:
                continue
            totals["tests"] += 1
            for key, tag in (("failures", "failure"), ("errors", "error"), ("skipped", "skipped")):
                totals[key] += case.find(tag) is not None
        return totals
    for suite in suites:
        for key in totals:
            totals[key] += int(suite.get(key, 0) or 0)
    return totals


def rostest_cases_with_details(path, names):
    """Test cases of a rostest-*.xml whose test node left its own rosunit-<test-name>.xml
    (rostest names the case "test" + test-name): those count through their own file."""
    found = set()
    for case in ET.parse(path).getroot().iter("testcase"):
        name = case.get("name", "")
        if name.startswith("test") and f"{ROSUNIT_PREFIX}{name[4:]}.xml" in names:
            found.add(name)
    return found


ROSUNIT_PREFIX = "rosunit-"


def registered_results(results_dir):
    """Result files the build registered with ctest (catkin's run_tests.py writes each),
    read from the CTestTestfile.cmake files of the build directory two levels above."""
    build = Path(results_dir).resolve().parents[1]
    name = re.escape(Path(results_dir).name)
    found = set()
    for ctest in build.rglob("CTestTestfile.cmake"):
        found |= set(re.findall(rf'test_results/{name}/([^"/\s]+\.xml)"', ctest.read_text()))
    return found


def skip_reasons(path):
    """The message of every skipped test case, so a skip says why (e.g. a missing dependency)."""
    return [el.get("message", "") for el in ET.parse(path).getroot().iter("skipped")]


def main(results_dir):
    files = sorted(Path(results_dir).glob("*.xml"))
    if not files:
        print(f"no test results in {results_dir}")
        return 1
    passed = failed = skipped = 0
    ok = True
    for missing in sorted(registered_results(results_dir) - {f.name for f in files}):
        print(f"{missing:40s}  <- registered but no result: that suite did not run")
        ok = False
    kinds = set()
    names = {f.name for f in files}
    for f in files:
        # rostest writes rostest-<file>.xml, one test case per <test> node, and each test node
        # its own rosunit-<test-name>.xml with its test cases. A node's cases count through its
        # own file (rostest's case can say "ok" when the node's own test failed); rostest's case
        # counts alone when the node left no file (it never started: a launch error).
        leave_out = rostest_cases_with_details(f, names) if f.name.startswith("rostest-") else set()
        c = suite_counts(f, leave_out)
        bad = c["failures"] + c["errors"]
        good = c["tests"] - bad - c["skipped"]
        passed, failed, skipped = passed + good, failed + bad, skipped + c["skipped"]
        kinds.add(f.name.split("-")[0])
        flag = f"  ({len(leave_out)} counted in rosunit-*)" if leave_out else ""
        if c["tests"] == 0 and not leave_out:
            flag, ok = flag + "  <- ran no test", False
        elif bad:
            flag, ok = flag + "  <- failures", False
        print(f"{f.name:40s} {c['tests']:5d} tests {bad:3d} failed {c['skipped']:3d} skipped{flag}")
        for reason in skip_reasons(f):
            print(f"    skipped: {reason}")
    for needed in ("gtest", "pytest"):
        if needed not in kinds:
            print(f"no {needed} results: that suite did not run")
            ok = False
    print(f"{passed} passed, {failed} failed, {skipped} skipped")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1] if len(sys.argv) > 1 else "build/dynamic_gap/test_results/dynamic_gap"))
