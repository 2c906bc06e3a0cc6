"""test/ros/plugin_load_skipped.py: where nav_core is absent, the skipped result names every
gtest of test/ros/plugin_load_test.cpp, each skipped with the reason."""

import importlib.util
import xml.etree.ElementTree as ET
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
spec = importlib.util.spec_from_file_location("plugin_load_skipped", ROOT / "test" / "ros" / "plugin_load_skipped.py")
skipped = importlib.util.module_from_spec(spec)
spec.loader.exec_module(skipped)


def test_the_plugin_skip_names_each_gtest_of_the_plugin_test(tmp_path):
    source = (ROOT / "test" / "ros" / "plugin_load_test.cpp").read_text()
    expected = [line.split("(", 1)[1].split(")", 1)[0].replace(" ", "").split(",")
                for line in source.splitlines() if line.startswith("TEST(")]
    assert len(expected) >= 4
    skipped.write(tmp_path / "out.xml", "plugin")
    root = ET.parse(tmp_path / "out.xml").getroot()
    cases = root.findall("testcase")
    assert [[c.get("classname"), c.get("name")] for c in cases] == expected
    assert root.get("tests") == root.get("skipped") == str(len(expected))
    for case in cases:
        assert "nav_core not found" in case.find("skipped").get("message")


def test_the_move_base_skip_names_the_two_move_base_rostests(tmp_path):
    skipped.write(tmp_path / "out.xml", "move_base")
    names = [c.get("name") for c in ET.parse(tmp_path / "out.xml").getroot().findall("testcase")]
    assert names == ["move_base_crossing", "move_base_sealed"]
