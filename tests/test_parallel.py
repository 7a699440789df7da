"""The local process pool gives the same results, in the same order, as a plain loop."""
from __future__ import annotations

import os

from sim.parallel import run_many


def square_and_pid(x: int) -> tuple[int, int]:
    return x * x, os.getpid()


def test_pool_matches_the_loop_in_order():
    jobs = list(range(12))
    serial = run_many(square_and_pid, jobs, workers=1)
    pooled = run_many(square_and_pid, jobs, workers=2)
    assert [r[0] for r in pooled] == [r[0] for r in serial] == [x * x for x in jobs]
    assert {r[1] for r in serial} == {os.getpid()}
    assert os.getpid() not in {r[1] for r in pooled}  # really ran in worker processes
