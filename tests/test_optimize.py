"""optimize kick: CMA-ES over Table 1. The same run whatever the executor and the number of
workers, resumed runs equal to uninterrupted ones, bounds kept, results placed for the right
direction, one-line errors for bad input; one short run of real kicks."""
from __future__ import annotations

import json
import pickle
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from agent.agent import KICK_CONFIG
from behaviors.kick.power import table1_for_direction
from configs import CONFIG_DIR, load
from configs.kick_schema import KickSpec
from configs.optimize_schema import OptimizeSpec
from sim.optimize.objective import accuracy_cost, candidate_stats, distance_cost
from sim.optimize.runner import Execution, Optimisation, load_checkpoint
from sim.optimize.space import SearchSpace, place_table1
from sim.parallel import JobFailed

ROOT = Path(__file__).resolve().parents[1]
DIRECTION = 45.0  # right foot: inward 45
# The synthetic objective's optimum (m, s): `a` beyond its high bound, to press on it.
TARGET = {"a": 0.20, "hP1": 0.05, "duration_s": 0.3}


def synthetic_rollout(job: dict) -> dict:
    """A cheap, deterministic stand-in for a kick: the direction error grows with the distance
    of the job's Table 1 (for DIRECTION) from TARGET, plus noise drawn from the job's seed."""
    table1 = table1_for_direction(KickSpec.model_validate(job["kick"]), DIRECTION)
    miss = sum(abs(getattr(table1, k) - v) / v for k, v in TARGET.items())
    noise = np.random.default_rng(job["seed"]).normal(0.0, 0.2)
    return {"kicked": True, "fell": False, "reason": None, "error_deg": 10.0 * miss + noise,
            "distance_m": 1.0, "resulting_direction_deg": None, "foot": "right",
            "ball_start_m": list(job["ball_xy"]), "seed": job["seed"], "table1": table1.model_dump()}


def broken_in_generation_2(job: dict) -> dict:
    """Fails for good in the rollouts of generation 2 (told by a marker in the job's kick)."""
    if job["kick"]["table1"]["b"] == -1.0:
        raise RuntimeError("simulated crash")
    return synthetic_rollout(job)


@pytest.fixture(scope="module")
def spec() -> OptimizeSpec:
    """configs/optimize.yaml with small generations: 4 candidates x 2 trials, 2 baseline, a
    selection of 4 finalists (hand-tuned, 2 best, the mean) x 2 trials."""
    full = load(OptimizeSpec, CONFIG_DIR / "optimize.yaml")
    return full.model_copy(update={
        "cma": full.cma.model_copy(update={"population": 4, "trials_per_candidate": 2}),
        "selection": full.selection.model_copy(update={"candidates": 2, "include_mean": True,
                                                       "trials": 2}),
        "defaults": full.defaults.model_copy(update={"baseline_trials": 2})})


@pytest.fixture(scope="module")
def kick() -> KickSpec:
    return load(KickSpec, KICK_CONFIG)


def optimise(spec, kick, budget, execution, rollout=synthetic_rollout, checkpoint=None,
             seed=5) -> Optimisation:
    run = Optimisation.start("accuracy", DIRECTION, seed, budget, spec, kick, rollout=rollout)
    run.run(execution, checkpoint, progress=False)
    return run


def outcome(run: Optimisation):
    """What must not depend on the executor: every candidate and objective, and the best."""
    s = run.state
    return ([(c["x"], c["objective"]) for h in s.history for c in h["candidates"]],
            s.baseline["objective"], s.best["params"], s.best["objective"], s.rollouts,
            [(f["source"], f["objective"]) for f in s.selection["finalists"]], run.result["params"])


def test_the_run_is_the_same_on_ray_the_pool_and_one_process(ray_local, spec, kick):
    one = optimise(spec, kick, 24, Execution("local", None, 1))
    pool = optimise(spec, kick, 24, Execution("local", None, 2))
    ray = optimise(spec, kick, 24, Execution("ray", None, 2))
    assert outcome(one) == outcome(pool) == outcome(ray)
    assert one.state.generation == 3 and one.state.rollouts == 2 + 3 * 8 + 4 * 2
    other_seed = Optimisation.start("accuracy", DIRECTION, 6, 8, spec, kick,
                                    rollout=synthetic_rollout)
    other_seed.run(Execution("local", None, 1), progress=False)
    assert other_seed.state.history[0]["objectives"] != one.state.history[0]["objectives"]


def test_rollout_seeds_come_from_seed_generation_and_index(spec, kick):
    from sim.optimize.rollout import rollout_seed

    run = optimise(spec, kick, 8, Execution("local", None, 1))
    seeds = [r["seed"] for c in run.state.history[0]["candidates"] for r in c["rollouts"]]
    assert seeds == [rollout_seed(5, 1, i) for i in range(8)]
    assert [r["seed"] for r in run.state.baseline["rollouts"]] == [rollout_seed(5, 0, i)
                                                                   for i in range(2)]


def test_the_selection_runs_finalists_on_common_seeds_and_keeps_the_best(spec, kick):
    from sim.optimize.rollout import rollout_seed

    run = optimise(spec, kick, 8 * 3, Execution("local", None, 1))
    finalists = run.state.selection["finalists"]
    assert [f["source"] for f in finalists][0] == "hand-tuned"
    assert finalists[-1]["source"] == "CMA-ES mean" and len(finalists) == 4
    sampled = sorted(c["objective"] for h in run.state.history for c in h["candidates"])
    assert [f["sampled_objective"] for f in finalists[1:3]] == sampled[:2]
    for f in finalists:  # every finalist on the same seeds, of generation 4
        assert [r["seed"] for r in f["rollouts"]] == [rollout_seed(5, 4, t) for t in range(2)]
    assert run.result["objective"] == min(f["objective"] for f in finalists)
    written = {k: getattr(table1_for_direction(run.best_kick(), DIRECTION), k)
               for k in run.result["params"]}
    assert written == pytest.approx(run.result["params"])
    summary = run.summary(Execution("local", None, 1))
    assert summary["best_objective"] == run.result["objective"]
    assert summary["best_source"] == run.result["source"]


def test_a_resumed_run_with_a_larger_budget_equals_the_uninterrupted_run(tmp_path, spec, kick):
    whole = optimise(spec, kick, 32, Execution("local", None, 2))
    first = optimise(spec, kick, 8, Execution("local", None, 2), checkpoint=tmp_path / "c.pkl")
    assert load_checkpoint(tmp_path / "c.pkl").generation == 1 == first.state.generation
    resumed = Optimisation.resume(tmp_path / "c.pkl", budget=32, rollout=synthetic_rollout)
    resumed.run(Execution("local", None, 1), tmp_path / "c.pkl", progress=False)
    same = lambda run: outcome(run)[:4] + outcome(run)[5:]  # noqa: E731
    assert same(resumed) == same(whole)
    # the first run's selection (4 finalists x 2) was spent, and the resumed run selected anew
    assert resumed.state.rollouts == whole.state.rollouts + 4 * 2
    assert load_checkpoint(tmp_path / "c.pkl").generation == 4
    assert load_checkpoint(tmp_path / "c.pkl").selection is not None


def test_a_run_stopped_by_a_crash_resumes_from_its_last_checkpoint(tmp_path, spec, kick,
                                                                   monkeypatch):
    whole = optimise(spec, kick, 24, Execution("local", None, 2))
    from sim.optimize import runner

    real_place = runner.place_table1
    calls = {"generation": 0}

    def marked(kick_spec, inward, values):  # generation 2's candidates carry the crash marker
        placed = real_place(kick_spec, inward, values)
        if calls["generation"] == 2:
            placed = placed.model_copy(update={"table1": placed.table1.model_copy(
                update={"b": -1.0})})
        return placed

    real_generation = Optimisation._run_generation

    def counting(self, generation, execution, bar):
        calls["generation"] = generation
        return real_generation(self, generation, execution, bar)

    monkeypatch.setattr(runner, "place_table1", marked)
    monkeypatch.setattr(Optimisation, "_run_generation", counting)
    with pytest.raises(JobFailed, match="simulated crash"):
        optimise(spec, kick, 24, Execution("local", None, 2), rollout=broken_in_generation_2,
                 checkpoint=tmp_path / "c.pkl")
    monkeypatch.undo()
    assert load_checkpoint(tmp_path / "c.pkl").generation == 1
    resumed = Optimisation.resume(tmp_path / "c.pkl", rollout=synthetic_rollout)
    resumed.run(Execution("local", None, 2), tmp_path / "c.pkl", progress=False)
    assert outcome(resumed) == outcome(whole)


def test_candidates_stay_within_the_bounds_and_the_search_improves(spec, kick):
    run = optimise(spec, kick, 8 * 12, Execution("local", None, 2))
    space = SearchSpace.from_spec(spec)
    params = [c["rollouts"][0]["table1"] for h in run.state.history for c in h["candidates"]]
    for name, low, high in zip(space.names, space.low, space.high):
        values = [p[name] for p in params]
        assert low <= min(values) and max(values) <= high, name
    assert max(p["a"] for p in params) > 0.13  # pressed against the high bound of a (0.14)
    assert run.state.best["objective"] < 0.6 * run.state.baseline["objective"]  # floor: 0.31


def test_normalised_coordinates_round_trip_and_reject_values_outside(spec):
    space = SearchSpace.from_spec(spec)
    values = {n: (lo + hi) / 2 for n, lo, hi in zip(space.names, space.low, space.high)}
    assert space.normalised(values) == pytest.approx(np.full(len(space.names), 0.5))
    assert space.physical(space.normalised(values)) == pytest.approx(values)
    with pytest.raises(ValueError, match="a = 0.5 not in"):
        space.normalised({**values, "a": 0.5})


def test_the_result_is_placed_for_its_direction_only(kick):
    values = {"a": 0.1, "b": 0.06, "hP0": 0.05, "hP1": 0.05, "hP2": 0.03, "hP3": 0.04,
              "duration_s": 0.3, "strike_shift_m": 0.01}
    at_45 = place_table1(kick, 45.0, values)
    assert {k: getattr(table1_for_direction(at_45, 45.0), k) for k in values} == pytest.approx(values)
    for other in (0.0, 90.0, -45.0):
        assert table1_for_direction(at_45, other) == table1_for_direction(kick, other)
    forward = place_table1(kick, 0.0, values)
    assert {k: getattr(forward.table1, k) for k in values} == pytest.approx(values)
    for other in (45.0, 90.0):  # the other entries keep the values they had
        assert table1_for_direction(forward, other) == table1_for_direction(kick, other)


def test_costs_penalise_falls_refusals_and_misses(spec):
    acc, dist = spec.objectives.accuracy, spec.objectives.distance
    good = {"kicked": True, "fell": False, "error_deg": -3.0, "distance_m": 1.2}
    assert accuracy_cost(good, acc) == 3.0
    assert accuracy_cost({**good, "fell": True}, acc) == 3.0 + acc.fall_penalty_deg
    assert accuracy_cost({**good, "kicked": False}, acc) == acc.refusal_penalty_deg
    assert accuracy_cost({**good, "distance_m": 0.1}, acc) == acc.refusal_penalty_deg
    assert distance_cost({**good, "error_deg": 1.0}, dist) == -1.2
    assert distance_cost(good, dist) == pytest.approx(-1.2 + dist.error_weight_m_per_deg * 1.0)
    assert distance_cost({**good, "kicked": False}, dist) == dist.refusal_penalty_m
    stats = candidate_stats("accuracy", [good, {**good, "error_deg": 5.0}], spec.objectives)
    assert stats["objective"] == 4.0 and stats["max_abs_error_deg"] == 5.0


def test_throughput_scales_with_workers_on_a_sleeping_job():
    # The local pool forks per run_many, about 0.1 to 0.2 s on a loaded 2-core machine, inside
    # the timing; jobs of 0.3 s (real rollouts take seconds) keep that start-up a small part of
    # the two-worker wall time, so the ratio measures the scaling rather than the fork.
    from sim.benchmarks.optimize_throughput import measure

    result = measure(_sleep, list(range(8)), [1, 2], "local")
    assert [r["workers"] for r in result["rows"]] == [1, 2]
    assert result["ratio"] > 1.6


def _sleep(job):
    import time

    time.sleep(0.3)
    return job


def cli(*args, timeout=120):
    return subprocess.run([sys.executable, "run_agent.py", *map(str, args)], cwd=ROOT,
                          capture_output=True, text=True, timeout=timeout)


@pytest.mark.parametrize("args, message", [
    (("--objective", "speed"), "argument --objective: invalid choice: 'speed'"),
    (("--objective", "accuracy", "--direction", "left"), "--direction: expected 1"),
    (("--objective", "accuracy", "--direction", "200"), "--direction: expected degrees in"),
    (("--objective", "accuracy", "--budget", "0"), "--budget: expected a number of at least 1"),
    (("--objective", "accuracy", "--budget", "3"), "--budget: a budget of 3 rollouts is less"),
    (("--objective", "accuracy", "--address", "auto"), "--address: a Ray cluster's address "
                                                       "needs --executor ray"),
    (("--objective", "accuracy", "--executor", "ray", "--address", "nohost"),
     "--address: expected auto or HOST:PORT"),
    (("--direction", "10"), "--objective: required"),
    (("--resume", "missing.pkl"), "--resume: missing.pkl: no such checkpoint file"),
])
def test_bad_input_is_one_line_and_exit_2(args, message):
    result = cli("optimize", "kick", *args)
    assert result.returncode == 2, result.stderr
    assert message in result.stderr
    assert len(result.stderr.strip().splitlines()) == 1, result.stderr
    assert "Traceback" not in result.stderr


@pytest.mark.parametrize("content", [b"not a pickle", pickle.dumps({"format": "other"})])
def test_a_corrupt_checkpoint_is_one_line_and_exit_2(tmp_path, content):
    path = tmp_path / "bad.pkl"
    path.write_bytes(content)
    result = cli("optimize", "kick", "--resume", path)
    assert result.returncode == 2
    assert f"--resume: {path}: not" in result.stderr and "checkpoint" in result.stderr
    assert len(result.stderr.strip().splitlines()) == 1, result.stderr


def test_a_checkpoint_whose_kick_parameters_no_longer_load_is_one_line_and_exit_2(
        tmp_path, spec, kick):
    """A checkpoint written before a kick parameter was added (phases.carry_speed_mps)."""
    optimise(spec, kick, 8, Execution("local", None, 1), checkpoint=tmp_path / "c.pkl")
    data = pickle.loads((tmp_path / "c.pkl").read_bytes())
    del data["state"].kick["phases"]["carry_speed_mps"]
    (tmp_path / "c.pkl").write_bytes(pickle.dumps(data))
    result = cli("optimize", "kick", "--resume", tmp_path / "c.pkl")
    assert result.returncode == 2, result.stderr
    assert "KickSpec no longer loads (phases.carry_speed_mps: Field required)" in result.stderr
    assert len(result.stderr.strip().splitlines()) == 1, result.stderr


def test_resume_rejects_other_run_settings(tmp_path, spec, kick):
    optimise(spec, kick, 8, Execution("local", None, 1), checkpoint=tmp_path / "c.pkl")
    result = cli("optimize", "kick", "--resume", tmp_path / "c.pkl", "--objective", "distance")
    assert result.returncode == 2
    assert "--objective: the checkpoint" in result.stderr and "accuracy, not distance" in result.stderr


@pytest.mark.slow
def test_real_kicks_optimise_and_the_result_loads_everywhere(tmp_path):
    """One generation of 4 real kicks (+1 hand-tuned, +2 in the selection: the hand-tuned and
    the best candidate) on the local pool, end to end."""
    config = tmp_path / "optimize.yaml"
    text = (CONFIG_DIR / "optimize.yaml").read_text()
    for old, new in (("population: 8 ", "population: 4 "),
                     ("trials_per_candidate: 2", "trials_per_candidate: 1"),
                     ("baseline_trials: 8", "baseline_trials: 1"),
                     ("candidates: 3", "candidates: 1"), ("include_mean: true", "include_mean: false"),
                     ("trials: 8", "trials: 1")):
        assert old in text
        text = text.replace(old, new)
    config.write_text(text)
    out, summary = tmp_path / "kick.yaml", tmp_path / "opt.json"
    result = cli("optimize", "kick", "--objective", "accuracy", "--direction", "45", "--budget",
                 4, "--workers", 2, "--config", config, "--out", out, "--json", summary,
                 "--plot", tmp_path / "opt.png", timeout=600)
    assert result.returncode == 0, result.stderr
    data = json.loads(summary.read_text())
    s = data["summary"]
    for key in ("initial_objective", "best_objective", "rollouts", "rollouts_per_s", "executor",
                "workers", "best_params", "initial_params"):
        assert key in s
    assert s["rollouts"] == 7 and s["executor"] == "local" and s["workers"] == 2
    rollouts = data["baseline"]["rollouts"] + [r for c in data["history"][0]["candidates"]
                                               for r in c["rollouts"]]
    assert len(rollouts) == 5 and all(r["foot"] in ("right", None) for r in rollouts)
    assert len({r["seed"] for r in rollouts}) == 5
    assert (tmp_path / "opt.png").stat().st_size > 1000
    written = load(KickSpec, out)  # the result is a KickSpec with the best values for 45 deg
    placed = table1_for_direction(written, 45.0)
    assert {k: getattr(placed, k) for k in s["best_params"]} == pytest.approx(s["best_params"])
    kicked = cli("kick", "--ball", "0.15,-0.05", "--direction", "45", "--no-walk", "--params", out)
    assert kicked.returncode == 0, kicked.stderr


def test_match_params_reach_every_agents_kick(tmp_path, kick):
    from sim.match import MatchSettings, build
    from sim.optimize.report import write_params

    values = {"a": 0.1, "b": 0.06, "hP0": 0.05, "hP1": 0.05, "hP2": 0.03, "hP3": 0.04,
              "duration_s": 0.3, "strike_shift_m": 0.01}
    path = tmp_path / "kick.yaml"
    write_params(place_table1(kick, 45.0, values), path,
                 {"inward_deg": 45.0, "objective": "accuracy", "direction_deg": 45.0, "seed": 0,
                  "budget": 8, "foot": "right", "initial_objective": 5.0, "best_objective": 4.0,
                  "best_source": "test"})
    simulation, _ = build(MatchSettings(field="spl", team_size=1, duration_s=0.1,
                                        params=path, agent_processes=1))  # agents inspected here
    try:
        for player in simulation.players:
            used = player.agent.behaviors.behaviors["kick"].spec
            assert table1_for_direction(used, 45.0).a == pytest.approx(0.1)
    finally:
        simulation.close()
