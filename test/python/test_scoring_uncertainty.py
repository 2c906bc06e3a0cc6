"""Scoring against what an unconverged track could reach (mirrors
test/cpp/test_scoring_uncertainty.cpp; issue 11, item 4)."""

import dynamic_gap as dg
import pytest
from scene_utils import Scene, run_edges


def tracked(scan, sigma):
    pts = run_edges(scan, (0.0, 0.0))
    for p in pts:
        p.velocity_std = [sigma, sigma]
    return pts


def test_new_track_reaches_and_converged_does_not():
    scan = dg.PolarScan(Scene(discs=[(2.0, 0.6, 0.25)]).full_scan(512))
    fresh = dg.propagate_scan(scan, tracked(scan, 1.0))
    converged = dg.propagate_scan(scan, tracked(scan, 0.05))
    pose = [2.0, -0.2]
    d0 = dg.scan_distance(fresh, 0, pose, 1.0)
    assert d0 == pytest.approx(0.55, abs=0.01)
    # reach(t) = min(0.5, (1 - 0.2) t): 0.4 m at 0.5 s, the bound from 0.625 s.
    assert dg.scan_distance(fresh, 1, pose, 1.0) == pytest.approx(d0 - 0.4, abs=1e-9)
    assert dg.scan_distance(fresh, 2, pose, 1.0) == pytest.approx(d0 - 0.5, abs=1e-9)
    assert fresh.max_reach(0) == 0.0 and fresh.max_reach(10) == pytest.approx(0.5)
    for k in range(converged.steps):
        assert dg.scan_distance(converged, k, pose, 1.0) == d0
        assert converged.max_reach(k) == 0.0


def test_reach_config_is_validated():
    scan = dg.PolarScan(Scene(discs=[(2.0, 0.0, 0.3)]).full_scan(360))
    c = dg.ScanPropagationConfig()
    c.max_uncertainty_reach = -0.5
    with pytest.raises(dg.InvalidConfig, match=r"scan_propagation.max_uncertainty_reach must be finite and >= 0 \(got -0.5\)"):
        dg.propagate_scan(scan, [], c)
