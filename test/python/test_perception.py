"""GapPerception through the bindings, on synthetic scenes with exact ground truth.

Tolerances come from the laser, not from the filter being lenient: a gap point is the
last beam that hits an edge, so it jumps by up to a beam spacing across the edge (and, on
a disc at grazing incidence, by several centimetres in range) as things move. A
tracked velocity therefore jitters by about 0.1-0.2 m/s around the truth even on exact
scans. The bugs these tests are there to catch are larger: a missing or mis-signed
ego-motion term is off by v_e (0.3 m/s) or omega x p (about 1 m/s at 3 m), and a filter
stuck on its prior is off by the whole object speed.
"""

from __future__ import annotations

import math

import dynamic_gap as dg
import numpy as np
import pytest
from dynamic_gap.scene import Disc, Pose, ScanGeometry, Scene, Twist, Wall

RATE = 25.0
FULL = ScanGeometry.full_circle(720)
PARTIAL = ScanGeometry.symmetric(541, math.radians(270.0))


def corner_room() -> tuple[Wall, ...]:
    """A convex room with a 1 m doorway in the middle of every side and nothing outside:
    every gap point is a wall end, a fixed world point, so its true velocity is zero
    (no occlusion edge sliding along a wall, no wall leaving the range circle)."""
    x0, x1, y0, y1, half = -2.5, 3.0, -2.2, 2.2, 0.5
    xm, ym = 0.5 * (x0 + x1), 0.5 * (y0 + y1)
    return (
        Wall((x0, y0), (xm - half, y0)), Wall((xm + half, y0), (x1, y0)),
        Wall((x1, y0), (x1, ym - half)), Wall((x1, ym + half), (x1, y1)),
        Wall((x1, y1), (xm + half, y1)), Wall((xm - half, y1), (x0, y1)),
        Wall((x0, y1), (x0, ym + half)), Wall((x0, ym - half), (x0, y0)),
    )


def run(scene: Scene, geometry: ScanGeometry, duration: float = 3.0, noise: float = 0.0, seed: int = 0, config=None):
    """Feeds every simulated frame to one GapPerception; returns [(frame, output)]."""
    perception = dg.GapPerception(config if config is not None else dg.PerceptionConfig())
    steps = []
    for frame in scene.simulate(geometry, duration, RATE, noise, seed):
        out = perception.update(dg.PerceptionInput(frame.scan, frame.ego, frame.time))
        assert out.status == dg.Status.OK, out.reason
        steps.append((frame, out))
    return steps


def points(out):
    return [p for g in out.gaps for p in (g.right, g.left)]


def on_disc(p, frame, disc: int = 0, tol: float = 0.05) -> bool:
    d = np.linalg.norm(np.asarray(p.position) - frame.disc_centers[disc])
    return abs(d - frame.disc_radii[disc]) < tol


def good_scan(n: int = 64, r: float = 2.0) -> dg.LaserScan:
    """A full circle of n beams with two 1 m openings, so there are gaps to track."""
    ranges = np.full(n, r)
    ranges[5:15] = np.inf
    ranges[40:50] = np.inf
    return dg.LaserScan(-math.pi, 2 * math.pi / n, 0.05, 5.0, ranges.tolist())


# --- static world -------------------------------------------------------------------------

ACCELERATION = 0.6  # m/s^2, forward, from rest


def accelerating(t: float) -> Twist:
    """Speeding up while turning: the ego acceleration a_e = dv/dt + omega x v the filters
    need is then large enough that a wrong or missing one shows."""
    return Twist(ACCELERATION * t, 0.0, 0.2)


STATIC_MOTIONS = {
    "forward": (Pose(), Twist(0.3, 0.0, 0.0)),
    "turn_in_place": (Pose(), Twist(0.0, 0.0, 0.5)),
    "forward_and_turn": (Pose(), Twist(0.3, 0.0, 0.3)),
    "holonomic_and_turn": (Pose(), Twist(0.2, -0.15, -0.4)),
    "accelerating_and_turn": (Pose(-1.5, 0.0, 0.0), accelerating),
}


@pytest.mark.parametrize("geometry", [FULL, PARTIAL], ids=["full", "partial"])
@pytest.mark.parametrize("start,twist", STATIC_MOTIONS.values(), ids=STATIC_MOTIONS.keys())
@pytest.mark.parametrize("noise", [0.0, 0.01], ids=["exact", "noisy"])
def test_static_world_has_zero_gap_only_velocity(geometry, start, twist, noise):
    steps = run(Scene(walls=corner_room(), start=start, twist=twist), geometry, noise=noise, seed=4)
    assert_static(steps)


def assert_static(steps) -> None:
    """Every world point's tracked gap-only velocity stays near zero after 1 s."""
    speeds, normalised = [], []
    for _, out in steps[25:]:  # after 1 s
        # The edge of a partial field of view turns with the robot: not a world point.
        for p in (p for p in points(out) if not p.fov_edge):
            v = np.asarray(p.velocity)
            speeds.append(np.linalg.norm(v))
            normalised.append(np.max(np.abs(v) / np.asarray(p.velocity_std)))
    assert len(speeds) >= 2 * 50, "the room's doorways should give gap points in every scan"
    speeds = np.asarray(speeds)
    assert speeds.mean() < 0.08, f"mean |v| {speeds.mean():.3f} m/s"
    # A percentile, not the maximum: a corner that stops being a gap point hands its track
    # to another one within tau_assoc now and then, a real but separate (association) effect.
    assert np.percentile(speeds, 98) < 0.3, f"98th percentile |v| {np.percentile(speeds, 98):.3f} m/s"
    # The filter's own uncertainty should cover its error most of the time.
    assert np.mean(np.asarray(normalised) < 3.0) > 0.95


def test_static_world_with_measured_ego_acceleration():
    """An IMU's acceleration (given in EgoMotion) is used instead of the derived one; the
    true value must give the same static world, the negated one must not."""
    scene = Scene(walls=corner_room(), start=Pose(-1.5, 0.0, 0.0), twist=accelerating)

    def run_with(sign: float):
        p, steps = dg.GapPerception(), []
        for f in scene.simulate(FULL, 3.0, RATE, 0.01, 4):
            v, w = np.asarray(f.ego.linear_velocity), f.ego.angular_velocity
            a = np.array([ACCELERATION, 0.0]) + w * np.array([-v[1], v[0]])  # dv/dt + omega x v
            out = p.update(dg.PerceptionInput(f.scan, dg.EgoMotion(v, w, sign * a), f.time))
            assert np.asarray(out.ego_acceleration) == pytest.approx(sign * a)
            steps.append((f, out))
        return steps

    assert_static(run_with(1.0))
    with pytest.raises(AssertionError):
        assert_static(run_with(-1.0))


def test_static_world_velocity_std_shrinks_and_stays_positive():
    steps = run(Scene(walls=corner_room(), twist=Twist(0.3, 0.0, 0.3)), FULL, noise=0.01)
    first = np.mean([np.asarray(p.velocity_std) for p in points(steps[1][1])])
    last = np.mean([np.asarray(p.velocity_std) for p in points(steps[-1][1])])
    assert 0.0 < last < 0.5 * first


def test_gap_point_filters_take_the_measured_range_noise_above_the_configured_floor():
    # mirrors PerceptionRangeNoise.GapPointFiltersAssumeTheMeasuredNoiseWithTheConfiguredFloor
    scene = Scene(walls=corner_room(), twist=Twist(0.3, 0.0, 0.0))
    perception = dg.GapPerception(dg.PerceptionConfig())
    assert perception.range_noise == pytest.approx(0.03)  # before any scan: the configured value
    for noise, expected, tol in ((0.05, 0.05, 0.0075), (0.01, 0.03, 0.0)):
        perception = dg.GapPerception(dg.PerceptionConfig())
        for frame in scene.simulate(FULL, 2.0, RATE, noise, 0):
            assert perception.update(dg.PerceptionInput(frame.scan, frame.ego, frame.time)).status == dg.Status.OK
        assert perception.range_noise == pytest.approx(expected, abs=tol)
        assert perception.range_noise == pytest.approx(max(0.03, perception.surface_tracker.measured_range_noise))


# --- moving disc --------------------------------------------------------------------------

DISC_CASES = {
    "crossing_robot_still": ((0.0, 0.5), Twist()),
    "approaching_robot_still": ((-0.5, 0.0), Twist()),
    "diagonal_robot_driving_and_turning": ((0.4, -0.3), Twist(0.3, 0.0, 0.2)),
    "crossing_robot_turning_in_place": ((0.0, 0.5), Twist(0.0, 0.0, -0.4)),
}


@pytest.mark.parametrize("velocity,twist", DISC_CASES.values(), ids=DISC_CASES.keys())
@pytest.mark.parametrize("noise", [0.0, 0.01], ids=["exact", "noisy"])
def test_moving_disc_edge_velocity_converges_to_truth(velocity, twist, noise):
    scene = Scene(discs=(Disc((3.0, 0.5), 0.3, velocity),), twist=twist)
    steps = run(scene, FULL, duration=3.0, noise=noise, seed=7)
    errors, estimates, truths = [], [], []
    for frame, out in steps[50:]:  # the last second
        for p in points(out):
            assert on_disc(p, frame), "only the disc is in range: every gap point is on it"
            v = np.asarray(p.velocity)
            errors.append(np.linalg.norm(v - frame.disc_velocities[0]))
            estimates.append(v)
            truths.append(frame.disc_velocities[0])
    assert len(errors) == 2 * len(steps[50:])
    initial = [np.linalg.norm(np.asarray(p.velocity) - steps[0][0].disc_velocities[0]) for p in points(steps[0][1])]
    assert min(initial) > 0.45, "the prior is a static world, so the disc starts 0.5 m/s off"
    mean_error = float(np.mean(errors))
    bias = np.linalg.norm(np.mean(estimates, axis=0) - np.mean(truths, axis=0))
    assert mean_error < 0.2, f"mean |v_est - v_true| {mean_error:.3f} m/s"
    assert bias < 0.08, f"time-averaged estimate off by {bias:.3f} m/s"


def test_moving_disc_gives_an_ungap_that_recedes_only_when_moving_away():
    # Two gaps border the disc when a wall stands behind it; the disc is the ungap.
    walls = (Wall((4.5, -3.0), (4.5, -0.2)), Wall((4.5, 1.2), (4.5, 3.0)))
    for velocity, receding in (((0.6, 0.0), True), ((-0.6, 0.0), False)):
        scene = Scene(walls=walls, discs=(Disc((2.5, 0.5), 0.3, velocity),))
        _, out = run(scene, FULL, duration=1.5)[-1]
        assert len(out.ungaps) >= 1
        assert all(u.receding == receding for u in out.ungaps)


# --- track identity -----------------------------------------------------------------------

@pytest.mark.parametrize("twist", [Twist(), Twist(0.2, 0.0, 0.3)], ids=["still", "moving"])
def test_track_ids_persist_in_a_static_scene(twist):
    steps = run(Scene(walls=corner_room(), twist=twist), FULL, duration=2.0, noise=0.01, seed=2)
    first = sorted(p.track_id for p in points(steps[0][1]))
    assert len(first) >= 4 and len(set(first)) == len(first)
    for _, out in steps[1:]:
        assert sorted(p.track_id for p in points(out)) == first


def test_long_pause_resets_tracks_and_short_one_does_not():
    config = dg.PerceptionConfig()
    config.max_scan_interval = 0.5
    p = dg.GapPerception(config)
    ego = dg.EgoMotion()
    first = p.update(dg.PerceptionInput(good_scan(), ego, 0.0))
    ids = sorted(q.track_id for q in points(first))
    short = p.update(dg.PerceptionInput(good_scan(), ego, 0.4))
    assert not short.tracks_reset and sorted(q.track_id for q in points(short)) == ids
    long = p.update(dg.PerceptionInput(good_scan(), ego, 1.0))
    assert long.status == dg.Status.OK
    assert long.tracks_reset
    assert "max_scan_interval" in long.reason and "0.6" in long.reason
    assert min(q.track_id for q in points(long)) > max(ids)
    assert p.track_count == len(points(long))


# --- mirror -------------------------------------------------------------------------------

def mirror_scene() -> Scene:
    """Asymmetric on purpose (lateral motion, turning, a disc crossing), so that a
    left/right mix-up cannot hide behind a symmetric scene."""
    walls = (
        Wall((-3.0, -2.5), (4.0, -2.2)), Wall((-3.0, 2.0), (1.0, 2.8)),
        Wall((2.2, 2.5), (4.0, 2.5)), Wall((-3.0, -2.5), (-3.0, 2.0)),
    )
    discs = (Disc((2.5, -1.0), 0.3, (-0.3, 0.4)), Disc((1.5, 1.2), 0.25, (0.2, 0.1)))
    return Scene(walls=walls, discs=discs, twist=Twist(0.3, 0.1, 0.25))


def mirrored_bearing(b: float) -> float:
    m = -b
    return m - 2 * math.pi if m >= math.pi else m  # wrap_angle's [-pi, pi)


def assert_mirrored(out, mirror) -> None:
    """Gaps of the mirrored scene are the reflections of the original's, with right and
    left swapped; velocities reflect to (vx, -vy); ungaps keep their receding flag."""
    assert len(mirror.gaps) == len(out.gaps)
    for g in out.gaps:
        matches = [h for h in mirror.gaps if abs(h.right.bearing - mirrored_bearing(g.left.bearing)) < 1e-9]
        assert len(matches) == 1, f"no mirror image of {g}"
        h = matches[0]
        assert h.kind == g.kind
        for p, q in ((g.right, h.left), (g.left, h.right)):
            assert q.range == pytest.approx(p.range, abs=1e-9)
            assert np.asarray(q.position) == pytest.approx(np.asarray(p.position) * [1, -1], abs=1e-9)
            assert np.asarray(q.velocity) == pytest.approx(np.asarray(p.velocity) * [1, -1], abs=1e-6)
    assert sorted(u.receding for u in mirror.ungaps) == sorted(u.receding for u in out.ungaps)


def mirror_geometry_is_symmetric(geometry: ScanGeometry) -> bool:
    b = np.array([mirrored_bearing(math.remainder(x, 2 * math.pi)) for x in geometry.bearings()])
    return np.allclose(np.sort(b), np.sort([math.remainder(x, 2 * math.pi) for x in geometry.bearings()]), atol=1e-9)


def test_mirror_partial_field_of_view():
    assert mirror_geometry_is_symmetric(PARTIAL)
    original = run(mirror_scene(), PARTIAL, duration=2.0)
    mirror = run(mirror_scene().mirrored(), PARTIAL, duration=2.0)
    assert any(len(out.ungaps) for _, out in original), "the scene should exercise ungaps"
    for (_, out), (_, mout) in zip(original, mirror):
        assert_mirrored(out, mout)


def test_mirror_full_circle():
    """Also across the seam at +/-pi, where detection starts its counter-clockwise order
    at an anchor beam: the result must not depend on where that anchor falls."""
    assert mirror_geometry_is_symmetric(FULL)
    geometry = ScanGeometry.full_circle(512)
    original = run(mirror_scene(), geometry, duration=2.0)
    mirror = run(mirror_scene().mirrored(), geometry, duration=2.0)
    for (_, out), (_, mout) in zip(original, mirror):
        assert_mirrored(out, mout)


# --- bad input ----------------------------------------------------------------------------

def started() -> tuple[dg.GapPerception, list[int]]:
    p = dg.GapPerception()
    out = p.update(dg.PerceptionInput(good_scan(), dg.EgoMotion(), 1.0))
    assert out.status == dg.Status.OK
    return p, sorted(q.track_id for q in points(out))


def scan_with(**fields) -> dg.LaserScan:
    s = good_scan()
    for k, v in fields.items():
        setattr(s, k, v)
    return s


NAN, INF = float("nan"), float("inf")
BAD_SCANS = {
    "empty": (scan_with(ranges=[]), "scan.ranges.size()", "got 0"),
    "one_beam": (scan_with(ranges=[1.0]), "scan.ranges.size()", "got 1"),
    "fov_over_360": (scan_with(angle_increment=0.2), "field of view", "got 12.6"),
    "zero_increment": (scan_with(angle_increment=0.0), "scan.angle_increment", "got 0"),
    "negative_increment": (scan_with(angle_increment=-0.01), "scan.angle_increment", "got -0.01"),
    "nan_increment": (scan_with(angle_increment=NAN), "scan.angle_increment", "got nan"),
    "inf_angle_min": (scan_with(angle_min=INF), "scan.angle_min", "got inf"),
    "range_max_below_min": (scan_with(range_min=2.0, range_max=1.0), "scan.range_max", "got 1"),
    "nan_range_max": (scan_with(range_max=NAN), "scan.range_max", "got nan"),
    "negative_range_min": (scan_with(range_min=-0.5), "scan.range_min", "got -0.5"),
}


@pytest.mark.parametrize("scan,field,value", BAD_SCANS.values(), ids=BAD_SCANS.keys())
def test_bad_scan_is_a_status_naming_the_field_and_nothing_changes(scan, field, value):
    p, ids = started()
    out = p.update(dg.PerceptionInput(scan, dg.EgoMotion(), 1.04))
    assert out.status == dg.Status.INVALID_SCAN
    assert field in out.reason and value in out.reason, out.reason
    assert not out.gaps
    assert_keeps_working(p, ids, 1.08)


def assert_keeps_working(p: dg.GapPerception, ids: list[int], t: float) -> None:
    """The next good scan continues the same tracks, as if the bad one never came."""
    out = p.update(dg.PerceptionInput(good_scan(), dg.EgoMotion(), t))
    assert out.status == dg.Status.OK, out.reason
    assert not out.tracks_reset
    assert sorted(q.track_id for q in points(out)) == ids


@pytest.mark.parametrize("value", [NAN, INF, -INF], ids=["nan", "inf", "-inf"])
def test_non_finite_ranges_everywhere_are_handled(value):
    p, _ = started()
    out = p.update(dg.PerceptionInput(scan_with(ranges=[value] * 64), dg.EgoMotion(), 1.04))
    assert out.status == dg.Status.OK
    if value == INF:  # nothing in range: the whole circle is one way out
        assert len(out.gaps) == 1 and out.gaps[0].kind == dg.GapKind.SWEPT
    else:  # unknown (NaN, REP 117 error) or blocked (-inf, too close): no way out
        assert out.gaps == []
    assert p.update(dg.PerceptionInput(good_scan(), dg.EgoMotion(), 1.08)).status == dg.Status.OK


def test_random_garbage_ranges_never_crash():
    rng = np.random.default_rng(11)
    p = dg.GapPerception()
    pool = np.array([NAN, INF, -INF, -1.0, 0.0, 1e-9, 1e9, 0.04, 4.99, 5.0])
    for k in range(300):
        n = int(rng.integers(2, 200))
        ranges = np.where(rng.random(n) < 0.5, rng.choice(pool, n), rng.uniform(0.0, 6.0, n))
        fov = rng.choice([2 * math.pi, rng.uniform(0.1, 2 * math.pi)])
        scan = dg.LaserScan(rng.uniform(-4, 4), fov / n, 0.05, 5.0, ranges.tolist())
        out = p.update(dg.PerceptionInput(scan, dg.EgoMotion(np.array([0.2, 0.0]), 0.1), 0.04 * k))
        assert out.status == dg.Status.OK, out.reason
        for q in points(out):
            assert np.all(np.isfinite(q.position)) and np.all(np.isfinite(q.velocity))
            assert 0.0 <= q.range <= 5.0


@pytest.mark.parametrize("t,expected", [(1.0, "got 1 after 1"), (0.5, "got 0.5 after 1"), (NAN, "got nan")],
                         ids=["zero_step", "backwards", "nan"])
def test_bad_time_is_a_status_naming_time(t, expected):
    p, ids = started()
    out = p.update(dg.PerceptionInput(good_scan(), dg.EgoMotion(), t))
    assert out.status == dg.Status.INVALID_TIME
    assert "time" in out.reason and expected in out.reason, out.reason
    assert_keeps_working(p, ids, 1.04)


BAD_EGO = {
    "nan_velocity": (dg.EgoMotion(np.array([NAN, 0.0]), 0.0), "ego.linear_velocity", "nan"),
    "inf_velocity": (dg.EgoMotion(np.array([0.0, -INF]), 0.0), "ego.linear_velocity", "-inf"),
    "nan_omega": (dg.EgoMotion(np.zeros(2), NAN), "ego.angular_velocity", "got nan"),
    "inf_acceleration": (dg.EgoMotion(np.zeros(2), 0.0, np.array([INF, 0.0])), "ego.linear_acceleration", "inf"),
}


@pytest.mark.parametrize("ego,field,value", BAD_EGO.values(), ids=BAD_EGO.keys())
def test_non_finite_odometry_is_a_status_naming_the_field(ego, field, value):
    p, ids = started()
    out = p.update(dg.PerceptionInput(good_scan(), ego, 1.04))
    assert out.status == dg.Status.INVALID_EGO_MOTION
    assert field in out.reason and value in out.reason, out.reason
    assert_keeps_working(p, ids, 1.08)


def _set(config, path: str, value) -> None:
    *parents, leaf = path.split(".")
    target = config
    for name in parents:
        target = getattr(target, name)
    setattr(target, leaf, value)


BAD_CONFIG = {
    "max_scan_interval_zero": ("max_scan_interval", 0.0, "perception.max_scan_interval", "got 0"),
    "max_scan_interval_nan": ("max_scan_interval", NAN, "perception.max_scan_interval", "got nan"),
    "max_fill_beams": ("scan.max_fill_beams", -1, "scan.max_fill_beams", "got -1"),
    "min_gap_width": ("detection.min_gap_width", -0.6, "detection.min_gap_width", "got -0.6"),
    "min_speed": ("ungap.min_speed", -0.1, "ungap.min_speed", "got -0.1"),
    "assoc_distance": ("association.max_distance", 0.0, "association.max_distance", "got 0"),
    "range_noise": ("estimation.range_noise", 0.0, "estimation.range_noise", "got 0"),
    "process_noise": ("estimation.process_noise", INF, "estimation.process_noise", "got inf"),
    "acc_filter": ("ego_acceleration.filter_time_constant", -1.0, "ego_acceleration.filter_time_constant", "got -1"),
}


@pytest.mark.parametrize("path,value,field,shown", BAD_CONFIG.values(), ids=BAD_CONFIG.keys())
def test_invalid_config_raises_naming_field_and_value(path, value, field, shown):
    config = dg.PerceptionConfig()
    _set(config, path, value)
    with pytest.raises(dg.InvalidConfig) as err:
        dg.GapPerception(config)
    assert field in str(err.value) and shown in str(err.value)
    assert isinstance(err.value, ValueError)
    with pytest.raises(dg.InvalidConfig):
        config.validate()
