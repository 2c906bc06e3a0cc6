"""`python3 -m dynamic_gap perception` as a user runs it: a subprocess, a figure on disk."""

from __future__ import annotations

import re
import subprocess
import sys


def run_cli(*args: str, timeout: float = 120.0) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-m", "dynamic_gap", *args], capture_output=True, text=True, timeout=timeout
    )


def test_perception_prints_frames_and_saves_png(tmp_path):
    png = tmp_path / "figs" / "last.png"  # a directory that does not exist yet
    result = run_cli("perception", "--png", str(png), "--every", "25")
    assert result.returncode == 0, result.stderr
    out = result.stdout
    # 3 s at 25 Hz = frames 0..75; every 25th frame is printed.
    assert re.findall(r"^frame +(\d+)", out, re.M) == ["0", "25", "50", "75"]
    assert re.search(r"^  gap 0 (radial|swept) +R .*deg .*m #\d+ +v=\(.*\| L ", out, re.M), out
    assert "ungap gap" in out and "receding" in out
    assert "estimated vs true" in out
    errors = [float(m) for m in re.findall(r"^ +\d+ +\d+ +\(.*\) +\(.*\) +([0-9.]+) +[0-9.]+$", out, re.M)]
    assert errors, "the final table should list at least one disc"
    assert max(errors) < 0.3, f"mean velocity error per disc {errors} m/s"
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert png.stat().st_size > 20_000, "a figure, not an empty canvas"
    assert f"saved {png}" in out


def test_every_frame_option_and_no_png(tmp_path):
    result = run_cli("perception", "--duration", "0.4", "--every", "1", "--no-png", "--noise", "0")
    assert result.returncode == 0, result.stderr
    assert len(re.findall(r"^frame ", result.stdout, re.M)) == 11
    assert "saved" not in result.stdout


def test_help_lists_subcommands_and_bad_usage_fails():
    result = run_cli("--help")
    assert result.returncode == 0 and "perception" in result.stdout
    assert run_cli().returncode != 0  # a subcommand is required
    bad = run_cli("perception", "--every", "0", "--no-png")
    assert bad.returncode == 2 and "--every" in bad.stderr


def test_bench_montecarlo_writes_the_split(tmp_path):
    import json

    out = tmp_path / "mc" / "split.json"
    result = run_cli("bench", "montecarlo", "--trials", "200", "--seed", "3", "--json", str(out))
    assert result.returncode == 0, result.stderr
    split = json.loads(out.read_text())
    assert set(split) == {"trials", "passed", "infeasible", "closed", "collisions"}
    assert split["trials"] == 200
    assert split["passed"] + split["infeasible"] + split["closed"] + split["collisions"] == 200
    assert split["collisions"] == 0
    assert re.search(r"^passed +\d+ +\d+$", result.stdout, re.M)


def test_drive_reaches_the_goal_and_saves_a_figure(tmp_path):
    png = tmp_path / "drive.png"
    result = run_cli("drive", "--robot", "diffdrive", "--png", str(png))
    assert result.returncode == 0, result.stdout + result.stderr
    assert re.search(r"reached the goal in [0-9.]+ s, 0 contacts", result.stdout), result.stdout
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_params_lists_every_parameter_as_yaml():
    result = run_cli("params")
    assert result.returncode == 0, result.stderr
    assert re.search(r"^robot:\n(  .*\n)*  radius: 0\.2  # m", result.stdout, re.M)
    assert re.search(r"^    process_noise: 0\.1  # m\^2/s\^3", result.stdout, re.M)
