#!/usr/bin/env python3
"""Writes a skipped rostest result when the navigation stack was not found at configure time,
so scripts/summarize_tests.py counts the tests as skipped (never as passed) and prints why.

    plugin_load_skipped.py OUT.xml             # nav_core absent: the plugin's rostest
    plugin_load_skipped.py OUT.xml move_base   # move_base absent: the two move_base rostests
"""

import re
import sys
from pathlib import Path
from xml.sax.saxutils import quoteattr

HERE = Path(__file__).resolve().parent


def gtests(source):
    """(suite, name) of every TEST(Suite, Name) in a gtest source, in file order."""
    return re.findall(r"^TEST(?:_F)?\(\s*(\w+)\s*,\s*(\w+)\s*\)", source.read_text(), re.MULTILINE)


SKIPS = {
    "plugin": ("plugin_load", gtests(HERE / "plugin_load_test.cpp"),
               "nav_core not found when CMake ran (Debian ships no navigation stack): the move_base plugin "
               "dynamic_gap/DynamicGapPlanner was not built, so it cannot be loaded through pluginlib"),
    "move_base": ("move_base_sim", [("move_base_sim", "move_base_crossing"), ("move_base_sim", "move_base_sealed")],
                  "move_base not found when CMake ran (Debian ships no navigation stack): the plugin cannot be "
                  "run inside move_base (test/ros/move_base_*.test)"),
}



def write(out, kind):
    suite, cases, reason = SKIPS[kind]
    assert cases, f"no test cases found for {kind}"
    out.parent.mkdir(parents=True, exist_ok=True)
    body = "".join(f'  <testcase classname="{cls}" name="{case}"><skipped message={quoteattr(reason)}/></testcase>\n'
                   for cls, case in cases)
    out.write_text(
        '<?xml version="1.0" encoding="utf-8"?>\n'
        f'<testsuite name="{suite}" tests="{len(cases)}" failures="0" errors="0" skipped="{len(cases)}">\n'
        f"{body}</testsuite>\n"
    )
    print(f"{suite}: {len(cases)} skipped: {reason}")


if __name__ == "__main__":
    write(Path(sys.argv[1]), sys.argv[2] if len(sys.argv) > 2 else "plugin")
