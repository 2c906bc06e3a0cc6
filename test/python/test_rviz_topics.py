"""Every topic an RViz config under launch_configs/ shows is published by the launch file that
starts RViz with it. The launch files are read (following <include>, args, remaps, node names
and namespaces); what a node publishes comes from our own sources for our nodes and the move_base
plugin (their advertise/Publisher calls) and, for the navigation stack's nodes, from their
documented topics (ros.org wiki pages of map_server, amcl, move_base, costmap_2d, navfn).
ROS-free: no roslaunch, no master."""

import re
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest
import yaml
from dynamic_gap.ros.launch_files import _resolve

ROOT = Path(__file__).resolve().parents[2]
LAUNCH_FILES = sorted((ROOT / "launch_configs").rglob("*.launch"))

# The navigation stack's publishers ("~" = the node's private namespace), from its documentation.
EXTERNAL = {
    ("map_server", "map_server"): ["map"],
    ("amcl", "amcl"): ["amcl_pose", "particlecloud"],
    ("move_base", "move_base"): [f"~{c}/{t}" for c in ("global_costmap", "local_costmap")
                                 for t in ("costmap", "costmap_updates", "footprint")] + ["~NavfnROS/plan"],
}
PLUGIN_NAMESPACE = "DynamicGapPlanner"  # move_base gives a local planner its class name as namespace


def cpp_advertised(path):
    """(topic, private?) for each advertise call; private when on a private NodeHandle."""
    text = path.read_text()
    return [("~" + t if "private" in nh else t) for nh, t in re.findall(r"(\w+)\.advertise<[^>]+>\(\"([^\"]+)\"", text)]


def python_publishers(path, params):
    """rospy.Publisher topics; a publisher created only `if settings.<flag>` needs that param true."""
    found = []
    for line in path.read_text().splitlines():
        m = re.search(r"rospy\.Publisher\(\"([^\"]+)\"", line)
        if not m:
            continue
        flag = re.search(r"if settings\.(\w+)", line)
        if flag and str(params.get(flag.group(1), "true")).lower() == "false":
            continue
        found.append(m.group(1))
    return found


def node_topics(pkg, kind, params):
    if (pkg, kind) == ("dynamic_gap", "dynamic_gap_node"):
        return cpp_advertised(ROOT / "ros/src/node.cpp")
    if (pkg, kind) == ("dynamic_gap", "sim_node"):
        return python_publishers(ROOT / "python/dynamic_gap/ros/sim_node.py", params)
    topics = list(EXTERNAL.get((pkg, kind), []))
    if (pkg, kind) == ("move_base", "move_base"):
        plugin = [t[1:] for t in cpp_advertised(ROOT / "plugins/dynamic_gap_planner.cpp") if t.startswith("~")]
        topics += [f"~{PLUGIN_NAMESPACE}/{t}" for t in plugin]
    return topics


def resolve_name(topic, node_name, ns, remaps):
    if topic.startswith("~"):
        return f"{ns}/{node_name}/{topic[1:]}".replace("//", "/")
    if not topic.startswith("/"):
        topic = remaps.get(topic, topic)
    return topic if topic.startswith("/") else f"{ns}/{topic}".replace("//", "/")


def walk(launch, args=None):
    """(published topics, rviz configs) of a launch file and the files it includes."""
    root = ET.parse(launch).getroot()
    args = dict(args or {})
    for a in root.findall("arg"):  # the file's own args; an include's values win
        if a.get("name") not in args:
            value = a.get("value", a.get("default"))
            if value is not None:
                args[a.get("name")] = _resolve(value, launch, ROOT, args)
    published, configs = set(), []
    # A TurtleBot2 launch file starts navigation beside the robot's own bringup: the laser
    # driver publishes the scan the launch file is told to read.
    if "scan_topic" in args and launch.parent.name == "turtlebot2":
        published.add(resolve_name(args["scan_topic"], "", "", {}))
    for include in root.findall("include"):
        passed = {a.get("name"): _resolve(a.get("value"), launch, ROOT, args) for a in include.findall("arg")}
        p, c = walk(Path(_resolve(include.get("file"), launch, ROOT, args)), passed)
        published |= p
        configs += c
    for node in root.findall("node"):
        pkg, kind, name = node.get("pkg"), node.get("type"), node.get("name")
        if kind == "rviz":
            m = re.search(r"-d\s+(\S+)", _resolve(node.get("args", ""), launch, ROOT, args))
            configs.append(Path(m.group(1)))
            continue
        params = {p.get("name"): _resolve(p.get("value", ""), launch, ROOT, args) for p in node.findall("param")}
        remaps = {r.get("from"): _resolve(r.get("to"), launch, ROOT, args) for r in node.findall("remap")}
        for t in node_topics(pkg, kind, params):
            published.add(resolve_name(t, name, node.get("ns", ""), remaps))
    return published, configs


def shown_topics(config):
    """Topics of the enabled displays (Topic / Marker Topic keys)."""
    out = []

    def visit(display):
        if not display.get("Enabled", True):
            return
        for key in ("Topic", "Marker Topic"):
            if key in display:
                out.append((display.get("Name"), display[key]))
        for child in display.get("Displays", []) or []:
            visit(child)

    for d in yaml.safe_load(config.read_text())["Visualization Manager"]["Displays"]:
        visit(d)
    return out


PAIRS = [(launch, config) for launch in LAUNCH_FILES for config in walk(launch)[1]]


def test_every_rviz_config_is_started_by_a_launch_file():
    configs = set((ROOT / "launch_configs").rglob("*.rviz"))
    assert configs == {c for _, c in PAIRS}


@pytest.mark.parametrize("launch, config", PAIRS, ids=lambda x: x.name)
def test_every_shown_topic_is_published(launch, config):
    published, _ = walk(launch)
    missing = [f"{name}: {topic}" for name, topic in shown_topics(config) if topic not in published]
    assert not missing, f"{config.name} (started by {launch.name}) shows topics nobody publishes: {missing}"


def test_the_check_can_fail():
    # The config this test was written against: sim.rviz showed the node's markers, which
    # move_base_sim.launch (the plugin inside move_base) publishes under another name.
    published, _ = walk(ROOT / "launch_configs/sim/move_base_sim.launch")
    assert "/dynamic_gap/markers" not in published
    assert "/sim/plan" not in published  # publish_plan is false there
    assert f"/move_base/{PLUGIN_NAMESPACE}/markers" in published
    assert f"/move_base/{PLUGIN_NAMESPACE}/local_plan" in published
