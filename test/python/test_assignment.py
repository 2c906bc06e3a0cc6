"""solve_assignment through the bindings: hand-enumerated optima, scipy's
linear_sum_assignment on seeded random matrices (square, wide, tall), errors, empties."""

import itertools

import dynamic_gap as dg
import numpy as np
import pytest
from scipy.optimize import linear_sum_assignment


def check_valid(cost, a):
    rows, cols = cost.shape
    assert len(a.row_to_col) == rows and len(a.col_to_row) == cols
    pairs = [(i, j) for i, j in enumerate(a.row_to_col) if j >= 0]
    assert len(pairs) == min(rows, cols)
    assert len({j for _, j in pairs}) == len(pairs)
    for i, j in pairs:
        assert a.col_to_row[j] == i
    assert sum(1 for i in a.col_to_row if i >= 0) == len(pairs)
    total = sum(cost[i, j] for i, j in pairs)
    assert a.total_cost == pytest.approx(total, rel=1e-12, abs=1e-12)


def test_hand_enumerated_3x3():
    cost = np.array([[4.0, 1, 3], [2, 0, 5], [3, 2, 2]])
    # Every permutation's total, written out: the optimum (1, 0, 2) = 1 + 2 + 2 = 5 is unique.
    totals = {p: sum(cost[i, p[i]] for i in range(3)) for p in itertools.permutations(range(3))}
    assert totals == {
        (0, 1, 2): 6, (0, 2, 1): 11, (1, 0, 2): 5, (1, 2, 0): 9, (2, 0, 1): 7, (2, 1, 0): 6
    }
    a = dg.solve_assignment(cost)
    check_valid(cost, a)
    assert list(a.row_to_col) == [1, 0, 2]
    assert a.total_cost == 5.0


def test_rectangular_both_orientations_by_hand():
    wide = np.array([[1.0, 2, 3], [2, 4, 6]])  # optimum (0,1) + (1,0) = 4
    a = dg.solve_assignment(wide)
    assert list(a.row_to_col) == [1, 0] and list(a.col_to_row) == [1, 0, -1]
    assert a.total_cost == 4.0
    b = dg.solve_assignment(wide.T)
    assert list(b.row_to_col) == [1, 0, -1] and list(b.col_to_row) == [1, 0]
    assert b.total_cost == 4.0


def test_matches_brute_force_small():
    rng = np.random.default_rng(5)
    for _ in range(200):
        r, c = (int(z) for z in rng.integers(1, 6, size=2))
        cost = rng.integers(0, 4, size=(r, c)).astype(float)  # many ties
        a = dg.solve_assignment(cost)
        check_valid(cost, a)
        small, big = sorted((r, c))
        m = cost if r <= c else cost.T
        best = min(
            sum(m[i, p[i]] for i in range(small))
            for p in itertools.permutations(range(big), small)
        )
        assert a.total_cost == pytest.approx(best, abs=1e-12)


@pytest.mark.parametrize("shape_kind", ["square", "wide", "tall"])
def test_matches_scipy_on_random_matrices(shape_kind):
    rng = np.random.default_rng({"square": 1, "wide": 2, "tall": 3}[shape_kind])
    for trial in range(400):  # 1,200 matrices over the three shapes
        n = int(rng.integers(1, 30))
        k = int(rng.integers(1, 30))
        shape = {"square": (n, n), "wide": (n, n + k), "tall": (n + k, n)}[shape_kind]
        kind = trial % 4
        if kind == 0:
            cost = rng.uniform(-100, 100, size=shape)
        elif kind == 1:
            cost = rng.integers(0, 5, size=shape).astype(float)  # heavy ties
        elif kind == 2:
            cost = rng.exponential(1.0, size=shape) * 10.0 ** rng.uniform(-3, 6)
        else:  # distances between random point sets, as association uses
            p = rng.uniform(-5, 5, size=(shape[0], 2))
            q = rng.uniform(-5, 5, size=(shape[1], 2))
            cost = np.linalg.norm(p[:, None, :] - q[None, :, :], axis=2)
        a = dg.solve_assignment(cost)
        check_valid(cost, a)
        ri, ci = linear_sum_assignment(cost)
        ref = cost[ri, ci].sum()
        assert a.total_cost == pytest.approx(ref, rel=1e-9, abs=1e-9), (trial, shape)


@pytest.mark.parametrize("bad", [np.nan, np.inf, -np.inf])
def test_non_finite_entry_is_named(bad):
    cost = np.ones((3, 4))
    cost[2, 1] = bad
    with pytest.raises(dg.InvalidInput, match=r"cost\(2, 1\) must be finite"):
        dg.solve_assignment(cost)
    assert issubclass(dg.InvalidInput, ValueError)


@pytest.mark.parametrize("shape", [(0, 0), (0, 3), (3, 0)])
def test_empty(shape):
    a = dg.solve_assignment(np.zeros(shape))
    assert list(a.row_to_col) == [-1] * shape[0]
    assert list(a.col_to_row) == [-1] * shape[1]
    assert a.total_cost == 0.0
