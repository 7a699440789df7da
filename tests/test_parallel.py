"""run_many: the same results, in the same order, in this process, on the local pool and on
Ray; failed jobs (an exception, a killed worker) retried, then reported, never dropped."""
from __future__ import annotations

import os
from pathlib import Path

import pytest

from sim.parallel import JobFailed, run_many


def square_and_pid(x: int) -> tuple[int, int]:
    return x * x, os.getpid()


def fails_first(job: tuple[str, int]) -> int:
    """Raises on its first attempt (no marker file yet), then succeeds."""
    marker = Path(job[0]) / f"{job[1]}.tried"
    if not marker.exists():
        marker.touch()
        raise RuntimeError(f"first attempt of job {job[1]}")
    return job[1] * 10


def killed_first(job: tuple[str, int]) -> int:
    """Its worker process dies on the first attempt of job 3."""
    marker = Path(job[0]) / f"{job[1]}.tried"
    if job[1] == 3 and not marker.exists():
        marker.touch()
        os._exit(1)
    return job[1] * 10


def always_fails(job):
    raise ValueError(f"job {job} is broken")


def test_pool_matches_the_loop_in_order():
    jobs = list(range(12))
    serial = run_many(square_and_pid, jobs, workers=1)
    pooled = run_many(square_and_pid, jobs, workers=2)
    assert [r[0] for r in pooled] == [r[0] for r in serial] == [x * x for x in jobs]
    assert {r[1] for r in serial} == {os.getpid()}
    assert os.getpid() not in {r[1] for r in pooled}  # really ran in worker processes


@pytest.mark.parametrize("workers", [1, 2])
def test_a_failing_job_is_retried(tmp_path, workers):
    jobs = [(str(tmp_path), i) for i in range(6)]
    assert run_many(fails_first, jobs, workers, retries=1) == [i * 10 for i in range(6)]
    assert len(list(tmp_path.glob("*.tried"))) == 6  # every job did fail once


def test_a_killed_worker_is_retried_on_the_pool(tmp_path):
    jobs = [(str(tmp_path), i) for i in range(6)]
    assert run_many(killed_first, jobs, 2, retries=1) == [i * 10 for i in range(6)]
    assert (tmp_path / "3.tried").exists()


@pytest.mark.parametrize("workers", [1, 2])
def test_a_job_failing_every_time_is_reported(workers):
    # with 2 workers either job may be the first to run out of attempts
    with pytest.raises(JobFailed, match=r"job ([01]) failed 3 time\(s\).*ValueError: job \1 is broken"):
        run_many(always_fails, [0, 1], workers, retries=2)


def test_ray_matches_the_loop_and_retries(ray_local, tmp_path):
    jobs = list(range(8))
    on_ray = run_many(square_and_pid, jobs, workers=2, executor="ray")
    assert [r[0] for r in on_ray] == [x * x for x in jobs]
    assert os.getpid() not in {r[1] for r in on_ray}
    failing = [(str(tmp_path), i) for i in range(4)]
    assert run_many(fails_first, failing, 2, executor="ray", retries=1) == [0, 10, 20, 30]
    killed = [(str(tmp_path / "k"), i) for i in range(5)]
    (tmp_path / "k").mkdir()
    assert run_many(killed_first, killed, 2, executor="ray", retries=1) == [0, 10, 20, 30, 40]
    with pytest.raises(JobFailed, match="ValueError"):
        run_many(always_fails, [0], 2, executor="ray", retries=1)
