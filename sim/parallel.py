"""Run many independent simulations: in this process, on a local process pool, or on Ray.

One code path for every executor: `run_many(function, jobs, executor, workers)` maps a
module-level function over picklable jobs and returns the results in order. Each job carries its
own seed, so results do not depend on the executor or the number of workers.
"""
from __future__ import annotations

import multiprocessing as mp
from typing import Callable, Iterable, Sequence

from tqdm import tqdm

EXECUTORS = ("local", "ray")


def run_many(function: Callable, jobs: Sequence, executor: str = "local", workers: int = 1,
             progress: str | None = None, address: str | None = None) -> list:
    """`[function(job) for job in jobs]`, in parallel when `workers` > 1 or on Ray."""
    jobs = list(jobs)
    bar = tqdm(total=len(jobs), desc=progress, disable=progress is None, leave=False)
    try:
        if executor == "ray":
            return _on_ray(function, jobs, workers, address, bar)
        if executor != "local":
            raise ValueError(f"executor must be one of {EXECUTORS}, got {executor!r}")
        if workers <= 1:
            results = []
            for job in jobs:
                results.append(function(job))
                bar.update()
            return results
        with mp.get_context("fork").Pool(workers) as pool:
            results = []
            for result in pool.imap(function, jobs):
                results.append(result)
                bar.update()
            return results
    finally:
        bar.close()


def _on_ray(function: Callable, jobs: list, workers: int, address: str | None, bar) -> list:
    try:
        import ray
    except ImportError:
        raise RuntimeError("the ray executor needs Ray: pip install -e '.[ray]'") from None
    started_here = not ray.is_initialized()
    if started_here:
        ray.init(address=address, num_cpus=None if address else workers,
                 include_dashboard=False, log_to_driver=False)
    remote = ray.remote(function)
    pending = {remote.remote(job): i for i, job in enumerate(jobs)}
    results: list = [None] * len(jobs)
    try:
        while pending:
            done, _ = ray.wait(list(pending), num_returns=1)
            for ref in done:
                results[pending.pop(ref)] = ray.get(ref)
                bar.update()
    finally:
        if started_here:
            ray.shutdown()
    return results


def chunks(items: Iterable, size: int) -> list[list]:
    items = list(items)
    return [items[i:i + size] for i in range(0, len(items), size)]
