"""Schema of configs/optimize.yaml: CMA-ES over the kick's Table 1 (issue 9)."""
from __future__ import annotations

from typing import Literal

from pydantic import Field, field_validator, model_validator

from configs.schema import Strict

# The Table 1 values CMA-ES may search (footOrientation is chosen by the planner).
SEARCHABLE = ("a", "b", "hP0", "hP1", "hP2", "hP3", "duration_s", "strike_shift_m",
              "sole_swing_deg")


class CmaSpec(Strict):
    sigma0: float = Field(gt=0, le=1, description="initial step size, normalised coordinates")
    population: int = Field(ge=2, description="candidates per generation")
    trials_per_candidate: int = Field(ge=1, description="rollouts per candidate")


class SelectionSpec(Strict):
    candidates: int = Field(ge=0, description="best sampled candidates run again")
    include_mean: bool = Field(description="... and the last generation's CMA-ES mean")
    trials: int = Field(ge=1, description="rollouts of each finalist, the same seeds for all")


class RolloutSpec(Strict):
    ball_m: tuple[float, float] = Field(description="ball start, robot frame (m)")
    foot: Literal["left", "right"]
    ball_jitter_m: float = Field(ge=0)
    sensor_noise: bool


class DefaultsSpec(Strict):
    direction_deg: float = Field(ge=-180, le=180)
    budget: int = Field(ge=1, description="rollouts of the CMA-ES generations")
    workers: int = Field(ge=1)
    baseline_trials: int = Field(ge=1, description="rollouts of the hand-tuned parameters")


class AccuracySpec(Strict):
    min_distance_m: float = Field(ge=0)
    refusal_penalty_deg: float = Field(ge=0)
    fall_penalty_deg: float = Field(ge=0)


class DistanceSpec(Strict):
    max_error_deg: float = Field(ge=0)
    error_weight_m_per_deg: float = Field(ge=0)
    refusal_penalty_m: float
    fall_penalty_m: float = Field(ge=0)


class ObjectivesSpec(Strict):
    accuracy: AccuracySpec
    distance: DistanceSpec


class ThroughputSpec(Strict):
    rollouts: int = Field(ge=1)
    workers: list[int] = Field(min_length=2)
    goal_ratio: float = Field(gt=0)

    @field_validator("workers")
    @classmethod
    def _increasing(cls, value: list[int]) -> list[int]:
        if value != sorted(set(value)) or value[0] < 1:
            raise ValueError("workers must be increasing whole numbers from at least 1")
        return value


class OptimizeSpec(Strict):
    parameters: dict[str, tuple[float, float]] = Field(min_length=1)
    cma: CmaSpec
    selection: SelectionSpec
    rollout: RolloutSpec
    defaults: DefaultsSpec
    retries: int = Field(ge=0, description="re-runs of a failed job before the run stops")
    objectives: ObjectivesSpec
    throughput: ThroughputSpec

    @model_validator(mode="after")
    def _known_and_ordered(self) -> "OptimizeSpec":
        unknown = sorted(set(self.parameters) - set(SEARCHABLE))
        if unknown:
            raise ValueError(f"parameters: unknown Table 1 values {unknown} (searchable: "
                             f"{list(SEARCHABLE)})")
        for name, (low, high) in self.parameters.items():
            if not low < high:
                raise ValueError(f"parameters.{name}: the low bound must be below the high one, "
                                 f"got [{low}, {high}]")
        return self
