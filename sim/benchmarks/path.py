"""`bench path`: the paper's Fig. 5, the Path Planning module's curves planned and executed.

A linear, a quadratic and a cubic curve for the same forward kick, each executed
`path_trials` times (configs/kick_bench.yaml; seeded sensor noise) by the robot standing
freely on its support foot (no fixed base). The executed path of the striking point is
the simulator's ground truth, in the support sole frame, compared cycle by cycle with the
planned point for that instant; the RMS is over every kick's samples pooled. The plot shows
each curve's first kick that ran its Kick phase.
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
from sim.kick_trial import KickTrial, kick_params_files, run_kick_trial
from sim.parallel import run_many

CURVES = ("linear", "quadratic", "cubic")


def add_parser(subparsers) -> argparse.ArgumentParser:
    parser = subparsers.add_parser("path", help="Fig. 5: planned and executed foot paths",
                                   description=__doc__)
    parser.add_argument("--workers", type=positive_int, default=2)
    add_common(parser, gui=False, plot=True)
    return parser


def executed_vs_planned(result: dict) -> tuple[np.ndarray, np.ndarray]:
    """(planned, executed) striking points (N, 3) in the support sole frame at the same instants."""
    key = "right_in_left" if result["support"] == "left" else "left_in_right"
    by_time = {round(row["t"], 4): np.array(row[key]) for row in result["trace"]}
    offset = np.append(result["strike_offset_m"], 1.0)
    planned, executed = [], []
    for t, point in result["planned_strike"]:
        pose = by_time.get(round(t, 4))
        if pose is not None:
            planned.append(point)
            executed.append((pose @ offset)[:3])
    return np.array(planned), np.array(executed)


def run_path_job(job: dict) -> dict:
    """One traced kick (KickTrial fields): its planned and executed striking points (m)."""
    result = run_kick_trial(KickTrial(**job), trace=True)
    # every kick that ran its Kick phase counts, whether it met the ball or not
    planned, executed = (executed_vs_planned(result) if result["planned_strike"] else ([], []))
    return {"kicked": result["kicked"], "reason": result["reason"],
            "direction_deg": result["resulting_direction_deg"],
            "planned_m": np.asarray(planned).tolist(), "executed_m": np.asarray(executed).tolist()}


def tracking_errors_mm(kicks: list[dict]) -> dict:
    """RMS over all the kicks' samples pooled, the largest sample and each kick's RMS (mm)."""
    per_kick = [1000.0 * np.linalg.norm(np.subtract(k["planned_m"], k["executed_m"]), axis=1)
                for k in kicks if len(k["planned_m"])]
    if not per_kick:
        return {}
    pooled = np.concatenate(per_kick)
    return {"rms": round(float(np.sqrt(np.mean(pooled ** 2))), 2),
            "max": round(float(pooled.max()), 2),
            "rms_by_kick": [round(float(np.sqrt(np.mean(e ** 2))), 2) for e in per_kick]}


def run(args: argparse.Namespace) -> int:
    base = load(KickSpec, CONFIG_DIR / "kick.yaml")
    bench = load(KickBenchSpec, BENCH_CONFIG)
    with kick_params_files() as write:
        jobs = []
        for k, curve in enumerate(CURVES):
            params = write(base.model_copy(update={"curve": curve}))
            jobs += [asdict(KickTrial(ball_xy=bench.path_ball_m, direction_deg=0.0, foot="right",
                                      seed=trial_seed(args.seed, k, i), params_path=params))
                     for i in range(bench.path_trials)]
        results = run_many(run_path_job, jobs, args.workers, progress="kicks")
    summary = {"rms_tracking_error_mm": {}, "max_tracking_error_mm": {},
               "rms_by_kick_mm": {}, "kicks_per_curve": bench.path_trials}
    curves = {}
    print("Fig. 5: striking point, planned vs executed (support sole frame), the robot free")
    print(f"{'curve':>10}  {'kicked':>6}  {'rms (mm)':>8}  {'max (mm)':>8}  rms of each kick (mm)")
    for k, curve in enumerate(CURVES):
        kicks = results[k * bench.path_trials:(k + 1) * bench.path_trials]
        errors = tracking_errors_mm(kicks)
        kicked = sum(bool(kick["kicked"]) for kick in kicks)
        if not errors:
            print(f"{curve:>10}  {kicked:>6}  not kicked ({kicks[0]['reason']})")
            continue
        summary["rms_tracking_error_mm"][curve] = errors["rms"]
        summary["max_tracking_error_mm"][curve] = errors["max"]
        summary["rms_by_kick_mm"][curve] = errors["rms_by_kick"]
        curves[curve] = {"kicks": kicks}
        print(f"{curve:>10}  {kicked:>6}  {errors['rms']:>8.2f}  {errors['max']:>8.2f}  "
              + " ".join(f"{e:.1f}" for e in errors["rms_by_kick"]))
    if args.plot:
        plot({c: next(k for k in d["kicks"] if k["planned_m"]) for c, d in curves.items()}, args.plot)
    write_json(args.json, {"benchmark": "path", "seed": args.seed, "summary": summary,
                           "curves": curves})
    return 0


def plot(curves: dict, path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 2, figsize=(11, 4))
    for curve, data in curves.items():
        planned, executed = np.array(data["planned_m"]), np.array(data["executed_m"])
        line, = axes[0].plot(1000 * planned[:, 0], 1000 * planned[:, 2], "--", label=f"{curve} planned")
        axes[0].plot(1000 * executed[:, 0], 1000 * executed[:, 2], "-", color=line.get_color(),
                     label=f"{curve} executed")
        axes[1].plot(1000 * planned[:, 0], 1000 * planned[:, 1], "--", color=line.get_color())
        axes[1].plot(1000 * executed[:, 0], 1000 * executed[:, 1], "-", color=line.get_color())
    axes[0].set_xlabel("x (mm)")
    axes[0].set_ylabel("height z (mm)")
    axes[0].set_title("side view")
    axes[1].set_xlabel("x (mm)")
    axes[1].set_ylabel("y (mm)")
    axes[1].set_title("top view")
    axes[0].legend(fontsize=7)
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    print(f"wrote {path}")
