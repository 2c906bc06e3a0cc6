"""The README is a front page whose links lead somewhere, and the tuning page's names are
parameters of the one table (issue 13, item 7)."""

import re
from pathlib import Path

import pytest

from dynamic_gap.parameter_table import table

ROOT = Path(__file__).resolve().parents[2]
README = ROOT / "README.md"
#: Pages other branches write (issue 13): skipped, with this reason, until they are merged.
def links(page: Path):
    return [m for m in re.findall(r"\]\(([^)#\s]+)(?:#[^)]*)?\)", page.read_text()) if "://" not in m]


@pytest.mark.parametrize("page", [README, *sorted((ROOT / "docs").glob("*.md"))], ids=lambda p: p.name)
def test_every_relative_link_resolves(page):
    missing = []
    for target in links(page):
        path = (page.parent / target).resolve()
        if not path.exists():
            missing.append(target)
    assert not missing, f"{page.name} links to missing files: {missing}"


def test_the_readme_is_a_front_page_linking_every_docs_page():
    text = README.read_text()
    assert len(text.splitlines()) < 150
    assert "docs/closing_reopening.gif" in text
    assert "bash scripts/test.sh" in text and "bash scripts/demo.sh" in text
    linked = {Path(t).name for t in links(README)}
    for page in ["deploying_turtlebot2.md", "sensors.md", "tuning.md", "parameters.md", "python_api.md",
                 "benchmarks.md", "design.md", "limitations.md", "building.md", "ros.md"]:
        assert page in linked, page


def test_every_dynamic_gap_name_in_the_tuning_table_is_a_parameter():
    text = (ROOT / "docs/tuning.md").read_text()
    rows = [line.split("|") for line in text.splitlines() if line.startswith("| `")]
    assert len(rows) >= 15
    names = {n for row in rows for n in re.findall(r"`([a-z_.]+)`", row[2])}
    assert {"robot.max_linear_velocity", "control.max_linear_acceleration", "goal.xy_tolerance"} <= names
    unknown = sorted(n for n in names if n not in table().parameters)
    assert not unknown, unknown


def test_the_ros_layer_and_core_sections_are_in_the_reference():
    text = (ROOT / "docs/parameters.md").read_text()
    for p in table().parameters.values():
        assert f"| `{p.name}` |" in text, p.name


def test_every_documented_roslaunch_passes_only_arguments_its_launch_file_declares():
    import xml.etree.ElementTree as ET

    launch_files = {p.name: p for p in (ROOT / "launch_configs").rglob("*.launch")}
    commands = []
    for page in [README, *sorted((ROOT / "docs").glob("*.md"))]:
        text = re.sub(r"\\\n\s*", " ", page.read_text())  # join continued shell lines
        commands += [(page.name, name, re.findall(r"(\w+):=", rest))
                     for name, rest in re.findall(r"roslaunch dynamic_gap (\S+\.launch)([^\n`]*)", text)]
    assert any(args for _, _, args in commands)
    for page, name, args in commands:
        assert name in launch_files, (page, name)
        declared = {a.get("name") for a in ET.parse(launch_files[name]).getroot().findall("arg")}
        assert set(args) <= declared, (page, name, sorted(set(args) - declared))
