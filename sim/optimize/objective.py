"""The objectives (minimised): a rollout's cost and a candidate's objective.

A rollout result has `kicked`, `fell`, `error_deg` (deg, None when the ball moved too little to
give a direction) and `distance_m` (m), as sim/kick_trial.py returns them. The penalties and
tolerances are configs/optimize.yaml's `objectives`.
"""
from __future__ import annotations

import numpy as np

from configs.optimize_schema import AccuracySpec, DistanceSpec, ObjectivesSpec

OBJECTIVES = ("accuracy", "distance")
UNITS = {"accuracy": "mean |direction error| (deg) with penalties",
         "distance": "-(mean distance, m) with penalties"}


def accuracy_cost(result: dict, spec: AccuracySpec) -> float:
    """|direction error| (deg); refusal_penalty_deg when not kicked or too short; + fall."""
    usable = (result["kicked"] and result["error_deg"] is not None
              and result["distance_m"] >= spec.min_distance_m)
    cost = abs(result["error_deg"]) if usable else spec.refusal_penalty_deg
    return cost + (spec.fall_penalty_deg if result["fell"] else 0.0)


def distance_cost(result: dict, spec: DistanceSpec) -> float:
    """-distance (m) + weight x error beyond max_error_deg; refusal_penalty_m; + fall."""
    if not result["kicked"]:
        cost = spec.refusal_penalty_m
    else:
        error = abs(result["error_deg"]) if result["error_deg"] is not None else 180.0
        cost = (-result["distance_m"]
                + spec.error_weight_m_per_deg * max(0.0, error - spec.max_error_deg))
    return cost + (spec.fall_penalty_m if result["fell"] else 0.0)


def rollout_cost(objective: str, result: dict, spec: ObjectivesSpec) -> float:
    if objective == "accuracy":
        return accuracy_cost(result, spec.accuracy)
    if objective == "distance":
        return distance_cost(result, spec.distance)
    raise ValueError(f"objective must be one of {OBJECTIVES}, got {objective!r}")


def candidate_stats(objective: str, results: list[dict], spec: ObjectivesSpec) -> dict:
    """A candidate's objective (mean cost of its rollouts) and what it is made of."""
    kicked = [r for r in results if r["kicked"]]
    errors = [abs(r["error_deg"]) for r in kicked if r["error_deg"] is not None]
    return {
        "objective": float(np.mean([rollout_cost(objective, r, spec) for r in results])),
        "kicked": len(kicked), "falls": sum(bool(r["fell"]) for r in results),
        "mean_abs_error_deg": float(np.mean(errors)) if errors else None,
        "max_abs_error_deg": float(np.max(errors)) if errors else None,
        "mean_distance_m": (float(np.mean([r["distance_m"] for r in kicked]))
                            if kicked else None),
    }
