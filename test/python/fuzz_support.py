"""Shared pieces of the hypothesis fuzz tests (test_fuzz_*.py): settings profiles, input
strategies and the invariants every output of the core must satisfy.

Profiles (DYNAMIC_GAP_FUZZ_PROFILE):
  ci        (default) derandomized, a bounded number of examples: the same inputs every run,
            so CI is deterministic and a failure reproduces.
  thorough  random, 20x the examples; for a run on demand:
            DYNAMIC_GAP_FUZZ_PROFILE=thorough python3 -m pytest test/python/test_fuzz_*.py
"""

from __future__ import annotations

import math
import os

import dynamic_gap as dg
import numpy as np
from hypothesis import HealthCheck, settings
from hypothesis import strategies as st

_COMMON = dict(deadline=None, database=None, print_blob=True,
               suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])
settings.register_profile("ci", max_examples=60, derandomize=True, **_COMMON)
settings.register_profile("thorough", max_examples=1200, **_COMMON)
settings.load_profile(os.environ.get("DYNAMIC_GAP_FUZZ_PROFILE", "ci"))

#: Values a driver or a bug can put into a float field.
NASTY = [math.nan, math.inf, -math.inf, 0.0, -0.0, -1.0, 1e-300, 1e300, -1e300, 5e-324]

nasty_float = st.one_of(st.sampled_from(NASTY), st.floats(allow_nan=True, allow_infinity=True))


def range_value(range_max: float = 5.0):
    """A range reading: mostly plausible, sometimes anything a driver can send."""
    return st.one_of(st.floats(0.0, range_max * 1.2), st.sampled_from(NASTY),
                     st.floats(-1e6, 1e6), st.floats(allow_nan=True, allow_infinity=True))


@st.composite
def laser_scans(draw, max_beams: int = 720, valid_geometry: bool = False):
    """LaserScans with any ranges; the geometry is valid when asked, else anything at all
    (zero/negative/huge increments, inverted limits, too few beams, a FOV beyond 2 pi)."""
    n = draw(st.integers(0 if not valid_geometry else 2, max_beams))
    if valid_geometry or draw(st.booleans()):
        fov = draw(st.one_of(st.just(2 * math.pi), st.floats(0.05, 2 * math.pi)))
        increment = fov / max(n, 2)
        angle_min = draw(st.floats(-4.0, 4.0))
        range_min = draw(st.floats(0.0, 0.2))
        range_max = draw(st.floats(range_min + 0.5, 30.0))
    else:
        increment = draw(st.one_of(nasty_float, st.floats(-1.0, 1.0)))
        angle_min = draw(nasty_float)
        range_min = draw(nasty_float)
        range_max = draw(nasty_float)
    # Ranges: a plausible scene (smooth walls with steps) corrupted by nasty values.
    base = draw(st.floats(0.3, 4.0))
    ranges = [base] * n
    steps = draw(st.lists(st.tuples(st.integers(0, max(n - 1, 0)), range_value()), max_size=40))
    for i, r in steps:
        if n:
            run = draw(st.integers(1, 8))
            for k in range(i, min(n, i + run)):
                ranges[k] = r
    return dg.LaserScan(angle_min, increment, range_min, range_max, ranges)


def finite(x) -> bool:
    return bool(np.all(np.isfinite(np.asarray(x, dtype=float))))


def assert_gap_finite(g) -> None:
    for p in (g.right, g.left):
        for field in ("range", "bearing", "position", "relative_velocity", "velocity",
                      "position_std", "velocity_std"):
            assert finite(getattr(p, field)), (field, getattr(p, field), g)


def assert_trajectory_finite(t) -> None:
    for p in t.points:
        assert finite([p.time, p.heading]) and finite(p.position) and finite(p.velocity), p


def assert_cost_sane(c) -> None:
    """No NaN anywhere; +inf only as the documented collision/none sentinel."""
    for field in ("terminal", "obstacle", "social", "total", "min_distance"):
        assert not math.isnan(getattr(c, field)), (field, c)
    assert math.isfinite(c.terminal) and math.isfinite(c.social), c
    if not math.isfinite(c.total):
        assert c.total == math.inf and c.first_collision >= 0, c


def assert_output_sane(out) -> None:
    """Every number a PlannerOutput carries is finite (costs: see assert_cost_sane)."""
    cmd = out.command
    assert finite(cmd.linear_velocity) and math.isfinite(cmd.angular_velocity), cmd
    assert finite(out.waypoint), out.waypoint
    if out.status != dg.Status.OK:
        assert out.reason.strip(), f"{out.status} without a reason"
        assert np.allclose(cmd.linear_velocity, 0.0) and cmd.angular_velocity == 0.0, cmd
    for g in out.gaps:
        assert_gap_finite(g)
    for m in out.manipulated:
        assert_gap_finite(m.gap)
    for t in [out.chosen, *out.candidates]:
        assert_trajectory_finite(t)
    assert len(out.costs) == len(out.candidates)
    for c in out.costs:
        assert_cost_sane(c)
    timings = out.timings
    for field in ("perception", "manipulation", "propagation", "feasibility", "rollout",
                  "scan_propagation", "scoring", "control", "total"):
        assert math.isfinite(getattr(timings, field)) and getattr(timings, field) >= 0.0


def assert_command_within_limits(out, ego_velocity, ego_omega, model, limits) -> None:
    """Speed limits always; acceleration limits relative to the measured twist whenever that
    twist is itself within the speed limits (otherwise the speed limit wins, by design) and
    the safety filter did not brake (it may brake harder: see docs/design.md, "Input validation")."""
    eps = 1e-9
    v = np.asarray(out.command.linear_velocity, dtype=float)
    w = out.command.angular_velocity
    assert np.linalg.norm(v) <= limits.max_linear_velocity + eps, v
    assert abs(w) <= limits.max_angular_velocity + eps, w
    if model == dg.RobotModel.DIFFERENTIAL_DRIVE:
        assert v[1] == 0.0, v
    if out.status != dg.Status.OK:
        return  # a stop request: zero (checked by assert_output_sane)
    current = np.asarray(ego_velocity, dtype=float).copy()
    if model == dg.RobotModel.DIFFERENTIAL_DRIVE:
        current[1] = 0.0
    if np.linalg.norm(current) <= limits.max_linear_velocity and not out.projection_active:
        dv = limits.max_linear_acceleration * limits.control_period
        assert np.linalg.norm(v - current) <= dv + 1e-7, (v, current)
    if abs(ego_omega) <= limits.max_angular_velocity:
        dw = limits.max_angular_acceleration * limits.control_period
        assert abs(w - ego_omega) <= dw + 1e-7, (w, ego_omega)


def assert_named_error(err: Exception) -> None:
    """A refusal from the core: an InvalidInput/InvalidConfig whose message names a field
    and the offending value ("field must be rule (got value)")."""
    assert isinstance(err, (dg.InvalidInput, dg.InvalidConfig)), type(err)
    text = str(err)
    assert "must be" in text or "must" in text, text
