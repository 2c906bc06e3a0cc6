"""What a beam without a return looks like, per sensor (issue 13 item 1): scan.nan_means for
long runs of invalid readings (obstacle | free | unknown), scan.no_return_margin for drivers
that report "no return" a hair below range_max, scan.zero_means_no_return for drivers that
report 0. Checked on the clean scan and on the planner with the scans of the issue: a
640-beam 58 degree depth-camera scan with every beam NaN, and a 3 m wall with a 20-beam NaN
patch."""

import math

import dynamic_gap as dg
import numpy as np
import pytest
from dynamic_gap import config as cfg

NAN, INF = math.nan, math.inf
FOV = math.radians(58.0)
BEAMS = 640
INC = FOV / (BEAMS - 1)  # depthimage_to_laserscan: angle_max - angle_min over width - 1
RANGE_MIN, RANGE_MAX = 0.45, 4.0


def depth_scan(ranges):
    return dg.LaserScan(-0.5 * FOV, INC, RANGE_MIN, RANGE_MAX, [float(r) for r in ranges])


def all_nan():
    return depth_scan([NAN] * BEAMS)


def wall_with_nan_patch(distance=3.0, patch=20):
    """A wall across x = distance, every beam seeing it, the middle `patch` beams NaN."""
    bearings = -0.5 * FOV + INC * np.arange(BEAMS)
    r = distance / np.cos(bearings)
    mid = BEAMS // 2
    r[mid - patch // 2: mid + patch // 2] = NAN
    return depth_scan(r)


def scan_config(**values):
    return cfg.apply(dg.PerceptionConfig(), {"scan": values}).scan


def planner(**scan_values):
    c = cfg.apply(dg.PlannerConfig(), {"robot.model": dg.RobotModel.HOLONOMIC})
    c = cfg.apply(c, {"perception": {"scan": scan_values}})
    return dg.Planner(c)


def plan(p, scan, goal):
    out = None
    for k in range(3):  # a few cycles: the tracks settle, the chosen trajectory is kept
        out = p.update(dg.PlannerInput(scan, path=[np.array(goal, dtype=float)], time=0.1 * k))
    return out


# ------------------------------------------------------------------ the clean scan
def test_default_keeps_a_long_nan_run_an_obstacle_at_range_min():
    s = dg.PolarScan(all_nan(), dg.ScanConfig())
    assert dg.ScanConfig().nan_means == dg.NanMeaning.OBSTACLE
    assert s.count(dg.BeamKind.BLOCKED) == BEAMS
    np.testing.assert_array_equal(s.ranges, RANGE_MIN)


def test_free_makes_a_long_nan_run_no_return():
    s = dg.PolarScan(all_nan(), scan_config(nan_means="free"))
    assert s.count(dg.BeamKind.NO_RETURN) == BEAMS
    np.testing.assert_array_equal(s.ranges, RANGE_MAX)
    assert all(s.is_free(i) and not s.is_obstacle(i) for i in range(BEAMS))


def test_unknown_is_free_for_detection_up_to_unknown_range_and_an_obstacle_for_safety():
    s = dg.PolarScan(all_nan(), scan_config(nan_means="unknown", unknown_range=1.5))
    assert s.count(dg.BeamKind.UNKNOWN) == BEAMS
    np.testing.assert_array_equal(s.ranges, 1.5)
    assert all(s.is_free(i) and s.is_obstacle(i) for i in range(BEAMS))


def test_unknown_range_is_capped_at_range_max():
    s = dg.PolarScan(all_nan(), scan_config(nan_means="unknown", unknown_range=9.0))
    np.testing.assert_array_equal(s.ranges, RANGE_MAX)


def test_short_nan_runs_are_filled_whatever_nan_means():
    for meaning in ("obstacle", "free", "unknown"):
        s = dg.PolarScan(depth_scan([3.0, NAN, NAN, 2.5] + [3.0] * 6), scan_config(nan_means=meaning))
        assert [s.kind(i) for i in (1, 2)] == [dg.BeamKind.FILLED] * 2, meaning
        np.testing.assert_allclose(s.ranges[1:3], 2.5)


PATCH = slice(BEAMS // 2 - 10, BEAMS // 2 + 10)


def patch_neighbour_range(distance=3.0):
    """The nearer of the two returns beside the patch of wall_with_nan_patch (hand-derived)."""
    b = -0.5 * FOV + INC * np.array([PATCH.start - 1, PATCH.stop])
    return float(np.min(distance / np.cos(b)))


@pytest.mark.parametrize(
    "meaning, kind, patch_range",
    [("obstacle", "BLOCKED", RANGE_MIN), ("free", "NO_RETURN", RANGE_MAX),
     # unknown_range 2 m, the wall 3 m away: the patch is unknown at the wall's range, not in front of it
     ("unknown", "UNKNOWN", patch_neighbour_range())],
)
def test_nan_patch_in_a_wall(meaning, kind, patch_range):
    kind = getattr(dg.BeamKind, kind)
    s = dg.PolarScan(wall_with_nan_patch(), scan_config(nan_means=meaning, unknown_range=2.0))
    assert {s.kind(i) for i in range(PATCH.start, PATCH.stop)} == {kind}
    np.testing.assert_allclose(s.ranges[PATCH], patch_range, rtol=1e-12)
    assert s.kind(0) == dg.BeamKind.HIT and s.range(0) == pytest.approx(3.0 / math.cos(0.5 * FOV))


def test_unknown_patch_in_a_near_wall_is_at_unknown_range():
    s = dg.PolarScan(wall_with_nan_patch(1.0), scan_config(nan_means="unknown", unknown_range=2.0))
    np.testing.assert_array_equal(s.ranges[PATCH], 2.0)


def test_nan_means_and_unknown_range_errors_name_parameter_and_value():
    with pytest.raises(dg.InvalidConfig,
                       match=r"^perception.scan.nan_means must be one of obstacle, free, unknown \(got 'maybe'\)$"):
        scan_config(nan_means="maybe")
    with pytest.raises(dg.InvalidConfig, match=r"^scan.unknown_range must be finite and > 0 \(got -1\)$"):
        scan_config(unknown_range=-1.0)
    with pytest.raises(dg.InvalidConfig, match=r"^scan.no_return_margin must be finite and >= 0 \(got -0.1\)$"):
        scan_config(no_return_margin=-0.1)


# ------------------------------------------------------------------ no return
def test_without_margin_a_reading_a_hair_below_range_max_is_a_return():
    s = dg.PolarScan(depth_scan([RANGE_MAX - 1e-4] * 10), dg.ScanConfig())
    assert s.count(dg.BeamKind.HIT) == 10


def test_no_return_margin_makes_readings_near_range_max_free():
    c = scan_config(no_return_margin=0.01)
    # two neighbouring returns just outside the margin (a lone one would be an isolated return)
    ranges = [2.0, RANGE_MAX - 1e-4, RANGE_MAX - 0.009, RANGE_MAX - 0.011, RANGE_MAX - 0.012, INF, 2.0, 2.0]
    s = dg.PolarScan(depth_scan(ranges), c)
    hit, free = dg.BeamKind.HIT, dg.BeamKind.NO_RETURN
    assert [s.kind(i) for i in range(8)] == [hit, free, free, hit, hit, free, hit, hit]
    np.testing.assert_allclose(s.ranges[1:5], [RANGE_MAX, RANGE_MAX, RANGE_MAX - 0.011, RANGE_MAX - 0.012])


def test_zero_is_invalid_by_default_and_no_return_when_asked():
    ranges = [2.0] + [0.0] * 8 + [2.0]
    assert dg.PolarScan(depth_scan(ranges)).count(dg.BeamKind.BLOCKED) == 8
    s = dg.PolarScan(depth_scan(ranges), scan_config(zero_means_no_return=True))
    assert [s.kind(i) for i in range(1, 9)] == [dg.BeamKind.NO_RETURN] * 8
    # only an exact 0: a small positive reading below range_min stays invalid
    s = dg.PolarScan(depth_scan([2.0, 0.1, 2.0] + [2.0] * 7), scan_config(zero_means_no_return=True))
    assert s.kind(1) == dg.BeamKind.FILLED


def test_zero_with_range_min_zero_is_a_hit_unless_it_means_no_return():
    scan = dg.LaserScan(-0.5, 0.1, 0.0, 5.0, [2.0, 0.0, 0.0, 2.0])  # two: a lone one would be isolated
    assert [dg.PolarScan(scan).kind(i) for i in (1, 2)] == [dg.BeamKind.HIT] * 2
    s = dg.PolarScan(scan, scan_config(zero_means_no_return=True))
    assert [s.kind(i) for i in (1, 2)] == [dg.BeamKind.NO_RETURN] * 2


# ------------------------------------------------------------------ the planner
GOAL = (3.0, 0.0)


def test_planner_all_nan_obstacle_refuses():
    out = plan(planner(), all_nan(), GOAL)
    assert out.status == dg.Status.NO_SAFE_TRAJECTORY


def test_planner_all_nan_free_drives_toward_the_goal():
    out = plan(planner(nan_means="free"), all_nan(), GOAL)
    assert out.status == dg.Status.OK
    assert out.command.linear_velocity[0] > 0.09  # from rest: 1 m/s^2 over the measured 0.1 s cycle
    assert max(np.linalg.norm(q.position) for q in out.chosen.points) > 1.5


def test_planner_all_nan_unknown_drives_with_unknown_space_an_obstacle_for_scoring():
    # defaults: v_e = 0.4 m/s over T = 5 s, r_infl = 0.3 m, r_max = 0.5 m (scoring cut-off);
    # every trajectory ends 2.0 m ahead. Unknown at 2.4 m is 0.4 m from that end, inside
    # (r_infl, r_max): its obstacle cost is > 0. Free space (at range_max 4 m) costs nothing.
    free = plan(planner(nan_means="free"), all_nan(), GOAL)
    unknown = plan(planner(nan_means="unknown", unknown_range=2.4), all_nan(), GOAL)
    assert unknown.status == dg.Status.OK, unknown.reason
    assert unknown.command.linear_velocity[0] > 0.09  # from rest: 1 m/s^2 over the 0.1 s cycle
    assert min(c.obstacle for c in free.costs) == 0.0
    assert min(c.obstacle for c in unknown.costs) > 0.0


def test_unknown_range_shorter_than_a_plan_is_a_config_error():
    c = cfg.apply(dg.PlannerConfig(), {"perception.scan.nan_means": "unknown"})
    with pytest.raises(dg.InvalidConfig, match=r"^perception.scan.unknown_range must be >= robot.max_linear_velocity "
                       r"\* horizon.horizon \+ robot.radius \* robot.inflation_ratio = 2.3 m when scan.nan_means is "
                       r"unknown \(got 2.2\)$"):
        cfg.apply(c, {"perception.scan.unknown_range": 2.2})


@pytest.mark.parametrize("meaning, status", [("obstacle", dg.Status.NO_SAFE_TRAJECTORY),
                                             ("free", dg.Status.OK), ("unknown", dg.Status.OK)])
def test_planner_wall_with_nan_patch(meaning, status):
    goal = (2.5, 0.0)  # in front of the wall at 3 m
    out = plan(planner(nan_means=meaning), wall_with_nan_patch(), goal)
    assert out.status == status, out.reason
    if status == dg.Status.OK:
        assert out.command.linear_velocity[0] > 0.09  # from rest: 1 m/s^2 over the measured 0.1 s cycle


def test_a_ring_of_almost_range_max_readings_has_no_gap_without_a_margin_and_is_open_with_one():
    ring = dg.LaserScan(-math.pi, 2 * math.pi / 360, 0.05, 5.0, [5.0 - 1e-4] * 360)
    assert dg.detect_gaps(dg.PolarScan(ring)) == []  # a closed wall all round at 5 m
    gaps = dg.detect_gaps(dg.PolarScan(ring, scan_config(no_return_margin=0.01)))
    assert len(gaps) == 1 and gaps[0].kind == dg.GapKind.SWEPT  # nothing in range anywhere
