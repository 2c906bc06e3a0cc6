"""`python3 -m dynamic_gap run`: one trial, its metrics, its GIF; and the frame geometry the
GIF draws (robot frame -> world, predicted gaps of a tube), hand-derived."""

from __future__ import annotations

import json
import math
import re
import subprocess
import sys

import dynamic_gap as dg
import numpy as np
import pytest
from dynamic_gap.run_frames import FrameRecorder, RobotToWorld, predicted_gaps
from dynamic_gap.scenarios import load_scenario
from dynamic_gap.sim import Lidar
from dynamic_gap.trial import run_trial


def run_cli(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "dynamic_gap", *args], capture_output=True, text=True, timeout=300)


def point(p, v=(0.0, 0.0)):
    q = dg.GapPoint()
    q.position = np.asarray(p, float)
    q.velocity = np.asarray(v, float)
    return q


def test_robot_to_world_rotates_then_translates():
    w = RobotToWorld((1.0, 2.0, math.pi / 2))
    # robot x axis is world +y: (1, 0) -> (1, 3); robot y axis is world -x: (0, 1) -> (0, 2)
    np.testing.assert_allclose(w([[1.0, 0.0], [0.0, 1.0]]), [[1.0, 3.0], [0.0, 2.0]], atol=1e-12)


def test_predicted_gaps_move_with_the_gap_only_velocities():
    g = dg.Gap()
    g.kind = dg.GapKind.SWEPT
    g.right, g.left = point((2.0, -1.0), (0.0, 0.2)), point((2.0, 1.0), (0.0, -0.2))
    closed = dg.Gap()
    closed.kind = dg.GapKind.SWEPT
    closed.right, closed.left = point((2.0, -0.2), (0.0, 0.0)), point((2.0, 0.2), (0.0, 0.0))
    tube = dg.GapTube([dg.TubeSegment(g, 0.0, 1.2, True), dg.TubeSegment(closed, 1.2, 0.8, False)], 0)
    shown = predicted_gaps(tube, RobotToWorld((0.0, 0.0, 0.0)), step=0.5)
    # first segment at 0, 0.5, 1.0; second at its start 1.2 then 1.5
    assert [round(p.time, 9) for p in shown] == [0.0, 0.5, 1.0, 1.2, 1.5]
    assert [p.available for p in shown] == [True, True, True, False, False]
    np.testing.assert_allclose(shown[2].right, [2.0, -0.8])  # -1 + 1.0 s * 0.2 m/s
    np.testing.assert_allclose(shown[2].left, [2.0, 0.8])
    np.testing.assert_allclose(shown[4].right, [2.0, -0.2])  # the closed segment does not move


def test_observer_sees_every_cycle_and_frames_are_in_the_world():
    scenario = load_scenario("corridor_approaching")
    seen = []
    recorder = FrameRecorder(Lidar(), every=3)

    def observer(obs, out):
        seen.append(obs.time)
        recorder(obs, out)

    m = run_trial(scenario, 0, 0, "dgap+", "holonomic", seed=0, time_limit=2.0, observer=observer)
    assert len(seen) == m.cycles == 21  # 0.0 .. 2.0 s at 10 Hz
    assert len(recorder.frames) == 7  # cycles 0, 3, ..., 18
    f = recorder.frames[0]
    assert f.pose == pytest.approx(tuple(scenario.starts[0]))
    # the scan returns lie on the corridor walls (y = +-1) or on the agent
    assert len(f.scan_points) > 100
    on_wall = np.abs(np.abs(f.scan_points[:, 1]) - 1.0) < 0.05
    on_agent = np.linalg.norm(f.scan_points - f.agents[0], axis=1) < f.agent_radii[0] + 0.05
    assert np.all(on_wall | on_agent | (f.scan_points[:, 0] < 0.05) | (f.scan_points[:, 0] > 13.95))
    for frame in recorder.frames:
        assert all(np.isfinite(c).all() for c in frame.candidates)


def test_run_prints_metrics_and_writes_a_gif(tmp_path):
    gif, js = tmp_path / "g" / "run.gif", tmp_path / "run.json"
    r = run_cli("run", "closing_reopening", "--time-limit", "3", "--gif", str(gif), "--gif-every", "5",
                "--json", str(js))
    assert r.returncode == 0, r.stderr
    assert re.search(r"^outcome +timeout$", r.stdout, re.M)  # 3 s cannot reach a goal 12 m away
    assert re.search(r"^collisions +0 +\(0 static, 0 agent\)$", r.stdout, re.M)
    from PIL import Image

    with Image.open(gif) as im:
        assert im.format == "GIF" and im.n_frames == 7  # cycles 0, 5, ..., 30
    data = json.loads(js.read_text())
    assert data["scenario"] == "closing_reopening" and data["outcome"] == "timeout" and data["cycles"] == 31


@pytest.mark.parametrize("args, message", [
    (["run", "closing_reopening", "--trial", "1"], "--trial must be in 0..0"),
    (["run", "no_such_scenario"], "no_such_scenario"),
    (["run", "empty", "--rate", "0"], "--rate must be > 0"),
])
def test_run_rejects_bad_arguments(args, message):
    r = run_cli(*args)
    assert r.returncode == 2 and message in r.stderr
