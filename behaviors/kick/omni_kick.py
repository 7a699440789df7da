"""The omnidirectional kick behavior: plan from the agent's own ball estimate, then run the five
phases, replanning while the ball moves and aborting safely when it can no longer be reached.

Arguments of :meth:`OmniKick.start`: ``direction_deg`` (the ball's target direction in the
robot frame, 0 = forward, positive to the left), optionally ``distance_m`` (kick power, see
`behaviors.kick.power`) and ``foot`` ('auto', 'left' or 'right').

Frames: the ball comes from `world.ball` in the robot frame (ground below the pelvis, x
forward); planning and execution happen in the support frame S of `behaviors.kick.body`.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np

from agent.interface import JOINT_INDEX
from behaviors.base import Behavior
from behaviors.kick.body import (HIP_YAW_PITCH, KickBody, Posture, blend_poses,
                                 hip_yaw_pitch_window, other, rot_z, transform, yaw_of)
from behaviors.kick.phases import (SINGLE_SUPPORT, Phase, inverse_time_law, next_phase,
                                   time_law)
from behaviors.kick.planner import KickPlan, KickPlanner, Refusal, raise_anchor_weight
from behaviors.kick.power import table1_for
from behaviors.kick.reposition import long_kick_spot
from behaviors.motion.bezier import BezierCurve, CompositePath
from behaviors.motion.stability import StabilityController, StabilityLimits, ankle_strategy
from behaviors.stand import minimum_jerk
from configs.kick_schema import KickSpec, Table1

if TYPE_CHECKING:
    from world_model.world_model import WorldModel

FOOT_CHOICES = ("auto", "left", "right")


def stability_limits(spec: KickSpec) -> StabilityLimits:
    s = spec.stability
    return StabilityLimits(s.required_margin_m, s.release_margin_m, math.radians(s.arm_step_deg),
                           math.radians(s.arm_max_deg), math.radians(s.tilt_step_deg),
                           math.radians(s.tilt_max_deg), s.release_fraction)


@dataclass
class KickLog:
    """What the kick did, cycle by cycle, for logs, plots and benchmarks."""

    refused: str | None = None
    # the refusal came with the run-up held to start()'s min_run_scale: a shorter one might fit
    refused_held_run_up: bool = False
    aborted: str | None = None
    replans: int = 0
    phases: list[tuple[float, str]] = field(default_factory=list)
    margins: list[tuple[float, float]] = field(default_factory=list)  # (time s, margin m)
    planned_strike: list[tuple[float, np.ndarray]] = field(default_factory=list)  # (t, S frame)
    plan: KickPlan | None = None
    touchdown_s: float | None = None  # when the foot met the ground early in UnRaise
    # cycles whose posture had HipYawPitch at an edge of its window (what its motor can reach)
    hip_yaw_pitch_held: int = 0
    lean_to_spot_m: float = 0.0  # the far kick's CoM shift toward a ball off its spot (S x)


class OmniKick(Behavior):
    """The paper's omnidirectional kick on the support-foot-anchored whole-body kinematics."""

    name = "kick"

    def __init__(self, spec: KickSpec, body: KickBody, ball_radius: float) -> None:
        self.spec, self.body = spec, body
        self.planner = KickPlanner(spec, body, ball_radius)
        self.stability = StabilityController(stability_limits(spec))
        self.log = KickLog()
        self.phase = Phase.DONE
        self.plan: KickPlan | None = None
        self._touchdown: tuple[float, float] | None = None
        self._time_s = 0.0
        # the last postures' HipYawPitch (time s, angle rad), newest last
        self._hip_yaw_pitch_history: list[tuple[float, float]] = []

    # --- the computational part -----------------------------------------------------------

    def start(self, world: "WorldModel", direction_deg: float = 0.0,
              distance_m: float | None = None, foot: str = "auto",
              min_run_scale: float | None = None) -> None:
        """Plan the kick toward `direction_deg` (robot frame, deg) for `distance_m` (m; None:
        Table 1's power) with `foot`, its run-up shortened to no less than `min_run_scale`
        (None: as far as planning.run_scales go; a replan after the ball moved may always
        shorten it fully), and start it, or refuse it with a reason (`log.refused`). With
        foot 'auto' the nearer foot is tried first, then the other, both held to the
        minimum: the other foot may kick with its whole run-up where the nearer one would
        have needed a short one."""
        if foot not in FOOT_CHOICES:
            raise ValueError(f"foot must be one of {FOOT_CHOICES}, got {foot!r}")
        if not math.isfinite(direction_deg):
            raise ValueError(f"direction_deg must be a finite number, got {direction_deg!r}")
        self.log = KickLog()
        self.plan = None
        self.stability.reset()
        self.distance_m = distance_m
        self.min_run_scale = min_run_scale
        self.direction_robot = math.radians(direction_deg)
        self.table1 = self._table1_for("right")  # for the timing of the first plan
        self.start_joints = world.joint_angles.copy()
        self._time_s = self._phase_start = world.time_s
        self.phase = Phase.LEAN  # for the timing of the first plan
        self._last_pelvis = None
        # No window for the first posture: seeded with the measured HipYawPitch instead,
        # bench kick seed 0 gave 0.85 / 2.81 deg against 0.72 / 2.17 without (not traced).
        self._hip_yaw_pitch_history = []
        self._unraise_com = None
        self._touchdown = None  # (UnRaise fraction, foot progress) when the foot met the ground
        refusal = self._ball_refusal(world)
        if refusal is None:
            refusal = self._plan_first(world, foot)
        if refusal is not None:
            self.log.refused = refusal.reason
            self.log.refused_held_run_up = refusal.held_run_up
            self.phase = Phase.DONE
            return
        self._enter(Phase.LEAN, world.time_s)

    def _ball_refusal(self, world: "WorldModel") -> Refusal | None:
        ball = world.ball
        if not ball.known:
            return Refusal("the ball has not been seen")
        if ball.speed > self.spec.planning.max_ball_speed_mps:
            return Refusal(f"the ball rolls too fast ({ball.speed:.2f} m/s)")
        return None

    def _plan_first(self, world: "WorldModel", foot: str) -> Refusal | None:
        ball_robot = world.ball.position
        if foot == "auto":
            nearer = "right" if ball_robot[1] < 0 else "left"
            kicking_feet = [nearer, other(nearer)]
        else:
            kicking_feet = [foot]
        reasons, held = [], False
        for kicking in kicking_feet:
            refusal = self._plan_with_support(world, other(kicking))
            if refusal is None:
                return None
            reasons.append(f"{kicking} foot: {refusal.reason}")
            held = held or refusal.held_run_up
        return Refusal("; ".join(reasons), held_run_up=held)

    def _plan_with_support(self, world: "WorldModel", support: str) -> Refusal | None:
        p = self.spec.planning
        self.support = support
        self.table1 = self._table1_for(other(support))
        self.pelvis_start, self.home = self.body.frames_from_joints(support, self.start_joints)
        self.robot_in_s = self._robot_frame_in_s(self.pelvis_start)
        lean_pelvis = self.pelvis_start.copy()
        lean_pelvis[2, 3] = self.spec.phases.pelvis_height_m
        self.com_start = self.body.com_xy(self.start_joints, self.pelvis_start)
        assumed_s = self._time_to_contact()
        ball = self._ball_in_s(world, assumed_s)
        lean_to_spot = self._lean_to_spot(ball)
        self.log.lean_to_spot_m = float(lean_to_spot[0])
        self.com_target = self.planner.com_target(support) + lean_to_spot
        self.lean = self.body.solve(support, lean_pelvis, self.home, self.start_joints,
                                    self.com_target, p.com_iterations, p.yaw_iterations)
        plan = self._plan_for(ball, self.min_run_scale)
        if isinstance(plan, Refusal):
            return plan
        self.plan = self.log.plan = self._on_its_own_timing(world, plan, assumed_s,
                                                            self.min_run_scale)
        return None

    def _plan_for(self, ball_s: np.ndarray, min_run_scale: float | None = None
                  ) -> KickPlan | Refusal:
        """A plan from the Lean's posture for the ball at `ball_s` (S, m), its run-up no
        shorter than `min_run_scale` of Table 1's (None: any run scale)."""
        return self.planner.plan(self.support, self.lean.pelvis, self.home, self.lean.joints,
                                 ball_s, self._direction_in_s(), self.table1, self.com_target,
                                 min_run_scale)

    def _on_its_own_timing(self, world: "WorldModel", plan: KickPlan,
                           assumed_s: float, min_run_scale: float | None = None) -> KickPlan:
        """`plan`, made for the ball predicted `assumed_s` from now, or, for a rolling ball whose
        prediction at the plan's own time to contact lies more than
        `contact_prediction_tolerance_m` away, the plan made again for that (if it can be)."""
        own_s = self._time_to_contact(plan)
        shift = world.ball.speed * abs(own_s - assumed_s)
        if (world.ball.speed <= self.spec.planning.rest_speed_mps
                or shift <= self.spec.planning.contact_prediction_tolerance_m):
            return plan
        again = self._plan_for(self._ball_in_s(world, own_s), min_run_scale)
        return plan if isinstance(again, Refusal) else again

    def _lean_to_spot(self, ball_s: np.ndarray) -> np.ndarray:
        """The shift (S, m) of the CoM target, and with it of the hips, that a far kick makes
        toward a ball found ahead of or behind its spot (`reposition.long_kick.lean_to_spot`),
        along the support sole's x axis: its swung sole was optimised with the ball at the
        spot, and 1 cm ahead of it, its leg stretched nearer the knee's and ankle's limits,
        it went 2.77 and 2.59 m instead of 2.9 (configs/kick.yaml). Zero for other kicks:
        nearer ones, and far kicks more than `long_kick.within_deg` to a side (their sole
        swings less or not at all, and the direction's ball spot was found at the CoM
        target without the shift)."""
        long = self.spec.reposition.long_kick
        if (long is None or long.lean_to_spot is None or self.distance_m is None
                or self.distance_m <= long.beyond_m
                or abs(math.degrees(self.direction_robot)) > long.within_deg):
            return np.zeros(2)
        spot = long_kick_spot(self.spec.reposition, math.degrees(self.direction_robot),
                              other(self.support))
        spot_s = self.robot_in_s @ np.array([spot[0], spot[1], 0.0, 1.0])
        ahead = float(ball_s[0] - spot_s[0])
        lean = long.lean_to_spot
        return np.array([float(np.clip(ahead, -lean.behind_max_m, lean.ahead_max_m)), 0.0])

    def _table1_for(self, kicking: str) -> Table1:
        """Table 1 for this kick's direction and distance, kicked with the `kicking` foot."""
        inward = math.degrees(self.direction_robot) * (1.0 if kicking == "right" else -1.0)
        return table1_for(self.spec, inward, self.distance_m)

    def _robot_frame_in_s(self, pelvis: np.ndarray) -> np.ndarray:
        """The robot frame (ground below the pelvis, x along the torso's heading) in S."""
        return transform(rot_z(yaw_of(pelvis)), [pelvis[0, 3], pelvis[1, 3], 0.0])

    def _direction_in_s(self) -> float:
        """The direction the kick is aimed at (rad, S): the one asked, less Table 1's
        `aim_offset_deg` toward the support foot."""
        toward_support = 1.0 if self.support == "left" else -1.0
        aim = self.direction_robot - toward_support * math.radians(self.table1.aim_offset_deg)
        return aim + yaw_of(self.robot_in_s)

    def _ball_in_s(self, world: "WorldModel", ahead_s: float) -> np.ndarray:
        """The ball where it will be in `ahead_s` seconds (where it is, when it is not rolling):
        the robot-frame estimate, moved to S through the robot frame's current place in S (from
        the measured joint angles)."""
        rolling = world.ball.speed > self.spec.planning.rest_speed_mps
        position = world.ball.predicted(ahead_s)[0] if rolling else world.ball.position
        pelvis, _ = self.body.frames_from_joints(self.support, world.joint_angles)
        robot_in_s = self._robot_frame_in_s(pelvis)
        xy = (robot_in_s @ np.array([position[0], position[1], 0.0, 1.0]))[:2]
        return np.array([xy[0], xy[1], self.planner.ball_radius])

    def _time_to_contact(self, plan: KickPlan | None = None) -> float:
        """Seconds from now to the contact of `plan` (default: the current plan) in the
        phases still to run."""
        ph = self.spec.phases
        plan = plan if plan is not None else self.plan
        if plan is not None:
            kick = plan.contact_time_s()
        else:  # before the first plan: Table 1's timing
            t1 = self.table1
            kick = t1.duration_s * inverse_time_law(self.spec.time_law, t1.a / (t1.a + t1.b),
                                                    ramp=self.spec.cruise_ramp)
        raise_s = (plan.raise_s if plan is not None else ph.raise_s) + ph.raise_hold_s
        remaining = {Phase.LEAN: ph.lean_s + raise_s, Phase.RAISE: raise_s}
        elapsed = self._time_s - self._phase_start
        return max(0.0, remaining.get(self.phase, 0.0) - elapsed) + kick

    # --- the execution part ---------------------------------------------------------------

    def _enter(self, phase: Phase, time_s: float) -> None:
        self.phase, self._phase_start = phase, time_s
        if phase == Phase.UNRAISE and self._unraise_com is None:
            self._unraise_com = self.com_target
        self.log.phases.append((time_s, phase.value))

    def _duration(self, phase: Phase) -> float:
        ph = self.spec.phases
        return {Phase.LEAN: ph.lean_s, Phase.RAISE: self.plan.raise_s + ph.raise_hold_s,
                Phase.KICK: self.plan.table1.duration_s, Phase.RETURN: ph.return_s,
                Phase.UNRAISE: ph.unraise_s}.get(phase, 0.0)

    def step(self, world: "WorldModel") -> np.ndarray:
        self._time_s = world.time_s
        if self.phase == Phase.DONE:
            return self.start_joints.copy()
        s = (world.time_s - self._phase_start) / self._duration(self.phase)
        if s >= 1.0:
            self._enter(next_phase(self.phase), world.time_s)
            if self.phase == Phase.DONE:
                return self.start_joints.copy()
            s = 0.0
        if self.phase == Phase.LEAN:
            self._follow_the_ball(world)
            if self.phase != Phase.LEAN:  # aborted: UnRaise begins now
                s = 0.0
        if self.phase == Phase.KICK:
            self.log.planned_strike.append((world.time_s, self.plan.kick_curve(
                self.plan.kick_parameter(s))))
        if self.phase in SINGLE_SUPPORT:  # lead the lagging servos along the fast motions
            s += self.spec.phases.command_lead_s / self._duration(self.phase)
        if self.phase == Phase.UNRAISE:
            self._watch_touchdown(world, s)
        posture = self._posture(min(s, 1.0))
        return self._stabilised(posture, world)

    def _posture(self, s: float) -> Posture:
        """The planned posture at fraction s of the current phase, its HipYawPitch within
        what the motor can turn since the last one (:meth:`_hip_yaw_pitch_window`)."""
        window = self._hip_yaw_pitch_window()
        posture = self._phase_posture(s, window)
        angle = float(posture.joints[HIP_YAW_PITCH])
        if window is not None and window[0] < window[1] and min(
                abs(angle - window[0]), abs(angle - window[1])) < 1e-9:
            self.log.hip_yaw_pitch_held += 1
        self._hip_yaw_pitch_history = self._hip_yaw_pitch_history[-1:] + [(self._time_s, angle)]
        return posture

    def _hip_yaw_pitch_window(self) -> tuple[float, float] | None:
        """HipYawPitch values (rad) the motor can reach from the last postures' by now: within
        its speed limit of the last value, and within `hip_yaw_pitch_max_acceleration_radps2`
        of going on at the last turn's speed (from rest after the first posture). Two values
        can turn the sole about as well where the leg works at a joint limit, and the posture
        solved each cycle jumped between them: 16 deg in one cycle and back four cycles later
        (Return, bench kick seed 0, #2 toward -45, which then fell); within the speed limit
        alone, a full cycle's turn (4.8 deg) back and forth every cycle at a raise's end (#3
        toward -45), and the support sole spun on the ground under it."""
        return hip_yaw_pitch_window(self._hip_yaw_pitch_history, self._time_s,
                                    self.body.model.max_velocity[HIP_YAW_PITCH],
                                    self.spec.planning.hip_yaw_pitch_max_acceleration_radps2)

    def _hip_yaw_pitch_hold(self, curve: str | None = None, t: float = 0.0) -> float | None:
        """The HipYawPitch (rad) a posture keeps where others in its window do no better: on a
        checked curve the checked posture's (two values can orient the sole about as well,
        and a posture that went downhill from the last value ended in the other valley from
        the one checked, the foot turned a few degrees off at contact: bench kick seed 0, #2
        toward +45, 12 deg off); else the last posture's."""
        planned = None if curve is None else self.plan.planned_hip_yaw_pitch(curve, t)
        if planned is not None:
            return planned
        return self._hip_yaw_pitch_history[-1][1] if self._hip_yaw_pitch_history else None

    def _phase_posture(self, s: float, window: tuple[float, float] | None) -> Posture:
        p, plan = self.spec.planning, self.plan
        u = minimum_jerk(s)
        if self.phase == Phase.LEAN:
            pelvis = blend_poses(self.pelvis_start, self.lean.pelvis, u)
            target = self.com_start + u * (self.com_target - self.com_start)
            return self.body.solve(self.support, pelvis, self.home, self.start_joints, target,
                                   p.com_iterations, p.yaw_iterations, yaw_window=window,
                                   yaw_hold=self._hip_yaw_pitch_hold())
        if self.phase == Phase.RAISE:  # along the carry, then held at the curve start
            carried = min(1.0, s * self._duration(Phase.RAISE) / plan.raise_s)
            # anchored on the striking point by the end of the carry, as in the Kick phase:
            # where the IK must tilt the sole at the curve start, the Kick phase would otherwise
            # begin with a jump of the striking point (the toes 12 mm low for the forward
            # kick); eased in as the planner checked it (raise_anchor_weight)
            t = time_law("smoothstep", carried)
            sole, anchor = plan.sole_on_raise_curve(t), plan.strike_offset
            anchor_weight = raise_anchor_weight(t, p.raise_anchor_from)
            # Solved from a pelvis that depends on s only (and HipYawPitch kept within a
            # cycle's turn of the last): from the last cycle's pelvis, the held pose at the
            # curve start flipped HipYawPitch by 17 to 108 deg every cycle (two solutions,
            # each one's pelvis leading to the other; bench kick, #1 at +45).
            previous = blend_poses(self.lean.pelvis, plan.kick_warm_start(0.0), carried)
            curve = "raise"
        elif self.phase == Phase.KICK:
            t = plan.kick_parameter(s)
            previous = plan.kick_warm_start(t)
            sole, anchor, anchor_weight = plan.sole_on_kick_curve(t), plan.strike_offset, 1.0
            curve = "kick"
        elif self.phase == Phase.RETURN:
            t = time_law("smoothstep", s)
            sole, anchor, anchor_weight = plan.sole_on_return_curve(t), None, 1.0
            previous = blend_poses(plan.kick_warm_start(1.0), self.lean.pelvis, t)  # as in Raise
            curve = "return"
        else:  # UnRaise: foot down, then the CoM back between the feet
            foot_down, com_back = self._unraise_progress(s)
            above = plan.sole_on_return_curve(1.0)
            sole = blend_poses(above, self.home, foot_down)
            last = self._last_pelvis if self._last_pelvis is not None else self.lean.pelvis
            pelvis = blend_poses(last, self.pelvis_start, com_back)
            target = self._unraise_com + com_back * (self.com_start - self._unraise_com)
            return self.body.solve(self.support, pelvis, sole, self.start_joints, target,
                                   p.com_iterations, p.yaw_iterations, yaw_window=window,
                                   yaw_hold=self._hip_yaw_pitch_hold())
        posture = self.body.solve(self.support, previous, sole, self.start_joints,
                                  self.com_target, p.com_iterations, p.yaw_iterations,
                                  anchor=anchor, anchor_weight=anchor_weight, yaw_window=window,
                                  yaw_hold=self._hip_yaw_pitch_hold(curve, t))
        self._last_pelvis = posture.pelvis
        return posture

    def _unraise_progress(self, s: float) -> tuple[float, float]:
        """(foot, CoM) progress in [0, 1] at fraction s of UnRaise. The foot goes down first,
        the CoM staying over the support foot; the CoM moves back between the feet only once
        the foot carries weight: shifting it earlier tips the robot over the foot in the air.
        A foot that met the ground early (:meth:`_watch_touchdown`) goes the rest of its way
        down with the CoM's move, which then begins at once."""
        share = self.spec.phases.unraise_foot_share
        if self._touchdown is not None:
            at, foot_then = self._touchdown
            com = minimum_jerk(min(1.0, max(0.0, (s - at) / (1.0 - at))))
            return foot_then + (1.0 - foot_then) * com, com
        foot = minimum_jerk(min(1.0, s / share))
        com = minimum_jerk(max(0.0, (s - share) / (1.0 - share)))
        return foot, com

    def _watch_touchdown(self, world: "WorldModel", s: float) -> None:
        """Note when the kicking sole first carries `touchdown_load_n` (N) on its way down."""
        share = self.spec.phases.unraise_foot_share
        if self._touchdown is not None or s >= share or self.plan is None or self.log.aborted:
            return  # an aborted kick's foot never left the ground
        loads = getattr(world, "foot_load_n", None)
        if loads is not None and loads[self.plan.kick] >= self.spec.phases.touchdown_load_n:
            self._touchdown = (s, self._unraise_progress(s)[0])
            self.log.touchdown_s = world.time_s

    def _stabilised(self, posture: Posture, world: "WorldModel") -> np.ndarray:
        """The paper's Stability module, in single support: open the support-side arm, then
        tilt the support hip and ankle roll, while the measured CoM is too near the edge."""
        joints = posture.joints.copy()
        if self.phase == Phase.UNRAISE:  # the foot is still up at first: fade the help out
            c = self.stability.correction
            s = (world.time_s - self._phase_start) / self._duration(Phase.UNRAISE)
            fade = 1.0 - self._unraise_progress(s)[1]
            joints = self._ankle_strategy(joints, world, fade)
            return self._apply_correction(joints, fade * c.arm_opening_rad, fade * c.tilt_rad)
        if self.phase not in SINGLE_SUPPORT:
            return joints
        if self.phase != Phase.KICK:  # in the swing it would move the striking foot off its path
            joints = self._ankle_strategy(joints, world, 1.0)
        com = self.body.measured_com_xy(self.support, world.joint_angles,
                                        world.orientation.rotation)
        polygon = self.body.soles[self.support]
        toward = 1.0 if polygon[:, 1].mean() > com[1] else -1.0
        outward = 1.0 if self.support == "left" else -1.0
        c = self.stability.update(com, polygon, toward, outward)
        self.log.margins.append((world.time_s, c.margin_m))
        return self._apply_correction(joints, c.arm_opening_rad, c.tilt_rad)

    def _ankle_strategy(self, joints: np.ndarray, world: "WorldModel", weight: float) -> np.ndarray:
        """Turn the support ankle against the torso's measured tilt (IMU): roll and pitch
        times the gain, plus their rates times the damping. The plan keeps the torso upright,
        so any tilt is the robot starting to tip over its foot; the CoM check above acts only
        once the CoM has moved, this acts as the tilt begins."""
        st = self.spec.stability
        return ankle_strategy(joints, self.support, world.orientation.roll_pitch,
                              world.gyro_radps, st.ankle_gain, st.ankle_damping_s, weight)

    def _apply_correction(self, joints: np.ndarray, arm_rad: float, tilt_rad: float) -> np.ndarray:
        """Open an arm by |arm_rad| (the support-side one when positive, the other when
        negative) and tilt the support hip and ankle roll by `tilt_rad`."""
        side = self.support if arm_rad >= 0.0 else other(self.support)
        prefix, outward = ("L", 1.0) if side == "left" else ("R", -1.0)
        joints[JOINT_INDEX[prefix + "ShoulderRoll"]] += outward * abs(arm_rad)
        support = "L" if self.support == "left" else "R"
        joints[JOINT_INDEX[support + "HipRoll"]] += tilt_rad
        joints[JOINT_INDEX[support + "AnkleRoll"]] += tilt_rad
        return joints

    # --- replanning -----------------------------------------------------------------------

    def _follow_the_ball(self, world: "WorldModel") -> None:
        """During Lean, replan when the ball's predicted contact position moved; abort (foot
        still on the ground: straight to UnRaise) if it cannot be reached any more. Once the
        foot is off the ground the plan holds: the swing is too short to change course."""
        if not world.ball.known:
            return
        assumed_s = self._time_to_contact()
        predicted = self._ball_in_s(world, assumed_s)
        moved = float(np.linalg.norm(predicted[:2] - self.plan.ball[:2]))
        if moved < self.spec.planning.replan_threshold_m:
            return
        plan = self._plan_for(predicted)
        if isinstance(plan, Refusal):
            self._abort(f"the ball moved {100 * moved:.0f} cm and is out of reach: {plan.reason}",
                        world.time_s)
            return
        self.plan = self.log.plan = self._on_its_own_timing(world, plan, assumed_s)
        self.log.replans += 1

    def _abort(self, reason: str, time_s: float) -> None:
        """Leave the Lean phase for UnRaise from where the pelvis is, the foot staying home."""
        self.log.aborted = reason
        u = minimum_jerk((time_s - self._phase_start) / self._duration(Phase.LEAN))
        self._last_pelvis = blend_poses(self.pelvis_start, self.lean.pelvis, u)
        self._unraise_com = self.com_start + u * (self.com_target - self.com_start)
        self.plan.return_curve = CompositePath([BezierCurve([self.home[:3, 3]] * 4)])
        self._enter(Phase.UNRAISE, time_s)

    # --- behavior interface ---------------------------------------------------------------

    def done(self) -> bool:
        return self.phase == Phase.DONE

    def interruptible(self) -> bool:
        return self.phase == Phase.DONE
