"""`optimize kick`: CMA-ES over the kick's Table 1 for one direction (issue 9).

Every rollout is a full simulated kick from the robot's noisy perception (configs/optimize.yaml
says where the ball lies, which foot kicks, the bounds and the penalties). Rollouts run on a
local process pool (default) or on Ray (`--executor ray`: a local runtime, or a cluster with
`--address auto|HOST:PORT`); the result depends only on `--seed`. A checkpoint is written after
every generation; `--resume FILE` continues one. The optimised parameters are written as a
KickSpec file for `kick --params`, `bench kick --params` and `match --params`.
"""
from __future__ import annotations

import argparse
import json
import math
from pathlib import Path

from sim.commands import CommandError, parse_floats
from sim.commands.common import positive_int, write_json

CONFIG = Path(__file__).resolve().parents[2] / "configs" / "optimize.yaml"
DEFAULT_OUT = Path("results") / "optimized_kick.yaml"


def add_parser(subparsers) -> argparse.ArgumentParser:
    parser = subparsers.add_parser("optimize", help="optimise kick parameters (CMA-ES)",
                                   description=__doc__)
    targets = parser.add_subparsers(dest="target", required=True, parser_class=type(parser))
    kick = targets.add_parser("kick", help="CMA-ES over Table 1 for one kick direction",
                              description=__doc__)
    add_options(kick)
    return parser


def add_options(parser: argparse.ArgumentParser) -> None:
    from sim.optimize.objective import OBJECTIVES
    from sim.parallel import EXECUTORS

    parser.add_argument("--objective", choices=OBJECTIVES,
                        help="accuracy: direction error; distance: how far, within the error "
                             "tolerance (required unless --resume)")
    parser.add_argument("--direction", metavar="DEG",
                        help="kick direction (deg, robot frame, positive to the left; "
                             "default from configs/optimize.yaml)")
    parser.add_argument("--budget", type=positive_int, metavar="N",
                        help="rollouts of the CMA-ES generations (default from the config)")
    parser.add_argument("--executor", choices=EXECUTORS, default="local")
    parser.add_argument("--address", metavar="auto|HOST:PORT",
                        help="a running Ray cluster (with --executor ray); default: a local "
                             "Ray runtime")
    parser.add_argument("--workers", type=positive_int, metavar="K",
                        help="rollouts in parallel (default from the config)")
    parser.add_argument("--seed", type=int, help="random seed (default 0)")
    parser.add_argument("--out", type=Path, metavar="FILE", default=DEFAULT_OUT,
                        help=f"the optimised KickSpec (default {DEFAULT_OUT})")
    parser.add_argument("--checkpoint", type=Path, metavar="FILE",
                        help="written after every generation (default: the --resume file, "
                             "else --out with .checkpoint.pkl)")
    parser.add_argument("--resume", type=Path, metavar="FILE", help="continue this checkpoint")
    parser.add_argument("--config", type=Path, default=CONFIG, metavar="FILE",
                        help="optimisation settings (default configs/optimize.yaml)")
    parser.add_argument("--json", type=Path, metavar="FILE", help="write the summary and history")
    parser.add_argument("--plot", type=Path, metavar="FILE", help="write the convergence plot")


def parse_address(text: str | None, executor: str) -> str | None:
    """`auto` or HOST:PORT, only for the Ray executor."""
    if text is None:
        return None
    if executor != "ray":
        raise CommandError("--address: a Ray cluster's address needs --executor ray")
    if text == "auto":
        return text
    host, _, port = text.rpartition(":")
    if not host or not port.isdigit() or not 0 < int(port) < 65536:
        raise CommandError(f"--address: expected auto or HOST:PORT, got {text!r}")
    return text


def parse_direction(text: str | None) -> float | None:
    if text is None:
        return None
    (direction,) = parse_floats(text, "--direction", (1,))
    if not -180.0 <= direction <= 180.0:
        raise CommandError(f"--direction: expected degrees in [-180, 180], got {direction:g}")
    return direction


def build(args: argparse.Namespace):
    """The Optimisation asked for (new or resumed) and its Execution."""
    from configs import load
    from configs.optimize_schema import OptimizeSpec
    from sim.optimize.runner import CheckpointError, Execution, Optimisation

    direction = parse_direction(args.direction)
    address = parse_address(args.address, args.executor)
    if args.resume is not None:
        try:
            run = Optimisation.resume(args.resume, budget=args.budget)
        except CheckpointError as exc:
            raise CommandError(f"--resume: {exc}") from None
        _check_same(args, direction, run.state)
        workers = args.workers or run.spec.defaults.workers
    else:
        if args.objective is None:
            raise CommandError("--objective: required (accuracy or distance) unless --resume")
        spec = load(OptimizeSpec, args.config)
        run = _start(args, spec, direction)
        workers = args.workers or spec.defaults.workers
    return run, Execution(args.executor, address, workers)


def _start(args, spec, direction):
    from agent.agent import KICK_CONFIG
    from configs import load
    from configs.kick_schema import KickSpec
    from sim.optimize.runner import Optimisation

    try:
        return Optimisation.start(
            args.objective, spec.defaults.direction_deg if direction is None else direction,
            0 if args.seed is None else args.seed, args.budget or spec.defaults.budget, spec,
            load(KickSpec, KICK_CONFIG))
    except ValueError as exc:
        name = "--budget" if "budget" in str(exc) else str(args.config)
        raise CommandError(f"{name}: {exc}") from None


def _check_same(args, direction, state) -> None:
    """Options given with --resume must agree with the checkpoint's run."""
    for option, given, saved in (("--objective", args.objective, state.objective),
                                 ("--direction", direction, state.direction_deg),
                                 ("--seed", args.seed, state.seed)):
        if given is not None and given != saved:
            raise CommandError(f"{option}: the checkpoint {args.resume} is a run with "
                               f"{option} {saved}, not {given}")


def run(args: argparse.Namespace) -> int:
    from sim.optimize.report import plot_convergence, write_params
    from sim.parallel import ExecutorUnavailable, JobFailed

    optimisation, execution = build(args)
    s = optimisation.state
    checkpoint = args.checkpoint or args.resume or args.out.with_suffix(".checkpoint.pkl")
    print(f"optimize kick: {s.objective} toward {s.direction_deg:g} deg "
          f"({optimisation.spec.rollout.foot} foot, ball at {optimisation.spec.rollout.ball_m}), "
          f"{optimisation.generations} generation(s) of {optimisation.per_generation} rollouts "
          f"+ {optimisation.spec.defaults.baseline_trials} hand-tuned + "
          f"{optimisation.finalists} x {optimisation.spec.selection.trials} in the selection, "
          f"on {execution.executor} "
          f"with {execution.workers} worker(s), seed {s.seed}")
    try:
        summary = optimisation.run(execution, checkpoint)
    except ExecutorUnavailable as exc:
        raise CommandError(f"--executor {execution.executor}: {exc}") from None
    except JobFailed as exc:
        raise CommandError(f"a rollout failed on every attempt ({exc}); the last checkpoint "
                           f"is {checkpoint}", code=1) from None
    write_params(optimisation.best_kick(), args.out, summary)
    summary.update({"out": str(args.out), "checkpoint": str(checkpoint)})
    print_summary(summary)
    print(f"wrote {args.out} (checkpoint {checkpoint})")
    if args.plot:
        plot_convergence(s.history, summary["initial_objective"], s.objective, args.plot)
        print(f"wrote {args.plot}")
    write_json(args.json, {"summary": summary, "baseline": s.baseline, "history": s.history})
    return 0


def print_summary(summary: dict) -> None:
    from sim.optimize.objective import UNITS

    print(f"objective ({UNITS[summary['objective']]}): hand-tuned "
          f"{_fmt(summary['initial_objective'])}, best sampled "
          f"{_fmt(summary['best_sampled_objective'])} (generation "
          f"{summary['best_sampled_generation']})")
    for finalist in summary["selection"] or []:
        print(f"  run again: {finalist['source']:<28} {_fmt(finalist['objective'])}")
    print(f"selected: {summary['best_source']}, objective {_fmt(summary['best_objective'])}")
    print(f"{'parameter':>16} {'hand-tuned':>11} {'optimised':>11}")
    for name, value in summary["initial_params"].items():
        best = (summary["best_params"] or {}).get(name)
        print(f"{name:>16} {value:11.4f} {_fmt(best, 11)}")
    for label, stats in (("hand-tuned", summary["initial_stats"]),
                         ("optimised", summary["best_stats"])):
        print(f"  {label}: {json.dumps({k: _round(v) for k, v in stats.items()})}")
    rate = summary["rollouts_per_s"]
    print(f"rollouts {summary['rollouts']}, {_fmt(rate)} per second on {summary['executor']} "
          f"with {summary['workers']} worker(s)")


def _round(value):
    return round(value, 4) if isinstance(value, float) else value


def _fmt(value, width: int = 0) -> str:
    if value is None or (isinstance(value, float) and not math.isfinite(value)):
        return f"{'-':>{width}}"
    return f"{value:{width}.4f}"
