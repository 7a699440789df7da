"""`bench match`: seeded matches of the omnidirectional team against the keyframe team.

Match k (k = 0 .. N-1) is played with seed `--seed + k`, the measured team (configs/match.yaml
`match_bench.opponents[0]`, the omnidirectional kick) on the left in even matches and on the
right in odd ones, so that neither team always kicks off first. Everything else is the default
match (`run_agent.py match`): field, team size, formation, referee. Per match: the score, goals
for and against, passes attempted and completed by each team, shots, falls, real-time factor;
`summary` adds them up. Matches run in parallel (`--workers`), each in its own process.
"""
from __future__ import annotations

import argparse
from configs import load
from configs.schema import MatchSpec
from sim.commands.common import add_common, positive_int, write_json
from sim.parallel import run_many


def add_parser(subparsers) -> argparse.ArgumentParser:
    parser = subparsers.add_parser("match", description=__doc__,
                                   help="N seeded matches: omni team vs keyframe team")
    parser.add_argument("--matches", type=positive_int, help="number of matches (default from "
                                                             "configs/match.yaml match_bench)")
    parser.add_argument("--halves", type=positive_int)
    parser.add_argument("--half-duration", type=float, metavar="S", help="game time per half")
    parser.add_argument("--team-size", type=positive_int)
    parser.add_argument("--workers", type=positive_int, default=2)
    add_common(parser, gui=False)
    return parser


def play_one(job: dict) -> dict:
    """One match; the measured team's figures first."""
    from sim.match import MatchSettings, play

    measured, other = job["kickers"]
    side = "left" if job["index"] % 2 == 0 else "right"
    opposite = "right" if side == "left" else "left"
    kickers = (measured, other) if side == "left" else (other, measured)
    summary = play(MatchSettings(field=job["field"], team_size=job["team_size"], seed=job["seed"],
                                 halves=job["halves"], half_duration_s=job["half_duration_s"],
                                 kickers=kickers, quiet=True,
                                 # the exact game, in one process (the matches run side by side)
                                 agent_processes=1, pipelined=False))["summary"]
    passes = summary["passes_by_side"]
    return {"seed": job["seed"], "measured_side": side,
            "goals_for": summary["score"][side], "goals_against": summary["score"][opposite],
            "passes_for": passes[side], "passes_against": passes[opposite],
            "shots": summary["shots"], "falls": summary["falls"], "errors": summary["errors"],
            "rtf": summary["rtf"], "game_time_s": summary["game_time_s"]}


def summarise(matches: list[dict], kickers: tuple[str, str]) -> dict:
    measured, other = kickers
    goals_for = sum(m["goals_for"] for m in matches)
    goals_against = sum(m["goals_against"] for m in matches)
    return {
        "matches": len(matches), "teams": {"measured": measured, "opponent": other},
        "goals_for": goals_for, "goals_against": goals_against,
        "wins": sum(m["goals_for"] > m["goals_against"] for m in matches),
        "draws": sum(m["goals_for"] == m["goals_against"] for m in matches),
        "losses": sum(m["goals_for"] < m["goals_against"] for m in matches),
        "passes_completed_for": sum(m["passes_for"]["completed"] for m in matches),
        "passes_attempted_for": sum(m["passes_for"]["attempted"] for m in matches),
        "passes_completed_against": sum(m["passes_against"]["completed"] for m in matches),
        "passes_attempted_against": sum(m["passes_against"]["attempted"] for m in matches),
        "falls": sum(m["falls"] for m in matches), "errors": sum(m["errors"] for m in matches),
        "mean_rtf": round(sum(m["rtf"] for m in matches) / len(matches), 3),
        "outscores": goals_for > goals_against,
    }


def run(args: argparse.Namespace) -> int:
    from sim.match import MATCH_CONFIG

    if args.half_duration is not None and args.half_duration <= 0:
        from sim.commands import CommandError

        raise CommandError(f"--half-duration: expected a positive number of seconds, got "
                           f"{args.half_duration}")
    spec = load(MatchSpec, MATCH_CONFIG)
    bench = spec.match_bench
    kickers = tuple(bench.opponents)
    jobs = [{"index": k, "seed": args.seed + k, "kickers": kickers, "field": spec.field,
             "team_size": args.team_size or spec.team_size,
             "halves": args.halves or bench.halves,
             "half_duration_s": args.half_duration or bench.half_duration_s}
            for k in range(args.matches or bench.matches)]
    matches = run_many(play_one, jobs, args.workers, progress="matches")
    measured, other = kickers
    print(f"{'seed':>4} | {measured} side | {measured:>5}-{other:<8} | passes {measured} "
          f"| passes {other} | shots | falls | rtf")
    for m in matches:
        print(f"{m['seed']:4d} | {m['measured_side']:>9} | {m['goals_for']:5d}-{m['goals_against']:<8d} "
              f"| {m['passes_for']['completed']:>3}/{m['passes_for']['attempted']:<8} "
              f"| {m['passes_against']['completed']:>3}/{m['passes_against']['attempted']:<9} "
              f"| {m['shots']:5d} | {m['falls']:5d} | {m['rtf']:.2f}")
    summary = summarise(matches, kickers)
    print(f"{measured} vs {other}: goals {summary['goals_for']}-{summary['goals_against']}, "
          f"wins/draws/losses {summary['wins']}/{summary['draws']}/{summary['losses']}, passes "
          f"completed {summary['passes_completed_for']}/{summary['passes_attempted_for']} vs "
          f"{summary['passes_completed_against']}/{summary['passes_attempted_against']}, "
          f"falls {summary['falls']}, errors {summary['errors']}")
    write_json(args.json, {"benchmark": "match", "seed": args.seed, "settings": jobs[0] | {
        "index": None, "seed": None}, "summary": summary, "matches": matches})
    return 0
