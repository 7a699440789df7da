"""`bench compare-kicks`: the omnidirectional kick against the keyframe kick, on the same trials.

The robot stands with the ball 0.20 m ahead between its feet (configs/kick_bench.yaml
`compare`); for each target direction both kickers kick in the same trials (same ball jitter,
same seeds for the sensor noise). The omnidirectional kick kicks from where it stands, or walks
a little first where it cannot (`behaviors/kick/reposition.py`; beyond 90 degrees that walk
also turns the robot); the keyframe kick walks around the ball to its ideal alignment
(`behaviors/ball_approach.py`) and kicks straight. Per kicker and direction: the time from the
decision to the first contact and to the ball's rest, the direction error, the distance, falls
and the success rate (rest point within `success_within_deg` of the target).

First, `straight_trials` kicks of each kicker straight ahead from its ideal place (the omni
kick at the nominal position with its default power, the keyframe kick aligned): the baseline
must be good at what it does.
"""
from __future__ import annotations

import argparse
import math
from dataclasses import asdict
from pathlib import Path

import numpy as np

from agent.agent import KEYFRAME_KICK_CONFIG
from behaviors.ball_approach import aim_rad, ball_spot
from configs import load
from configs.bench_schema import KickBenchSpec
from configs.keyframe_schema import KeyframeKickSpec
from sim.benchmarks.kick import BENCH_CONFIG, jittered, trial_seed
from sim.commands.common import add_common, positive_int, write_json
from sim.kick_trial import KickTrial, count_timed_out, run_trial_job, warn_timed_out
from sim.parallel import run_many

KICKERS = ("omni", "keyframe")


def add_parser(subparsers) -> argparse.ArgumentParser:
    parser = subparsers.add_parser("compare-kicks", help="omnidirectional vs keyframe kick",
                                   description=__doc__)
    parser.add_argument("--trials", type=positive_int, help="trials per kicker and direction")
    parser.add_argument("--straight-trials", type=int, help="straight kicks per kicker "
                                                            "(0: none)")
    parser.add_argument("--directions", metavar="DEG,DEG,...",
                        help="target directions (default: the bench config's)")
    parser.add_argument("--workers", type=positive_int, default=2, help="parallel simulations")
    parser.add_argument("--bench-config", type=Path, default=BENCH_CONFIG, metavar="FILE")
    add_common(parser, gui=False, plot=True)
    return parser


def _trial(kicker: str, xy, direction: float, seed: int, bench_config: Path) -> dict:
    return asdict(KickTrial(ball_xy=tuple(float(v) for v in xy), direction_deg=float(direction),
                            seed=seed, kicker=kicker, bench_config=str(bench_config)))


def comparison_jobs(spec: KickBenchSpec, seed: int, trials: int, directions: list[float],
                    bench_config: Path) -> list[dict]:
    """Both kickers on the same trials: trial k of direction d has one seed and ball start."""
    c = spec.compare
    jobs = []
    for d, direction in enumerate(directions):
        for k in range(trials):
            s = trial_seed(seed, 100, d, k)
            xy = jittered(c.ball_m, c.ball_jitter_m, s)
            for kicker in KICKERS:
                jobs.append({"part": "compare", "trial": _trial(kicker, xy, direction, s,
                                                                bench_config)})
    return jobs


def straight_jobs(spec: KickBenchSpec, keyframe: KeyframeKickSpec, seed: int, trials: int,
                  bench_config: Path) -> list[dict]:
    """Each kicker straight from its ideal place: the omni kick forward from the nominal
    position (default power), the keyframe kick aligned (ball at its spot, facing the aim)."""
    places = {"omni": (spec.positions[spec.nominal_position], 0.0),
              "keyframe": (ball_spot(keyframe.alignment, "right"),
                           -math.degrees(aim_rad(keyframe.alignment, "right")))}
    jobs = []
    for k in range(trials):
        s = trial_seed(seed, 200, k)
        for kicker, (xy, direction) in places.items():
            jobs.append({"part": "straight", "trial": _trial(
                kicker, jittered(xy, spec.ball_jitter_m, s), direction, s, bench_config)})
    return jobs


def run_job(job: dict) -> dict:
    result = run_trial_job(job["trial"])
    result["part"] = job["part"]
    return result


def _mean(values) -> float | None:
    values = [v for v in values if v is not None]
    return round(float(np.mean(values)), 3) if values else None


def group_summary(results: list[dict], success_within_deg: float, min_distance: float) -> dict:
    """Figures of one kicker over trials of one direction (or all)."""
    moved = [r for r in results if r["distance_m"] >= min_distance and r["error_deg"] is not None]
    success = [r for r in moved if abs(r["error_deg"]) <= success_within_deg]
    return {
        "trials": len(results),
        "kicked": sum(r["kicked"] for r in results),
        "mean_contact_time_s": _mean(r["contact_time_s"] for r in results),
        "mean_rest_time_s": _mean(r["rest_time_s"] for r in results),
        "mean_abs_error_deg": _mean(abs(r["error_deg"]) for r in moved),
        "mean_distance_m": _mean(r["distance_m"] for r in moved),
        "falls": sum(r["fell"] for r in results),
        "success_rate": round(len(success) / len(results), 3) if results else None,
        "reasons": sorted({r["reason"][:100] for r in results if r["reason"]}),
    }


def summarise(results: list[dict], spec: KickBenchSpec, directions: list[float]) -> dict:
    c, t = spec.compare, spec.trial
    compare = [r for r in results if r["part"] == "compare"]
    by_direction = {kicker: {f"{d:g}": group_summary(
        [r for r in compare if r["kicker"] == kicker and r["direction_deg"] == d],
        c.success_within_deg, t.min_kick_distance_m) for d in directions} for kicker in KICKERS}
    summary = {kicker: group_summary([r for r in compare if r["kicker"] == kicker],
                                     c.success_within_deg, t.min_kick_distance_m)
               for kicker in KICKERS}
    ratios = {}
    for d in directions:
        omni, keyframe = (by_direction[k][f"{d:g}"]["mean_contact_time_s"] for k in KICKERS)
        ratios[f"{d:g}"] = round(keyframe / omni, 2) if omni and keyframe else None
    summary["time_ratio_by_direction"] = ratios
    summary["claim"] = _claim(by_direction, ratios, c, directions)
    straight = [r for r in results if r["part"] == "straight"]
    if straight:
        summary["straight"] = {kicker: group_summary(
            [r for r in straight if r["kicker"] == kicker], c.success_within_deg,
            t.min_kick_distance_m) for kicker in KICKERS}
    return {"summary": summary, "by_direction": by_direction}


def _claim(by_direction: dict, ratios: dict, c, directions: list[float]) -> dict:
    """The issue's expectation, checked: for |direction| >= claim_from_deg the omni kick reaches
    the ball claim_speedup times sooner, with no worse success rate; no falls for either."""
    wide = [f"{d:g}" for d in directions if abs(d) >= c.claim_from_deg]
    sooner = [k for k in wide if ratios[k] is not None and ratios[k] >= c.claim_speedup]
    as_good = [k for k in wide if by_direction["omni"][k]["success_rate"]
               >= by_direction["keyframe"][k]["success_rate"]]
    return {"directions": wide, "speedup_reached": sooner, "success_no_worse": as_good,
            "falls": {k: sum(g["falls"] for g in by_direction[k].values()) for k in KICKERS}}


def print_table(out: dict, directions: list[float]) -> None:
    by = out["by_direction"]
    print("direction | kicker   | contact s | rest s | |error| deg | distance m | success | falls | kicked")
    for d in directions:
        key = f"{d:g}"
        for kicker in KICKERS:
            g = by[kicker][key]
            print(f"{key:>9} | {kicker:8} | {_fmt(g['mean_contact_time_s'])} | "
                  f"{_fmt(g['mean_rest_time_s'], 6)} | {_fmt(g['mean_abs_error_deg'], 11)} | "
                  f"{_fmt(g['mean_distance_m'], 10)} | {g['success_rate']:7.2f} | {g['falls']:5d} | "
                  f"{g['kicked']}/{g['trials']}")
        ratio = out["summary"]["time_ratio_by_direction"][key]
        print(f"{'':>9}   keyframe / omni time to contact: {ratio if ratio is not None else '-'}")
    s = out["summary"]
    for kicker in KICKERS:
        g = s[kicker]
        print(f"{kicker}: contact {g['mean_contact_time_s']} s, |error| {g['mean_abs_error_deg']} deg, "
              f"success {g['success_rate']}, falls {g['falls']}")
    claim = s["claim"]
    print(f"|direction| >= {claim['directions']}: {len(claim['speedup_reached'])} of "
          f"{len(claim['directions'])} at least the claimed speed-up "
          f"({', '.join(claim['speedup_reached']) or 'none'}); success no worse in "
          f"{len(claim['success_no_worse'])}; falls {claim['falls']}")
    if "straight" in s:
        for kicker, g in s["straight"].items():
            print(f"straight from its ideal place, {kicker}: |error| {g['mean_abs_error_deg']} deg, "
                  f"distance {g['mean_distance_m']} m, falls {g['falls']}, kicked "
                  f"{g['kicked']}/{g['trials']}")


def _fmt(value, width: int = 9) -> str:
    return f"{value:{width}.2f}" if value is not None else f"{'-':>{width}}"


def plot(out: dict, results: list[dict], directions: list[float], path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (times, rests) = plt.subplots(1, 2, figsize=(13, 5))
    x = np.arange(len(directions))
    for i, kicker in enumerate(KICKERS):
        values = [out["by_direction"][kicker][f"{d:g}"]["mean_contact_time_s"] or 0.0
                  for d in directions]
        times.bar(x + (i - 0.5) * 0.4, values, 0.4, label=kicker)
    times.set_xticks(x, [f"{d:g}" for d in directions])
    times.set_xlabel("target direction (deg)")
    times.set_ylabel("decision to ball contact (s)")
    times.set_title("time to reach the ball")
    times.legend()
    for kicker, marker in zip(KICKERS, ("o", "x")):
        rest = np.array([np.subtract(r["ball_rest_m"], r["ball_start_m"]) for r in results
                         if r["part"] == "compare" and r["kicker"] == kicker]).reshape(-1, 2)
        rests.scatter(rest[:, 1], rest[:, 0], s=14, marker=marker, label=kicker)
    for d in directions:
        a = math.radians(d)
        rests.plot([0, 3 * math.sin(a)], [0, 3 * math.cos(a)], lw=0.5, color="grey")
    rests.set_title("ball rest points (robot start frame)")
    rests.set_xlabel("y (m, left)")
    rests.set_ylabel("x (m, forward)")
    rests.invert_xaxis()
    rests.set_aspect("equal")
    rests.legend()
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    print(f"wrote {path}")


def run(args: argparse.Namespace) -> int:
    from sim.commands import CommandError, parse_floats

    spec = load(KickBenchSpec, args.bench_config)
    keyframe = load(KeyframeKickSpec, KEYFRAME_KICK_CONFIG)
    directions = (parse_floats(args.directions, "--directions", tuple(range(1, 37))) if args.directions
                  else list(spec.compare.directions_deg))
    trials = args.trials or spec.compare.trials
    straight = spec.compare.straight_trials if args.straight_trials is None else args.straight_trials
    if straight < 0:
        raise CommandError(f"--straight-trials: expected 0 or more, got {straight}")
    jobs = (straight_jobs(spec, keyframe, args.seed, straight, args.bench_config)
            + comparison_jobs(spec, args.seed, trials, directions, args.bench_config))
    results = run_many(run_job, jobs, args.workers, progress="kicks")
    warn_timed_out(count_timed_out(results))
    out = summarise(results, spec, directions)
    print_table(out, directions)
    if args.plot:
        plot(out, results, directions, args.plot)
    write_json(args.json, {"benchmark": "compare-kicks", "seed": args.seed,
                           "trials_per_direction": trials, **out, "trials": results})
    return 0
