"""Perception replayed on a recorded scan sequence and on its exact mirror image.

The sequence (test/data/mirror_door_scans.json) is the one on which the closed-loop mirror
test (test_planner.py::test_closed_loop_is_mirror_symmetric) diverged once the escape ranking
of 668ab21 was applied: robot-frame scans, odometry twists and times of the holonomic run,
cycles 50-60. Its mirror is built here from the recorded numbers, not by simulating the
mirrored scene, so that only the planner can break the symmetry:

- the scan is a full circle of N beams from angle_min = -pi in steps of 2 pi / N, so beam i
  (bearing -pi + i 2pi/N) reflects to bearing pi - i 2pi/N, which is beam (N - i) mod N
  (beam 0, at -pi = +pi, is its own image, and so is beam N/2 at bearing 0);
- the twist (vx, vy, omega) reflects to (vx, -vy, -omega); times are unchanged.

The mirrored output must then be the reflection of the original: every gap (right, left)
has an image (right', left') = (reflection of left, reflection of right) of the same kind,
with positions and tracked velocities reflected ((x, y) -> (x, -y)), the same standard
deviations, the same ungaps and receding flags, and the same track structure (two points
share or continue a filter in one run exactly when their images do in the other). The
tolerances are those of floating-point rounding (the bearings of beams i and N - i are
computed separately and differ in the last bits), far below any real difference: the fault
this pins gave one tracked velocity 1.55 m/s in one run and 0 in the other.
"""

from __future__ import annotations

import json
import math
from pathlib import Path

import dynamic_gap as dg
import numpy as np
import pytest

DATA = Path(__file__).resolve().parents[1] / "data" / "mirror_door_scans.json"
REFLECT = np.array([1.0, -1.0])
POSITION_TOL = 1e-9  # m
VELOCITY_TOL = 1e-9  # m/s, and m or m/s for the standard deviations


def load():
    doc = json.loads(DATA.read_text())
    n = doc["beams"]
    increment = 2.0 * math.pi / n
    frames = []
    for f in doc["frames"]:
        ranges = np.array([math.inf if r is None else r for r in f["ranges"]], dtype=float)
        frames.append((f["time"], np.array(f["linear_velocity"], dtype=float), f["angular_velocity"], ranges))
    return doc, n, increment, frames


def mirror_beam(i: int, n: int) -> int:
    return (n - i) % n


def replay(config, doc, increment, frames, mirrored: bool):
    n = doc["beams"]
    image = np.array([mirror_beam(i, n) for i in range(n)])
    perception = dg.GapPerception(config)
    outputs = []
    for time, v, w, ranges in frames:
        r = ranges[image] if mirrored else ranges
        scan = dg.LaserScan(doc["angle_min"], increment, doc["range_min"], doc["range_max"], r.tolist())
        ego = dg.EgoMotion(v * REFLECT if mirrored else v, -w if mirrored else w)
        out = perception.update(dg.PerceptionInput(scan, ego, time))
        assert out.status == dg.Status.OK, out.reason
        outputs.append(out)
    return outputs


def image_of(g, mirror_gaps, n):
    """The gap of the mirrored output whose ends are the reflected beams of g's."""
    right, left = mirror_beam(g.left.beam, n), mirror_beam(g.right.beam, n)
    found = [h for h in mirror_gaps if h.right.beam == right and h.left.beam == left]
    assert len(found) == 1, f"gap on beams ({g.right.beam}, {g.left.beam}) has {len(found)} images"
    return found[0]


def assert_point_mirrored(p, q, where):
    assert np.abs(np.asarray(q.position) - np.asarray(p.position) * REFLECT).max() <= POSITION_TOL, where
    dv = np.abs(np.asarray(q.velocity) - np.asarray(p.velocity) * REFLECT).max()
    assert dv <= VELOCITY_TOL, f"{where}: velocity {np.asarray(p.velocity)} vs mirrored {np.asarray(q.velocity)}"
    assert np.abs(np.asarray(q.relative_velocity) - np.asarray(p.relative_velocity) * REFLECT).max() <= VELOCITY_TOL, where
    for a, b in ((p.position_std, q.position_std), (p.velocity_std, q.velocity_std)):
        assert np.abs(np.asarray(a) - np.asarray(b)).max() <= VELOCITY_TOL, f"{where}: std {np.asarray(a)} vs {np.asarray(b)}"


def test_recorded_sequence_is_perceived_mirror_symmetrically():
    doc, n, increment, frames = load()
    config = dg.PlannerConfig().resolved().perception
    original = replay(config, doc, increment, frames, mirrored=False)
    mirror = replay(config, doc, increment, frames, mirrored=True)
    track_image = {}  # original track id -> mirrored track id, the same over the whole run
    for k, (a, b) in enumerate(zip(original, mirror)):
        where = f"frame {k} (t = {frames[k][0]} s)"
        assert len(b.raw_gaps) == len(a.raw_gaps), where
        assert len(b.gaps) == len(a.gaps), where
        for g in a.gaps:
            h = image_of(g, b.gaps, n)
            assert h.kind == g.kind, where
            for p, q, side in ((g.right, h.left, "right"), (g.left, h.right, "left")):
                spot = f"{where}, {side} end of the gap on beams ({g.right.beam}, {g.left.beam})"
                assert_point_mirrored(p, q, spot)
                mapped = track_image.setdefault(p.track_id, q.track_id)
                assert mapped == q.track_id, f"{spot}: track {p.track_id} maps to {mapped} and {q.track_id}"
        assert len(set(track_image.values())) == len(track_image), f"{where}: two tracks share one image"
        beams_a = sorted((mirror_beam(a.gaps[u.left.gap].point(u.left.side).beam, n),
                          mirror_beam(a.gaps[u.right.gap].point(u.right.side).beam, n), u.receding) for u in a.ungaps)
        beams_b = sorted((b.gaps[u.right.gap].point(u.right.side).beam,
                          b.gaps[u.left.gap].point(u.left.side).beam, u.receding) for u in b.ungaps)
        assert beams_b == beams_a, where
        assert np.abs(np.asarray(b.ego_acceleration) - np.asarray(a.ego_acceleration) * REFLECT).max() <= 1e-12


def test_recorded_sequence_has_the_configuration_it_pins():
    """The replay is only a test of the fault if the sequence still contains it: a gap point
    shared by two gaps (a swept gap ending on the return that starts a radial gap) appearing
    where one point was tracked before, with moving points, in the last frames."""
    doc, n, increment, frames = load()
    config = dg.PlannerConfig().resolved().perception
    scan = config.scan
    scan.isolated_jump = 0.0  # recorded before the isolated-return filter: its shared return is one beam
    config.scan = scan
    outputs = replay(config, doc, increment, frames, mirrored=False)
    shared = []
    for out in outputs:
        beams = [g.point(s).beam for g in out.gaps for s in (dg.Side.RIGHT, dg.Side.LEFT)]
        shared.append(len(beams) - len(set(beams)))
    assert shared[:8] == [0] * 8 and shared[8] == 2, shared
    speeds = [np.linalg.norm(p.velocity) for g in outputs[8].gaps for p in (g.right, g.left)]
    assert max(speeds) > 0.3, speeds


@pytest.mark.parametrize("beams", [511, 512])
def test_mirror_beam_map_reflects_bearings(beams):
    """The map used above is the reflection for any N (odd N has no beam at bearing 0)."""
    inc = 2.0 * math.pi / beams
    for i in range(beams):
        b = -math.pi + i * inc
        m = -math.pi + mirror_beam(i, beams) * inc
        assert math.remainder(m + b, 2.0 * math.pi) == pytest.approx(0.0, abs=1e-12)
