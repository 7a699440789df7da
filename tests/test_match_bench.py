"""bench match: sides swapped every other seed, each team's figures read from its own side, the
sums, a short real run; and the match summary's memory trace."""
from __future__ import annotations

import json

import pytest

import sim.match
from sim.benchmarks import match as match_bench
from sim.match import MemoryTrace
from tests.test_cli import run


def _summary(left_goals, right_goals):
    return {"summary": {"score": {"left": left_goals, "right": right_goals},
                        "passes_by_side": {"left": {"attempted": 4, "completed": 1},
                                           "right": {"attempted": 2, "completed": 2}},
                        "shots": 3, "falls": 5, "errors": 0, "rtf": 1.0, "game_time_s": 10.0}}


@pytest.mark.parametrize("index, side", [(0, "left"), (1, "right"), (2, "left")])
def test_the_measured_team_changes_sides_and_its_figures_are_its_own(monkeypatch, index, side):
    played = []
    monkeypatch.setattr(sim.match, "play", lambda settings: played.append(settings) or _summary(2, 1))
    job = {"index": index, "seed": 7 + index, "kickers": ("omni", "keyframe"), "field": "spl",
           "team_size": 3, "halves": 1, "half_duration_s": 5.0}
    result = match_bench.play_one(job)
    assert played[0].kickers == (("omni", "keyframe") if side == "left" else ("keyframe", "omni"))
    assert played[0].seed == 7 + index and played[0].quiet
    assert result["measured_side"] == side
    assert (result["goals_for"], result["goals_against"]) == ((2, 1) if side == "left" else (1, 2))
    assert result["passes_for"]["completed"] == (1 if side == "left" else 2)


def test_summary_adds_up_the_matches():
    matches = [{"goals_for": g, "goals_against": a, "passes_for": {"attempted": 3, "completed": 1},
                "passes_against": {"attempted": 2, "completed": 0}, "falls": 4, "errors": 0,
                "rtf": 1.2} for g, a in ((2, 0), (1, 1), (0, 1))]
    s = match_bench.summarise(matches, ("omni", "keyframe"))
    assert (s["goals_for"], s["goals_against"]) == (3, 2)
    assert (s["wins"], s["draws"], s["losses"]) == (1, 1, 1)
    assert s["passes_completed_for"] == 3 and s["passes_attempted_against"] == 6
    assert s["outscores"] and s["falls"] == 12 and s["mean_rtf"] == pytest.approx(1.2)


def test_memory_growth_is_counted_after_the_warm_up(monkeypatch):
    readings = iter([100.0, 180.0, 200.0, 210.0, 205.0])
    monkeypatch.setattr(sim.match, "resident_mb", lambda pid=None: next(readings))
    trace = MemoryTrace(warm_up_s=15.0, every_s=10.0)
    for step in range(0, 4100, 2):  # 41 s in 20 ms cycles: samples at 0, 10, 20, 30, 40 s
        trace.sample(step / 100)
    s = trace.summary()
    assert len(s["samples"]) == 5
    assert s["after_warm_up_mb"] == 200.0 and s["growth_after_warm_up_mb"] == 10.0
    assert s["peak_mb"] == 210.0 and s["start_mb"] == 100.0


def test_bench_match_plays_and_writes_its_summary(tmp_path):
    out = tmp_path / "bench.json"
    result = run("bench", "match", "--matches", "2", "--halves", "1", "--half-duration", "1",
                 "--team-size", "1", "--workers", "1", "--json", str(out), timeout=300)
    assert result.returncode == 0, result.stderr
    data = json.loads(out.read_text())
    assert [m["measured_side"] for m in data["matches"]] == ["left", "right"]
    for key in ("goals_for", "goals_against", "passes_completed_for", "wins", "falls", "errors"):
        assert key in data["summary"]
    assert data["summary"]["matches"] == 2 and data["summary"]["errors"] == 0


def test_bench_match_rejects_a_negative_half():
    result = run("bench", "match", "--half-duration", "-3")
    assert result.returncode == 2 and "--half-duration" in result.stderr
    assert "Traceback" not in result.stderr


def test_memory_counts_the_agent_processes_too(monkeypatch):
    monkeypatch.setattr(sim.match, "resident_mb", lambda pid=None: 50.0 if pid == 4242 else 100.0)
    trace = MemoryTrace(warm_up_s=0.0, pids=(4242,))
    trace.sample(0.0)
    assert trace.samples == [(0.0, 150.0)]


def test_resident_memory_of_a_process_by_its_id():
    import os

    assert sim.match.resident_mb(os.getpid()) == pytest.approx(sim.match.resident_mb(), rel=0.05)
