"""Run many independent simulations, in this process or on a local process pool.

`run_many(function, jobs, workers)` maps a module-level function over picklable jobs and returns
the results in order. Each job carries its own seed, so results do not depend on the number of
workers. (Issue 9 adds a Ray executor behind the same call.)
"""
from __future__ import annotations

import multiprocessing as mp
from typing import Callable, Sequence

from tqdm import tqdm


def run_many(function: Callable, jobs: Sequence, workers: int = 1,
             progress: str | None = None) -> list:
    """`[function(job) for job in jobs]`, on `workers` processes when more than one."""
    jobs = list(jobs)
    with tqdm(total=len(jobs), desc=progress, disable=progress is None, leave=False) as bar:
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
