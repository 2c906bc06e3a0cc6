"""Gap propagation through the bindings: mirrors test/cpp/test_propagation.cpp."""

import math

import dynamic_gap as dg
import numpy as np
import pytest


def pt(p, v=(0.0, 0.0), track=-1, ungap=-1):
    q = dg.GapPoint()
    q.position = np.asarray(p, float)
    q.range = float(np.linalg.norm(q.position))
    q.bearing = math.atan2(q.position[1], q.position[0])
    q.velocity = np.asarray(v, float)
    q.track_id = track
    q.ungap_id = ungap
    return q


def polar(r, b):
    return (r * math.cos(b), r * math.sin(b))


def gap(right, left):
    g = dg.Gap()
    g.kind = dg.GapKind.SWEPT
    g.right, g.left = right, left
    return g


def fine(horizon=5.0):
    c = dg.PropagationConfig()
    c.horizon = horizon
    c.event_tolerance = 1e-7
    return c


def crossing_pair():
    return [gap(pt(polar(2, -0.3), (0, 0.5), 10), pt(polar(2, 0.3), (0, -0.5), 11))]


def passing_agents():
    v1, v2 = (0.0, 0.5), (0.0, -0.75)
    return [gap(pt(polar(4, -1.5), track=0), pt((2, -1.2), v1, 1, 0)),
            gap(pt((2, -0.8), v1, 2, 0), pt((3, 1.3), v2, 3, 1)),
            gap(pt((3, 1.7), v2, 4, 1), pt(polar(4, 1.5), track=5))]


def summary(tube):
    return [(round(s.start, 5), round(s.lifespan, 5), s.available,
             s.gap.right.track_id, s.gap.left.track_id) for s in tube.segments]


def test_config_validation_names_field():
    dg.PropagationConfig().validate()
    c = dg.PropagationConfig()
    c.horizon = -1.0
    with pytest.raises(dg.InvalidConfig, match=r"propagation.horizon must be finite and > 0 \(got -1\)"):
        c.validate()
    c = dg.PropagationConfig()
    c.step = 0.0
    with pytest.raises(dg.InvalidConfig, match="propagation.step"):
        dg.propagate_gaps(crossing_pair(), False, c)


def test_point_moves_with_gap_only_velocity():
    q = dg.propagate_point(pt((1, 0), (0, 1), 7, 3), 1.0)
    assert np.allclose(q.position, [1, 1]) and q.range == pytest.approx(math.sqrt(2))
    assert q.bearing == pytest.approx(math.pi / 4)
    assert np.allclose(q.velocity, [0, 1]) and q.track_id == 7 and q.ungap_id == 3


@pytest.mark.parametrize("full", [False, True])
def test_crossing_points_close_the_gap(full):
    tc = 4 * math.sin(0.3)  # y_r(t) = -2 sin 0.3 + 0.5 t = 0
    (tube,) = dg.propagate_gaps(crossing_pair(), full, fine())
    assert len(tube) == 2
    assert tube.segments[0].lifespan == pytest.approx(tc, abs=1e-6)
    closed = tube.segments[1]
    assert not closed.available and closed.start == pytest.approx(tc, abs=1e-6)
    assert closed.end == pytest.approx(5.0)
    # velocities are kept, not zeroed
    assert np.allclose(closed.gap.right.velocity, [0, 0.5])
    assert np.allclose(closed.gap.left.velocity, [0, -0.5])


def test_algorithm_two_alone_on_a_full_circle():
    (e,) = dg.extract_propagated_gaps(crossing_pair(), 2.0, True)
    assert e.available and (e.right, e.left) == (0, 1)
    (e,) = dg.extract_propagated_gaps(crossing_pair(), 2.0, False)
    assert not e.available


def test_passing_agents_close_change_and_reopen():
    tubes = dg.propagate_gaps(passing_agents(), False, fine())
    r = lambda x: round(x, 5)  # noqa: E731
    assert summary(tubes[1]) == [
        (0.0, r(5 / 3), True, 2, 3),
        (r(5 / 3), r(6.2 / 3 - 5 / 3), False, 2, 3),
        (r(6.2 / 3), r(7 / 3 - 6.2 / 3), False, 4, 1),
        (r(7 / 3), r(5 - 7 / 3), True, 4, 1),
    ]
    assert summary(tubes[0])[1][3:] == (0, 3)
    assert summary(tubes[2])[1][3:] == (2, 5)


def test_earlier_version_truncates():
    c = fine()
    c.truncate_at_first_change = True
    tubes = dg.propagate_gaps(passing_agents(), False, c)
    assert all(t.truncated and len(t) == 1 for t in tubes)
    assert tubes[1].segments[0].lifespan == pytest.approx(5 / 3, abs=1e-6)
    assert tubes[1].horizon == pytest.approx(5 / 3, abs=1e-6)


def test_third_agent_interrupts():
    v = (0.0, 0.5)
    gaps = [gap(pt(polar(4, -1.4), track=0), pt(polar(2, -1.1), v, 1, 0)),
            gap(pt(polar(2, -0.9), v, 2, 0), pt(polar(4, -0.6), track=3)),
            gap(pt(polar(4, -0.4), track=4), pt(polar(4, 0.4), track=5)),
            gap(pt(polar(4, 0.6), track=6), pt(polar(4, 1.4), track=7))]

    def reach(b):
        return (2 * math.sin(0.9) + 2 * math.cos(0.9) * math.tan(b)) / 0.5

    tubes = dg.propagate_gaps(gaps, False, fine(2.2))
    a = tubes[2]
    assert len(a) == 2
    assert a.segments[1].start == pytest.approx(reach(-0.4), abs=1e-6)
    assert a.segments[1].available and a.segments[1].gap.right.track_id == 2
    y = tubes[1]
    assert [s.available for s in y.segments] == [True, False, False]
    assert y.segments[1].start == pytest.approx(reach(-0.6), abs=1e-6)


def test_seeded_random_static_gaps_are_unchanged():
    rng = np.random.default_rng(7)
    for trial in range(50):
        n = 1 + trial % 4
        b = np.sort(rng.uniform(-math.pi + 0.01, math.pi - 0.01, 2 * n))
        gaps = [gap(pt(polar(rng.uniform(1, 5), b[2 * i]), track=2 * i),
                    pt(polar(rng.uniform(1, 5), b[2 * i + 1]), track=2 * i + 1)) for i in range(n)]
        for full in (False, True):
            tubes = dg.propagate_gaps(gaps, full)
            assert [t.source for t in tubes] == list(range(n))
            for t, g in zip(tubes, gaps):
                assert len(t) == 1 and t.segments[0].lifespan == pytest.approx(5.0)
                assert np.array_equal(t.segments[0].gap.right.position, g.right.position)
                assert np.array_equal(t.segments[0].gap.left.position, g.left.position)


def test_tube_types_construct():
    s = dg.TubeSegment(gap(pt((2, -1)), pt((2, 1))), 0.0, 5.0, True)
    t = dg.GapTube([s], 3)
    assert t.horizon == pytest.approx(5.0) and t.source == 3 and not t.truncated and len(t) == 1
