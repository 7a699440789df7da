"""The boundary between an agent and the simulator: a Perception in, an Action out, every 20 ms.

Nothing here, nor anywhere under `agent/`, `behaviors/` or `world_model/`, imports the simulator
or reads its ground truth. Frames and units (SI, radians):

* joint angles follow the manufacturer's joint names and sign conventions;
* the IMU is expressed in the torso frame (x forward, y left, z up);
* vision is polar, relative to the head's top camera: (distance m, horizontal angle rad
  positive to the left, vertical angle rad positive up), as in the RoboCup 3D Simulation League.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

JOINT_NAMES: tuple[str, ...] = (
    "HeadYaw", "HeadPitch",
    "LHipYawPitch", "LHipRoll", "LHipPitch", "LKneePitch", "LAnklePitch", "LAnkleRoll",
    "RHipYawPitch", "RHipRoll", "RHipPitch", "RKneePitch", "RAnklePitch", "RAnkleRoll",
    "LShoulderPitch", "LShoulderRoll", "LElbowYaw", "LElbowRoll", "LWristYaw",
    "RShoulderPitch", "RShoulderRoll", "RElbowYaw", "RElbowRoll", "RWristYaw",
)
"""The 24 joints in the order used by every joint vector of the interface."""

JOINT_INDEX: dict[str, int] = {name: i for i, name in enumerate(JOINT_NAMES)}

POLAR_DIM = 3  # distance, horizontal angle, vertical angle


@dataclass(frozen=True)
class SeenPlayer:
    """Another robot in view: body parts as polar coordinates (rows: head, left foot, right foot)."""

    team: str  # "own" or "opponent"
    number: int
    parts: dict[str, np.ndarray]


@dataclass(frozen=True)
class Vision:
    """One vision update, describing the world at `time_s` (it may arrive later)."""

    time_s: float
    ball: np.ndarray | None  # polar (3,) or None when not in view
    landmarks: dict[str, np.ndarray]  # e.g. "G1L" (own-left goal post), "F1R" (corner flag)
    lines: list[tuple[np.ndarray, np.ndarray]]  # visible segments, both ends polar
    players: list[SeenPlayer]


@dataclass(frozen=True)
class FootForce:
    """Total contact force on one sole and its centre of pressure, in the sole frame (N, m)."""

    force_n: np.ndarray  # (3,)
    centre_m: np.ndarray  # (3,)


@dataclass(frozen=True)
class GameState:
    play_mode: str
    game_time_s: float
    score_own: int
    score_opponent: int
    team: str  # this agent's team name
    side: str  # "left" (defends x < 0) or "right"
    number: int  # this agent's player number


@dataclass(frozen=True)
class Perception:
    """Everything an agent receives in one 20 ms cycle."""

    time_s: float
    joint_angles: np.ndarray  # (24,) rad, JOINT_NAMES order
    joint_rates: np.ndarray  # (24,) rad/s
    gyro_radps: np.ndarray  # (3,) torso frame
    accelerometer_mps2: np.ndarray  # (3,) torso frame, proper acceleration (reads +g up at rest)
    left_foot: FootForce
    right_foot: FootForce
    vision: Vision | None  # None on cycles without a vision update
    game: GameState
    heard: list[tuple[int, str]] = field(default_factory=list)  # (teammate number, message)


@dataclass
class Action:
    """Everything an agent may do in one cycle."""

    joint_targets: np.ndarray  # (24,) rad, position targets in JOINT_NAMES order
    beam: tuple[float, float, float] | None = None  # (x m, y m, theta rad) in set plays only
    say: str | None = None  # at most the simulator's `say_max_chars` characters

    def __post_init__(self) -> None:
        targets = np.asarray(self.joint_targets, dtype=float)
        if targets.shape != (len(JOINT_NAMES),):
            raise ValueError(f"joint_targets must have {len(JOINT_NAMES)} entries, got {targets.shape}")
        if not np.all(np.isfinite(targets)):
            raise ValueError("joint_targets must be finite")
        self.joint_targets = targets
