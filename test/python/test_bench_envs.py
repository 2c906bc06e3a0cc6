"""Smoke runs of ``bench envs`` and ``bench scenarios``: the JSON has the required keys and
its counts are consistent (the targets are measured by the full benchmark, not here)."""

import json

from dynamic_gap.__main__ import main
from dynamic_gap.metrics import OUTCOMES

REQUIRED = {"env", "agents", "planner", "robot", "trials", "success", "timeout", "failed", "failed_timeout",
            "collisions", "mean_time_to_goal", "time_in_personal_space"}


def _check(result, expected_rows, trials_per_row):
    rows = result["results"]
    assert len(rows) == expected_rows
    for r in rows:
        assert REQUIRED <= set(r)
        assert r["trials"] == trials_per_row == sum(r[k] for k in OUTCOMES)
        # collisions count trials: exactly the failed ones, each with static or agent contact
        assert r["collisions"] == r["failed"] + r["failed_timeout"] <= r["trials"]
        assert max(r["static_collisions"], r["agent_collisions"]) <= r["collisions"]
        assert r["collisions"] <= r["static_collisions"] + r["agent_collisions"]
        assert r["collision_events"] == r["static_collision_events"] + r["agent_collision_events"]
        assert r["collision_events"] >= r["collisions"]
        if r["success"]:
            assert 0.0 < r["mean_time_to_goal"] <= 10.0 + 1e-9
            assert r["time_in_personal_space"] >= 0.0
        else:
            assert r["mean_time_to_goal"] is None
    assert len(result["trials"]) == expected_rows * trials_per_row


def test_bench_envs_smoke(tmp_path):
    out = tmp_path / "envs.json"
    rc = main(["bench", "envs", "--envs", "empty", "--agents", "15", "--planners", "dgap+", "--robots", "holonomic",
               "--trials", "1", "--time-limit", "10", "--workers", "1", "--quiet", "--json", str(out)])
    assert rc == 0
    result = json.loads(out.read_text())
    _check(result, 1, 1)
    row = result["results"][0]
    assert (row["env"], row["agents"], row["planner"], row["robot"]) == ("empty", 15, "dgap+", "holonomic")
    for name in ("outcomes", "collisions", "time_to_goal", "personal_space"):
        assert (tmp_path / f"envs_{name}.png").stat().st_size > 0


def test_bench_envs_parallel_workers_match_serial(tmp_path):
    args = ["bench", "envs", "--envs", "empty", "--agents", "0", "--planners", "static-gap", "--robots", "diffdrive",
            "--trials", "2", "--time-limit", "5", "--quiet", "--no-plots"]
    assert main(args + ["--workers", "1", "--json", str(tmp_path / "a.json")]) == 0
    assert main(args + ["--workers", "2", "--json", str(tmp_path / "b.json")]) == 0
    a, b = (json.loads((tmp_path / f).read_text()) for f in ("a.json", "b.json"))
    _check(a, 1, 2)
    def simulated(result):  # everything but the planner's wall-clock time
        return [{k: v for k, v in t.items() if "planner_time" not in k} for t in result["trials"]]

    assert simulated(a) == simulated(b)  # seeded: the same trials whatever the process layout


def test_bench_scenarios_smoke(tmp_path):
    out = tmp_path / "sc.json"
    rc = main(["bench", "scenarios", "--scenarios", "corridor_receding", "--planners", "dgap+", "dgap",
               "--robots", "holonomic", "--time-limit", "10", "--workers", "1", "--quiet", "--no-plots",
               "--json", str(out)])
    assert rc == 0
    result = json.loads(out.read_text())
    _check(result, 2, 1)
    assert {r["planner"] for r in result["results"]} == {"dgap+", "dgap"}
    assert all(r["agents"] == 1 for r in result["results"])


def test_wilson_interval_hand_derived():
    from dynamic_gap.metrics import wilson_interval

    # p = 1/2, n = 4, z = 1.96: centre (0.5 + 0.4802) / 1.9604 = 0.5,
    # half 1.96 * sqrt(0.0625 + 0.0600) / 1.9604 = 0.3498
    lo, hi = wilson_interval(2, 4)
    assert abs(lo - 0.1502) < 1e-3 and abs(hi - 0.8498) < 1e-3
    # all successes out of 10: the upper end is 1, the lower end n / (n + z^2) = 0.7225
    lo, hi = wilson_interval(10, 10)
    assert hi == 1.0 and abs(lo - 10 / (10 + 1.959964**2)) < 1e-9
    assert wilson_interval(0, 0) == (0.0, 1.0)


def test_parse_seeds():
    import argparse

    import pytest

    from dynamic_gap.bench_envs import parse_seeds

    assert parse_seeds("0-4") == [0, 1, 2, 3, 4]
    assert parse_seeds("0,2,5") == [0, 2, 5]
    assert parse_seeds("3") == [3]
    assert parse_seeds("0-2,1,7") == [0, 1, 2, 7]
    for bad in ("4-0", "a", "1-", ""):
        with pytest.raises(argparse.ArgumentTypeError, match="--seeds"):
            parse_seeds(bad)


def test_bench_envs_seeds_pool_into_one_row(tmp_path):
    """--seeds 0-1 is one row of twice the trials, the trials of --seed 0 and --seed 1 together."""
    args = ["bench", "envs", "--envs", "empty", "--agents", "15", "--planners", "dgap+", "--robots", "holonomic",
            "--trials", "1", "--time-limit", "4", "--workers", "1", "--quiet", "--no-plots"]
    assert main(args + ["--seeds", "0-1", "--json", str(tmp_path / "both.json")]) == 0
    for s in (0, 1):
        assert main(args + ["--seed", str(s), "--json", str(tmp_path / f"s{s}.json")]) == 0
    both = json.loads((tmp_path / "both.json").read_text())
    single = [json.loads((tmp_path / f"s{s}.json").read_text()) for s in (0, 1)]
    _check(both, 1, 2)
    assert both["protocol"]["seeds"] == [0, 1]
    assert [t["seed"] for t in both["trials"]] == [r["trials"][0]["seed"] for r in single]
    assert len({t["seed"] for t in both["trials"]}) == 2
    lo, hi = both["results"][0]["success_ci95"]
    assert 0.0 <= lo <= both["results"][0]["success"] / 2 <= hi <= 1.0
