"""`bench sensitivity`: the paper's Fig. 8, one forward kick over a grid of ball positions.

The kick's parameters are fixed (configs/kick.yaml, footOrientation 0, no shortening of the
curve): only the ball's start moves, over the grid of configs/kick_bench.yaml (robot frame).
Heat maps of the resulting distance and direction. The kickable area is where the planner
accepts the kick; `accurate_area_fraction` is the share of it where the direction error is at
most `accurate_error_deg` and the distance at least `accurate_distance_fraction` of the nominal
(the distance kicked from position #2).
"""
from __future__ import annotations

import argparse
from dataclasses import asdict
from pathlib import Path

import numpy as np

from configs import CONFIG_DIR, load
from configs.bench_schema import KickBenchSpec
from configs.kick_schema import KickSpec
from sim.benchmarks.kick import BENCH_CONFIG, trial_seed
from sim.commands.common import add_common, positive_int, write_json
from sim.kick_trial import (KickTrial, count_timed_out, kick_params_files, run_trial_job,
                             warn_timed_out)
from sim.parallel import run_many


def add_parser(subparsers) -> argparse.ArgumentParser:
    parser = subparsers.add_parser("sensitivity", help="Fig. 8: one kick over a grid of ball positions",
                                   description=__doc__)
    parser.add_argument("--workers", type=positive_int, default=2)
    parser.add_argument("--bench-config", type=Path, default=BENCH_CONFIG, metavar="FILE")
    add_common(parser, gui=False, plot=True)
    return parser


def fixed_kick_spec() -> KickSpec:
    """configs/kick.yaml with the foot orientation fixed to the front, no shortening and no
    walk before the kick: Fig. 8 maps the kick from where the robot stands."""
    spec = load(KickSpec, CONFIG_DIR / "kick.yaml")
    return spec.model_copy(update={
        "table1": spec.table1.model_copy(update={"foot_orientation_deg": 0.0}),
        "planning": spec.planning.model_copy(update={"run_scales": [1.0]}),
        # (min_run_scale must be one of the run scales, and there are no walks to hold it)
        "reposition": spec.reposition.model_copy(update={"enabled": False,
                                                         "min_run_scale": None})})


def run(args: argparse.Namespace) -> int:
    bench = load(KickBenchSpec, args.bench_config)
    s = bench.sensitivity
    xs = np.arange(s.x_range[0], s.x_range[1] + 1e-9, s.step_m)
    ys = np.arange(s.y_range[0], s.y_range[1] + 1e-9, s.step_m)
    nominal_xy = bench.nominal_xy
    rng = np.random.default_rng(args.seed)
    jitter = bench.ball_jitter_m
    nominal_xys = [tuple(np.asarray(nominal_xy) + rng.uniform(-jitter, jitter, 2))
                   for _ in range(s.nominal_trials)]
    grid = [(float(x), float(y)) for x in xs for y in ys] + nominal_xys
    with kick_params_files() as write:
        params = write(fixed_kick_spec())
        jobs = [asdict(KickTrial(ball_xy=xy, direction_deg=s.direction_deg, foot=s.foot,
                                 seed=trial_seed(args.seed, i), params_path=params,
                                 bench_config=str(args.bench_config)))
                for i, xy in enumerate(grid)]
        results = run_many(run_trial_job, jobs, args.workers, progress="grid")
    warn_timed_out(count_timed_out(results))
    grid_points = len(xs) * len(ys)
    results, nominal = results[:grid_points], results[grid_points:]
    nominal_distance = float(np.mean([r["distance_m"] for r in nominal]))
    distance = np.full((len(xs), len(ys)), np.nan)
    error = np.full((len(xs), len(ys)), np.nan)
    for r, (i, j) in zip(results, [(i, j) for i in range(len(xs)) for j in range(len(ys))]):
        if r["kicked"] and r["distance_m"] >= bench.trial.min_kick_distance_m:
            distance[i, j], error[i, j] = r["distance_m"], r["error_deg"]
    kickable = ~np.isnan(distance)
    accurate = kickable & (np.abs(np.nan_to_num(error, nan=99)) <= s.accurate_error_deg) & (
        np.nan_to_num(distance) >= s.accurate_distance_fraction * nominal_distance)
    fraction = float(accurate.sum() / max(kickable.sum(), 1))
    print(f"Fig. 8: forward kick, fixed parameters; nominal distance {nominal_distance:.2f} m "
          f"(mean of {s.nominal_trials} kicks from {nominal_xy}, jittered by {jitter} m)")
    print("rows x (m), columns y (m); each cell: distance m / direction error deg ('  --  ' refused)")
    print("        " + "".join(f"{y:>13.2f}" for y in ys))
    for i, x in enumerate(xs):
        cells = "".join(f"{distance[i, j]:>6.2f}/{error[i, j]:>+6.1f}" if kickable[i, j]
                        else f"{'--':>13}" for j in range(len(ys)))
        print(f"{x:>6.2f}  {cells}")
    print(f"kickable points {int(kickable.sum())}/{kickable.size}; accurate (|error| <= "
          f"{s.accurate_error_deg:g} deg, distance >= {s.accurate_distance_fraction:.0%} of nominal): "
          f"{int(accurate.sum())}, accurate_area_fraction {fraction:.2f} (paper: about 0.8)")
    summary = {"accurate_area_fraction": round(fraction, 3), "kickable_points": int(kickable.sum()),
               "grid_points": int(kickable.size), "nominal_distance_m": round(nominal_distance, 3),
               "nominal_distances_m": [r["distance_m"] for r in nominal],
               "falls": sum(r["fell"] for r in results)}
    if args.plot:
        plot(xs, ys, distance, error, args.plot)
    write_json(args.json, {"benchmark": "sensitivity", "seed": args.seed, "summary": summary,
                           "x_m": xs.tolist(), "y_m": ys.tolist(),
                           "distance_m": np.where(kickable, distance, None).tolist(),
                           "error_deg": np.where(kickable, error, None).tolist(),
                           "trials": results})
    return 0


def plot(xs, ys, distance, error, path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 2, figsize=(11, 4.5))
    extent = [ys[0] - 0.01, ys[-1] + 0.01, xs[0] - 0.01, xs[-1] + 0.01]
    for ax, data, title, cmap in ((axes[0], distance, "distance (m)", "viridis"),
                                  (axes[1], np.abs(error), "|direction error| (deg)", "magma_r")):
        image = ax.imshow(data, origin="lower", extent=extent, cmap=cmap, aspect="equal")
        ax.set_xlabel("ball y (m, robot frame)")
        ax.set_ylabel("ball x (m)")
        ax.invert_xaxis()
        ax.set_title(title)
        fig.colorbar(image, ax=ax)
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    print(f"wrote {path}")
