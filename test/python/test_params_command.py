"""`python3 -m dynamic_gap params` as a deployer uses it: every planner YAML shipped in the
repository loads, the output loads back unchanged, the mode is spelled one way, and a bad
file is one clear line with exit code 2 (issue 13, item 6)."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from dynamic_gap.ros.launch_files import planner_params

ROOT = Path(__file__).resolve().parents[2]
LAUNCH_FILES = sorted((ROOT / "launch_configs").rglob("*.launch"))
PLANNER_YAML = sorted({p.yaml.resolve() for launch in LAUNCH_FILES for p in planner_params(launch, ROOT)
                       if p.yaml is not None})
SHIPPED_YAML = sorted(p.resolve() for p in ROOT.glob("**/*.yaml")
                      if not {"build", "install", "log", ".git"} & set(p.relative_to(ROOT).parts))


def params(*args: str, cwd: Path = ROOT) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "dynamic_gap", "params", *args], capture_output=True, text=True,
                          timeout=120, cwd=cwd)


def one_line_error(result: subprocess.CompletedProcess) -> str:
    assert result.returncode == 2, result.stdout + result.stderr
    assert "Traceback" not in result.stderr, result.stderr
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1, result.stderr
    return lines[0]


def test_the_launch_files_load_planner_yaml():
    # the glob below must not be vacuous: both the node's and the plugin's files exist
    names = {p.name for p in PLANNER_YAML}
    assert {"dynamic_gap_node.yaml", "dynamic_gap_planner.yaml"} <= names, names


@pytest.mark.parametrize("path", PLANNER_YAML, ids=lambda p: str(p.relative_to(ROOT)))
def test_every_planner_yaml_loads_and_its_values_are_shown(path):
    result = params("--yaml", str(path))
    assert result.returncode == 0, result.stderr
    shown = yaml.safe_load(result.stdout)
    given = yaml.safe_load(path.read_text())

    def leaves(d, prefix=""):
        for k, v in d.items():
            yield from leaves(v, f"{prefix}{k}.") if isinstance(v, dict) else [(f"{prefix}{k}", v)]

    shown_leaves = dict(leaves(shown))
    for name, value in leaves(given):
        expected = {"diffdrive": "differential_drive"}.get(value, value)
        assert shown_leaves[name] == expected, name


@pytest.mark.parametrize("path", [p for p in SHIPPED_YAML if p not in PLANNER_YAML],
                         ids=lambda p: str(p.relative_to(ROOT)))
def test_every_other_shipped_yaml_is_refused_in_one_line_naming_the_file(path):
    # costmap, move_base and scenario files are not planner parameter files
    line = one_line_error(params("--yaml", str(path)))
    assert line.startswith(f"params: {path}: "), line


def test_the_defaults_round_trip(tmp_path):
    first = params()
    assert first.returncode == 0, first.stderr
    f = tmp_path / "defaults.yaml"
    f.write_text(first.stdout)
    again = params("--yaml", str(f))
    assert again.returncode == 0, again.stderr
    assert again.stdout == first.stdout


def test_changed_values_round_trip_with_canonical_spellings(tmp_path):
    f = tmp_path / "mine.yaml"
    f.write_text("mode: dynamic_gap\nrobot:\n  model: diffdrive\n  radius: 0.17\nperception.estimation.range_noise: "
                 "0.00001\nbase_frame: base_footprint\n")
    first = params("--yaml", str(f))
    assert first.returncode == 0, first.stderr
    shown = yaml.safe_load(first.stdout)
    assert shown["mode"] == "dgap"  # the alias in, the canonical spelling out
    assert shown["robot"]["model"] == "differential_drive"
    assert shown["robot"]["radius"] == 0.17
    assert shown["perception"]["estimation"]["range_noise"] == 1e-5  # a float, not the string '1e-05'
    assert shown["base_frame"] == "base_footprint"
    g = tmp_path / "again.yaml"
    g.write_text(first.stdout)
    assert params("--yaml", str(g)).stdout == first.stdout


def test_the_mode_is_printed_by_its_canonical_name():
    out = params().stdout
    assert "mode: dgap+\n" in out
    assert "PlannerMode" not in out and "RobotModel" not in out


@pytest.mark.parametrize(
    "text, expected",
    [
        ("robot:\n  radius: [0.2\n", r"not valid YAML: line 3, column 1: expected ','"),
        ("robot:\n  radus: 0.2\n", r"unknown parameter 'robot.radus' (did you mean 'robot.radius'?"),
        ("base_frmae: base_link\n", r"did you mean 'base_frame'?"),
        ("robot:\n  radius: -0.2\n", r"robot.radius must be"),
        ("mode: fastest\n", r"mode must be one of dgap+, dgap, static-gap (got 'fastest')"),
        ("- 1\n", r"the top level must be a mapping"),
    ],
)
def test_a_bad_file_is_one_line_and_exit_code_2(tmp_path, text, expected):
    f = tmp_path / "bad.yaml"
    f.write_text(text)
    line = one_line_error(params("--yaml", str(f)))
    assert line.startswith(f"params: {f}: "), line
    assert expected in line, line


def test_a_missing_file_is_one_line_and_exit_code_2(tmp_path):
    line = one_line_error(params("--yaml", str(tmp_path / "nowhere.yaml")))
    assert line == f"params: {tmp_path / 'nowhere.yaml'}: no such file"


# ---------------------------------------------------------------- run and bench take --params
def cli(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "dynamic_gap", *args], capture_output=True, text=True, timeout=300,
                          cwd=ROOT)


@pytest.mark.parametrize("command", [["run", "closing_reopening"], ["bench", "scenarios"], ["bench", "timing"]])
def test_run_and_bench_refuse_a_bad_params_file_in_one_line(tmp_path, command):
    f = tmp_path / "bad.yaml"
    f.write_text("robot:\n  radius: -1\n")
    line = one_line_error(cli(*command, "--params", str(f)))
    assert line.startswith(f"{command[0]}: {f}: robot.radius must be"), line


def test_a_params_file_sets_the_trials_planner_config(tmp_path, monkeypatch):
    from dynamic_gap.parameter_overrides import use_parameter_file
    from dynamic_gap.scenarios import load_scenario
    from dynamic_gap.trial import trial_config

    f = tmp_path / "mine.yaml"
    f.write_text("mode: dgap\nrobot:\n  max_linear_velocity: 0.35\nscoring:\n  terminal_weight: 2.5\n"
                 "base_frame: base_footprint\n")
    monkeypatch.setenv("DYNAMIC_GAP_PARAMS", "")  # restored (unset) after the test
    scenario = load_scenario("closing_reopening")
    before = trial_config(scenario, "dgap+", "diffdrive")
    assert before.scoring.terminal_weight == 1.0
    use_parameter_file(f)
    after = trial_config(scenario, "dgap+", "diffdrive")
    assert after.scoring.terminal_weight == 2.5
    assert after.robot.max_linear_velocity == 0.35  # over the scenario's 1.0 m/s
    assert after.mode.name == "DYNAMIC_GAP"
    assert after.robot.model.name == "DIFFERENTIAL_DRIVE"  # not in the file: --robot's stays
