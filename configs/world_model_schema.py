"""Schema of configs/world_model.yaml: the world model's estimators (ball, self pose, players,
team messages, head control). Units SI unless a key's name says otherwise."""
from __future__ import annotations

from typing import Literal

from pydantic import Field, model_validator

from configs.schema import Strict


class RollingSpec(Strict):
    """Deceleration of a freely rolling ball as a function of its speed: piecewise linear
    between the knots (measured in the simulator: `bench world-model --measure-ball`)."""

    speeds_mps: list[float] = Field(min_length=2)
    deceleration_mps2: list[float] = Field(min_length=2)

    @model_validator(mode="after")
    def _table(self) -> "RollingSpec":
        if len(self.speeds_mps) != len(self.deceleration_mps2):
            raise ValueError("speeds_mps and deceleration_mps2 need the same length")
        if self.speeds_mps[0] != 0.0 or any(b <= a for a, b in zip(self.speeds_mps,
                                                                      self.speeds_mps[1:])):
            raise ValueError("speeds_mps must start at 0 and increase")
        if any(d <= 0 for d in self.deceleration_mps2):
            raise ValueError("decelerations must be positive")
        return self


class BallTrackerSpec(Strict):
    radius: float = Field(gt=0)
    on_ground_method: Literal["distance", "sphere", "ray"]
    rolling: RollingSpec
    # Process noise: white acceleration, growing with speed (the friction model's misfit).
    acceleration_sigma_mps2: float = Field(gt=0)
    acceleration_sigma_per_speed: float = Field(ge=0, description="(m/s^2) per (m/s)")
    # Measurement noise of a ball position derived from vision (robot frame).
    distance_sigma_percent: float = Field(ge=0)
    angle_sigma_deg: float = Field(ge=0)
    tilt_sigma_deg: float = Field(ge=0, description="torso tilt estimate error")
    floor_sigma_m: float = Field(gt=0, description="calibration and kinematic errors")
    # Odometry noise: fraction of the translation and rotation of the robot frame.
    odometry_translation_fraction: float = Field(ge=0)
    odometry_rotation_fraction: float = Field(ge=0)
    initial_speed_sigma_mps: float = Field(gt=0)
    gate_chi2: float = Field(gt=0, description="Mahalanobis gate on the 2D innovation")
    max_rejections: int = Field(ge=1, description="consecutive rejections before a reset")
    max_speed_mps: float = Field(gt=0)
    lost_after_s: float = Field(gt=0, description="estimate dropped when unseen this long")
    frame_jump_m: float = Field(gt=0, description="a pose change this far from the odometry "
                                "is a relocalisation, not a motion")
    frame_jump_deg: float = Field(gt=0)


class VisionErrorSpec(Strict):
    """Noise of a point seen by the camera and put in the robot frame (used for landmarks,
    line ends and players)."""

    distance_sigma_percent: float = Field(ge=0)
    angle_sigma_deg: float = Field(ge=0)
    tilt_sigma_deg: float = Field(ge=0, description="torso tilt estimate error")
    floor_sigma_m: float = Field(gt=0)


class LocalisationSpec(Strict):
    vision: VisionErrorSpec
    # odometry noise per cycle: sigma = base + fraction * motion
    odometry_translation_fraction: float = Field(ge=0)
    odometry_rotation_fraction: float = Field(ge=0)
    odometry_base_sigma_m: float = Field(ge=0)
    odometry_base_sigma_deg: float = Field(ge=0)
    landmark_gate_chi2: float = Field(gt=0)
    line_gate_chi2: float = Field(gt=0)
    line_min_length_m: float = Field(gt=0)
    line_max_distance_m: float = Field(gt=0, description="association: end to field line")
    line_max_angle_deg: float = Field(gt=0)
    line_max_range_m: float = Field(gt=0, description="lines farther than this are ignored")
    line_max_count: int = Field(ge=0, description="the nearest segments used per update")
    line_every_updates: int = Field(ge=0, description="lines fused every n-th vision update "
                                    "(and whenever fewer than 2 landmarks fit); 0: never")
    line_end_margin_m: float = Field(ge=0)
    # relocalisation from landmarks accumulated over a window of odometry
    relocalise_window_s: float = Field(gt=0)
    relocalise_max_residual_m: float = Field(gt=0)
    relocalise_min_spread_m: float = Field(gt=0)
    lost_after_rejected_updates: int = Field(ge=1)
    reset_sigma_m: float = Field(gt=0)
    reset_sigma_deg: float = Field(gt=0)
    after_fall_sigma_m: float = Field(gt=0)
    after_fall_sigma_deg: float = Field(gt=0)
    localised_max_sigma_m: float = Field(gt=0)


class PlayersSpec(Strict):
    vision: VisionErrorSpec
    merge_distance_m: float = Field(gt=0, description="observations this close are one player")
    forget_after_s: float = Field(gt=0)
    heard_forget_after_s: float = Field(gt=0)


class HeadControlSpec(Strict):
    """behaviors/head_control.py: keep the ball in view, glance at landmarks when needed."""

    ball_pitch_offset_deg: float = Field(description="camera axis this far above the ball")
    ball_lost_after_s: float = Field(gt=0, description="unseen this long: scan for it")
    min_landmarks: int = Field(ge=0, description="fewer in recent views: glance")
    recent_views: int = Field(ge=1, description="vision updates looked back on")
    glance_period_s: float = Field(gt=0, description="at most one glance this often")
    glance_hold_s: float = Field(ge=0, description="look this long once the head is there")
    glance_timeout_s: float = Field(gt=0)
    arrive_tolerance_deg: float = Field(gt=0)
    view_half_angle_deg: float = Field(gt=0, lt=90, description="usable half field of view")
    scan_speed_radps: float = Field(gt=0)
    max_speed_radps: float = Field(gt=0, description="of the head targets, every mode")
    scan_yaw_deg: float = Field(gt=0)
    scan_pitch_deg: tuple[float, float] = Field(description="alternating pitch of the sweeps")
    max_yaw_deg: float = Field(gt=0)
    pitch_limits_deg: tuple[float, float]
    localisation_sigma_m: float = Field(gt=0, description="glance when less sure than this")


class BodyFrameSpec(Strict):
    tilt_gain: float = Field(ge=0, le=1, description="per cycle, IMU tilt toward the support "
                             "sole's (world_model/body_frame.py)")
    odometry_yaw: Literal["kinematic", "imu", "fused"]
    yaw_gain: float = Field(ge=0, le=1, description="fused: per cycle toward the kinematic yaw")
    odometry_deadband_m: float = Field(ge=0, description="motion held back below this")
    odometry_deadband_deg: float = Field(ge=0)


class WorldModelSpec(Strict):
    """configs/world_model.yaml."""

    field: str = Field(description="field preset used when the agent is not told its field, "
                       "or 'auto': recognised from the landmarks seen")
    body_frame: BodyFrameSpec
    ball: BallTrackerSpec
    localisation: LocalisationSpec
    players: PlayersSpec
    head: HeadControlSpec
