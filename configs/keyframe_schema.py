"""Schemas of keyframe motions (the get-up in configs/getup.yaml) and of the keyframe kick
(configs/keyframe_kick.yaml).

A keyframe gives target angles (degrees, manufacturer sign conventions) for some joints by
name; the joints it does not name keep the previous keyframe's targets. It is reached in
`duration_s` along its `interpolation` and then held for `hold_s`.
"""
from __future__ import annotations

from typing import Literal

from pydantic import Field, field_validator

from configs.schema import Strict

INTERPOLATIONS = ("minimum_jerk", "linear")


class KeyframeSpec(Strict):
    duration_s: float = Field(gt=0)
    hold_s: float = Field(ge=0, default=0.0)
    interpolation: Literal["minimum_jerk", "linear"] = "minimum_jerk"
    balance: bool = Field(default=True, description="a motion's balance feedback acts during "
                                                    "this keyframe")
    joints_deg: dict[str, float]

    @field_validator("joints_deg")
    @classmethod
    def _known(cls, joints: dict[str, float]) -> dict[str, float]:
        from agent.interface import JOINT_NAMES

        unknown = sorted(set(joints) - set(JOINT_NAMES))
        if unknown:
            raise ValueError(f"unknown joint names {unknown}")
        return joints


class KickAlignmentSpec(Strict):
    """Where the ball must lie, in the robot frame (m; x forward, y left), and where the robot
    must face for the right foot's keyframe kick to go toward the target (mirrored for the
    left foot), and the window and heading tolerance within which the robot counts as
    aligned."""

    ball_x_m: float = Field(gt=0)
    ball_y_m: float
    window_x_m: float = Field(gt=0, description="aligned: |ball x - ball_x_m| within this")
    window_y_m: float = Field(gt=0, description="aligned: |ball y - ball_y_m| within this")
    angle_tolerance_deg: float = Field(gt=0, description="aligned: heading within this of the "
                                                         "aim")
    aim_offset_deg: float = Field(ge=-30, le=30, description="the aim: the heading, from the "
                                  "target direction, that sends the ball toward the target "
                                  "(the kick's own bias, measured)")


class OrbitSpec(Strict):
    """Walking around the ball (behaviors/ball_approach.py `waypoint`)."""

    orbit_radius_m: float = Field(gt=0, description="circle around the ball while the robot "
                                                    "is on the wrong side of it")
    direct_within_deg: float = Field(gt=0, le=90, description="nearer than this (bearing "
                                     "around the ball) to the kick pose, walk straight to it")
    orbit_step_deg: float = Field(gt=0, le=90, description="the orbit's waypoint leads the "
                                                           "robot by this bearing")


class BallApproachSpec(Strict):
    """The walk to the aligned pose around the ball (behaviors/ball_approach.py)."""

    orbit: OrbitSpec
    walk_to_pose: dict[str, float] = Field(
        default_factory=dict, description="walk_to_pose settings (configs/walk.yaml) replaced "
                                          "for the final approach")
    smoothing_s: float = Field(ge=0, description="the robot's pose from the ball is averaged "
                               "over this window while walking: the pelvis, and with it the "
                               "robot frame, sways over each support foot")
    stop_within_fraction: float = Field(gt=0, le=1, description="the walk stops once aligned "
                                        "within this fraction of the window and tolerance")
    max_attempts: int = Field(ge=1, description="approaches (walk, stop, check) before giving up")
    timeout_s: float = Field(gt=0, description="the preparation gives up after this")

    @field_validator("walk_to_pose")
    @classmethod
    def _known_walk_settings(cls, settings: dict[str, float]) -> dict[str, float]:
        from configs.walk_schema import WalkToPoseSpec

        unknown = sorted(set(settings) - set(WalkToPoseSpec.model_fields))
        if unknown:
            raise ValueError(f"unknown settings {unknown} (known: "
                             f"{sorted(WalkToPoseSpec.model_fields)})")
        return settings


class SteadySpec(Strict):
    """The open-loop kick starts only from a steady stance (IMU): after a walk the body
    sways for a while."""

    max_tilt_deg: float = Field(gt=0)
    max_rate_radps: float = Field(gt=0, description="torso angular rate about x and y")
    hold_s: float = Field(ge=0, description="steady for this long")


class KeyframeBalanceSpec(Strict):
    """The IMU ankle strategy on the support foot during the motion (the same as the
    omnidirectional kick's, configs/kick.yaml stability.ankle_gain)."""

    ankle_gain: float = Field(ge=0, description="ankle angle per rad of torso tilt")
    ankle_damping_s: float = Field(ge=0, description="ankle angle per rad/s of tilt rate")


class KeyframeKickSpec(Strict):
    """The baseline kick: a fixed keyframe motion of the right foot (mirrored for the left)
    from the stand posture, after walking to its ideal alignment."""

    motion: list[KeyframeSpec] = Field(min_length=1)
    alignment: KickAlignmentSpec
    approach: BallApproachSpec
    steady: SteadySpec
    balance: KeyframeBalanceSpec
    foot: Literal["auto", "left", "right"] = Field(description="auto: the foot whose kick pose "
                                                               "is nearer around the ball")
