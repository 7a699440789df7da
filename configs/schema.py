"""Schemas of the YAML files in `configs/` (pydantic, unknown keys rejected).

Units are SI (metres, kilograms, seconds, radians) unless a key's name says otherwise
(`*_deg`, `*_percent`, `*_cycles`).
"""
from __future__ import annotations

from typing import Literal

import numpy as np
from pydantic import BaseModel, ConfigDict, Field, field_validator, model_validator

Vec3 = tuple[float, float, float]
Rgba = tuple[float, float, float, float]


class Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


# --- robot -------------------------------------------------------------------------------------

class JointSpec(Strict):
    name: str
    parent_link: str
    child_link: str
    origin_xyz: Vec3
    axis: Vec3
    lower: float
    upper: float
    max_torque: float = Field(gt=0)
    max_velocity: float = Field(gt=0)


class LinkSpec(Strict):
    mass: float = Field(gt=0)
    com: Vec3
    inertia: tuple[float, float, float, float, float, float]  # ixx ixy ixz iyy iyz izz


class FrameSpec(Strict):
    parent_link: str
    xyz: Vec3
    rpy: Vec3


class RobotFigures(Strict):
    """The manufacturer's figures (configs/robot/nao_h25_v50.yaml)."""

    robot: str
    units: str
    provenance: str
    joints: list[JointSpec]
    links: dict[str, LinkSpec]
    frames: dict[str, FrameSpec]

    @model_validator(mode="after")
    def _links_exist(self) -> "RobotFigures":
        for joint in self.joints:
            for link in (joint.parent_link, joint.child_link):
                if link not in self.links:
                    raise ValueError(f"joint {joint.name} names link {link!r}, which has no figures")
        return self


class BoxShape(Strict):
    size: Vec3


class SphereShape(Strict):
    radius: float = Field(gt=0)


class CapsuleShape(Strict):
    radius: float = Field(gt=0)
    length: float = Field(gt=0)


class ShapeSpec(Strict):
    box: BoxShape | None = None
    sphere: SphereShape | None = None
    capsule: CapsuleShape | None = None
    xyz: Vec3 = (0.0, 0.0, 0.0)
    rpy: Vec3 = (0.0, 0.0, 0.0)
    colour: Literal["body", "joint", "team"] | None = None
    visual_only: bool = False

    @model_validator(mode="after")
    def _one_geometry(self) -> "ShapeSpec":
        if sum(g is not None for g in (self.box, self.sphere, self.capsule)) != 1:
            raise ValueError("a shape needs exactly one of box, sphere, capsule")
        return self


class SoleSpec(Strict):
    side_margin: float = Field(ge=0)
    thickness: float = Field(gt=0)


class RobotBody(Strict):
    """Our modelling choices (configs/robot/nao_body.yaml)."""

    sole: SoleSpec
    team_colours: dict[str, Rgba]
    body_colour: Rgba
    joint_colour: Rgba
    team_coloured_links: list[str]
    shapes: dict[str, list[ShapeSpec]]
    extra_frames: dict[str, FrameSpec]


# --- field -------------------------------------------------------------------------------------

class GoalSpec(Strict):
    width: float = Field(gt=0, description="inner distance between the posts")
    height: float = Field(gt=0, description="height of the crossbar's lower edge")
    depth: float = Field(gt=0)
    post_radius: float = Field(gt=0)


class AreaSpec(Strict):
    length: float = Field(gt=0, description="extent from the goal line into the field")
    width: float = Field(gt=0)


class FieldSpec(Strict):
    """A pitch preset (configs/field/*.yaml); the field frame has its origin at the centre spot,
    x toward the opponents' goal, y to the left, z up."""

    name: str
    length: float = Field(gt=0)
    width: float = Field(gt=0)
    border: float = Field(ge=0, description="carpet beyond the outer lines")
    line_width: float = Field(gt=0)
    centre_circle_radius: float = Field(gt=0)
    centre_circle_segments: int = Field(ge=4)
    goal: GoalSpec
    goal_area: AreaSpec
    penalty_area: AreaSpec | None = None
    corner_flag_height: float = Field(gt=0)


# --- simulation --------------------------------------------------------------------------------

class PhysicsSpec(Strict):
    time_step_s: float = Field(gt=0)
    steps_per_cycle: int = Field(ge=1)
    solver_iterations: int = Field(ge=1)
    contact_erp: float = Field(gt=0, le=1)
    gravity: float

    @property
    def cycle_s(self) -> float:
        return self.time_step_s * self.steps_per_cycle


class MotorSpec(Strict):
    position_gain_per_s: float = Field(gt=0, description="commanded speed per rad of error")
    target_interpolation: Literal["linear", "step"] = Field(
        description="how a cycle's target reaches the motors over its physics steps")


class SurfaceSpec(Strict):
    lateral_friction: float = Field(ge=0)
    restitution: float = Field(ge=0, le=1)


class BallSpec(Strict):
    radius: float = Field(gt=0)
    mass: float = Field(gt=0)
    lateral_friction: float = Field(ge=0)
    ground_contact: Literal["bullet", "own"] = Field(
        default="bullet", description="who computes the ball-ground contact: Bullet's collision "
        "(with rolling_friction) or sim/ball_ground.py (with rolling_resistance); the default "
        "is Bullet's, configs/sim.yaml ships own")
    rolling_friction: float = Field(default=0.0, ge=0,
                                    description="Bullet's contact's, a lever arm (m)")
    rolling_resistance: float = Field(
        default=0.0, ge=0, description="the own contact's coefficient: a torque of c N r "
        "against the rolling")
    max_spin_radps: float = Field(
        default=100.0, gt=0, description="Bullet's cap on the ball's angular speed (its "
        "default 100 rad/s keeps a ball of 4.2 cm from rolling faster than 4.2 m/s)")
    spinning_friction: float = Field(ge=0)
    restitution: float = Field(ge=0, le=1)
    linear_damping: float = Field(ge=0)
    angular_damping: float = Field(ge=0)
    contact_stiffness_npm: float | None = Field(
        default=None, gt=0, description="soft contact (N/m); None: the rigid contact with the solver's ERP")
    contact_damping_ratio: float | None = Field(default=None, gt=0, description="of the soft contact")

    @model_validator(mode="after")
    def _soft_contact_is_whole(self) -> "BallSpec":
        if (self.contact_stiffness_npm is None) != (self.contact_damping_ratio is None):
            raise ValueError("contact_stiffness_npm and contact_damping_ratio: expected both "
                             "(a soft contact) or neither (the rigid one)")
        if self.ground_contact == "own" and self.contact_stiffness_npm is None:
            raise ValueError("ground_contact own: expected contact_stiffness_npm and "
                             "contact_damping_ratio (its spring and damper)")
        if self.ground_contact == "own" and self.rolling_friction != 0.0:
            raise ValueError("ground_contact own: rolling_friction is Bullet's and unused; "
                             "expected 0 (the own contact's is rolling_resistance)")
        if self.ground_contact == "bullet" and self.rolling_resistance != 0.0:
            raise ValueError("ground_contact bullet: rolling_resistance is the own contact's "
                             "and unused; expected 0 (Bullet's is rolling_friction)")
        return self

    @property
    def contact_damping_nspm(self) -> float:
        """The soft contact's damping (N s/m) for its damping ratio on the ball's mass."""
        return 2.0 * self.contact_damping_ratio * (self.contact_stiffness_npm * self.mass) ** 0.5


class VisionNoiseSpec(Strict):
    """After SimSpark's RestrictedVisionPerceptor (the RoboCup 3D Simulation League)."""

    update_cycles: int = Field(ge=1)
    latency_cycles: int = Field(ge=0)
    field_of_view_deg: float = Field(gt=0, le=180)
    distance_sigma_percent: float = Field(ge=0)
    horizontal_sigma_deg: float = Field(ge=0)
    vertical_sigma_deg: float = Field(ge=0)
    calibration_error_m: float = Field(ge=0)
    max_distance_m: float = Field(gt=0)


class SensorNoiseSpec(Strict):
    enabled: bool
    joint_angle_sigma_deg: float = Field(ge=0)
    gyro_sigma_radps: float = Field(ge=0)
    accelerometer_sigma_mps2: float = Field(ge=0)
    force_sigma_n: float = Field(ge=0)
    vision: VisionNoiseSpec


class SimSpec(Strict):
    """Physics, motors, surfaces, ball and sensor noise (configs/sim.yaml)."""

    physics: PhysicsSpec
    motors: MotorSpec
    ground: SurfaceSpec
    foot: SurfaceSpec
    goal_post: SurfaceSpec
    ball: BallSpec
    sensors: SensorNoiseSpec
    say_max_chars: int = Field(ge=1)
    fallen_tilt_deg: float = Field(gt=0, lt=180, description="the referee counts a fall past it")
    upright_tilt_deg: float = Field(gt=0, lt=180, description="... and the next one only once "
                                                              "the torso was back within this")

    @model_validator(mode="after")
    def _upright_below_fallen(self) -> "SimSpec":
        if self.upright_tilt_deg >= self.fallen_tilt_deg:
            raise ValueError("upright_tilt_deg must be below fallen_tilt_deg")
        return self

    @model_validator(mode="after")
    def _own_ball_contact_is_stable(self) -> "SimSpec":
        """The own ball-ground spring is integrated explicitly, once per physics step: its
        natural frequency times the step must stay well below 2 (kept below 1)."""
        ball = self.ball
        if ball.ground_contact == "own":
            omega_dt = self.physics.time_step_s * (ball.contact_stiffness_npm / ball.mass) ** 0.5
            if omega_dt >= 1.0:
                raise ValueError(
                    f"ball.contact_stiffness_npm {ball.contact_stiffness_npm:g} with "
                    f"physics.time_step_s {self.physics.time_step_s:g}: the own ground contact's "
                    f"spring would be unstable (step x sqrt(k / m) = {omega_dt:.2f}); expected "
                    f"below 1")
        return self


# --- behaviors ---------------------------------------------------------------------------------

def check_joint_names(angles: dict[str, float]) -> dict[str, float]:
    """Every one of the 24 interface joints, and nothing else."""
    from agent.interface import JOINT_NAMES

    unknown = sorted(set(angles) - set(JOINT_NAMES))
    missing = [n for n in JOINT_NAMES if n not in angles]
    if unknown:
        raise ValueError(f"unknown joint names {unknown}")
    if missing:
        raise ValueError(f"missing joints {missing}")
    return angles


class StandSpec(Strict):
    """The knees-bent ready posture (configs/stand.yaml); angles in degrees by joint name."""

    posture_deg: dict[str, float]
    transition_speed_fraction: float = Field(gt=0, le=1)
    min_transition_s: float = Field(ge=0)

    _names = field_validator("posture_deg")(check_joint_names)

    @property
    def posture_rad(self) -> np.ndarray:
        """The posture (rad) in the interface's JOINT_NAMES order."""
        from agent.interface import JOINT_NAMES

        return np.radians([self.posture_deg[n] for n in JOINT_NAMES])


# --- agent -------------------------------------------------------------------------------------

class OrientationFilterSpec(Strict):
    """Complementary filter of the torso orientation from the IMU."""

    accelerometer_gain: float = Field(ge=0, le=1, description="per cycle, toward gravity")
    max_accelerometer_deviation_mps2: float = Field(gt=0)


class AgentSpec(Strict):
    """The agent's own estimation settings (configs/agent.yaml)."""

    orientation_filter: OrientationFilterSpec
    fallen_tilt_deg: float = Field(gt=0, lt=180)


# --- match -------------------------------------------------------------------------------------

class FormationSlot(Strict):
    role: str
    x_fraction: float = Field(ge=-0.5, le=0.0, description="of the field length, own half")
    y_fraction: float = Field(ge=-0.5, le=0.5, description="of the field width")
    theta_deg: float = 0.0


class SetPlayTimeouts(Strict):
    """How long each set play waits for its team to touch the ball before play goes on (s)."""

    kick_off_s: float = Field(gt=0)
    kick_in_s: float = Field(gt=0)
    corner_kick_s: float = Field(gt=0)
    goal_kick_s: float = Field(gt=0)


class RefereeSpec(Strict):
    """The referee's rules (the `referee:` section of configs/match.yaml), after the RoboCup 3D
    Simulation League's server. Distances in metres, times in seconds of simulated time."""

    halves: int = Field(ge=1)
    half_duration_s: float = Field(gt=0, description="game time of one half")
    first_kick_off: Literal["left", "right"] = Field(
        description="the side kicking off the first half; the other side kicks off the second")
    kick_off_delay_s: float = Field(ge=0, description="BeforeKickOff before the first kick-off "
                                                      "(the clock stands still; beam allowed)")
    goal_pause_s: float = Field(ge=0, description="Goal_Left/Right before the conceding team's "
                                                  "kick-off (the clock runs; beam allowed)")
    half_time_pause_s: float = Field(ge=0, description="between the halves (the clock stands "
                                                       "still; beam allowed)")
    set_play_timeout_s: SetPlayTimeouts
    free_kick_exclusion_radius_m: float = Field(
        gt=0, description="opponents of the team taking a kick-in, corner or goal kick keep this "
                          "far from the ball (at a kick-off: the centre circle)")
    move_intruders: bool = Field(description="the simulator moves opponents found inside the "
                                             "exclusion zone out of it, as the 3D server does")
    intruder_clearance_m: float = Field(ge=0, description="moved intruders end this far beyond "
                                                          "the exclusion zone's edge")
    kick_in_inset_m: float = Field(ge=0, description="kick-in ball this far inside the touch line "
                                                     "(0: on the line, where it left)")
    corner_inset_m: float = Field(ge=0, description="corner ball this far inside both lines "
                                                    "from the corner")
    goal_kick_distance_m: float = Field(gt=0, description="goal-kick ball this far in front of "
                                                          "the goal line, on the goal's axis")


class PassDrillSpec(Strict):
    """`bench pass` (sim/benchmarks/pass_drill.py)."""

    field: str
    passer_pose: tuple[float, float, float] = Field(description="field frame (m, rad)")
    ball_ahead_m: float = Field(gt=0)
    distances_m: list[float] = Field(min_length=1)
    angles_deg: list[float] = Field(min_length=1, description="from the passer's heading")
    timeout_s: float = Field(gt=0)


class MatchBenchSpec(Strict):
    """`bench match` (sim/benchmarks/match.py)."""

    matches: int = Field(ge=1, description="seeded matches, the omnidirectional team on the "
                                           "left in even seeds and on the right in odd ones")
    halves: int = Field(ge=1)
    half_duration_s: float = Field(gt=0, description="game time per half (s)")
    opponents: tuple[Literal["omni", "keyframe"], Literal["omni", "keyframe"]] = Field(
        description="the team measured and the one it plays")


class MatchSpec(Strict):
    """Default match settings (configs/match.yaml)."""

    field: str
    team_size: int = Field(ge=1, le=11)
    progress_every_s: float = Field(gt=0)
    teams: tuple[str, str]
    formation: list[FormationSlot]
    record_fps: float = Field(gt=0)
    record_size: tuple[int, int]
    kickers: tuple[Literal["omni", "keyframe"], Literal["omni", "keyframe"]] = Field(
        description="the two teams' kicks (the second is --opponent)")
    pass_success_m: float = Field(gt=0, description="a pass is completed when the ball passes "
                                  "this near the receiver")
    pass_watch_s: float = Field(gt=0, description="... within this long after the kick")
    rolling_mps: float = Field(gt=0, description="a kicked ball rolls faster than this")
    agent_processes: int = Field(ge=1, description="processes stepping a match's agents (this "
                                 "one and agent_processes - 1 workers; 1: all here)")
    pipelined: bool = Field(description="the physics runs while the agents think; each Action "
                            "then acts one cycle late (needs agent_processes >= 2)")
    pass_drill: PassDrillSpec
    match_bench: MatchBenchSpec
    memory_warm_up_s: float = Field(ge=0, description="a match's memory growth is counted from "
                                                      "this much simulated time on")
    referee: RefereeSpec
