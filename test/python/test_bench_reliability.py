"""`bench soak` and `bench faults` on a handful of short trials: they run, count what they
say, and write their JSON."""

from __future__ import annotations

import json

from dynamic_gap.__main__ import main


def test_soak_runs_trials_back_to_back_and_reports_memory_and_outcomes(tmp_path, capsys):
    out = tmp_path / "soak.json"
    assert main(["bench", "soak", "--trials", "12", "--time-limit", "1.5", "--sample-every", "4",
                 "--json", str(out), "--quiet"]) == 0
    result = json.loads(out.read_text())
    assert result["trials"] == 12 and result["crashes"] == 0
    assert sum(result["outcomes"].values()) == 12 and result["outcomes"]["error"] == 0
    assert result["cycles"] >= 12 * 15  # 1.5 s at 10 Hz, plus the first cycle
    rss = result["rss_kb"]
    assert rss["start"] > 0 and rss["end"] > 0 and rss["after_warmup"] > 0
    assert [n for n, _ in rss["samples"]] == [0, 4, 8, 12]
    text = capsys.readouterr().out
    assert "crashes 0" in text and "RSS: start" in text


def test_faults_benchmark_table_and_json(tmp_path, capsys):
    out = tmp_path / "faults.json"
    assert main(["bench", "faults", "--variants", "baseline", "dropped_scans", "popup_agent",
                 "--scenarios", "corridor_receding", "--robots", "holonomic", "--time-limit", "4",
                 "--workers", "1", "--json", str(out), "--quiet"]) == 0
    data = json.loads(out.read_text())
    rows = {r["variant"]: r for r in data["results"]}
    assert set(rows) == {"baseline", "dropped_scans", "popup_agent"}
    assert all(r["errors"] == 0 and r["trials"] == 1 for r in rows.values())
    assert rows["baseline"]["skipped_cycles"] == 0 and rows["dropped_scans"]["skipped_cycles"] > 0
    assert rows["baseline"]["success_delta"] == 0
    assert len(data["trials"]) == 3
    table = capsys.readouterr().out
    assert "popup_agent" in table and "d_succ" in table
