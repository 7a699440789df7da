"""`bench kick`: the paper's Table 3 and Fig. 7 in the simulator, from noisy perception.

Three ball positions (configs/kick_bench.yaml) x five directions x 10 trials, kicked from a
free stance (no fixed base, no help) with the foot the kick chooses (named per cell). Each
trial moves the ball start by up to `ball_jitter_m` and has its own seed for the sensor noise. Per cell, as in the paper: the mean
and standard deviation of the rest positions, and the direction of the mean rest position.
"""
from __future__ import annotations

import argparse
import math
from collections import Counter
from dataclasses import asdict
from pathlib import Path

import numpy as np

from configs import CONFIG_DIR, load
from configs.bench_schema import KickBenchSpec
from configs.kick_schema import KickSpec
from sim.benchmarks.paper import paper_results
from sim.commands.common import add_common, positive_int, write_json
from behaviors.kick.planner import wrap
from sim.kick_trial import KickTrial, count_timed_out, run_trial_job, warn_timed_out
from sim.parallel import run_many

BENCH_CONFIG = CONFIG_DIR / "kick_bench.yaml"


def add_parser(subparsers) -> argparse.ArgumentParser:
    parser = subparsers.add_parser("kick", help="Table 3 / Fig. 7: 3 positions x 5 directions",
                                   description=__doc__)
    add_bench_options(parser)
    return parser


def add_bench_options(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--trials", type=positive_int, help="trials per cell (default 10)")
    parser.add_argument("--workers", type=positive_int, default=2, help="parallel simulations")
    parser.add_argument("--params", type=Path, metavar="FILE", help="kick parameter file")
    parser.add_argument("--bench-config", type=Path, default=BENCH_CONFIG, metavar="FILE")
    add_common(parser, gui=False, plot=True)


def trial_seed(seed: int, *indices: int) -> int:
    return int(np.random.SeedSequence([seed, *indices]).generate_state(1)[0])


def jittered(xy, jitter_m: float, seed: int) -> tuple[float, float]:
    """A trial's ball start: `xy` (m) moved by up to `jitter_m` in x and y, drawn from `seed`."""
    jitter = np.random.default_rng(seed).uniform(-1, 1, 2) * jitter_m
    return tuple(np.add(xy, jitter))


def jobs_for(spec: KickBenchSpec, seed: int, trials: int, params: Path | None,
             bench_config: Path | None = None) -> list[dict]:
    jobs = []
    for p, (name, xy) in enumerate(spec.positions.items()):
        for d, direction in enumerate(spec.directions_deg):
            for k in range(trials):
                s = trial_seed(seed, p, d, k)
                trial = KickTrial(ball_xy=jittered(xy, spec.ball_jitter_m, s), direction_deg=direction,
                                  foot=spec.foot, seed=s,
                                  params_path=None if params is None else str(params),
                                  bench_config=None if bench_config is None else str(bench_config))
                jobs.append({"position": name, "trial": asdict(trial)})
    return jobs


def run_job(job: dict) -> dict:
    result = run_trial_job(job["trial"])
    result["position"] = job["position"]
    return result


def kicked_trials(results: list[dict], min_distance: float) -> list[dict]:
    """The trials that count as kicked: the kick touched the ball and it moved at least
    `min_distance` m."""
    return [r for r in results if r["kicked"] and r["distance_m"] >= min_distance]


def cell_summary(results: list[dict], min_distance: float) -> dict:
    """The paper's per-cell figures from the trials of one position and direction (a trial
    counts as kicked when the ball moved at least `min_distance` m)."""
    direction = results[0]["direction_deg"]
    kicked = kicked_trials(results, min_distance)
    row = {"direction_deg": direction, "trials": len(results), "kicked_trials": len(kicked),
           "falls": sum(r["fell"] for r in results),
           "refusals": sorted({r["reason"] for r in results if r["reason"]}),
           "feet": dict(Counter(r["foot"] for r in kicked)),
           # kicks done only after a walk to a ball spot (behaviors/kick/reposition.py)
           "walked_trials": sum(r.get("reposition", {}).get("walks", 0) > 0 for r in kicked),
           # kicks whose robot touched the ball before the kick (a walk's step brushing it)
           "touched_before_kick_trials": sum(r.get("touches_before_kick", 0) > 0 for r in kicked)}
    if kicked:
        rest = 1000.0 * np.array([np.subtract(r["ball_rest_m"], r["ball_start_m"]) for r in kicked])
        mean = rest.mean(axis=0)
        resulting = math.degrees(math.atan2(mean[1], mean[0]))
        row.update({
            "mean_mm": np.round(mean, 1).tolist(), "std_mm": np.round(rest.std(axis=0), 1).tolist(),
            "resulting_direction_deg": round(resulting, 2),
            "error_deg": round(math.degrees(wrap(math.radians(resulting - direction))), 2),
            "mean_distance_m": round(float(np.linalg.norm(rest, axis=1).mean()) / 1000, 3),
            "mean_contact_time_s": round(float(np.mean([r["contact_time_s"] for r in kicked])), 3),
            "mean_walk_m": round(float(np.mean([r.get("reposition", {}).get("walk_m", 0.0)
                                                for r in kicked])), 3),
        })
    exits = [r["ball_exit_speed_mps"] for r in kicked if r.get("ball_exit_speed_mps") is not None]
    if exits:  # how fast the ball left the foot: the kick's share of the rest points' spread
        row["exit_speed_mps"] = [round(float(np.mean(exits)), 3), round(float(np.std(exits)), 3)]
    turns = [abs(r["support_slip_deg"]) for r in kicked if r.get("support_slip_deg") is not None]
    if turns:  # the support sole's turn on the ground, Lean to the Kick's end (sim/kick_trial.py)
        row["max_support_slip_deg"] = round(float(max(turns)), 2)
    return row


def standing_contact_times(results: list[dict]) -> list[float] | None:
    """[min, max] of contact_time_s over the kicked trials made without a walk first (s), or
    None."""
    times = [r["contact_time_s"] for r in results if r["contact_time_s"] is not None
             and r.get("reposition", {}).get("walks", 0) == 0]
    return [round(float(min(times)), 3), round(float(max(times)), 3)] if times else None


def slip_summary(results: list[dict]) -> dict:
    """The support sole's turn and slide on the ground from the Lean to the Kick's end, over
    every kick that got that far: the plan assumes the sole stays put."""
    turns = [abs(r["support_slip_deg"]) for r in results if r.get("support_slip_deg") is not None]
    slides = [r["support_slip_mm"] for r in results if r.get("support_slip_mm") is not None]
    if not turns:
        return {"mean_support_slip_deg": None, "max_support_slip_deg": None,
                "max_support_slip_mm": None}
    return {"mean_support_slip_deg": round(float(np.mean(turns)), 2),
            "max_support_slip_deg": round(float(np.max(turns)), 2),
            "max_support_slip_mm": round(float(np.max(slides)), 1)}


def summarise(results: list[dict], spec: KickBenchSpec) -> dict:
    cells = {}
    for name in spec.positions:
        for direction in spec.directions_deg:
            trials = [r for r in results if r["position"] == name and r["direction_deg"] == direction]
            cells.setdefault(name, {})[f"{direction:g}"] = cell_summary(
                trials, spec.trial.min_kick_distance_m)
    kicked = [c for row in cells.values() for c in row.values() if c["kicked_trials"] == c["trials"]]
    made = kicked_trials(results, spec.trial.min_kick_distance_m)
    errors = [abs(c["error_deg"]) for c in kicked]
    summary = {
        "cells_kicked": len(kicked), "cells_total": sum(len(r) for r in cells.values()),
        # of those, the cells whose every trial kicked from where the robot stood
        "cells_kicked_without_walk": sum(c["walked_trials"] == 0 for c in kicked),
        "mean_abs_error_deg": round(float(np.mean(errors)), 3) if errors else None,
        "max_abs_error_deg": round(float(np.max(errors)), 3) if errors else None,
        "falls": sum(c["falls"] for row in cells.values() for c in row.values()),
        "mean_distance_m": (round(float(np.mean([c["mean_distance_m"] for c in kicked])), 3)
                            if kicked else None),
        "max_std_mm": (round(float(max(max(c["std_mm"]) for c in kicked)), 1) if kicked else None),
        "max_contact_time_s": (round(float(max(c["mean_contact_time_s"] for c in kicked)), 3)
                               if kicked else None),
        # over the kicked trials, as the cells count them: the contact times of the kicks
        # made from where the robot stood (no walk first), fastest and slowest, and the
        # trials whose robot touched the ball before its kick
        "standing_contact_time_s": standing_contact_times(made),
        "trials_touched_before_kick": sum(r.get("touches_before_kick", 0) > 0 for r in made),
        # trials that ended at the bench config's timeout_s, the ball perhaps still rolling
        "trials_timed_out": count_timed_out(results),
    }
    summary.update(slip_summary(results))
    return {"summary": summary, "cells": cells}


def print_table(cells: dict) -> None:
    paper = paper_results()["table3_kick_results"]["cells"]
    print("Table 3: rest position of the ball (mean, std in mm) and resulting direction (deg);"
          " the paper's in brackets")
    for name, row in cells.items():
        print(f"{name}:")
        for key, c in row.items():
            theirs = paper.get(name, {}).get(key)
            ref = (f"[{theirs['mean_mm']} +- {theirs['std_mm']}, {theirs['direction_deg']:.2f}]"
                   if theirs else "[paper: not kicked]")
            if "mean_mm" in c:
                mine = (f"{c['mean_mm']} +- {c['std_mm']}, {c['resulting_direction_deg']:.2f} deg "
                        f"(error {c['error_deg']:+.2f}), {c['kicked_trials']}/{c['trials']} kicked "
                        f"({', '.join(f'{n} {foot}' for foot, n in c['feet'].items())}"
                        + (f"; ball left at {c['exit_speed_mps'][0]:.2f} +- "
                           f"{c['exit_speed_mps'][1]:.3f} m/s" if "exit_speed_mps" in c else "")
                        + (f"; {c['walked_trials']} after a walk of {c['mean_walk_m']:.2f} m, "
                           f"contact {c['mean_contact_time_s']:.1f} s" if c["walked_trials"] else "")
                        + ")")
            else:
                mine = f"not kicked: {'; '.join(c['refusals'])[:140]}"
            print(f"  {key:>4} deg  {mine}  falls {c['falls']}  {ref}")


def plot(results: list[dict], spec: KickBenchSpec, path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, len(spec.positions), figsize=(5 * len(spec.positions), 5),
                             squeeze=False)
    for ax, name in zip(axes[0], spec.positions):
        for direction in spec.directions_deg:
            rest = np.array([np.subtract(r["ball_rest_m"], r["ball_start_m"]) for r in results
                             if r["position"] == name and r["direction_deg"] == direction
                             and r["kicked"]]).reshape(-1, 2)
            ax.scatter(rest[:, 1], rest[:, 0], s=12, label=f"{direction:g} deg")
            a = math.radians(direction)
            ax.plot([0, -2 * math.sin(-a)], [0, 2 * math.cos(a)], lw=0.5, color="grey")
        ax.set_title(f"{name}: ball rest points (robot frame)")
        ax.set_xlabel("y (m, left)")
        ax.set_ylabel("x (m, forward)")
        ax.invert_xaxis()
        ax.set_aspect("equal")
        ax.legend(fontsize=7)
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    print(f"wrote {path}")


def run(args: argparse.Namespace) -> int:
    spec = load(KickBenchSpec, args.bench_config)
    if args.params is not None:
        load(KickSpec, args.params)  # a bad file is reported before the pool starts
    trials = args.trials or spec.trials
    jobs = jobs_for(spec, args.seed, trials, args.params, args.bench_config)
    results = run_many(run_job, jobs, args.workers, progress="kicks")
    out = summarise(results, spec)
    print_table(out["cells"])
    s = out["summary"]
    print(f"cells kicked {s['cells_kicked']}/{s['cells_total']} ({s['cells_kicked_without_walk']} "
          f"without a walk)  mean |error| "
          f"{s['mean_abs_error_deg']} deg  max {s['max_abs_error_deg']} deg  falls {s['falls']}  "
          f"mean distance {s['mean_distance_m']} m  max std {s['max_std_mm']} mm  "
          f"(paper: 13/15 cells, 1.04 deg mean, 1.88 deg max)")
    warn_timed_out(s["trials_timed_out"])
    if args.plot:
        plot(results, spec, args.plot)
    write_json(args.json, {"benchmark": "kick", "seed": args.seed, "trials_per_cell": trials,
                           **out, "trials": results})
    return 0
