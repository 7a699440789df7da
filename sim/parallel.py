"""Run many independent simulations: in this process, on a local process pool, or on Ray.

`run_many(function, jobs, workers, executor=...)` maps a module-level function over picklable
jobs and returns the results in job order, whatever the executor. Each job carries its own seed,
so results depend neither on the executor nor on the number of workers.

* ``executor="local"`` (default): in this process for one worker, else a pool of `workers`
  forked processes (concurrent.futures, so a killed worker process is noticed, not waited for).
* ``executor="ray"``: Ray tasks, at most `workers` in flight. A Ray runtime already started in
  this process is used as it is; otherwise one is started for the call (``address=None``: a
  local runtime of `workers` CPUs on loopback; ``"auto"`` or ``"HOST:PORT"``: a running cluster,
  to which this project's packages are shipped with the tasks) and stopped after. Ray is an
  optional extra: ``pip install -e .[ray]``.

A job that fails (raises, or its worker process dies) is run again up to `retries` times; then
:class:`JobFailed` is raised, naming the job: a failed job is never silently dropped. On the
local pool a killed worker breaks the pool: it is restarted and every unfinished job is counted
one attempt (which job killed it is not known).
"""
from __future__ import annotations

import logging
import multiprocessing as mp
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
from concurrent.futures.process import BrokenProcessPool
from contextlib import contextmanager, nullcontext
from pathlib import Path
from typing import Callable, Sequence

from tqdm import tqdm

EXECUTORS = ("local", "ray")
PROJECT_ROOT = Path(__file__).resolve().parents[1]
PROJECT_PACKAGES = ("agent", "behaviors", "configs", "sim", "world_model")
# Ray starts its workers at niceness 15 (to keep its own processes responsive): on a machine
# shared with other work they then get a fraction of a core. The local runtime's workers run at
# the pool's niceness instead (a cluster's are its administrator's choice: RAY_worker_niceness).
LOCAL_RAY_WORKER_NICENESS = 0


class JobFailed(RuntimeError):
    """A job failed on every attempt."""

    def __init__(self, index: int, attempts: int, cause: str) -> None:
        super().__init__(f"job {index} failed {attempts} time(s); last error: {cause}")
        self.index, self.attempts = index, attempts


class ExecutorUnavailable(RuntimeError):
    """The executor asked for cannot run here (Ray not installed, no cluster at the address)."""


def run_many(function: Callable, jobs: Sequence, workers: int = 1, progress: str | None = None,
             executor: str = "local", address: str | None = None, retries: int = 0,
             on_result: Callable[[int, object], None] | None = None) -> list:
    """`[function(job) for job in jobs]` on the executor; `on_result(index, result)` is called
    as each job finishes (in completion order)."""
    if executor not in EXECUTORS:
        raise ValueError(f"executor must be one of {EXECUTORS}, got {executor!r}")
    jobs = list(jobs)
    with tqdm(total=len(jobs), desc=progress, disable=progress is None, leave=False) as bar:
        def done(index: int, result) -> None:
            bar.update()
            if on_result is not None:
                on_result(index, result)

        if executor == "ray":
            return _run_ray(function, jobs, workers, retries, address, done)
        if workers <= 1:
            return _run_here(function, jobs, retries, done)
        return _run_pool(function, jobs, workers, retries, done)


def _run_here(function, jobs, retries, done) -> list:
    results = []
    for index, job in enumerate(jobs):
        for attempt in range(1, retries + 2):
            try:
                result = function(job)
                break
            except Exception as exc:  # noqa: BLE001 - any failure of the job is retried
                if attempt > retries:
                    raise JobFailed(index, attempt, _describe(exc)) from exc
        results.append(result)
        done(index, result)
    return results


def _run_pool(function, jobs, workers, retries, done) -> list:
    results: dict[int, object] = {}
    attempts = [0] * len(jobs)
    while len(results) < len(jobs):
        pending = [i for i in range(len(jobs)) if i not in results]
        broken = _pool_round(function, jobs, pending, workers, retries, attempts, results, done)
        for index in broken:  # the pool broke (a worker died): these were unfinished
            attempts[index] += 1
            if attempts[index] > retries:
                raise JobFailed(index, attempts[index], "its worker process died")
    return [results[i] for i in range(len(jobs))]


def _pool_round(function, jobs, pending, workers, retries, attempts, results, done) -> list[int]:
    """Run `pending` jobs on one pool until all finish or the pool breaks; return the jobs left
    unfinished by a broken pool."""
    pool = ProcessPoolExecutor(workers, mp_context=mp.get_context("fork"))
    try:
        futures = {pool.submit(function, jobs[i]): i for i in pending}
        while futures:
            finished, _ = wait(futures, return_when=FIRST_COMPLETED)
            for future in finished:
                index = futures.pop(future)
                error = future.exception()
                if isinstance(error, BrokenProcessPool):
                    return sorted([index, *futures.values()])
                if error is None:
                    results[index] = future.result()
                    done(index, results[index])
                    continue
                attempts[index] += 1
                if attempts[index] > retries:
                    raise JobFailed(index, attempts[index], _describe(error)) from error
                futures[pool.submit(function, jobs[index])] = index
        return []
    finally:
        pool.shutdown(wait=True, cancel_futures=True)


def _describe(error: BaseException) -> str:
    text = str(error).strip().splitlines()
    return f"{type(error).__name__}: {text[-1] if text else ''}"


def import_ray():
    """The ray module, or ExecutorUnavailable saying how to install it."""
    try:
        import ray
    except ImportError:
        raise ExecutorUnavailable("the Ray executor needs the 'ray' extra: "
                                  "pip install -e .[ray]") from None
    return ray


@contextmanager
def ray_runtime(address: str | None, workers: int):
    """A Ray runtime for the block: the one this process already has, or one started (and
    stopped after) locally on loopback with `workers` CPUs, or a connection to a cluster."""
    ray = import_ray()
    if ray.is_initialized():
        yield ray
        return
    try:
        if address is None:
            ray.init(num_cpus=workers, include_dashboard=False, log_to_driver=False,
                     logging_level=logging.WARNING, _node_ip_address="127.0.0.1",
                     _system_config={"worker_niceness": LOCAL_RAY_WORKER_NICENESS})
        else:  # the cluster's nodes run this checkout's code, shipped with the tasks
            ray.init(address=address, log_to_driver=False, logging_level=logging.WARNING,
                     runtime_env={"py_modules": [str(PROJECT_ROOT / p) for p in PROJECT_PACKAGES]})
    except (ConnectionError, RuntimeError, ValueError) as exc:
        raise ExecutorUnavailable(f"cannot start or reach a Ray runtime at "
                                  f"{address or 'a local runtime'}: {_describe(exc)}") from None
    try:
        yield ray
    finally:
        ray.shutdown()


def executor_session(executor: str, address: str | None, workers: int):
    """A context in which many run_many calls share one executor: for Ray, one runtime (not
    one per call); for the local pool, nothing to hold."""
    if executor == "ray":
        return ray_runtime(address, workers)
    return nullcontext()


def _run_ray(function, jobs, workers, retries, address, done) -> list:
    with ray_runtime(address, workers) as ray:
        remote = ray.remote(function).options(num_cpus=1, max_retries=retries,
                                              retry_exceptions=True)
        results: dict[int, object] = {}
        waiting = list(range(len(jobs)))
        running: dict = {}
        while waiting or running:
            while waiting and len(running) < max(workers, 1):
                index = waiting.pop(0)
                running[remote.remote(jobs[index])] = index
            ready, _ = ray.wait(list(running), num_returns=1)
            index = running.pop(ready[0])
            try:
                results[index] = ray.get(ready[0])
            except Exception as exc:  # noqa: BLE001 - Ray has retried it `retries` times
                raise JobFailed(index, retries + 1, _describe(exc)) from None
            done(index, results[index])
        return [results[i] for i in range(len(jobs))]
