"""CMA-ES over Table 1: ask a whole generation, run its rollouts in parallel, tell.

The run (`Optimisation`) first runs the hand-tuned parameters (`baseline_trials` rollouts,
generation 0: the initial objective, and the best until a candidate does better), then generations 1, 2, ... of `population` candidates x
`trials_per_candidate` rollouts until the budget (CMA-ES rollouts) is spent, then a selection:
the best sampled candidates, the last CMA-ES mean and the hand-tuned parameters run again on the
same `selection.trials` rollouts each; the best of them is the result. Rollout `i` of
generation `g` has the seed rollout_seed(seed, g, i), and CMA-ES's own sampler is reseeded from
(seed, g) before each generation is asked, so the run depends only on its seed: not on the
executor, the number of workers, or whether it was interrupted and resumed.

After every generation a checkpoint (a pickle: settings, configs, CMA-ES state, history) is
written atomically; `Optimisation.resume` continues from one. Checkpoints are trusted files, as
any pickle.
"""
from __future__ import annotations

import os
import pickle
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable

from cmaes import CMA
from pydantic import ValidationError
from tqdm import tqdm

from configs.kick_schema import KickSpec
from configs.optimize_schema import OptimizeSpec
from sim.optimize.objective import OBJECTIVES, candidate_stats
from sim.optimize.rollout import kick_rollout, make_job, rollout_seed
from sim.optimize.space import SearchSpace, hand_tuned, inward_deg, place_table1
from sim.parallel import executor_session, run_many

CHECKPOINT_FORMAT = "nao-omnikick optimize checkpoint"
CHECKPOINT_VERSION = 1
SAMPLER_INDEX = 2**31 - 1  # the seed of CMA-ES's sampler is rollout_seed(seed, g, this)


class CheckpointError(ValueError):
    """A checkpoint file is missing, unreadable or not an optimisation checkpoint."""


@dataclass
class Execution:
    """Where the rollouts run (does not change the result)."""

    executor: str = "local"
    address: str | None = None
    workers: int = 1


@dataclass
class State:
    """Everything a checkpoint holds."""

    objective: str
    direction_deg: float
    seed: int
    budget: int
    spec: dict  # configs/optimize.yaml as validated
    kick: dict  # the hand-tuned KickSpec the search starts from
    optimizer: CMA | None = None
    generation: int = 0  # generations told
    baseline: dict | None = None
    history: list = field(default_factory=list)
    best: dict | None = None  # the best sampled candidate (the hand-tuned one at first)
    selection: dict | None = None  # the finalists run again, and the one selected
    rollouts: int = 0
    rollout_wall_s: float = 0.0


class Optimisation:
    def __init__(self, state: State, rollout: Callable[[dict], dict] = kick_rollout) -> None:
        self.state, self.rollout = state, rollout
        self.spec = OptimizeSpec.model_validate(state.spec)
        self.kick = KickSpec.model_validate(state.kick)
        self.space = SearchSpace.from_spec(self.spec)
        self.inward = inward_deg(state.direction_deg, self.spec.rollout.foot)

    @classmethod
    def start(cls, objective: str, direction_deg: float, seed: int, budget: int,
              spec: OptimizeSpec, kick: KickSpec, rollout=kick_rollout) -> "Optimisation":
        """A new run; ValueError for an unknown objective, a budget below one generation or
        hand-tuned values outside the bounds."""
        if objective not in OBJECTIVES:
            raise ValueError(f"objective must be one of {OBJECTIVES}, got {objective!r}")
        state = State(objective, float(direction_deg), int(seed), int(budget),
                      spec.model_dump(mode="json"), kick.model_dump(mode="json"))
        run = cls(state, rollout)
        if budget < run.per_generation:
            raise ValueError(f"a budget of {budget} rollouts is less than one generation "
                             f"({run.spec.cma.population} candidates x "
                             f"{run.spec.cma.trials_per_candidate} trials = "
                             f"{run.per_generation})")
        x0 = run.space.normalised(run.initial_params)
        state.optimizer = CMA(mean=x0, sigma=run.spec.cma.sigma0, bounds=run.space.unit_bounds,
                              seed=seed, population_size=run.spec.cma.population)
        return run

    @classmethod
    def resume(cls, path: Path, budget: int | None = None, rollout=kick_rollout) -> "Optimisation":
        """The run saved in checkpoint `path`, its budget raised to `budget` when given."""
        state = load_checkpoint(path)
        if budget is not None:
            state.budget = int(budget)
        return cls(state, rollout)

    @property
    def per_generation(self) -> int:
        return self.spec.cma.population * self.spec.cma.trials_per_candidate

    @property
    def generations(self) -> int:
        return self.state.budget // self.per_generation

    @property
    def finalists(self) -> int:
        """Parameter sets of the selection: best candidates, the mean, the hand-tuned one."""
        sel = self.spec.selection
        return sel.candidates + int(sel.include_mean) + 1

    @property
    def total_rollouts(self) -> int:
        return (self.spec.defaults.baseline_trials + self.generations * self.per_generation
                + self.finalists * self.spec.selection.trials)

    @property
    def initial_params(self) -> dict[str, float]:
        return hand_tuned(self.kick, self.inward, self.space.names)

    def run(self, execution: Execution, checkpoint: Path | None = None,
            progress: bool = True) -> dict:
        """Run to the budget, checkpointing after the baseline and every generation; return
        the summary."""
        s = self.state
        with tqdm(total=self.total_rollouts, initial=s.rollouts, desc="rollouts",
                  disable=not progress, dynamic_ncols=True) as bar, \
                executor_session(execution.executor, execution.address, execution.workers):
            self._show_best(bar)
            if s.baseline is None:
                self._run_baseline(execution, bar)
                save_checkpoint(s, checkpoint)
            while s.generation < self.generations:
                self._run_generation(s.generation + 1, execution, bar)
                s.selection = None  # a later generation needs a new selection
                save_checkpoint(s, checkpoint)
                self._show_best(bar)
            if s.selection is None:
                self._run_selection(execution, bar)
                save_checkpoint(s, checkpoint)
        return self.summary(execution)

    def _evaluate(self, jobs: list[dict], execution: Execution, bar) -> list[dict]:
        start = time.perf_counter()
        results = run_many(self.rollout, jobs, execution.workers, executor=execution.executor,
                           address=execution.address, retries=self.spec.retries,
                           on_result=lambda i, r: bar.update())
        self.state.rollout_wall_s += time.perf_counter() - start
        self.state.rollouts += len(jobs)
        return results

    def _job(self, kick: KickSpec, generation: int, index: int) -> dict:
        return make_job(kick, self.spec.rollout, self.state.direction_deg,
                        rollout_seed(self.state.seed, generation, index))

    def _run_baseline(self, execution: Execution, bar) -> None:
        jobs = [self._job(self.kick, 0, i) for i in range(self.spec.defaults.baseline_trials)]
        results = self._evaluate(jobs, execution, bar)
        stats = candidate_stats(self.state.objective, results, self.spec.objectives)
        self.state.baseline = {"params": self.initial_params, **stats, "rollouts": results}
        # the hand-tuned parameters are the best until a candidate does better
        self.state.best = {"params": self.initial_params, **stats, "generation": 0}

    def _run_generation(self, generation: int, execution: Execution, bar) -> None:
        s, cma = self.state, self.spec.cma
        s.optimizer.reseed_rng(rollout_seed(s.seed, generation, SAMPLER_INDEX))
        xs = [s.optimizer.ask() for _ in range(cma.population)]
        kicks = [place_table1(self.kick, self.inward, self.space.physical(x)) for x in xs]
        jobs = [self._job(kick, generation, c * cma.trials_per_candidate + t)
                for c, kick in enumerate(kicks) for t in range(cma.trials_per_candidate)]
        results = self._evaluate(jobs, execution, bar)
        candidates = []
        for c, x in enumerate(xs):
            mine = results[c * cma.trials_per_candidate:(c + 1) * cma.trials_per_candidate]
            candidates.append({"x": x.tolist(), "params": self.space.physical(x),
                               **candidate_stats(s.objective, mine, self.spec.objectives),
                               "rollouts": mine})
        s.optimizer.tell([(x, c["objective"]) for x, c in zip(xs, candidates)])
        s.generation = generation
        self._record(generation, candidates)

    def _run_selection(self, execution: Execution, bar) -> None:
        """Run the finalists again on common seeds (generation index generations + 1) and
        select the best."""
        s, sel = self.state, self.spec.selection
        finalists = self._finalists()
        generation = s.generation + 1
        jobs = [self._job(place_table1(self.kick, self.inward, f["params"]), generation, t)
                for f in finalists for t in range(sel.trials)]
        results = self._evaluate(jobs, execution, bar)
        for k, finalist in enumerate(finalists):
            mine = results[k * sel.trials:(k + 1) * sel.trials]
            finalist.update(candidate_stats(s.objective, mine, self.spec.objectives),
                            rollouts=mine)
        chosen = min(finalists, key=lambda f: f["objective"])  # ties: the earlier, hand-tuned
        s.selection = {"finalists": finalists, "selected": chosen["source"]}

    def _finalists(self) -> list[dict]:
        """The hand-tuned parameters, the best distinct sampled candidates, the last mean."""
        s, sel = self.state, self.spec.selection
        finalists = [{"source": "hand-tuned", "params": self.initial_params}]
        sampled = sorted(((c["objective"], h["generation"], i, c["params"])
                          for h in s.history for i, c in enumerate(h["candidates"])),
                         key=lambda item: item[:3])
        for objective, generation, index, params in sampled[:sel.candidates]:
            finalists.append({"source": f"generation {generation} candidate {index}",
                              "sampled_objective": objective, "params": params})
        if sel.include_mean and s.history:
            finalists.append({"source": "CMA-ES mean", "params": s.history[-1]["mean_params"]})
        return finalists

    @property
    def result(self) -> dict:
        """The selected finalist (or, before a selection, the best sampled candidate)."""
        s = self.state
        if s.selection is None:
            return s.best
        return next(f for f in s.selection["finalists"] if f["source"] == s.selection["selected"])

    def _record(self, generation: int, candidates: list[dict]) -> None:
        s = self.state
        leader = min(candidates, key=lambda c: c["objective"])
        if leader["objective"] < s.best["objective"]:
            s.best = {**{k: v for k, v in leader.items() if k != "rollouts"},
                      "generation": generation}
        s.history.append({"generation": generation,
                          "objectives": [c["objective"] for c in candidates],
                          "best_objective_so_far": s.best["objective"],
                          "mean_params": self.space.physical(s.optimizer.mean),
                          "candidates": candidates})

    def _show_best(self, bar) -> None:
        if self.state.best is not None:
            bar.set_postfix(best=f"{self.state.best['objective']:.3f}", refresh=True)

    def best_kick(self) -> KickSpec:
        """The hand-tuned KickSpec with the result's Table 1 placed for the direction (the
        hand-tuned values themselves if no candidate did better)."""
        params = self.result["params"] if self.state.best else self.initial_params
        return KickSpec.model_validate(
            place_table1(self.kick, self.inward, params).model_dump(mode="json"))

    def summary(self, execution: Execution) -> dict:
        s = self.state
        base = s.baseline or {}
        best = (self.result or {}) if s.best else {}
        return {
            "objective": s.objective, "direction_deg": s.direction_deg,
            "inward_deg": self.inward, "foot": self.spec.rollout.foot,
            "ball_m": list(self.spec.rollout.ball_m), "seed": s.seed, "budget": s.budget,
            "generations": s.generation, "population": self.spec.cma.population,
            "trials_per_candidate": self.spec.cma.trials_per_candidate,
            "initial_objective": base.get("objective"),
            "best_objective": best.get("objective"),
            "best_source": best.get("source", "sampled"),
            "best_sampled_objective": (s.best or {}).get("objective"),
            "best_sampled_generation": (s.best or {}).get("generation"),
            "rollouts": s.rollouts,
            "rollouts_per_s": s.rollouts / s.rollout_wall_s if s.rollout_wall_s > 0 else None,
            "executor": execution.executor, "workers": execution.workers,
            "initial_params": self.initial_params, "best_params": best.get("params"),
            "initial_stats": {k: v for k, v in base.items() if k not in ("params", "rollouts")},
            "best_stats": {k: v for k, v in best.items()
                           if k not in ("params", "x", "generation", "rollouts", "source")},
            "selection": None if s.selection is None else [
                {k: v for k, v in f.items() if k != "rollouts"}
                for f in s.selection["finalists"]],
        }


def save_checkpoint(state: State, path: Path | None) -> None:
    """Write `state` to `path` atomically (a half-written checkpoint never replaces one)."""
    if path is None:
        return
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    temporary = path.with_name(path.name + ".tmp")
    with open(temporary, "wb") as out:
        pickle.dump({"format": CHECKPOINT_FORMAT, "version": CHECKPOINT_VERSION,
                     "state": state}, out)
    os.replace(temporary, path)


def load_checkpoint(path: Path) -> State:
    """The State in checkpoint `path`; CheckpointError when it is missing or not one."""
    path = Path(path)
    if not path.is_file():
        raise CheckpointError(f"{path}: no such checkpoint file")
    try:
        with open(path, "rb") as source:
            data = pickle.load(source)
    except Exception as exc:  # noqa: BLE001 - any unreadable content is a corrupt file
        raise CheckpointError(f"{path}: not a readable optimisation checkpoint "
                              f"({type(exc).__name__})") from None
    if not (isinstance(data, dict) and data.get("format") == CHECKPOINT_FORMAT
            and isinstance(data.get("state"), State)):
        raise CheckpointError(f"{path}: not an optimisation checkpoint")
    if data.get("version") != CHECKPOINT_VERSION:
        raise CheckpointError(f"{path}: checkpoint version {data.get('version')}, expected "
                              f"{CHECKPOINT_VERSION}")
    state = data["state"]
    for schema, values in ((OptimizeSpec, state.spec), (KickSpec, state.kick)):
        try:
            schema.model_validate(values)
        except ValidationError as exc:  # written by a version with other parameters
            error = exc.errors()[0]
            where = ".".join(str(part) for part in error["loc"])
            raise CheckpointError(f"{path}: its {schema.__name__} no longer loads ({where}: "
                                  f"{error['msg']}); start a new run") from None
    return state

