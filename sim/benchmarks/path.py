"""`bench path`: the paper's Fig. 5, the Path Planning module's curves planned and executed.

A linear, a quadratic and a cubic curve for the same forward kick, each executed by the robot
standing freely on its support foot (no fixed base). The executed path of the striking point is
the simulator's ground truth, in the support sole frame, compared cycle by cycle with the
planned point for that instant.
"""
from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

from configs import CONFIG_DIR, load
from configs.bench_schema import KickBenchSpec
from configs.kick_schema import KickSpec
from sim.benchmarks.kick import BENCH_CONFIG
from sim.commands.common import add_common, write_json
from sim.kick_trial import KickTrial, run_kick_trial, write_kick_params

CURVES = ("linear", "quadratic", "cubic")


def add_parser(subparsers) -> argparse.ArgumentParser:
    parser = subparsers.add_parser("path", help="Fig. 5: planned and executed foot paths",
                                   description=__doc__)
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


def run(args: argparse.Namespace) -> int:
    base = load(KickSpec, CONFIG_DIR / "kick.yaml")
    ball = load(KickBenchSpec, BENCH_CONFIG).path_ball_m
    summary, curves = {"rms_tracking_error_mm": {}, "max_tracking_error_mm": {}}, {}
    for k, curve in enumerate(CURVES):
        params = write_kick_params(base.model_copy(update={"curve": curve}))
        result = run_kick_trial(KickTrial(ball_xy=ball, direction_deg=0.0, foot="right",
                                          seed=args.seed + k, params_path=params), trace=True)
        planned, executed = executed_vs_planned(result)
        if len(planned) == 0:
            print(f"{curve}: not kicked ({result['reason']})")
            continue
        error = 1000.0 * np.linalg.norm(planned - executed, axis=1)
        summary["rms_tracking_error_mm"][curve] = round(float(np.sqrt(np.mean(error ** 2))), 2)
        summary["max_tracking_error_mm"][curve] = round(float(error.max()), 2)
        curves[curve] = {"planned_m": planned.tolist(), "executed_m": executed.tolist(),
                         "kicked": result["kicked"], "direction_deg": result["resulting_direction_deg"]}
    print("Fig. 5: striking point, planned vs executed (support sole frame), the robot free")
    print(f"{'curve':>10}  {'rms (mm)':>8}  {'max (mm)':>8}")
    for curve in curves:
        print(f"{curve:>10}  {summary['rms_tracking_error_mm'][curve]:>8.2f}  "
              f"{summary['max_tracking_error_mm'][curve]:>8.2f}")
    if args.plot:
        plot(curves, args.plot)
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
