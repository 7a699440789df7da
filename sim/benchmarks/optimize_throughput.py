"""`bench optimize-throughput`: rollouts per second of the optimiser's executor path, by workers.

The same real kick rollouts (the hand-tuned parameters toward configs/optimize.yaml's default
direction, seeds from (seed, 0, index)) are run through run_many with each worker count of
configs/optimize.yaml's `throughput`, on the executor asked. Ray's runtime is started once before
the timing (a local one with the most workers' CPUs, or the cluster at --address) and its worker
processes are warmed up (imports) first; the local pool forks from this process, which has
imported the simulation already. The ratio is rollouts/s with the most workers over one worker.
"""
from __future__ import annotations

import argparse
import time
from pathlib import Path

from sim.commands import CommandError
from sim.commands.common import positive_int, write_json

CONFIG = Path(__file__).resolve().parents[2] / "configs" / "optimize.yaml"


def add_parser(subparsers) -> argparse.ArgumentParser:
    from sim.parallel import EXECUTORS

    parser = subparsers.add_parser("optimize-throughput", description=__doc__,
                                   help="rollouts/s of optimize kick for 1 and 2 workers")
    parser.add_argument("--executor", choices=EXECUTORS, default="local")
    parser.add_argument("--address", metavar="auto|HOST:PORT", help="a running Ray cluster")
    parser.add_argument("--rollouts", type=positive_int, help="per worker count (default from "
                                                               "the config)")
    parser.add_argument("--config", type=Path, default=CONFIG, metavar="FILE")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--json", type=Path, metavar="FILE", help="write results as JSON")
    return parser


def warm_up(_job) -> bool:
    """A job that imports the simulation in a fresh worker process."""
    import sim.kick_trial  # noqa: F401

    return True


def measure(function, jobs: list, workers_list: list[int], executor: str,
            address: str | None = None) -> dict:
    """Wall time and rollouts/s of `jobs` for each worker count, and the ratio of the last to
    the first."""
    from sim.parallel import executor_session, run_many

    rows = []
    with executor_session(executor, address, max(workers_list)):
        if executor == "ray":
            run_many(warm_up, range(max(workers_list)), max(workers_list), executor=executor)
        for workers in workers_list:
            start = time.perf_counter()
            run_many(function, jobs, workers, executor=executor, address=address)
            wall = time.perf_counter() - start
            rows.append({"workers": workers, "rollouts": len(jobs), "wall_s": round(wall, 3),
                         "rollouts_per_s": round(len(jobs) / wall, 4)})
    ratio = rows[-1]["rollouts_per_s"] / rows[0]["rollouts_per_s"]
    return {"executor": executor, "rows": rows, "ratio": round(ratio, 3)}


def kick_jobs(spec, count: int, seed: int) -> list[dict]:
    """`count` rollout jobs of the hand-tuned kick toward the config's default direction."""
    from agent.agent import KICK_CONFIG
    from configs import load
    from configs.kick_schema import KickSpec
    from sim.optimize.rollout import make_job, rollout_seed

    kick = load(KickSpec, KICK_CONFIG)
    return [make_job(kick, spec.rollout, spec.defaults.direction_deg, rollout_seed(seed, 0, i))
            for i in range(count)]


def run(args: argparse.Namespace) -> int:
    from configs import load
    from configs.optimize_schema import OptimizeSpec
    from sim.commands.optimize import parse_address
    from sim.optimize.rollout import kick_rollout
    from sim.parallel import ExecutorUnavailable

    spec = load(OptimizeSpec, args.config)
    address = parse_address(args.address, args.executor)
    jobs = kick_jobs(spec, args.rollouts or spec.throughput.rollouts, args.seed)
    try:
        result = measure(kick_rollout, jobs, spec.throughput.workers, args.executor, address)
    except ExecutorUnavailable as exc:
        raise CommandError(f"--executor {args.executor}: {exc}") from None
    result["goal_ratio"] = spec.throughput.goal_ratio
    result["goal_met"] = result["ratio"] >= spec.throughput.goal_ratio
    print(f"optimize throughput on {args.executor} ({len(jobs)} kick rollouts each):")
    for row in result["rows"]:
        print(f"  {row['workers']} worker(s): {row['wall_s']:.1f} s, "
              f"{row['rollouts_per_s']:.3f} rollouts/s")
    print(f"  ratio {result['ratio']:.2f} (goal {spec.throughput.goal_ratio}: "
          f"{'met' if result['goal_met'] else 'not met'})")
    write_json(args.json, {"benchmark": "optimize-throughput", **result})
    return 0
