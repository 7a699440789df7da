"""Schemas of configs/walk.yaml (walk, walk to pose) and configs/getup.yaml (fall, get-up).

Units are SI unless a key's name says otherwise (`*_deg`); see the YAML files for the meaning
of every parameter.
"""
from __future__ import annotations

from pydantic import Field, model_validator

from configs.keyframe_schema import KeyframeSpec
from configs.schema import Strict


# --- walk ----------------------------------------------------------------------------------

class WalkLimitsSpec(Strict):
    max_forward_mps: float = Field(gt=0)
    max_backward_mps: float = Field(gt=0)
    max_sideways_mps: float = Field(gt=0)
    max_turn_radps: float = Field(gt=0)
    acceleration_mps2: float = Field(gt=0)
    angular_acceleration_radps2: float = Field(gt=0)
    deceleration_factor: float = Field(ge=1)
    combination_norm: float = Field(ge=1)


class WalkTimingSpec(Strict):
    step_duration_s: float = Field(gt=0)
    double_support_fraction: float = Field(ge=0, lt=1)
    start_delay_s: float = Field(ge=0)
    start_shift_s: float = Field(gt=0)
    start_hold_s: float = Field(ge=0)
    stop_shift_s: float = Field(gt=0)
    rest_settle_s: float = Field(ge=0)
    start_blend_s: float = Field(ge=0)


class WalkStanceSpec(Strict):
    foot_separation_m: float = Field(gt=0)
    pelvis_height_m: float = Field(gt=0)
    torso_pitch_deg: float
    torso_pitch_per_mps_deg: float
    zmp_offset_x_m: float
    zmp_inward_m: float


class WalkSwingSpec(Strict):
    height_m: float = Field(ge=0)
    height_per_mps: float = Field(ge=0)
    landing_fraction: float = Field(gt=0, le=1)
    height_shape: float = Field(gt=0)
    touchdown_fraction: float = Field(gt=0, le=1)

    @model_validator(mode="after")
    def _lands_after_arriving(self) -> "WalkSwingSpec":
        if self.touchdown_fraction < self.landing_fraction:
            raise ValueError("touchdown_fraction must not be below landing_fraction")
        return self


class WalkPreviewSpec(Strict):
    horizon_s: float = Field(gt=0)
    gravity_mps2: float = Field(gt=0)
    error_weight: float = Field(gt=0)
    input_weight: float = Field(gt=0)
    riccati_max_iterations: int = Field(ge=1)
    riccati_tolerance: float = Field(gt=0)
    com_model_iterations: int = Field(ge=0)


class WalkBalanceSpec(Strict):
    gyro_filter: float = Field(gt=0, le=1)
    ankle_pitch_per_radps: float
    ankle_roll_per_radps: float
    ankle_roll_sideways_extra_per_radps: float
    hip_pitch_per_radps: float
    hip_roll_per_radps: float
    tilt_pitch_gain: float
    tilt_roll_gain: float
    tilt_deadband_deg: float = Field(ge=0)
    give_way_tilt_deg: float = Field(gt=0)
    step_pitch_gain_m_per_rad: float
    step_pitch_rate_gain_m_per_radps: float
    step_adjust_max_m: float = Field(ge=0)
    step_pitch_deadband_deg: float = Field(ge=0)
    step_roll_gain_m_per_rad: float
    step_roll_rate_gain_m_per_radps: float
    step_adjust_max_lateral_m: float = Field(ge=0)
    step_roll_full_sideways_mps: float = Field(ge=0)
    heading_gain_per_s: float = Field(ge=0)
    heading_correction_max_radps: float = Field(ge=0)
    heading_hold_max_turn_radps: float = Field(ge=0)


class WalkFootForceSpec(Strict):
    enabled: bool
    contact_n: float = Field(gt=0)
    earliest_landing_fraction: float = Field(ge=0, le=1)


class WalkArmsSpec(Strict):
    shoulder_pitch_deg: float
    shoulder_roll_deg: float
    elbow_roll_deg: float
    swing_per_m: float


class WalkSpec(Strict):
    """The omnidirectional walk (section `walk` of configs/walk.yaml)."""

    limits: WalkLimitsSpec
    timing: WalkTimingSpec
    stance: WalkStanceSpec
    swing: WalkSwingSpec
    preview: WalkPreviewSpec
    balance: WalkBalanceSpec
    foot_forces: WalkFootForceSpec
    arms: WalkArmsSpec


class WalkToPoseSpec(Strict):
    """Walk to a pose (section `walk_to_pose` of configs/walk.yaml)."""

    position_tolerance_m: float = Field(gt=0)
    angle_tolerance_deg: float = Field(gt=0)
    position_gain_per_s: float = Field(gt=0)
    angle_gain_per_s: float = Field(gt=0)
    slow_down_distance_m: float = Field(gt=0)
    min_speed_fraction: float = Field(ge=0, le=1)
    face_target_beyond_m: float = Field(ge=0)
    align_within_m: float = Field(ge=0)
    hysteresis: float = Field(ge=1)
    obstacle_stop_m: float = Field(gt=0, description="no approach to another robot nearer "
                                   "than this (centre to centre), when obstacles are given")
    obstacle_influence_m: float = Field(gt=0, description="the approach is reduced from this "
                                        "distance on")

    @model_validator(mode="after")
    def _influence_beyond_stop(self) -> "WalkToPoseSpec":
        if self.obstacle_influence_m <= self.obstacle_stop_m:
            raise ValueError(f"obstacle_influence_m ({self.obstacle_influence_m}) must be larger "
                             f"than obstacle_stop_m ({self.obstacle_stop_m})")
        return self


class WalkBenchSpec(Strict):
    """`bench walk` settings (section `bench` of configs/walk.yaml)."""

    field: str
    settle_s: float = Field(ge=0)
    ramp_s: float = Field(ge=0)
    hold_s: float = Field(gt=0)
    forward_commands_mps: list[float]
    backward_commands_mps: list[float]
    sideways_commands_mps: list[float]
    turn_commands_radps: list[float]
    soak_s: float = Field(gt=0)
    soak_change_min_s: float = Field(gt=0)
    soak_change_max_s: float = Field(gt=0)
    soak_stop_probability: float = Field(ge=0, le=1)
    getup_trials_per_side: int = Field(ge=0)
    push_min_radps: float = Field(gt=0)
    push_max_radps: float = Field(gt=0)
    push_spread_deg: float = Field(ge=0)
    getup_timeout_s: float = Field(gt=0)
    upright_tilt_deg: float = Field(gt=0)
    upright_height_fraction: float = Field(gt=0, le=1)
    upright_hold_s: float = Field(ge=0)


class WalkConfig(Strict):
    """configs/walk.yaml."""

    walk: WalkSpec
    walk_to_pose: WalkToPoseSpec
    bench: WalkBenchSpec


# --- fall and get-up -----------------------------------------------------------------------

class FallSpec(Strict):
    falling_tilt_deg: float = Field(gt=0, lt=90)
    falling_tilt_rate_radps: float = Field(ge=0)
    certain_tilt_deg: float = Field(gt=0, lt=180)
    lying_tilt_deg: float = Field(gt=0, lt=180)
    lying_still_radps: float = Field(gt=0)
    lying_still_s: float = Field(ge=0)
    max_fall_s: float = Field(gt=0)
    posture_blend_s: float = Field(gt=0)
    front_posture_deg: dict[str, float]
    back_posture_deg: dict[str, float]


class GetupSpec(Strict):
    success_tilt_deg: float = Field(gt=0)
    retry_limit: int = Field(ge=0)
    # motions that may follow one another within an attempt when a motion leaves the robot
    # lying on another side (a roll: the back get-up onto the front, the side roll)
    chain_limit: int = Field(ge=0)
    # lying on the front with the IMU tilt beyond this: flat on the chest (not propped on the
    # forearms), so ``front_flat`` (lift onto the forearms) plays before ``front``
    front_flat_tilt_deg: float = Field(gt=0, lt=180)
    front: list[KeyframeSpec]
    front_flat: list[KeyframeSpec]
    back: list[KeyframeSpec]
    side_roll: list[KeyframeSpec]

    @model_validator(mode="after")
    def _non_empty(self) -> "GetupSpec":
        empty = [key for key in ("front", "front_flat", "back", "side_roll") if not getattr(self, key)]
        if empty:
            raise ValueError(f"getup.{', getup.'.join(empty)}: need at least one keyframe")
        return self


class GetupConfig(Strict):
    """configs/getup.yaml."""

    fall: FallSpec
    getup: GetupSpec
