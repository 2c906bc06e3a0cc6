"""Mirror of test/cpp/test_scan.cpp through the bindings: scan geometry and the rules for
special ranges (REP 117)."""

import math

import dynamic_gap as dg
import numpy as np
import pytest

INF, NAN = math.inf, math.nan


def make(ranges, angle_min=-1.0, inc=0.1):
    return dg.LaserScan(angle_min=angle_min, angle_increment=inc, range_min=0.1, range_max=5.0,
                        ranges=list(ranges))


def test_geometry_from_message_fields():
    s = dg.PolarScan(make([1.0, 2.0, 3.0], -1.0, 0.25))
    assert len(s) == 3
    assert s.bearing(0) == pytest.approx(-1.0)
    assert s.bearing(2) == pytest.approx(-0.5)
    np.testing.assert_allclose(s.point(1), [2.0 * math.cos(-0.75), 2.0 * math.sin(-0.75)])
    np.testing.assert_allclose(s.bearings, [-1.0, -0.75, -0.5])
    assert not s.full_circle


@pytest.mark.parametrize(
    "n, angle_min, inc, full",
    [
        (360, -math.pi, 2 * math.pi / 360, True),
        (1081, -2.356, 4.712 / 1080, False),  # a 270 degree Hokuyo
        (361, -math.pi, 2 * math.pi / 360, True),  # last beam repeats the first
    ],
)
def test_full_circle_from_beam_count_and_increment(n, angle_min, inc, full):
    assert dg.PolarScan(make([1.0] * n, angle_min, inc)).full_circle is full


def test_bearings_wrap_into_minus_pi_pi():
    s = dg.PolarScan(make([1, 1, 1, 1], 3.0, 0.1))
    assert s.bearing(2) == pytest.approx(3.2 - 2 * math.pi)


def test_rules_for_special_ranges():
    s = dg.PolarScan(make([INF, 7.0, 5.0, -INF, 2.0]))
    kinds = [s.kind(i) for i in range(5)]
    assert kinds == [dg.BeamKind.NO_RETURN] * 3 + [dg.BeamKind.TOO_CLOSE, dg.BeamKind.HIT]
    np.testing.assert_allclose(s.ranges, [5.0, 5.0, 5.0, 0.1, 2.0])


def test_short_invalid_run_takes_nearer_neighbour():
    s = dg.PolarScan(make([3.0, NAN, 0.05, 2.0]))  # NaN and below range_min are invalid
    assert [s.kind(i) for i in (1, 2)] == [dg.BeamKind.FILLED] * 2
    np.testing.assert_allclose(s.ranges, [3.0, 2.0, 2.0, 2.0])


def test_invalid_between_free_beams_stays_free():
    s = dg.PolarScan(make([INF, NAN, INF, 1.0]))
    assert s.kind(1) == dg.BeamKind.NO_RETURN and s.is_free(1)


def test_long_invalid_run_is_blocked_at_range_min():
    c = dg.ScanConfig()
    c.max_fill_beams = 2
    s = dg.PolarScan(make([3.0, NAN, NAN, NAN, 3.0]), c)
    assert [s.kind(i) for i in (1, 2, 3)] == [dg.BeamKind.BLOCKED] * 3
    np.testing.assert_allclose(s.ranges[1:4], 0.1)


def test_invalid_run_across_the_seam_of_a_full_scan():
    r = [2.0] * 8
    r[7] = r[0] = NAN
    r[1] = 1.5
    s = dg.PolarScan(make(r, -math.pi, 2 * math.pi / 8))
    assert s.kind(0) == s.kind(7) == dg.BeamKind.FILLED
    assert s.range(0) == s.range(7) == 1.5  # min(beam 6 = 2.0, beam 1 = 1.5)


def test_all_nan_is_blocked_everywhere():
    s = dg.PolarScan(make([NAN] * 10))
    assert s.count(dg.BeamKind.BLOCKED) == 10


def test_beam_at_bearing():
    s = dg.PolarScan(make([1, 1, 1, 1], -1.0, 0.1))
    assert s.beam_at(-0.79) == 2
    assert s.beam_at(0.5) == -1
    f = dg.PolarScan(make([1.0] * 8, -math.pi, 2 * math.pi / 8))
    assert f.beam_at(math.pi - 0.01) == 0


@pytest.mark.parametrize(
    "kwargs, field",
    [
        (dict(ranges=[]), "scan.ranges.size()"),
        (dict(angle_increment=0.0), "scan.angle_increment"),
        (dict(angle_increment=NAN), "scan.angle_increment"),
        (dict(angle_min=INF), "scan.angle_min"),
        (dict(range_max=0.05), "scan.range_max"),
        (dict(range_min=-1.0), "scan.range_min"),
        (dict(ranges=[1.0] * 100, angle_increment=0.1), "field of view"),
    ],
)
def test_malformed_geometry_names_the_field(kwargs, field):
    args = dict(angle_min=-1.0, angle_increment=0.1, range_min=0.1, range_max=5.0, ranges=[1.0, 1.0])
    args.update(kwargs)
    with pytest.raises(dg.InvalidInput, match=field.replace("(", r"\(").replace(")", r"\)")):
        dg.PolarScan(dg.LaserScan(**args))


def test_invalid_config_names_the_field():
    c = dg.ScanConfig()
    c.max_fill_beams = -1
    with pytest.raises(dg.InvalidConfig, match=r"^scan.max_fill_beams must be >= 0 \(got -1\)$"):
        c.validate()
    assert issubclass(dg.InvalidConfig, ValueError) and issubclass(dg.InvalidInput, ValueError)


def test_status_names():
    assert dg.status_name(dg.Status.OK) == "ok"
    assert dg.status_name(dg.Status.INVALID_TIME) == "invalid_time"
