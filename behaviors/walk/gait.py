"""The gait generator: footsteps -> ZMP reference -> CoM (preview control) -> feet and pelvis
poses -> joint targets through the analytic leg IK.

Everything is planned in the walk's *odometry frame* (ground plane at z = 0, fixed to the ground
where the walk started). One call of :meth:`GaitGenerator.update` advances one agent cycle.

Step k: it starts with a double-support phase in which the ZMP moves from the previous support
foot to the new one, then a single-support phase in which the other foot swings to its next
footstep (minimum-jerk horizontally, a smooth bump vertically). The ZMP reference over the
preview horizon comes from the current step and the steps the planner predicts for the present
command; the CoM follows it by the Kajita preview controller. The pelvis is placed so that the
whole-body CoM of the Pinocchio model (with the previous cycle's joint targets: one fixed-point
iteration per cycle) lies on the planned CoM, at a constant height, with the torso yawed to the
mean of the two feet (which the shared HipYawPitch can serve exactly) and pitched by the lean.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from agent.interface import JOINT_INDEX, JOINT_NAMES
from behaviors.motion.leg_ik import LegIK, LegsSolution, pose12_from
from behaviors.motion.robot_model import RobotModel
from behaviors.stand import minimum_jerk
from behaviors.walk.footsteps import (LEFT, RIGHT, Footstep, FootstepPlanner, compose, midpoint,
                                      other_side, relative, side_sign, wrap_angle)
from behaviors.walk.zmp_preview import PreviewController, PreviewTracker
from configs.walk_schema import WalkSpec

REST, WALKING, STOPPING = "rest", "walking", "stopping"
LEG_PREFIX = {LEFT: "L", RIGHT: "R"}
LEG_JOINTS = ("HipYawPitch", "HipRoll", "HipPitch", "KneePitch", "AnklePitch", "AnkleRoll")
MAX_PREVIEW_STEPS = 64
RAMP_SAMPLES = np.linspace(0.0, 1.0, 9)  # resolution of the smoothed ZMP transitions
_RAMP_S = RAMP_SAMPLES[1:]
_RAMP_BLEND = np.array([minimum_jerk(float(x)) for x in _RAMP_S])


def rot_z(a: float) -> np.ndarray:
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def rot_y(a: float) -> np.ndarray:
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])


@dataclass
class Step:
    """The step in progress: `support` stays planted, `swing` moves from `start` to `target`."""

    support: str
    swing: str
    start: np.ndarray  # swing foot pose at lift-off (x, y, theta)
    target: Footstep
    t0: float
    double_support_s: float
    duration_s: float
    zmp_from: np.ndarray  # ZMP at the start of the step
    ramp_s: float = 0.0  # the ZMP moves onto the support foot in this time (<= double support)

    def single_support_phase(self, t: float) -> float:
        """0 at lift-off, 1 at touch-down; < 0 during the initial double support."""
        ss = self.duration_s - self.double_support_s
        return (t - self.t0 - self.double_support_s) / ss if ss > 0 else 1.0


@dataclass
class GaitFrame:
    """What the gait wants this cycle (odometry frame, m and rad)."""

    joints: np.ndarray  # (24,) targets, JOINT_NAMES order
    feet: dict[str, np.ndarray]  # sole frame poses (x, y, z, yaw)
    pelvis: np.ndarray  # (x, y, z, yaw)
    com: np.ndarray  # planned CoM (x, y)
    zmp_reference: np.ndarray  # (x, y) now
    support: str | None  # the single-support foot, None in double support
    phase: float  # single-support phase of the current step in [0, 1], or -1
    ik: LegsSolution | None = None
    mode: str = REST


@dataclass
class GaitLog:
    """Per-cycle plan history, kept only when `record` is on (tests, plots)."""

    time: list = field(default_factory=list)
    zmp_reference: list = field(default_factory=list)
    zmp_plan: list = field(default_factory=list)
    com: list = field(default_factory=list)
    support_polygon: list = field(default_factory=list)  # list of feet (side, pose) on the ground


class GaitGenerator:
    def __init__(self, spec: WalkSpec, cycle_s: float, robot_model: RobotModel,
                 base_posture: np.ndarray, ik: LegIK | None = None, record: bool = False) -> None:
        self.spec, self.dt = spec, cycle_s
        self.model = robot_model
        self.ik = ik or LegIK()
        self.base_posture = np.asarray(base_posture, float).copy()
        self._set_arms()
        self.timing = spec.timing
        self.step_s = spec.timing.step_duration_s
        self.ds_s = spec.timing.double_support_fraction * self.step_s
        self.planner = FootstepPlanner(spec.limits, spec.stance.foot_separation_m, self.step_s)
        self.sole_to_ankle = self._sole_to_ankle()
        self._com_offset = self._nominal_com_offset()  # pelvis -> CoM, pelvis axes
        com_height = spec.stance.pelvis_height_m + self._com_offset[2]
        p = spec.preview
        self.horizon = max(1, int(round(p.horizon_s / cycle_s)))
        self.controller = PreviewController(cycle_s, com_height, p.gravity_mps2, self.horizon,
                                            p.error_weight, p.input_weight,
                                            p.riccati_max_iterations, p.riccati_tolerance)
        self.record = record
        self.log = GaitLog()
        self.tracker = PreviewTracker(self.controller, np.zeros(2))
        self.reset()

    # --- set-up -------------------------------------------------------------------------

    def _set_arms(self) -> None:
        a = self.spec.arms
        for side, s in (("L", 1.0), ("R", -1.0)):
            self.base_posture[JOINT_INDEX[side + "ShoulderPitch"]] = math.radians(a.shoulder_pitch_deg)
            self.base_posture[JOINT_INDEX[side + "ShoulderRoll"]] = s * math.radians(a.shoulder_roll_deg)
            self.base_posture[JOINT_INDEX[side + "ElbowRoll"]] = -s * math.radians(a.elbow_roll_deg)

    def _sole_to_ankle(self) -> float:
        """Height of the ankle frame above the sole frame, from the model."""
        self.model.forward(np.zeros(len(JOINT_NAMES)))
        return float(self.model.frame_pose("l_ankle").translation[2]
                     - self.model.frame_pose("l_sole").translation[2])

    def _pelvis_in_torso(self) -> np.ndarray:
        self.model.forward(np.zeros(len(JOINT_NAMES)))
        return np.array(self.model.frame_pose("pelvis").translation)

    def _nominal_com_offset(self) -> np.ndarray:
        """Pelvis -> CoM (pelvis axes) in the nominal stance, by a few fixed-point passes."""
        self._pelvis_offset = self._pelvis_in_torso()
        offset = np.zeros(3)
        w = self.spec.stance.foot_separation_m / 2
        h = self.spec.stance.pelvis_height_m
        lean = math.radians(self.spec.stance.torso_pitch_deg)
        for _ in range(5):
            pelvis = np.array([-offset[0], 0.0, h])
            feet = {LEFT: np.array([0.0, w, 0.0, 0.0]), RIGHT: np.array([0.0, -w, 0.0, 0.0])}
            q, _ = self._joints(pelvis, 0.0, lean, feet, LEFT)
            offset = self._model_com_offset(q)
        return offset

    def _model_com_offset(self, q: np.ndarray) -> np.ndarray:
        return self.model.centre_of_mass(q) - self._pelvis_offset

    # --- state --------------------------------------------------------------------------

    def reset(self, left=None, right=None) -> None:
        """At rest with the soles at the given poses (x, y, theta; default: nominal stance at
        the origin). The CoM is put above the rest ZMP."""
        w = self.spec.stance.foot_separation_m / 2
        self.feet = {LEFT: np.array([0.0, w, 0.0]) if left is None else np.asarray(left, float),
                     RIGHT: np.array([0.0, -w, 0.0]) if right is None else np.asarray(right, float)}
        self.reference = midpoint(self.feet[LEFT], self.feet[RIGHT])
        self.t = 0.0
        self.mode = REST
        self.step: Step | None = None
        self.future: list[Footstep] = []
        self._future_ends = True
        self.last_displacement = np.zeros(3)
        self.planner.velocity = np.zeros(3)
        self._stop_t0 = 0.0
        self._stop_from = self.rest_zmp()
        self.com_offset = self._com_offset.copy()
        self.tracker.reset(self.rest_zmp())
        self.log = GaitLog()

    def set_command(self, vx: float, vy: float, omega: float) -> None:
        self.planner.set_command(vx, vy, omega)
        if self.mode == WALKING:
            self._replan()

    @property
    def at_rest(self) -> bool:
        return self.mode == REST

    @property
    def in_start_delay(self) -> bool:
        """Walking, but the first step from rest has not begun yet."""
        return self.mode == WALKING and self.step is not None and self.t < self.step.t0

    @property
    def in_double_support(self) -> bool:
        if self.mode != WALKING or self.step is None:
            return True
        return self.step.single_support_phase(self.t) <= 0.0

    def rest_zmp(self) -> np.ndarray:
        r = self.reference
        return compose(r, (self.spec.stance.zmp_offset_x_m, 0.0, 0.0))[:2]

    def foot_zmp(self, side: str, pose) -> np.ndarray:
        st = self.spec.stance
        return compose(pose, (st.zmp_offset_x_m, -side_sign(side) * st.zmp_inward_m, 0.0))[:2]

    # --- the ZMP reference ----------------------------------------------------------------

    def _replan(self) -> None:
        """Recompute the predicted steps after the current one (the current target stays)."""
        if self.step is None:
            self.future, self._future_ends = [], True
            return
        self.future, self._future_ends = self._predict(self.step.target, self.step.support)

    def _predict(self, last: Footstep, next_swing: str) -> tuple[list[Footstep], bool]:
        """Steps after `last` until the preview horizon is covered, or until the plan comes to
        rest (then the second value is True)."""
        count = min(int(math.ceil(self.horizon * self.dt / self.step_s)) + 1, MAX_PREVIEW_STEPS)
        steps, velocity = [], self.planner.velocity.copy()
        reference, swing, previous = last.reference, next_swing, last.displacement
        for _ in range(count):
            velocity = self.planner.advance_velocity(velocity)
            velocity[np.abs(velocity) < 1e-9] = 0.0
            if not np.any(velocity) and not np.any(previous) and not np.any(self.planner.command):
                return steps, True
            step = self.planner.plan_step(reference, swing, velocity)
            steps.append(step)
            reference, swing, previous = step.reference, other_side(swing), step.displacement
        return steps, False

    @staticmethod
    def _smoothed(times: np.ndarray, points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Each linear ramp between knots replaced by a sampled minimum-jerk transition (the
        ZMP then moves between the feet without corners the preview controller would
        anticipate early). Runs every cycle of every walking robot: vectorised."""
        if len(times) < 2:
            return times, points
        t0, t1, p0, p1 = times[:-1], times[1:], points[:-1], points[1:]
        # np.allclose(p0, p1) per segment, written out
        held = np.all(np.abs(p1 - p0) <= 1e-8 + 1e-5 * np.abs(p1), axis=1) | (t1 <= t0)
        ramp_t = t0[:, None] + _RAMP_S[None, :] * (t1 - t0)[:, None]
        ramp_p = p0[:, None, :] + _RAMP_BLEND[None, :, None] * (p1 - p0)[:, None, :]
        # a held segment (no ZMP change, or no time) is its end knot alone, exactly
        ramp_t[held, -1], ramp_p[held, -1] = t1[held], p1[held]
        keep = np.ones(ramp_t.shape, bool)
        keep[held, :-1] = False
        return (np.concatenate([times[:1], ramp_t[keep]]),
                np.concatenate([points[:1], ramp_p[keep]]))

    def _knots(self) -> tuple[np.ndarray, np.ndarray]:
        """Breakpoints (times, ZMP xy) of the piecewise-linear ZMP reference from now on."""
        if self.mode == REST:
            z = self.rest_zmp()
            return np.array([self.t]), z[None, :]
        if self.mode == STOPPING:
            return (np.array([self._stop_t0, self._stop_t0 + self.timing.stop_shift_s]),
                    np.array([self._stop_from, self.rest_zmp()]))
        st = self.step
        times = [st.t0, st.t0 + (st.ramp_s or st.double_support_s), st.t0 + st.duration_s]
        support_zmp = self.foot_zmp(st.support, self.feet[st.support])
        points = [st.zmp_from, support_zmp, support_zmp]
        t = st.t0 + st.duration_s
        placed = st.target
        for nxt in self.future:  # `placed` becomes the support of the next step
            z = self.foot_zmp(placed.side, placed.pose)
            times += [t + self.ds_s, t + self.step_s]
            points += [z, z]
            t += self.step_s
            placed = nxt
        z_last = self.foot_zmp(placed.side, placed.pose)
        if self._future_ends:
            # the last step lands, then the ZMP goes back between the feet
            final_ref = placed.reference
            rest = compose(final_ref, (self.spec.stance.zmp_offset_x_m, 0.0, 0.0))[:2]
            times += [t + self.timing.stop_shift_s]
            points += [rest]
        else:
            times += [t + self.ds_s]
            points += [z_last]
        return np.array(times), np.array(points)

    def zmp_reference(self, times: np.ndarray) -> np.ndarray:
        kt, kp = self._smoothed(*self._knots())
        return np.stack([np.interp(times, kt, kp[:, 0]), np.interp(times, kt, kp[:, 1])], -1)

    # --- stepping -----------------------------------------------------------------------

    def _start_step(self, swing: str, t0: float, double_support_s: float, zmp_from,
                    hold_s: float = 0.0) -> None:
        support = other_side(swing)
        target = self.planner.next_step(self.reference, swing)
        ds = double_support_s + hold_s
        self.step = Step(support, swing, self.feet[swing].copy(), target, t0, ds,
                         self.step_s + ds - self.ds_s, np.asarray(zmp_from, float), double_support_s)
        self._replan()

    def _advance_state(self) -> None:
        """Step transitions at the current time."""
        if self.mode == REST:
            if np.any(self.planner.command):
                self.mode = WALKING
                self.reference = midpoint(self.feet[LEFT], self.feet[RIGHT])
                self._start_step(self.planner.first_swing(), self.t + self.timing.start_delay_s,
                                 self.timing.start_shift_s, self.rest_zmp(), self.timing.start_hold_s)
            return
        if self.mode == STOPPING:
            if (self.t >= self._stop_t0 + self.timing.stop_shift_s + self.timing.rest_settle_s):
                self.mode = REST
            return
        st = self.step
        if self.t + 1e-9 < st.t0 + st.duration_s:
            return
        self.land()

    def land(self) -> None:
        """The swing foot touches down now (on time, or early when the foot forces say so)."""
        st = self.step
        self.feet[st.swing] = st.target.pose.copy()
        self.reference = st.target.reference.copy()
        self.last_displacement = st.target.displacement.copy()
        zmp_from = self.foot_zmp(st.support, self.feet[st.support])
        velocity_after = self.planner.advance_velocity(self.planner.velocity)
        velocity_after[np.abs(velocity_after) < 1e-9] = 0.0
        if (not np.any(self.planner.command) and not np.any(velocity_after)
                and not np.any(self.last_displacement)):
            self.planner.velocity = np.zeros(3)
            self.mode, self._stop_t0, self._stop_from = STOPPING, self.t, zmp_from
            self.step = None
            return
        self._start_step(st.support, self.t, self.ds_s, zmp_from)

    def update(self) -> GaitFrame:
        """Advance one cycle and return the targets for it."""
        self._advance_state()
        times = self.t + self.dt * np.arange(self.horizon + 1)
        reference = self.zmp_reference(times)
        self.tracker.step(reference)
        self.t += self.dt
        frame = self._frame(reference[1])
        if self.record:
            self._record(frame)
        return frame

    # --- poses and joints ------------------------------------------------------------------

    def _swing_pose(self) -> tuple[np.ndarray, float]:
        st = self.step
        s = st.single_support_phase(self.t)
        if s <= 0.0:
            return np.append(st.start, 0.0)[[0, 1, 3, 2]], -1.0
        s = min(s, 1.0)
        horizontal = 0.5 * (1.0 - math.cos(math.pi * min(1.0, s / self.spec.swing.landing_fraction)))
        a, b = st.start, st.target.pose
        xy = a[:2] + (b[:2] - a[:2]) * horizontal
        yaw = wrap_angle(a[2] + wrap_angle(b[2] - a[2]) * horizontal)
        speed = float(np.hypot(*self.planner.velocity[:2]))
        height = (self.spec.swing.height_m + self.spec.swing.height_per_mps * speed)
        lift = min(1.0, s / self.spec.swing.touchdown_fraction)
        z = height * math.sin(math.pi * lift) ** self.spec.swing.height_shape
        return np.array([xy[0], xy[1], z, yaw]), s

    def _frame(self, zmp_now: np.ndarray) -> GaitFrame:
        feet = {side: np.array([p[0], p[1], 0.0, p[2]]) for side, p in self.feet.items()}
        support, phase = None, -1.0
        if self.mode == WALKING and self.step is not None:
            pose, phase = self._swing_pose()
            feet[self.step.swing] = pose
            if 0.0 <= phase < self.spec.swing.touchdown_fraction:
                support = self.step.support
        yaw = wrap_angle(feet[RIGHT][3] + wrap_angle(feet[LEFT][3] - feet[RIGHT][3]) / 2)
        st = self.spec.stance
        lean = math.radians(st.torso_pitch_deg + st.torso_pitch_per_mps_deg * self.planner.velocity[0])
        rotation = rot_z(yaw) @ rot_y(lean)
        com = self.tracker.com
        offset = rotation @ self.com_offset
        pelvis = np.array([com[0] - offset[0], com[1] - offset[1], st.pelvis_height_m])
        q, solution = self._joints(pelvis, yaw, lean, feet, support or LEFT)
        q = self._arm_swing(q, feet, yaw)
        for _ in range(self.spec.preview.com_model_iterations):
            self.com_offset = self._model_com_offset(q)
        return GaitFrame(q, feet, np.append(pelvis, yaw), com, zmp_now, support, phase, solution,
                         self.mode)

    def _joints(self, pelvis, yaw, lean, feet, priority) -> tuple[np.ndarray, LegsSolution]:
        """Leg joint angles putting the soles at `feet` (x, y, z, yaw) with the pelvis at
        `pelvis` (x, y, z), yawed by `yaw` and pitched by `lean`."""
        rotation = rot_z(yaw) @ rot_y(lean)
        targets = {}
        for side, f in feet.items():
            foot_rotation = rot_z(f[3])
            ankle = np.array(f[:3]) + foot_rotation @ np.array([0.0, 0.0, self.sole_to_ankle])
            position = rotation.T @ (ankle - pelvis)
            targets[side] = pose12_from(position, rotation.T @ foot_rotation)
        solution = self.ik.solve_legs(targets[LEFT], targets[RIGHT], priority, "full")
        q = self.base_posture.copy()
        for side, leg in ((LEFT, solution.left), (RIGHT, solution.right)):
            for name, angle in zip(LEG_JOINTS, leg.angles):
                q[JOINT_INDEX[LEG_PREFIX[side] + name]] = angle
        return q, solution

    def _arm_swing(self, q: np.ndarray, feet, yaw: float) -> np.ndarray:
        """Each arm swings with the opposite leg: forward (shoulder pitch down) when its own
        foot is behind the other, by `swing_per_m` rad per metre of foot offset."""
        k = self.spec.arms.swing_per_m
        for side, prefix, other in ((LEFT, "L", RIGHT), (RIGHT, "R", LEFT)):
            rel = relative(np.array([feet[other][0], feet[other][1], yaw]),
                           np.array([feet[side][0], feet[side][1], yaw]))
            q[JOINT_INDEX[prefix + "ShoulderPitch"]] += k * rel[0]
        return q

    def _record(self, frame: GaitFrame) -> None:
        log = self.log
        log.time.append(self.t)
        log.zmp_reference.append(frame.zmp_reference.copy())
        log.zmp_plan.append(self.tracker.zmp.copy())
        log.com.append(frame.com.copy())
        on_ground = [(side, frame.feet[side][[0, 1, 3]].copy()) for side in (LEFT, RIGHT)
                     if frame.support is None or side == frame.support]
        log.support_polygon.append(on_ground)
