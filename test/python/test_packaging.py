"""The package as pip and catkin install it: one version (package.xml's), the licence of
package.xml, a CLI and an ``import dynamic_gap`` that never import ROS, and ROS modules
that say what they need when ROS 1 is absent."""

from __future__ import annotations

import re
import subprocess
import sys
import xml.etree.ElementTree as ET
from importlib import metadata
from pathlib import Path

import dynamic_gap
import pytest
import tomllib

ROOT = Path(__file__).resolve().parents[2]
PACKAGE_XML = ET.parse(ROOT / "package.xml").getroot()
PYPROJECT = tomllib.loads((ROOT / "pyproject.toml").read_text())

# Top-level modules of ROS 1's Python side (Debian's python3-ros* and *-msgs packages).
ROS_MODULE = re.compile(r"^(rospy|genpy|roslib|rosgraph|roslaunch|rospkg|actionlib|tf2_ros|\w+_msgs)(\.|$)")


def installed_metadata():
    """The installed distribution's metadata; None only in a catkin devel space (colcon test
    imports the package from build/.../devel, which has no dist-info or egg-info)."""
    try:
        return metadata.metadata("dynamic-gap")
    except metadata.PackageNotFoundError:
        assert "devel" in Path(dynamic_gap.__file__).parts, f"no metadata for {dynamic_gap.__file__}"
        return None


def run_python(code: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)


def test_version_is_package_xml_version():
    version = PACKAGE_XML.findtext("version")
    assert re.fullmatch(r"\d+\.\d+\.\d+", version), version
    assert dynamic_gap.__version__ == version
    # The installed distribution's metadata (wheel: dist-info, catkin: egg-info) says the same.
    meta = installed_metadata()
    assert meta is None or meta["Version"] == version


def test_pyproject_takes_its_version_from_package_xml():
    assert "version" not in PYPROJECT["project"] and "version" in PYPROJECT["project"]["dynamic"]
    rule = PYPROJECT["tool"]["scikit-build"]["metadata"]["version"]
    assert rule["provider"] == "scikit_build_core.metadata.regex" and rule["input"] == "package.xml"
    found = re.search(rule["regex"], (ROOT / "package.xml").read_text())
    assert found and found.group("value") == PACKAGE_XML.findtext("version")


def test_licence_and_name_are_package_xml_ones():
    # {text = ...}: the form Debian 12's setuptools accepts (catkin's setup.py run reads [project]).
    assert PYPROJECT["project"]["license"] == {"text": PACKAGE_XML.findtext("license")}
    assert PACKAGE_XML.findtext("license") == "BSD-3-Clause"
    assert PYPROJECT["project"]["name"].replace("-", "_") == PACKAGE_XML.findtext("name")
    meta = installed_metadata()
    if meta is not None:  # the wheel's and the install space's
        assert meta["License"] == "BSD-3-Clause"
        assert meta["Name"].replace("-", "_").lower() == "dynamic_gap"


def test_cli_prints_the_version():
    result = subprocess.run([sys.executable, "-m", "dynamic_gap", "--version"], capture_output=True, text=True,
                            timeout=120)
    assert result.returncode == 0, result.stderr
    assert result.stdout.strip() == f"dynamic_gap {PACKAGE_XML.findtext('version')}"


def test_import_and_every_cli_command_import_no_ros():
    # build_parser() imports every command's and benchmark's module (their arguments).
    code = ("import sys, dynamic_gap, dynamic_gap.ros, dynamic_gap.__main__ as cli; cli.build_parser(); "
            "print('\\n'.join(sorted(sys.modules)))")
    result = run_python(code)
    assert result.returncode == 0, result.stderr
    modules = result.stdout.split()
    assert "dynamic_gap.bench_envs" in modules and "dynamic_gap.run_scenario" in modules
    assert [m for m in modules if ROS_MODULE.match(m)] == []


# Makes every ROS 1 module unimportable in a subprocess, as on a machine with the wheel only.
HIDE_ROS = f"""
import importlib.abc, re, sys
class HideRos(importlib.abc.MetaPathFinder):
    def find_spec(self, name, path=None, target=None):
        if re.match({ROS_MODULE.pattern!r}, name):
            raise ModuleNotFoundError(f"No module named {{name!r}}", name=name)
sys.meta_path.insert(0, HideRos())
"""


@pytest.mark.parametrize("module, needs", [
    ("dynamic_gap.ros.sim_node", "rospy"),
    ("dynamic_gap.ros.move_base_goal", "actionlib"),  # its first import
    ("dynamic_gap.ros.messages", "genpy"),
])
def test_ros_module_without_ros_says_what_it_needs(module, needs):
    result = run_python(HIDE_ROS + f"""
try:
    import {module}
except ImportError as e:
    print(type(e).__name__, e.name, '|', e)
else:
    print('imported')
""")
    assert result.returncode == 0, result.stderr
    kind, name, _, message = result.stdout.strip().split(" ", 3)
    assert kind == "RosUnavailable" and name == needs, result.stdout
    assert f"{module} needs ROS 1's Python packages: rospy," in message, message
    assert f"(missing: {needs})" in message, message
    assert "colcon" in message and "scripts/install_deps.sh" in message, message


def test_ros_free_ros_modules_import_without_ros():
    result = run_python(HIDE_ROS + "import dynamic_gap.ros.sim_loop, dynamic_gap.ros.planner_params, "
                        "dynamic_gap.ros.launch_files; print('ok')")
    assert result.returncode == 0 and result.stdout.strip() == "ok", result.stderr


# Debian package of each third-party module python/dynamic_gap imports outside its ROS layer
# (None: optional, installed by scripts/install_deps.sh only).
DEBIAN_PACKAGE = {"numpy": "python3-numpy", "matplotlib": "python3-matplotlib", "PIL": "python3-pil",
                  "yaml": "python3-yaml", "distributed": None}


def test_every_third_party_import_is_a_declared_dependency_and_installed():
    import ast

    imported = set()
    for path in (ROOT / "python" / "dynamic_gap").rglob("*.py"):
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.Import):
                imported |= {alias.name.split(".")[0] for alias in node.names}
            elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
                imported.add(node.module.split(".")[0])
    local = {p.stem for p in (ROOT / "python" / "dynamic_gap").rglob("*.py")} | {"dynamic_gap"}
    third_party = {m for m in imported - local if m not in sys.stdlib_module_names and not ROS_MODULE.match(m)}
    assert third_party <= DEBIAN_PACKAGE.keys(), sorted(third_party - DEBIAN_PACKAGE.keys())
    run_depends = {e.text for e in PACKAGE_XML if e.tag in ("exec_depend", "depend")}
    install_deps = (ROOT / "scripts" / "install_deps.sh").read_text().split()
    for module in sorted(third_party):
        if DEBIAN_PACKAGE[module]:
            assert DEBIAN_PACKAGE[module] in run_depends, (module, "package.xml")
        assert DEBIAN_PACKAGE[module] is None or DEBIAN_PACKAGE[module] in install_deps, (module, "install_deps.sh")
