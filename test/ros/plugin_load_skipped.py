#!/usr/bin/env python3
"""Writes a skipped rostest result when the navigation stack was not found at configure time,
so scripts/summarize_tests.py counts the tests as skipped (never as passed) and prints why.

    plugin_load_skipped.py OUT.xml             # nav_core absent: the plugin's rostest
    plugin_load_skipped.py OUT.xml move_base   # move_base absent: the two move_base rostests
"""

import sys
from pathlib import Path
from xml.sax.saxutils import quoteattr

SKIPS = {
    "plugin": ("plugin_load", ["loads_and_computes_velocity"],
               "nav_core not found when CMake ran (Debian ships no navigation stack): the move_base plugin "
               "dynamic_gap/DynamicGapPlanner was not built, so it cannot be loaded through pluginlib"),
    "move_base": ("move_base_sim", ["move_base_crossing", "move_base_sealed"],
                  "move_base not found when CMake ran (Debian ships no navigation stack): the plugin cannot be "
                  "run inside move_base (test/ros/move_base_*.test)"),
}

out = Path(sys.argv[1])
suite, cases, reason = SKIPS[sys.argv[2] if len(sys.argv) > 2 else "plugin"]
out.parent.mkdir(parents=True, exist_ok=True)
body = "".join(f'  <testcase classname="{suite}" name="{case}"><skipped message={quoteattr(reason)}/></testcase>\n'
               for case in cases)
out.write_text(
    '<?xml version="1.0" encoding="utf-8"?>\n'
    f'<testsuite name="{suite}" tests="{len(cases)}" failures="0" errors="0" skipped="{len(cases)}">\n'
    f"{body}</testsuite>\n"
)
print(f"{suite}: {len(cases)} skipped: {reason}")
