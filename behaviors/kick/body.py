"""Whole-body kinematics of a kick, anchored on the support foot.

Everything is planned in the **support frame** S: the support sole frame (origin on the bottom
face of the support sole, x toward its toes, z up), which stays still on the ground while the
robot stands on it. A kick posture is the pelvis pose in S plus the kicking ankle pose in S; the
leg IK turns both into joint angles with the kicking leg's priority for the shared HipYawPitch
motor. Two things are then made consistent, iteratively:

* the pelvis yaw: with HipYawPitch imposed by the kicking leg, the support leg cannot keep its
  foot's yaw, so the pelvis turns about the support foot by the support leg's yaw residual;
* the balance: the pelvis is shifted until the whole-body centre of mass (Pinocchio) projects
  onto the target point of the support sole;

and, when an anchor is given (the striking point), the kicking ankle's target is moved so that
the anchor stays on its path where the IK tilts the sole. The iterations end when all of them
hold (or after a fixed number).

Poses are 4x4 homogeneous matrices (m); angles rad.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from agent.interface import JOINT_INDEX
from behaviors.motion.leg_ik import LEG_JOINTS, LegIK, LegsSolution, pose12_from
from behaviors.motion.robot_model import RobotModel
from configs.robot_geometry import load_body, load_figures, sole_polygon

SIDES = ("left", "right")
HIP_YAW_PITCH = JOINT_INDEX["LHipYawPitch"]  # the one motor both legs' HipYawPitch share
YAW_STEP = 0.5
YAW_TOLERANCE_RAD = 1e-3
COM_TOLERANCE_M = 2e-4
ANCHOR_TOLERANCE_M = 2e-4
ANKLE_LINKS = {"left": "l_ankle", "right": "r_ankle"}
PREFIX = {"left": "L", "right": "R"}


def other(side: str) -> str:
    return "right" if side == "left" else "left"


def rot_z(angle: float) -> np.ndarray:
    c, s = np.cos(angle), np.sin(angle)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def transform(rotation: np.ndarray, position) -> np.ndarray:
    m = np.eye(4)
    m[:3, :3] = rotation
    m[:3, 3] = position
    return m


def blend_poses(a: np.ndarray, b: np.ndarray, u: float) -> np.ndarray:
    """Pose (4x4) at fraction u from a to b: positions interpolated, rotations (a yaw and the
    small roll/pitch of a pelvis or a sole) blended and re-orthonormalised."""
    out = np.eye(4)
    out[:3, 3] = a[:3, 3] + u * (b[:3, 3] - a[:3, 3])
    q, r = np.linalg.qr(a[:3, :3] + u * (b[:3, :3] - a[:3, :3]))
    out[:3, :3] = q @ np.diag(np.sign(np.diag(r)))
    return out


def yaw_of(matrix: np.ndarray) -> float:
    return float(np.arctan2(matrix[1, 0], matrix[0, 0]))


def leg_indices(side: str) -> list[int]:
    return [JOINT_INDEX[PREFIX[side] + j] for j in LEG_JOINTS]


@dataclass
class Posture:
    """A solved kick posture: joint angles (24,), the pelvis pose in S and what the IK said."""

    joints: np.ndarray
    pelvis: np.ndarray  # 4x4, S frame
    legs: LegsSolution
    com_xy: np.ndarray  # planned CoM ground projection in S (m)
    # How far (m) the kicking ankle fell short of its target in the solve's first pass, from
    # the pelvis given and before any correction of the pelvis or anchor shift of the target.
    first_kick_miss_m: float = 0.0

    @property
    def reachable(self) -> bool:
        return self.legs.left.position_reachable and self.legs.right.position_reachable


def hip_yaw_pitch_window(history: list[tuple[float, float]], time_s: float,
                         max_velocity: float, max_acceleration: float
                         ) -> tuple[float, float] | None:
    """HipYawPitch values (rad) the motor can reach by `time_s` (s) from its last values
    (`history`: (time s, angle rad), newest last; the last two count): within `max_velocity`
    (rad/s) of the last value, and within `max_acceleration` (rad/s^2) of going on at the
    last turn's speed (from rest with one value). None without a history. Used alike by the
    planner's check, point by point, and by the executed kick, cycle by cycle."""
    if not history:
        return None
    since, angle = history[-1]
    dt = max(time_s - since, 0.0)
    speed = 0.0
    if len(history) >= 2:
        before, previous = history[-2]
        if since > before:
            speed = (angle - previous) / (since - before)
    turn = max_velocity * dt
    ahead = angle + speed * dt
    change = max_acceleration * dt * dt
    lo, hi = max(angle - turn, ahead - change), min(angle + turn, ahead + change)
    if lo > hi:  # going on at the last speed is out of the speed limit: as near to it as allowed
        ahead = min(max(ahead, angle - turn), angle + turn)
        return ahead, ahead
    return lo, hi


class PelvisTurn:
    """The pelvis yaw search of :meth:`KickBody.solve`: the turn (rad) that makes the support
    leg's yaw residual vanish. A pelvis turn changes the support foot's target yaw and,
    through the kicking leg's HipYawPitch, its reached yaw by about as much again: half a
    step (YAW_STEP) lands on the consistent yaw instead of oscillating around it. Where the
    kicking leg works at a joint limit its HipYawPitch answers a small turn with a large
    change, and the half steps went back and forth across the root (HipYawPitch 0.27 and 0.41
    rad on alternate iterations, the last one deciding which was sent: bench kick seed 0, #3
    toward -45, a held foot whose target turned by 4.8 deg every cycle). When the last two
    residuals have opposite signs the next turn is the secant's through them instead. Only
    the last two: the pelvis also moves for the CoM between iterations, and a bracket kept
    from earlier ones (regula falsi) stalled on an end that no longer held, leaving up to
    0.5 deg of residual along a cross kick's path where the half steps converge."""

    def __init__(self) -> None:
        self.total = 0.0  # turned so far (rad)
        self._last: tuple[float, float] | None = None  # (total, residual) of the last step

    def step(self, residual: float) -> float:
        """The next turn (rad) after the residual (rad) at the current total."""
        target = self.total - YAW_STEP * residual
        if self._last is not None:
            before, residual_before = self._last
            if residual * residual_before < 0.0:
                target = self.total - residual * (self.total - before) / (residual - residual_before)
        self._last = (self.total, residual)
        turn, self.total = target - self.total, target
        return turn


class KickBody:
    """The robot seen from its support foot: sole geometry, leg IK, mass model."""

    def __init__(self, ik: LegIK | None = None, model: RobotModel | None = None,
                 twist_weight: float = 1.0) -> None:
        """`twist_weight` (when no `ik` is given): how much the IK weighs a twist of the
        kicking sole about its normal against a tilt (configs/kick.yaml
        `planning.ik_twist_weight`: the twist turns the striking face, the tilt does not)."""
        self.ik = ik or LegIK(twist_weight=twist_weight)
        self.model = model or RobotModel()
        figures, body = load_figures(), load_body()
        self.sole_height = -figures.frames["l_sole"].xyz[2]  # ankle above its sole (m)
        self.soles = {side: sole_polygon(figures, body, ANKLE_LINKS[side]) for side in SIDES}
        self.sole_thickness = body.sole.thickness
        left_hip = next(j for j in figures.joints if j.name == "LHipYawPitch").origin_xyz
        right_hip = next(j for j in figures.joints if j.name == "RHipYawPitch").origin_xyz
        offset = 0.5 * (np.asarray(left_hip) + np.asarray(right_hip))
        self.torso_in_pelvis = transform(np.eye(3), -offset)

    # --- frames ---------------------------------------------------------------------------

    def ankle_in_pelvis(self, side: str, joints: np.ndarray) -> np.ndarray:
        pose = self.ik.forward(side, [float(joints[i]) for i in leg_indices(side)])
        m = np.eye(4)
        m[:3] = np.asarray(pose).reshape(3, 4)
        return m

    def sole_to_ankle(self) -> np.ndarray:
        return transform(np.eye(3), [0.0, 0.0, self.sole_height])

    def frames_from_joints(self, support: str, joints: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(pelvis in S, kicking sole in S) for measured joint angles, the support sole on the
        ground."""
        support_sole_in_pelvis = self.ankle_in_pelvis(support, joints) @ np.linalg.inv(self.sole_to_ankle())
        pelvis = np.linalg.inv(support_sole_in_pelvis)
        kick_sole = pelvis @ self.ankle_in_pelvis(other(support), joints) @ np.linalg.inv(self.sole_to_ankle())
        return pelvis, kick_sole

    # --- solving --------------------------------------------------------------------------

    def solve(self, support: str, pelvis: np.ndarray, kick_sole: np.ndarray,
              base_joints: np.ndarray, com_target: np.ndarray | None, com_iterations: int = 3,
              yaw_iterations: int = 3, anchor: np.ndarray | None = None,
              give_up_miss_m: float | None = None, anchor_weight: float = 1.0,
              yaw_window: tuple[float, float] | None = None,
              yaw_hold: float | None = None) -> Posture:
        """Joint angles for the kicking sole at `kick_sole` (in S) with the pelvis near `pelvis`
        (in S; its yaw and, when `com_target` is given, its x, y are adjusted as the module
        docstring says). Arms and head keep `base_joints`.

        With `anchor` (a point of the kicking sole frame, m) it is that point, not the sole's
        origin, that is put where `kick_sole` puts it: if the IK must tilt the sole, the sole
        is shifted so that the anchor (the striking point) still follows its path. With
        `anchor_weight` w in [0, 1] the point held is w of the way from the ankle (w = 0: the
        ankle on its target, as without an anchor) to `anchor`.

        With `yaw_window` (rad) the shared HipYawPitch is kept within it where it can be
        (:meth:`LegIK.solve`): an executed motion passes the last posture's value and the
        turn its motor can make in a cycle, and `yaw_hold` the value it keeps where others
        in the window do not do better (:meth:`LegIK.solve`).

        With `give_up_miss_m`, a kicking ankle that misses its target by more than that (m)
        after an iteration ends the iterations: the pelvis moves by millimetres from one to
        the next, and a checker only needs to know that the pose is out of reach."""
        kick = other(support)
        pelvis = pelvis.copy()
        support_ankle = self.sole_to_ankle()
        kick_ankle = kick_sole @ self.sole_to_ankle()
        if anchor is not None and anchor_weight != 1.0:
            ankle_point = self.sole_to_ankle()[:3, 3]  # the ankle in the sole frame
            anchor = ankle_point + anchor_weight * (np.asarray(anchor, float) - ankle_point)
        anchor_target = None if anchor is None else (kick_sole @ np.append(anchor, 1.0))[:3]
        joints = base_joints.copy()
        # one more solve than CoM corrections: the pelvis returned is the one last solved with
        iterations = max(com_iterations + 1 if com_target is not None else 1, yaw_iterations)
        turn = PelvisTurn()
        first_miss = 0.0
        for k in range(iterations):
            legs = self._solve_legs(support, pelvis, support_ankle, kick_ankle, yaw_window,
                                    yaw_hold)
            if k == 0:
                first_miss = getattr(legs, kick).position_error_m
            for side in (support, kick):
                joints[leg_indices(side)] = getattr(legs, side).angles
            residual = getattr(legs, support).yaw_error_rad
            com_xy = self.com_xy(joints, pelvis)
            if give_up_miss_m is not None and getattr(legs, kick).position_error_m > give_up_miss_m:
                break
            com_error = (np.asarray(com_target) - com_xy if com_target is not None
                         else np.zeros(2))
            if (abs(residual) < YAW_TOLERANCE_RAD and np.linalg.norm(com_error) < COM_TOLERANCE_M
                    and (anchor_target is None or np.linalg.norm(self._anchor_shift(
                        getattr(legs, kick), pelvis, kick_ankle, anchor, anchor_target))
                         < ANCHOR_TOLERANCE_M)):
                break
            if k == iterations - 1:
                break  # the pelvis returned is the one the joints were solved with
            if k < yaw_iterations:
                pelvis[:3, :3] = pelvis[:3, :3] @ rot_z(turn.step(residual))
            if k < com_iterations:
                pelvis[:2, 3] += com_error
            if anchor_target is not None:
                kick_ankle[:3, 3] += self._anchor_shift(getattr(legs, kick), pelvis, kick_ankle,
                                                        anchor, anchor_target)
        return Posture(joints, pelvis, legs, com_xy, first_miss)

    def _anchor_shift(self, solution, pelvis: np.ndarray, kick_ankle: np.ndarray,
                      anchor: np.ndarray, anchor_target: np.ndarray) -> np.ndarray:
        """How far (m, S) to move the kicking ankle's target so that the anchor, with the sole
        turned as the IK turned it, lands on `anchor_target`. Only the sole's turn counts: the
        reached sole is taken at the target ankle's position, so that where the leg falls short
        of its target the shortfall is not added to the next target (it was, and near the
        edge of the workspace the target then ran away: a pose reachable to the millimetre was
        refused as 7 mm out of reach, or not, with float noise deciding)."""
        reached = self.reached_sole(solution, pelvis)
        reached_ankle = (reached @ self.sole_to_ankle())[:3, 3]
        reached[:3, 3] += kick_ankle[:3, 3] - reached_ankle
        return anchor_target - (reached @ np.append(anchor, 1.0))[:3]

    def _solve_legs(self, support: str, pelvis: np.ndarray, support_ankle: np.ndarray,
                    kick_ankle: np.ndarray, yaw_window: tuple[float, float] | None = None,
                    yaw_hold: float | None = None) -> LegsSolution:
        inverse = np.linalg.inv(pelvis)
        targets = {support: pose12_from(inverse @ support_ankle),
                   other(support): pose12_from(inverse @ kick_ankle)}
        return self.ik.solve_legs(targets["left"], targets["right"], priority=other(support),
                                  mode="position-first", yaw_window=yaw_window,
                                  yaw_hold=yaw_hold)

    def reached_sole(self, solution, pelvis: np.ndarray) -> np.ndarray:
        """The sole pose (4x4, S) that a leg solution reaches with the pelvis at `pelvis`."""
        ankle = np.eye(4)
        ankle[:3] = np.asarray(solution.reached).reshape(3, 4)
        return pelvis @ ankle @ np.linalg.inv(self.sole_to_ankle())

    def com_xy(self, joints: np.ndarray, pelvis: np.ndarray) -> np.ndarray:
        """Ground projection (m, in S) of the CoM for joint angles and a pelvis pose in S."""
        torso = pelvis @ np.linalg.inv(self.torso_in_pelvis)
        com = self.model.centre_of_mass(joints, pin.SE3(torso[:3, :3], torso[:3, 3]))
        return com[:2]

    def measured_com_xy(self, support: str, joints: np.ndarray,
                        torso_rotation: np.ndarray) -> np.ndarray:
        """The CoM's ground projection in S from measured joints and the IMU's torso
        orientation (gravity-aligned), as the Stability module needs it."""
        from behaviors.motion.stability import com_in_support_frame

        q = self.model.configuration(joints, pin.SE3(torso_rotation, np.zeros(3)))
        frame = self.model.frame_id("l_sole" if support == "left" else "r_sole")
        return com_in_support_frame(self.model.model, self.model.data, q, frame)[:2]
