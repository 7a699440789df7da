"""`bench kick-power`: requested kick distances against the distances reached.

Requested distances (default 0.5, 1.0, 1.5, 2.0 m) from position #2 toward 0 deg, several
trials each; the table in configs/kick.yaml maps a distance to the Kick phase's duration and
the curve lengths. With --calibrate the duration is swept instead, the distance measured for
each, and a new power table fitted (monotone interpolation) and written with --out FILE as a
complete kick parameter file.
"""
from __future__ import annotations

import argparse
from dataclasses import asdict
from pathlib import Path

import numpy as np

from configs import CONFIG_DIR, dump, load
from configs.bench_schema import KickBenchSpec
from configs.kick_schema import KickSpec, PowerPoint
from sim.benchmarks.kick import BENCH_CONFIG, trial_seed
from sim.commands import CommandError
from sim.commands.common import add_common, positive_int, write_json
from sim.kick_trial import (KickTrial, count_timed_out, kick_params_files, run_trial_job,
                             warn_timed_out)
from sim.parallel import run_many



def add_parser(subparsers) -> argparse.ArgumentParser:
    parser = subparsers.add_parser("kick-power", help="requested vs reached kick distances",
                                   description=__doc__)
    parser.add_argument("--trials", type=positive_int, default=5)
    parser.add_argument("--workers", type=positive_int, default=2)
    parser.add_argument("--calibrate", action="store_true", help="sweep durations, fit a table")
    parser.add_argument("--out", type=Path, metavar="FILE", help="with --calibrate: write params")
    parser.add_argument("--params", type=Path, metavar="FILE", help="kick parameter file")
    add_common(parser, gui=False)
    return parser


def _trials(bench, seed, count, tag, **kwargs) -> list[dict]:
    return [asdict(KickTrial(ball_xy=bench.nominal_xy, direction_deg=0.0, foot=bench.foot,
                             seed=trial_seed(seed, tag, k), **kwargs)) for k in range(count)]


def measure(args, bench) -> dict:
    params = str(args.params) if args.params else None
    jobs = [job for d in bench.power.distances_m
            for job in _trials(bench, args.seed, args.trials, int(100 * d), distance_m=d,
                               params_path=params)]
    results = run_many(run_trial_job, jobs, args.workers, progress="kicks")
    warn_timed_out(count_timed_out(results))
    rows = []
    for d in bench.power.distances_m:
        reached = [r["distance_m"] for r in results if r["distance_request_m"] == d and r["kicked"]]
        mean = float(np.mean(reached)) if reached else 0.0
        rows.append({"requested_m": d, "mean_m": round(mean, 3),
                     "std_m": round(float(np.std(reached)), 3) if reached else None,
                     "kicked": len(reached), "trials": args.trials,
                     "relative_error": round((mean - d) / d, 3),
                     "falls": sum(r["fell"] for r in results if r["distance_request_m"] == d)})
    print(f"{'requested (m)':>13}  {'reached (m)':>11}  {'std':>5}  {'error':>6}  kicked  falls")
    for row in rows:
        print(f"{row['requested_m']:>13.2f}  {row['mean_m']:>11.2f}  {row['std_m'] or 0:>5.2f}  "
              f"{100 * row['relative_error']:>+5.0f}%  {row['kicked']}/{row['trials']}  {row['falls']}")
    tolerance = bench.power.tolerance
    within = all(abs(r["relative_error"]) <= tolerance for r in rows)
    print(f"all within {tolerance:.0%}: {'yes' if within else 'no'}")
    return {"rows": rows, "tolerance": tolerance, "all_within_tolerance": within}


def calibrate(args, bench) -> dict:
    base = load(KickSpec, args.params or CONFIG_DIR / "kick.yaml")
    with kick_params_files() as write:
        jobs = []
        for k, duration in enumerate(bench.power.sweep_durations_s):
            params = write(base.model_copy(update={"table1": base.table1.model_copy(
                update={"duration_s": duration})}))
            jobs += _trials(bench, args.seed, args.trials, 1000 + k, params_path=params)
        results = run_many(run_trial_job, jobs, args.workers, progress="sweep")
    warn_timed_out(count_timed_out(results))
    sweep = []
    for k, duration in enumerate(bench.power.sweep_durations_s):
        reached = [r["distance_m"] for r in results[k * args.trials:(k + 1) * args.trials]
                   if r["kicked"]]
        sweep.append((duration, float(np.mean(reached)) if reached else 0.0))
        print(f"duration {duration:.2f} s -> {sweep[-1][1]:.2f} m ({len(reached)}/{args.trials} kicked)")
    kicked = [(d, m) for d, m in sweep if m > 0.0]
    if len(kicked) < 2:
        raise CommandError("kick-power --calibrate: fewer than two durations kicked; no fit")
    durations, distances = np.array(sorted(kicked)).T
    # Below some duration the Kick phase is slowed to the joints' speed limits (see
    # KickPlanner._fit_to_joint_speeds): the distance stops growing. Only the durations from
    # the farthest kick up are fitted; a farther request gets the farthest kick.
    farthest = int(np.argmax(distances))
    durations, distances = durations[farthest:], distances[farthest:]
    if np.any(np.diff(distances) > 0.1 * distances[:-1]):
        print("warning: the distance does not fall steadily with the duration; the fit "
              "interpolates the measured points in order of distance")
    for d in bench.power.distances_m:
        if d > distances.max():
            print(f"warning: {d:.2f} m is beyond the farthest kick measured "
                  f"({distances.max():.2f} m at {durations[0]:.3f} s); it gets that kick")
    order = np.argsort(distances)
    table = [PowerPoint(distance_m=d, a=base.table1.a, b=base.table1.b,
                        duration_s=round(float(np.interp(d, distances[order], durations[order])), 3))
             for d in bench.power.distances_m]
    print("fitted power table:", table)
    if args.out:
        spec = base.model_copy(update={"power": table})
        dump(spec, args.out)
        print(f"wrote {args.out}")
        dropped = [p.distance_m for p in base.power if not p.flat]
        if dropped:
            print(f"note: the entries of {args.params or 'configs/kick.yaml'} that set more than the "
                  f"power ({', '.join(f'{d:g} m' for d in dropped)}) are not in the file: add "
                  f"them back beyond the fitted table, and set reposition.long_kick.beyond_m")
        print("note: " + ("power_across (the kicks across the body) is kept as it was"
                          if base.power_across is not None else
                          "without power_across the kicks across the body take this table too"))
    return {"sweep": [{"duration_s": d, "mean_distance_m": round(m, 3)} for d, m in sweep],
            "power_table": [p.model_dump() for p in table]}


def run(args: argparse.Namespace) -> int:
    bench = load(KickBenchSpec, BENCH_CONFIG)
    if args.params is not None:
        load(KickSpec, args.params)  # a bad file is reported before the pool starts
    out = calibrate(args, bench) if args.calibrate else measure(args, bench)
    write_json(args.json, {"benchmark": "kick-power", "seed": args.seed, **out})
    return 0
