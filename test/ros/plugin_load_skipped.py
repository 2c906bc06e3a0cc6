#!/usr/bin/env python3
"""Writes the plugin rostest's result when nav_core was not found at configure time: one
test, skipped, with the reason, so scripts/summarize_tests.py counts it as skipped (never
as passed) and prints why."""

import sys
from pathlib import Path
from xml.sax.saxutils import quoteattr

REASON = ("nav_core not found when CMake ran (Debian ships no navigation stack): the move_base plugin "
          "dynamic_gap/DynamicGapPlanner was not built, so it cannot be loaded through pluginlib")

out = Path(sys.argv[1])
out.parent.mkdir(parents=True, exist_ok=True)
out.write_text(
    '<?xml version="1.0" encoding="utf-8"?>\n'
    '<testsuite name="plugin_load" tests="1" failures="0" errors="0" skipped="1">\n'
    f'  <testcase classname="plugin_load" name="loads_and_computes_velocity"><skipped message={quoteattr(REASON)}/>'
    "</testcase>\n</testsuite>\n"
)
print(f"plugin_load: skipped: {REASON}")
