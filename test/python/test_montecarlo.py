"""Experiment One (python/dynamic_gap/montecarlo.py): a small seeded batch."""

import json

import dynamic_gap as dg  # noqa: F401 - the core must import before the benchmark
from dynamic_gap import montecarlo


def test_small_batch_counts_and_no_collisions():
    res = montecarlo.run_montecarlo(300, seed=0, details=True)
    assert res["trials"] == 300
    assert sum(res[k] for k in montecarlo.OUTCOMES) == 300
    # The paper's protocol is not collision-free by construction: 7 in 10,000 trials with
    # seed 0 (see the module doc); this seeded batch has none.
    assert res["collisions"] == 0
    assert res["passed"] > res["infeasible"] > 0
    # With the planner's clearance check the result is collision-free by construction.
    safe = montecarlo.run_montecarlo(300, seed=0, safety_check=True)
    assert safe["collisions"] == 0


def test_seeded_runs_repeat():
    assert montecarlo.run_montecarlo(100, seed=5) == montecarlo.run_montecarlo(100, seed=5)


def test_main_writes_json(tmp_path, capsys):
    out = tmp_path / "mc.json"
    montecarlo.main(["--trials", "50", "--seed", "1", "--json", str(out)])
    data = json.loads(out.read_text())
    assert set(data) == {"trials", "passed", "infeasible", "closed", "collisions"}
    assert data["trials"] == 50
    assert "passed" in capsys.readouterr().out
