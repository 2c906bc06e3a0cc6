"""Smoke run of ``bench timing --quick``: the JSON has the issue's keys and every time is
finite and positive (speed itself is measured by the full benchmark, never asserted here)."""

import json
import math

import pytest
from dynamic_gap.__main__ import main
from dynamic_gap.bench_timing import STAGES, ring_scene, summarize


def _check_block(block, beams=None):
    for key in ("scan_stage_us", "plan_cycle_us"):
        assert set(block[key]) == {"median", "p95"}
        assert 0.0 < block[key]["median"] <= block[key]["p95"] < math.inf
    assert set(block["stages"]) == set(STAGES)
    for s in STAGES:
        assert 0.0 <= block["stages"][s]["median"] <= block["stages"][s]["p95"] < math.inf
    assert block["stages"]["total"]["median"] > 0.0
    assert math.isfinite(block["gaps_mean"]) and block["gaps_mean"] > 0.0
    assert block["horizon_s"] > 0.0 and block["cycles"] >= 1
    if beams is not None:
        assert block["beams"] == beams


def test_bench_timing_quick(tmp_path):
    out = tmp_path / "timing.json"
    assert main(["bench", "timing", "--quick", "--json", str(out)]) == 0
    result = json.loads(out.read_text())
    _check_block(result, beams=512)
    assert result["scene"] == "factory_15"
    assert result["paper"]["scan_loop_us"] == 7000.0 and result["paper"]["plan_loop_us"] == 16000.0
    assert {"factory_15", "closing_reopening", "ring_3", "ring_4"} <= set(result["scenes"])
    for block in result["scenes"].values():
        _check_block(block)
    sweeps = result["sweeps"]
    assert [r["x"] for r in sweeps["beams"]] == [256, 1024]
    for r in sweeps["beams"]:
        _check_block(r, beams=r["x"])
    assert [r["x"] for r in sweeps["gaps"]] == [1, 4]
    assert [r["horizon_s"] for r in sweeps["horizon"]] == [2.0, 5.0]
    assert [r["x"] for r in sweeps["agents"]] == [0, 15]
    for rows in sweeps.values():
        for r in rows:
            _check_block(r)
    # Each notch of the ring is two gaps: the sweep controls what it claims to.
    assert 2.0 <= sweeps["gaps"][0]["gaps_mean"] <= 4.0 and 8.0 <= sweeps["gaps"][1]["gaps_mean"] <= 10.0
    for name in ("beams", "gaps", "horizon", "agents"):
        assert (tmp_path / f"timing_{name}.png").stat().st_size > 0


def test_ring_scene_has_the_notches_asked_for():
    for notches in (0, 1, 8):
        scene = ring_scene(notches)
        backs = [w for w in scene.walls
                 if abs(math.hypot(*w.start) - 3.5) < 1e-9 and abs(math.hypot(*w.end) - 3.5) < 1e-9]
        assert len(backs) == notches and len(scene.discs) == 1


def test_summarize_takes_plan_cycle_as_total_minus_perception():
    times = {s: [1.0, 2.0, 3.0] for s in STAGES}
    times["perception"] = [0.5, 0.5, 1.0]
    times["total"] = [10.0, 20.0, 30.0]
    s = summarize({"times": times, "gaps": [2, 4, 6], "beams": 512, "horizon_s": 5.0})
    assert s["plan_cycle_us"]["median"] == pytest.approx(19.5)
    assert s["scan_stage_us"]["median"] == pytest.approx(0.5)
    assert s["gaps_mean"] == pytest.approx(4.0)
    assert s["cycles"] == 3


def test_bench_timing_rejects_bad_options(tmp_path, capsys):
    assert main(["bench", "timing", "--quick", "--cycles", "0", "--json", str(tmp_path / "t.json")]) == 2
    assert "--cycles" in capsys.readouterr().err
    assert main(["bench", "timing", "--quick", "--baseline-core", str(tmp_path / "none.so"),
                 "--json", str(tmp_path / "t.json")]) == 2
    assert "--baseline-core" in capsys.readouterr().err
