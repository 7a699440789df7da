"""Schema of configs/kick_bench.yaml (the kick benchmarks' experiment design)."""
from __future__ import annotations

from typing import Literal

from pydantic import Field, model_validator

from configs.schema import Strict


class SensitivitySpec(Strict):
    direction_deg: float
    foot: Literal["left", "right"]
    x_range: tuple[float, float]
    y_range: tuple[float, float]
    step_m: float = Field(gt=0)
    accurate_error_deg: float = Field(gt=0)
    accurate_distance_fraction: float = Field(gt=0, le=1)
    nominal_trials: int = Field(ge=1, description="kicks from the nominal position whose mean "
                                "distance is the nominal")


class TrialSpec(Strict):
    settle_s: float = Field(ge=0)
    max_ball_sigma_m: float = Field(gt=0)
    rest_speed_mps: float = Field(gt=0)
    rest_hold_s: float = Field(ge=0)
    timeout_s: float = Field(gt=0)
    keyframe_timeout_s: float = Field(gt=0, description="the keyframe kick walks around the "
                                                        "ball first")
    min_kick_distance_m: float = Field(ge=0)
    min_direction_distance_m: float = Field(gt=0)
    exit_speed_after_s: float = Field(gt=0, description=(
        "the ball's exit speed is its speed this long after its last touch of the robot"))

    def timeout_for(self, kicker: str) -> float:
        """The trial's time limit (s) for the kicker."""
        return self.keyframe_timeout_s if kicker == "keyframe" else self.timeout_s


class PowerBenchSpec(Strict):
    distances_m: list[float] = Field(min_length=1)
    sweep_durations_s: list[float] = Field(min_length=2)
    tolerance: float = Field(gt=0)


class CompareKicksSpec(Strict):
    """`bench compare-kicks`: the omnidirectional and the keyframe kick on the same trials."""

    ball_m: tuple[float, float] = Field(description="ball start, robot frame (m)")
    directions_deg: list[float] = Field(min_length=1)
    trials: int = Field(ge=1)
    ball_jitter_m: float = Field(ge=0)
    success_within_deg: float = Field(gt=0, description="success: the rest point within this "
                                                         "of the target direction")
    claim_from_deg: float = Field(ge=0, description="the claim holds for |direction| at least "
                                                    "this")
    claim_speedup: float = Field(gt=0, description="... : the omni kick reaches the ball this "
                                                   "many times sooner")
    straight_trials: int = Field(ge=0, description="kicks of each kicker straight from its "
                                                   "ideal place, to show the baseline is fair")


class KickBenchSpec(Strict):
    positions: dict[str, tuple[float, float]]
    nominal_position: str
    directions_deg: list[float] = Field(min_length=1)
    trials: int = Field(ge=1)
    ball_jitter_m: float = Field(ge=0)
    foot: Literal["auto", "left", "right"]
    sensitivity: SensitivitySpec
    trial: TrialSpec
    power: PowerBenchSpec
    path_ball_m: tuple[float, float]
    path_trials: int = Field(ge=1, description="kicks per curve in bench path")
    compare: CompareKicksSpec

    @model_validator(mode="after")
    def _nominal_is_a_position(self) -> "KickBenchSpec":
        if self.nominal_position not in self.positions:
            raise ValueError(f"nominal_position {self.nominal_position!r} is not one of the "
                             f"positions {sorted(self.positions)}")
        return self

    @property
    def nominal_xy(self) -> tuple[float, float]:
        return self.positions[self.nominal_position]
