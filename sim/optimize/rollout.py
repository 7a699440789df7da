"""One rollout: a full simulated kick with a candidate's Table 1, from noisy perception.

A rollout job is a plain dict (picklable, the same for every executor):
``{"kick": KickSpec as a dict, "ball_xy": (x, y) m in the robot frame, "direction_deg": deg,
"foot": "left" | "right", "seed": int, "noise": bool}``. Its seed comes from (run seed,
generation, index) alone, and it draws the ball's jitter and the simulation's sensor noise, so a
rollout's result does not depend on which worker runs it, or when.
"""
from __future__ import annotations

from configs.kick_schema import KickSpec
from configs.optimize_schema import RolloutSpec
from sim.benchmarks.kick import jittered, trial_seed

RESULT_KEYS = ("kicked", "fell", "reason", "error_deg", "distance_m", "resulting_direction_deg",
               "foot", "ball_start_m", "seed")


def rollout_seed(seed: int, generation: int, index: int) -> int:
    """The seed of rollout `index` of `generation` in a run with seed `seed`."""
    return trial_seed(seed, generation, index)


def make_job(kick: KickSpec, spec: RolloutSpec, direction_deg: float, seed: int) -> dict:
    """The rollout job of a kick toward `direction_deg` with parameters `kick`."""
    return {"kick": kick.model_dump(mode="json"),
            "ball_xy": tuple(jittered(spec.ball_m, spec.ball_jitter_m, seed)),
            "direction_deg": direction_deg, "foot": spec.foot, "seed": seed,
            "noise": spec.sensor_noise}


def kick_rollout(job: dict) -> dict:
    """Run the job's kick (no walk to a ball spot) and return the result's RESULT_KEYS."""
    from sim.kick_trial import KickTrial, kick_params_files, run_kick_trial

    with kick_params_files() as write:
        result = run_kick_trial(KickTrial(
            ball_xy=tuple(job["ball_xy"]), direction_deg=job["direction_deg"], foot=job["foot"],
            seed=job["seed"], noise=job["noise"], params_path=write(KickSpec.model_validate(job["kick"])),
            reposition=False))
    return {key: result.get(key) for key in RESULT_KEYS}
