"""Benchmark backends (dynamic_gap.bench_backend): a Dask LocalCluster gives the local
backend's trials, in spec order; option errors are one line and exit code 2; workers that
run another dynamic_gap are refused."""

import json
import time

import pytest
from dask_support import needs_dask

from dynamic_gap import bench_backend
from dynamic_gap.__main__ import main


def _simulated(trials):
    """Trial records without the planner's wall-clock times (the one thing a rerun changes)."""
    return [{k: v for k, v in t.items() if "planner_time" not in k} for t in trials]


@needs_dask
def test_dask_local_cluster_gives_the_local_backends_trials_in_spec_order(tmp_path):
    args = ["bench", "scenarios", "--scenarios", "closing_reopening", "intersection", "--planners", "dgap+",
            "--robots", "holonomic", "--trials", "2", "--time-limit", "4", "--quiet", "--no-plots"]
    assert main(args + ["--workers", "1", "--json", str(tmp_path / "local.json")]) == 0
    assert main(args + ["--backend", "dask", "--dask-workers", "2", "--json", str(tmp_path / "dask.json")]) == 0
    local, dask = (json.loads((tmp_path / f).read_text()) for f in ("local.json", "dask.json"))
    # spec order: scenario, then seed (bench scenarios' loops), whichever trial finished first
    assert [(t["env"], t["seed"]) for t in dask["trials"]] == [
        ("closing_reopening", 0), ("closing_reopening", 1), ("intersection", 0), ("intersection", 1)]
    assert _simulated(dask["trials"]) == _simulated(local["trials"])
    assert len({t["path_length"] for t in dask["trials"]}) > 1  # distinct trials, not one repeated
    strip = ("mean_planner_time",)
    assert [{k: v for k, v in r.items() if k not in strip} for r in dask["results"]] == \
        [{k: v for k, v in r.items() if k not in strip} for r in local["results"]]
    assert dask["protocol"]["backend"] == "dask" and dask["protocol"]["dask_workers"] == 2
    assert local["protocol"]["backend"] == "local"


def _sleep_then_finish(seconds):
    time.sleep(seconds)
    return seconds, time.monotonic()


@needs_dask
def test_dask_map_returns_results_in_task_order_not_completion_order():
    durations = [1.5, 0.0, 0.8, 0.0]
    out = bench_backend.map_ordered(_sleep_then_finish, durations, bench_backend.Backend("dask", 1, None, 2))
    assert [d for d, _ in out] == durations
    finished = [t for _, t in out]
    assert finished != sorted(finished)  # the tasks did finish out of order: the order was restored


def test_local_pool_returns_results_in_task_order():
    durations = [0.6, 0.0, 0.3, 0.0]
    out = bench_backend.map_ordered(_sleep_then_finish, durations, bench_backend.Backend("local", 2))
    assert [d for d, _ in out] == durations
    assert [t for _, t in out] != sorted(t for _, t in out)


@pytest.mark.parametrize("command", [
    ["bench", "envs", "--envs", "empty", "--agents", "0", "--trials", "1"],
    ["bench", "scenarios", "--scenarios", "intersection"],
    ["bench", "faults", "--variants", "baseline", "--scenarios", "intersection"],
    ["bench", "sweep", "robot.max_linear_velocity=0.5", "--envs", "empty", "--agents", "0", "--trials", "1"],
])
@pytest.mark.parametrize("options, message", [
    (["--scheduler", "tcp://10.0.0.5:8786"], "--scheduler needs --backend dask (got --backend local)"),
    (["--dask-workers", "2"], "--dask-workers needs --backend dask (got --backend local)"),
    (["--backend", "dask", "--dask-workers", "0"], "--dask-workers must be >= 1 (got 0)"),
    (["--backend", "dask", "--scheduler", "tcp://10.0.0.5:8786", "--dask-workers", "2"],
     "--dask-workers sizes a LocalCluster; the cluster at --scheduler tcp://10.0.0.5:8786 has its own workers"),
])
def test_inconsistent_backend_options_are_one_line_and_exit_2(capsys, tmp_path, command, options, message):
    rc = main(command + options + ["--quiet", "--json", str(tmp_path / "x.json")])
    err = capsys.readouterr().err.strip()
    assert rc == 2
    assert err == message
    assert not (tmp_path / "x.json").exists()


class _FakeClient:
    """Client.run(fingerprint) of a cluster whose workers answer `answers`."""

    def __init__(self, answers):
        self.answers = answers

    def run(self, fn, on_error):
        assert fn is bench_backend.fingerprint and on_error == "return"
        return self.answers


def test_workers_with_other_sources_or_version_are_refused_another_core_is_a_warning(capsys):
    mine = bench_backend.fingerprint()
    assert set(mine) == {"version", "sources", "params", "core"} and all(mine.values())
    bench_backend.check_workers(_FakeClient({"tcp://a:1": dict(mine), "tcp://b:1": dict(mine)}))
    assert capsys.readouterr().err == ""
    for key in ("version", "sources"):
        other = {**mine, key: "0000"}
        with pytest.raises(bench_backend.BackendError, match=f"worker tcp://b:1 runs dynamic_gap {key} 0000"):
            bench_backend.check_workers(_FakeClient({"tcp://a:1": mine, "tcp://b:1": other}))
    bench_backend.check_workers(_FakeClient({"tcp://a:1": {**mine, "core": "0000"}}))
    assert "worker tcp://a:1 runs another build of dynamic_gap._core (0000" in capsys.readouterr().err
    with pytest.raises(bench_backend.BackendError, match="tcp://a:1 cannot run this dynamic_gap"):
        bench_backend.check_workers(_FakeClient({"tcp://a:1": ModuleNotFoundError("dynamic_gap.bench_backend")}))
    with pytest.raises(bench_backend.BackendError, match="no workers"):
        bench_backend.check_workers(_FakeClient({}))


def test_workers_without_this_runs_params_file_are_refused(tmp_path, monkeypatch):
    """`--params FILE` is named by an environment variable of this machine: a remote worker
    without it would run the trials with other parameters, silently. Its fingerprint differs,
    and it is refused in one line that says what to do."""
    from dynamic_gap import parameter_overrides

    monkeypatch.delenv(parameter_overrides.ENV, raising=False)
    worker = bench_backend.fingerprint()
    params = tmp_path / "planner.yaml"
    params.write_text("robot:\n  max_linear_velocity: 0.3\n")
    monkeypatch.setenv(parameter_overrides.ENV, str(params))
    mine = bench_backend.fingerprint()
    assert mine["params"] != worker["params"] and mine["sources"] == worker["sources"]
    with pytest.raises(bench_backend.BackendError, match=f"worker tcp://a:1 does not apply this run's --params"):
        bench_backend.check_workers(_FakeClient({"tcp://a:1": worker}))


def test_fingerprint_changes_with_a_source_file(tmp_path, monkeypatch):
    """The digest covers the package's files: one changed byte in a scenario changes it."""
    import shutil

    import dynamic_gap

    import dynamic_gap.scenarios

    root = tmp_path / "dynamic_gap"
    sources = bench_backend.Path(dynamic_gap.scenarios.__file__).resolve().parents[1]  # also in a devel space
    shutil.copytree(sources, root, ignore=shutil.ignore_patterns("__pycache__", "*.so"))
    monkeypatch.setattr(dynamic_gap, "__path__", [str(root)])
    before = bench_backend.fingerprint()["sources"]
    scenario = root / "scenarios" / "intersection.yaml"
    scenario.write_text(scenario.read_text() + "\n# changed\n")
    assert bench_backend.fingerprint()["sources"] != before
