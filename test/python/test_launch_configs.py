"""launch_configs/: every YAML that a launch file loads into the planner (dynamic_gap_node or
the move_base plugin) is validated against the core config, with the same dotted names as
C++ and Python; every YAML there is loaded by some launch file (none escapes the check)."""

from pathlib import Path

import dynamic_gap as dg
import pytest
import yaml
from dynamic_gap.ros.launch_files import PLUGIN_NAMESPACE, loaded_yaml, planner_params
from dynamic_gap.ros.planner_params import validate_planner_params, validate_planner_yaml

ROOT = Path(__file__).resolve().parents[2]
LAUNCH_DIR = ROOT / "launch_configs"
LAUNCH_FILES = sorted(LAUNCH_DIR.rglob("*.launch"))
ALL_YAML = sorted(LAUNCH_DIR.rglob("*.yaml"))


def planner_loads():
    return [p for launch in LAUNCH_FILES for p in planner_params(launch, ROOT)]


def test_the_launch_directories_exist_and_give_both_planners_parameters():
    assert {p.parent.name for p in LAUNCH_FILES} >= {"sim", "turtlebot2"}
    kinds = {p.kind for p in planner_loads() if p.yaml is not None}
    assert kinds == {"node", "plugin"}


@pytest.mark.parametrize("load", [p for p in planner_loads() if p.yaml is not None],
                         ids=lambda p: str(p.yaml.relative_to(ROOT)))
def test_planner_yaml_is_valid_for_the_core_config(load):
    assert load.yaml.is_file(), f"{load.launch}: loads {load.yaml}, which does not exist"
    assert load.ns == "", f"{load.launch}: {load.yaml} loaded below the planner's namespace root ({load.ns})"
    config = validate_planner_yaml(load.yaml, load.kind)  # raises InvalidConfig naming file and key
    assert isinstance(config, dg.PlannerConfig)


@pytest.mark.parametrize("load", [p for p in planner_loads() if p.param is not None],
                         ids=lambda p: f"{p.launch.name}:{p.param}")
def test_planner_param_tags_name_real_parameters(load):
    dotted = load.param.replace("/", ".")
    value = load.value
    if value is not None and value.startswith("$(eval"):
        # an expression of launch arguments (the robot argument): check every value it gives
        import xml.etree.ElementTree as ET

        from dynamic_gap.sim.robot import MODELS

        defaults = {a.get("name"): a.get("default") for a in ET.parse(load.launch).getroot().iter("arg")}
        body = value[len("$(eval "):-1]
        candidates = []
        for model in MODELS:
            env = {**defaults, "robot": model}
            candidates.append(eval(body, {"arg": env.__getitem__, **env}))  # noqa: S307 (our own launch file)
        assert len(set(candidates)) == len(MODELS), f"{load.param}: {value} does not follow the robot argument"
    else:
        candidates = [yaml.safe_load(value)]
    assert candidates, f"{load.launch}: {load.param} has no value to check"
    for v in candidates:
        validate_planner_params({dotted: v}, load.kind)


def test_every_yaml_in_launch_configs_is_loaded_by_a_launch_file():
    loaded = {p.resolve() for launch in LAUNCH_FILES for p in loaded_yaml(launch, ROOT)}
    orphans = [str(p.relative_to(ROOT)) for p in ALL_YAML if p.resolve() not in loaded]
    assert not orphans, f"YAML files no launch file loads (so never validated): {orphans}"


def _keys(data, prefix=""):
    if isinstance(data, dict):
        for k, v in data.items():
            yield f"{prefix}{k}"
            yield from _keys(v, f"{prefix}{k}.")


def test_no_planner_parameters_hide_in_other_yaml():
    planner_files = {p.yaml.resolve() for p in planner_loads() if p.yaml is not None}
    for path in ALL_YAML:
        if path.resolve() in planner_files:
            continue
        keys = list(_keys(yaml.safe_load(path.read_text()) or {}))
        hidden = [k for k in keys if k.split(".")[-1] == PLUGIN_NAMESPACE]
        assert not hidden, f"{path}: planner parameters under {hidden} escape validation; move them to the plugin YAML"


# ---------------------------------------------------------------- the validator can fail
def write(tmp_path, text):
    p = tmp_path / "planner.yaml"
    p.write_text(text)
    return p


@pytest.mark.parametrize(
    "text, message",
    [
        ("robot:\n  radus: 0.2\n", r"planner.yaml: unknown parameter 'robot.radus'"),
        ("robot:\n  radius: -0.2\n", r"planner.yaml: robot.radius must be"),
        ("robot:\n  model: tank\n", r"planner.yaml: robot.model must be one of holonomic, differential_drive"),
        ("mode: fastest\n", r"planner.yaml: mode must be one of dgap\+, dgap, static-gap \(got 'fastest'\)"),
        ("scan_timeout: 0\n", r"planner.yaml: scan_timeout must be a finite number > 0 \(got 0\)"),
        ("base_frame: ''\n", r"planner.yaml: base_frame must be a non-empty frame name"),
        ("markers:\n  tubes: 1\n", r"planner.yaml: markers.tubes must be true or false \(got 1\)"),
        ("markers:\n  gaps: true\n", r"planner.yaml: unknown parameter 'markers.gaps' \(marker kinds: raw_gaps, "),
        ("yaw_goal_tolerance: 0.1\n", r"planner.yaml: yaw_goal_tolerance is a move_base plugin parameter"),
        ("transform_tolerance: -1\n", r"planner.yaml: transform_tolerance must be a finite number > 0"),
        ("refusal_patience: 1.0\n", r"planner.yaml: refusal_patience is a move_base plugin parameter"),
        ("horizon: 5\n", r"planner.yaml: 'horizon' is a group of parameters"),
        ("- 1\n", r"planner.yaml: the top level must be a mapping"),
    ],
)
def test_bad_planner_yaml_names_the_file_and_the_key(tmp_path, text, message):
    with pytest.raises(dg.InvalidConfig, match=message):
        validate_planner_yaml(write(tmp_path, text), "node")


@pytest.mark.parametrize("name", ["refusal_patience", "min_in_place_angular_velocity"])
def test_plugin_zero_means_off_but_negative_is_refused(name):
    assert validate_planner_params({name: 0.0}, "plugin") is not None
    with pytest.raises(dg.InvalidConfig, match=rf"{name} must be a finite number >= 0 \(got -0.5\)"):
        validate_planner_params({name: -0.5}, "plugin")


def test_plan_rate_belongs_to_the_node_only(tmp_path):
    path = write(tmp_path, "plan_rate: 10.0\n")
    assert validate_planner_yaml(path, "node") is not None
    with pytest.raises(dg.InvalidConfig, match="plan_rate is a dynamic_gap_node parameter"):
        validate_planner_yaml(path, "plugin")


def test_values_reach_the_config():
    c = validate_planner_params({"mode": "dgap", "robot": {"radius": 0.17, "model": "differential_drive"},
                                 "horizon.horizon": 4.0, "base_frame": "base_footprint"}, "plugin")
    assert c.mode == dg.PlannerMode.DYNAMIC_GAP
    assert c.robot.radius == 0.17 and c.robot.model == dg.RobotModel.DIFFERENTIAL_DRIVE
    assert c.horizon.horizon == 4.0
    # the C++ loader's alias for the model
    assert validate_planner_params({"robot.model": "diffdrive"}).robot.model == dg.RobotModel.DIFFERENTIAL_DRIVE
    assert validate_planner_params({"mode": "static-gap"}).mode == dg.PlannerMode.STATIC_GAP


# ---------------------------------------------------------------- the same names as the C++ node
def cpp_parameter_table():
    """Rows (name, type, default, unit, meaning) printed by the built dynamic_gap_parameters."""
    import os
    import subprocess

    dirs = [ROOT / "build/dynamic_gap/devel/lib/dynamic_gap", ROOT / "install/dynamic_gap/lib/dynamic_gap"]
    dirs += [Path(p) / "lib/dynamic_gap" for p in os.environ.get("CMAKE_PREFIX_PATH", "").split(os.pathsep) if p]
    exe = next((d / "dynamic_gap_parameters" for d in dirs if (d / "dynamic_gap_parameters").is_file()), None)
    if exe is None:
        pytest.fail(f"dynamic_gap_parameters not built (looked in {', '.join(map(str, dirs))})")
    out = subprocess.run([str(exe)], check=True, capture_output=True, text=True).stdout
    return {row[0]: row for row in (line.split("\t") for line in out.splitlines())}


@pytest.mark.ros  # the table comes from dynamic_gap_parameters, an executable of the colcon build
def test_ros_layer_names_and_types_are_the_cpp_nodes():
    from dynamic_gap.config import flatten
    from dynamic_gap.ros import planner_params as pp

    table = cpp_parameter_table()
    core = {n for n, _ in flatten(dg.PlannerConfig())} | {"mode"}
    cpp_ros = {n: row[1] for n, row in table.items() if n not in core}
    ours = {**pp.ROS_LAYER, **pp.NODE_ONLY, **pp.PLUGIN_ONLY}
    assert set(ours) == set(cpp_ros)
    for name, kind in cpp_ros.items():
        assert ours[name].type == kind, name


# ---------------------------------------------------------------- what the TurtleBot2 deployment must be
def test_turtlebot2_plugin_yaml_is_the_kobuki_deployment():
    # one plugin YAML, loaded by the deployment and by the simulator's move_base_sim.launch
    # (and the depth-camera overlay over it, see the next test)
    base = (LAUNCH_DIR / "turtlebot2" / "dynamic_gap_planner.yaml").resolve()
    loads = [p for p in planner_loads() if p.kind == "plugin" and p.yaml is not None and p.yaml.resolve() == base]
    assert {p.launch.name for p in loads} == {"move_base.launch", "move_base_sim.launch"}
    overlays = {p.yaml.resolve() for p in planner_loads() if p.kind == "plugin" and p.yaml is not None} - {base}
    assert overlays == {(LAUNCH_DIR / "turtlebot2" / "dynamic_gap_planner_depth_camera.yaml").resolve()}
    c = validate_planner_yaml(loads[0].yaml, "plugin")
    assert 0.15 <= c.robot.radius <= 0.2
    assert c.robot.max_linear_velocity == 0.4 and c.robot.max_angular_velocity == 0.8
    assert c.robot.model == dg.RobotModel.DIFFERENTIAL_DRIVE


def test_depth_camera_overlay_is_picked_by_the_sensor_argument_over_the_kobuki_values():
    import xml.etree.ElementTree as ET

    launch = LAUNCH_DIR / "turtlebot2" / "move_base.launch"
    node = next(n for n in ET.parse(launch).getroot().iter("node") if n.get("type") == "move_base")
    files = [(t.get("file"), t.get("if")) for t in node.iter("rosparam")]
    names = [f.rsplit("/", 1)[-1] for f, _ in files]
    base, overlay = names.index("dynamic_gap_planner.yaml"), names.index("dynamic_gap_planner_depth_camera.yaml")
    assert overlay > base  # loaded over the base values
    assert files[overlay][1] == "$(eval sensor == 'depth_camera')" and files[base][1] is None
    merged = yaml.safe_load((LAUNCH_DIR / "turtlebot2" / "dynamic_gap_planner.yaml").read_text())
    over = yaml.safe_load((LAUNCH_DIR / "turtlebot2" / "dynamic_gap_planner_depth_camera.yaml").read_text())
    merged.setdefault("perception", {}).setdefault("scan", {}).update(over["perception"]["scan"])
    c = validate_planner_params(merged, "plugin")
    assert c.perception.scan.nan_means == dg.NanMeaning.UNKNOWN
    assert c.robot.max_linear_velocity == 0.4  # the Kobuki values stay


def test_turtlebot2_move_base_uses_the_plugin_and_feeds_the_velocity_smoother():
    import xml.etree.ElementTree as ET

    launch = LAUNCH_DIR / "turtlebot2" / "move_base.launch"
    node = next(n for n in ET.parse(launch).getroot().iter("node") if n.get("type") == "move_base")
    remaps = {r.get("from"): r.get("to") for r in node.iter("remap")}
    args = {a.get("name"): a.get("default") for a in ET.parse(launch).getroot().iter("arg")}
    # turtlebot_navigation's chain: the smoother's input, never the multiplexer's output
    assert remaps["cmd_vel"] == "$(arg cmd_vel_topic)"
    assert args["cmd_vel_topic"] == "navigation_velocity_smoother/raw_cmd_vel"
    params = yaml.safe_load((LAUNCH_DIR / "turtlebot2" / "move_base_params.yaml").read_text())
    assert params["base_local_planner"] == "dynamic_gap/DynamicGapPlanner"
    assert params["base_global_planner"] in ("navfn/NavfnROS", "global_planner/GlobalPlanner")


def test_clearing_recoveries_clear_a_layer_both_costmaps_have():
    # clear_costmap_recovery clears only the layers named in layer_names (default "obstacles"):
    # a name that is not a layer makes the recovery a no-op (found running move_base)
    tb = LAUNCH_DIR / "turtlebot2"
    params = yaml.safe_load((tb / "move_base_params.yaml").read_text())
    for costmap in ("global_costmap", "local_costmap"):
        layers = {p["name"] for p in yaml.safe_load((tb / f"{costmap}_params.yaml").read_text())[costmap]["plugins"]}
        for recovery in ("conservative_reset", "aggressive_reset"):
            names = params[recovery]["layer_names"]
            assert names and set(names) <= layers, f"{recovery} clears {names}, {costmap} has {sorted(layers)}"
            assert "costmap_2d::ObstacleLayer" in {
                p["type"] for p in yaml.safe_load((tb / f"{costmap}_params.yaml").read_text())[costmap]["plugins"]
                if p["name"] in names}


def _move_base_params(launch):
    import xml.etree.ElementTree as ET

    node = next(n for n in ET.parse(launch).getroot().iter("node") if n.get("type") == "move_base")
    return {p.get("name"): p.get("value") for p in node.iter("param")}


def test_the_planner_and_the_costmaps_agree_on_the_robot_radius():
    tb = LAUNCH_DIR / "turtlebot2"
    common = yaml.safe_load((tb / "costmap_common_params.yaml").read_text())
    plugin = validate_planner_yaml(tb / "dynamic_gap_planner.yaml", "plugin")
    assert common["robot_radius"] == pytest.approx(plugin.robot.radius)
    # the simulator's launch file overrides all three with the scenarios' robot (0.2 m)
    sim = _move_base_params(LAUNCH_DIR / "sim" / "move_base_sim.launch")
    radii = {sim[k] for k in ("DynamicGapPlanner/robot/radius", "global_costmap/robot_radius",
                              "local_costmap/robot_radius")}
    assert radii == {"0.2"}


@pytest.mark.parametrize("name, global_frame", [("navigation.launch", "map"), ("navigation_odom_only.launch", "odom")])
def test_turtlebot2_bring_up_passes_its_frames_to_every_consumer(name, global_frame):
    import xml.etree.ElementTree as ET

    launch = LAUNCH_DIR / "turtlebot2" / name
    root = ET.parse(launch).getroot()
    include = next(i for i in root.iter("include") if i.get("file").endswith("move_base.launch"))
    passed = {a.get("name"): a.get("value") for a in include.iter("arg")}
    defaults = {a.get("name"): a.get("default") for a in root.findall("arg")}
    frame_arg = passed["global_frame"][len("$(arg "):-1]
    assert defaults[frame_arg] == global_frame
    assert defaults["base_frame"] == "base_footprint" and defaults["odom_frame"] == "odom"
    # move_base.launch sets every frame from those arguments; no YAML names a frame
    move_base = LAUNCH_DIR / "turtlebot2" / "move_base.launch"
    params = {p.get("name"): p.get("value") for p in ET.parse(move_base).getroot().iter("param")}
    for key, arg in [("global_costmap/global_frame", "global_frame"), ("global_costmap/robot_base_frame", "base_frame"),
                     ("local_costmap/global_frame", "odom_frame"), ("local_costmap/robot_base_frame", "base_frame"),
                     ("DynamicGapPlanner/base_frame", "base_frame"), ("DynamicGapPlanner/odom_frame", "odom_frame")]:
        assert params[key] == f"$(arg {arg})", key
    for path in (LAUNCH_DIR / "turtlebot2").glob("*.yaml"):
        keys = set(_keys(yaml.safe_load(path.read_text()) or {}))
        leaf = {k.split(".")[-1] for k in keys}
        assert not leaf & {"global_frame", "robot_base_frame", "base_frame", "odom_frame"}, path.name


@pytest.mark.parametrize("name", ["navigation.launch", "navigation_odom_only.launch"])
def test_turtlebot2_bring_up_forwards_the_sensor_argument(name):
    import xml.etree.ElementTree as ET

    root = ET.parse(LAUNCH_DIR / "turtlebot2" / name).getroot()
    include = next(i for i in root.iter("include") if i.get("file").endswith("move_base.launch"))
    passed = {a.get("name"): a.get("value") for a in include.iter("arg")}
    defaults = {a.get("name"): a.get("default") for a in root.findall("arg")}
    move_base_args = {a.get("name") for a in ET.parse(LAUNCH_DIR / "turtlebot2" / "move_base.launch").getroot()
                      .findall("arg")}
    assert set(passed) <= move_base_args  # roslaunch ignores a misspelt one
    assert defaults["sensor"] == "laser" and passed["sensor"] == "$(arg sensor)"


@pytest.mark.parametrize("name, argv", [("navigation.launch", ["map_file:=/tmp/map.yaml"]),
                                        ("navigation_odom_only.launch", [])])
def test_sensor_depth_camera_reaches_the_plugin_through_roslaunch(name, argv):
    loader = pytest.importorskip("roslaunch.xmlloader")
    import roslaunch.config

    def nan_means(sensor):
        config = roslaunch.config.ROSLaunchConfig()
        loader.XmlLoader().load(str(LAUNCH_DIR / "turtlebot2" / name), config, argv=argv + [f"sensor:={sensor}"],
                                verbose=False)
        param = config.params.get(f"/move_base/{PLUGIN_NAMESPACE}/perception/scan/nan_means")
        return param.value if param else None

    assert nan_means("depth_camera") == "unknown"
    assert nan_means("laser") is None  # the core default (an obstacle at range_min)
