"""run_agent.py: the default match, JSON output, and one-line errors with exit status 2."""
from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


def run(*args, timeout=120):
    return subprocess.run([sys.executable, "run_agent.py", *args], cwd=ROOT, capture_output=True,
                          text=True, timeout=timeout)


def test_short_match_writes_its_summary(tmp_path):
    out = tmp_path / "match.json"
    result = run("--duration", "1", "--team-size", "2", "--seed", "3", "--json", str(out))
    assert result.returncode == 0, result.stderr
    assert "final score 0-0" in result.stdout
    summary = json.loads(out.read_text())["summary"]
    for key in ("duration_s", "rtf", "falls", "score", "max_torso_tilt_deg", "errors", "goals",
                "passes_attempted", "passes_completed", "shots", "kickers", "memory"):
        assert key in summary
    assert summary["game_time_s"] == pytest.approx(1.0)  # the clock waits in BeforeKickOff
    assert summary["falls"] == 0 and summary["team_size"] == 2


def test_match_records_a_gif(tmp_path):
    video = tmp_path / "m.gif"
    result = run("match", "--duration", "0.4", "--team-size", "1", "--record", str(video))
    assert result.returncode == 0, result.stderr
    assert video.stat().st_size > 1000


@pytest.mark.parametrize("args, message", [
    (("--team-size", "abc"), "--team-size: expected a whole number, got 'abc'"),
    (("match", "--field", "moon"), "unknown field preset 'moon'"),
    (("match", "--duration", "nan"), "--duration: expected a positive finite number"),
    (("match", "--record", "out.avi", "--duration", "1"), "--record: expected a .mp4 or .gif"),
    (("bench", "nothing"), "invalid choice: 'nothing'"),
    (("kick", "--ball", "0.2,0", "--direction", "left"), "--direction: expected 1"),
    (("kick", "--kicker", "keyframe", "--ball", "0.2,0", "--direction", "0", "--distance", "1"),
     "--distance: the keyframe kick has one power"),
    (("bench", "compare-kicks", "--directions", "0,x"), "--directions: expected"),
    (("bench", "pass", "--kickers", "laser"), "--kickers: expected omni, keyframe or both"),
    (("match", "--opponent", "robot"), "invalid choice: 'robot'"),
    (("match", "--params", "nofile.yaml", "--duration", "1"), "nofile.yaml: no such config file"),
    (("bench", "optimize-throughput", "--executor", "spark"), "invalid choice: 'spark'"),
])
def test_bad_input_is_one_line_and_exit_2(args, message):
    result = run(*args)
    assert result.returncode == 2
    assert message in result.stderr
    assert len(result.stderr.strip().splitlines()) == 1, result.stderr
    assert "Traceback" not in result.stderr


def test_a_list_of_numbers_that_starts_negative_is_a_value():
    """`--target -100,-55,-100` (the paper's Table 2) and `--ball-velocity -0.15,0` are values,
    not unknown options; a word still is not."""
    from run_agent import build_parser

    parser = build_parser()
    args = parser.parse_args(["ik", "--leg", "right", "--target", "-100,-55,-100"])
    assert args.target == "-100,-55,-100"
    args = parser.parse_args(["kick", "--ball", "-.05,0.2", "--direction", "-90",
                              "--ball-velocity", "-0.15,0"])
    assert (args.ball, args.direction, args.ball_velocity) == ("-.05,0.2", "-90", "-0.15,0")
    result = run("kick", "--ball", "0.2,0", "--direction", "-x")
    assert result.returncode == 2 and "--direction" in result.stderr


def test_mistyped_config_key_is_named(tmp_path):
    config = tmp_path / "match.yaml"
    text = (ROOT / "configs" / "match.yaml").read_text().replace("team_size:", "team_sise:")
    config.write_text(text)
    result = run("match", "--match-config", str(config), "--duration", "1")
    assert result.returncode == 2
    assert result.stderr.strip() == (f"run_agent.py: error: {config}: key 'team_sise': unknown key "
                                     "(and 1 more problem)")
