"""``bench sweep PARAM=v1,v2,...``: parsing, one-line errors naming the parameter and value,
and the swept value really reaching the trials (run in worker processes)."""

import json

import pytest
from dask_support import DASK_MARKS

from dynamic_gap.__main__ import main
from dynamic_gap.bench_sweep import SweepError, combinations, parse_sweep

SMALL = ["--envs", "empty", "--agents", "0", "--planners", "dgap+", "--robots", "holonomic", "--trials", "1",
         "--time-limit", "5", "--quiet"]


def test_parse_sweep_reads_values_as_yaml_and_combines_them_first_parameter_slowest():
    sweep = parse_sweep(["robot.max_linear_velocity=0.2,1", "scoring.social_weight=0,0.5", "x.flag=true"])
    assert sweep == [("robot.max_linear_velocity", [0.2, 1]), ("scoring.social_weight", [0, 0.5]),
                     ("x.flag", [True])]
    assert isinstance(sweep[0][1][1], int) and sweep[2][1][0] is True
    assert combinations(sweep[:2]) == [
        (("robot.max_linear_velocity", 0.2), ("scoring.social_weight", 0)),
        (("robot.max_linear_velocity", 0.2), ("scoring.social_weight", 0.5)),
        (("robot.max_linear_velocity", 1), ("scoring.social_weight", 0)),
        (("robot.max_linear_velocity", 1), ("scoring.social_weight", 0.5)),
    ]


@pytest.mark.parametrize("texts, message", [
    (["robot.max_linear_velocity"], "expected PARAM=v1,v2,... (got 'robot.max_linear_velocity')"),
    (["=1,2"], "expected PARAM=v1,v2,... (got '=1,2')"),
    (["a=1,,2"], "a has an empty value (got 'a=1,,2')"),
    (["a=1", "a=2"], "a is swept twice (got 'a=2')"),
    (["a=[1"], "a=[1 is not a value (got 'a=[1')"),
])
def test_malformed_sweeps_are_refused(texts, message):
    with pytest.raises(SweepError) as e:
        parse_sweep(texts)
    assert str(e.value) == f"bench sweep: {message}"


@pytest.mark.parametrize("param, expected", [
    ("robot.max_linear_veloc=0.5,1.0", "bench sweep: robot.max_linear_veloc=0.5: unknown parameter "
                                       "'robot.max_linear_veloc'"),
    ("robot.max_linear_velocity=0.5,fast", "bench sweep: robot.max_linear_velocity=fast: "
                                           "robot.max_linear_velocity must be a number (got 'fast')"),
    ("robot.max_linear_velocity=0.5,-1", "bench sweep: robot.max_linear_velocity=-1: "
                                         "robot.max_linear_velocity must be finite and > 0 (got -1)"),
    ("perception.scan.max_fill_beams=2.5", "bench sweep: perception.scan.max_fill_beams=2.5: "
                                           "perception.scan.max_fill_beams must be an integer (got 2.5)"),
    ("robot.max_linear_velocity", "bench sweep: expected PARAM=v1,v2,... (got 'robot.max_linear_velocity')"),
])
def test_a_bad_name_or_value_is_one_line_naming_it_and_exit_2(capsys, tmp_path, param, expected):
    out = tmp_path / "sweep.json"
    rc = main(["bench", "sweep", param, *SMALL, "--json", str(out)])
    err = capsys.readouterr().err
    assert rc == 2
    assert len(err.strip().splitlines()) == 1
    assert err.startswith(expected)
    assert not out.exists()  # refused before any trial


@pytest.mark.parametrize("backend", [
    ["--workers", "2"],
    pytest.param(["--backend", "dask", "--dask-workers", "2"], marks=DASK_MARKS),
])
def test_the_swept_value_reaches_the_trials_in_worker_processes(tmp_path, backend):
    """robot.max_linear_velocity caps the planner's command, so a trial at 0.2 m/s cannot
    drive farther than 0.2 m/s x its duration (5 s: 1.0 m); at 1.0 m/s in the empty hall the
    robot heads for a goal metres away and must exceed that bound. The trials run in two
    forked processes or two Dask workers (spawned, no state shared with this process): the
    value travels inside each TrialSpec."""
    out = tmp_path / "sweep.json"
    rc = main(["bench", "sweep", "robot.max_linear_velocity=0.2,1.0", *SMALL, "--trials", "2", *backend,
               "--json", str(out)])
    assert rc == 0
    result = json.loads(out.read_text())
    assert [r["overrides"] for r in result["results"]] == [{"robot.max_linear_velocity": 0.2},
                                                           {"robot.max_linear_velocity": 1.0}]
    assert all(r["trials"] == 2 for r in result["results"])
    slow = [t for t in result["trials"] if t["overrides"] == {"robot.max_linear_velocity": 0.2}]
    fast = [t for t in result["trials"] if t["overrides"] == {"robot.max_linear_velocity": 1.0}]
    assert len(slow) == len(fast) == 2
    for t in slow:
        assert 0.0 < t["path_length"] <= 0.2 * t["time"] + 1e-6
    for t in fast:
        assert t["path_length"] > 0.2 * t["time"]
    assert result["protocol"]["sweep"] == {"robot.max_linear_velocity": [0.2, 1.0]}
    assert result["protocol"]["backend"] == ("dask" if "dask" in backend else "local")
