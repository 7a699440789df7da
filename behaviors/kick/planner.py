"""The kick's computational part: choose the kicking foot and footOrientation, plan the Bézier
path from the ball position, the target direction and the Table 1 parameters, and check every
point of it with the IK (paper sections 2.1 and 2.3).

All positions are in the support frame S of `behaviors.kick.body` (m); the direction is the
angle (rad) of the ball-to-target vector in S. The curve is the path of the **striking point**:
the centre of the face of the foot that meets the ball, chosen by footOrientation (the angle
from the foot's forward axis to the ball-to-target vector: 0 the front, +90 the left side,
-90 the right side, 180 the heel). A flat face drives the ball along its normal, so the foot is
turned to yaw = direction - footOrientation, and footOrientation picks which face that is.
"""
from __future__ import annotations

import math
from collections.abc import Iterator
from dataclasses import dataclass, field

import numpy as np

from behaviors.kick.body import (HIP_YAW_PITCH, KickBody, Posture, blend_poses,
                                 hip_yaw_pitch_window, other, rot_z, transform)
from behaviors.kick.phases import inverse_time_law, time_law
from behaviors.motion.bezier import DEGREES, BezierCurve, CompositePath
from behaviors.motion.leg_ik import POSITION_TOLERANCE_M
from behaviors.motion.stability import convex_hull, polygon_margin
from configs.kick_schema import KickSpec, Table1

# The endings of two of the checks' problems (after "point K "), which the planner reads back.
OUT_OF_REACH = "is out of the leg's reach"
TOUCHES_BALL = "would touch the ball before the kick"


@dataclass(frozen=True)
class Refusal:
    """The kick cannot be done from here, and why; `held_run_up`: the planner was held to a
    minimum run-up (`min_run_scale`) and left shorter ones untried."""

    reason: str
    held_run_up: bool = False


@dataclass(frozen=True, eq=False)
class KickTiming:
    """When the Kick phase reaches each point of its curve: the curve parameter u at phase
    fractions s (both increasing from 0 to 1; linear between the samples). Table 1's time law
    where no joint limits it; slower only where a joint would outrun its speed limit
    (:meth:`KickPlanner._fit_to_joint_speeds`)."""

    fractions: np.ndarray
    parameters: np.ndarray

    @classmethod
    def of_time_law(cls, name: str, samples: int = 200, ramp: float | None = None) -> "KickTiming":
        s = np.linspace(0.0, 1.0, samples + 1)
        return cls(s, np.array([time_law(name, float(x), ramp) for x in s]))

    def parameter_at(self, fraction: float) -> float:
        """The curve parameter reached at `fraction` of the Kick phase."""
        return float(np.interp(fraction, self.fractions, self.parameters))

    def fraction_at(self, parameter: float) -> float:
        """The fraction of the Kick phase at which the curve reaches `parameter`."""
        return float(np.interp(parameter, self.parameters, self.fractions))


@dataclass
class KickPlan:
    """A checked plan for one kick. Curves give sole positions (raise, return) or the striking
    point (kick) in S; yaws are of the kicking sole in S (rad)."""

    support: str
    foot_orientation: float
    foot_yaw: float
    start_yaw: float
    strike_offset: np.ndarray  # striking point in the kicking sole frame (m)
    kick_curve: BezierCurve
    raise_curve: CompositePath
    return_curve: CompositePath
    contact_fraction: float  # curve parameter at which the striking face reaches the ball
    ball: np.ndarray
    direction: float
    table1: Table1
    # The Kick phase's timing along its curve (its duration: table1.duration_s): the time law,
    # slowed where the joints' speed limits bind (KickPlanner._fit_to_joint_speeds).
    kick_timing: KickTiming
    # Fractions of the Raise's carry and of the Return (time) between which the foot turns
    # to its kicking yaw and back (configs/kick.yaml phases.raise_turn, return_turn).
    raise_turn: tuple[float, float]
    return_turn: tuple[float, float]
    # The Raise's carry to the curve start (s; the hold follows): phases.raise_s, longer for
    # a route that phases.carry_speed_mps would not cover in it (KickPlanner.carry_duration).
    raise_s: float = field(kw_only=True)
    # Where the CoM's ground projection is kept in single support (S, m): every checked
    # posture is balanced on it, as the executed ones are.
    com_target: np.ndarray = field(kw_only=True)
    check_margin_m: float = 0.0
    raise_ball_margin_m: float = 0.0  # kept beside the ball on the way to the curve's start
    notes: list[str] = field(default_factory=list)
    # The pelvis (S) of the checked postures along the kick curve, at curve parameters
    # kick_check_ts: each Kick posture is solved from their interpolation (kick_warm_start).
    kick_check_ts: np.ndarray | None = None
    kick_pelvises: list[np.ndarray] = field(default_factory=list)
    # HipYawPitch (rad) of the checked postures at the same parameters, by curve ("raise",
    # "kick", "return"): where two values orient the sole about as well, the executed
    # postures keep to the checked one (planned_hip_yaw_pitch).
    checked_hip_yaw_pitch: dict[str, np.ndarray] = field(default_factory=dict)

    @property
    def kick(self) -> str:
        return other(self.support)

    def kick_parameter(self, fraction: float) -> float:
        """The kick curve's parameter at `fraction` (0..1) of the Kick phase."""
        return self.kick_timing.parameter_at(min(max(fraction, 0.0), 1.0))

    def contact_time_s(self) -> float:
        """Seconds from the start of the Kick phase to the planned contact."""
        return self.table1.duration_s * self.kick_timing.fraction_at(self.contact_fraction)

    def swing_rad(self, t: float) -> float:
        """The sole's swing at kick curve parameter t (rad): Table 1's sole_swing_deg spread
        over the curve, none at contact, forward before it and back after it."""
        return math.radians(self.table1.sole_swing_deg) * (self.contact_fraction - t)

    def planned_hip_yaw_pitch(self, curve: str, t: float) -> float | None:
        """HipYawPitch (rad) of the checked postures on `curve` at parameter t (linear between
        the check points), or None when that curve was not checked."""
        values = self.checked_hip_yaw_pitch.get(curve)
        if values is None or self.kick_check_ts is None or len(values) != len(self.kick_check_ts):
            return None
        return float(np.interp(t, self.kick_check_ts, values))

    def sole_on_raise_curve(self, t: float) -> np.ndarray:
        """Kicking sole pose (4x4, S) at parameter t of the Raise phase: the foot turns toward
        its kicking yaw (and swing) only once it is off the ground."""
        share = turning(t, self.raise_turn)
        yaw = self.start_yaw + wrap(self.foot_yaw - self.start_yaw) * share
        return transform(swing_rotation(self.direction, self.swing_rad(0.0) * share) @ rot_z(yaw),
                         self.raise_curve(t))

    def sole_on_return_curve(self, t: float) -> np.ndarray:
        """Kicking sole pose (4x4, S) at parameter t of the Return phase."""
        share = turning(t, self.return_turn)
        yaw = self.foot_yaw + wrap(self.start_yaw - self.foot_yaw) * share
        return transform(swing_rotation(self.direction, self.swing_rad(1.0) * (1.0 - share))
                         @ rot_z(yaw), self.return_curve(t))

    def kick_warm_start(self, t: float) -> np.ndarray:
        """The pelvis (4x4, S) to solve the Kick posture at curve parameter t from: the checked
        postures' pelvis, interpolated (position and yaw). Solving each posture from the
        previous cycle's answer instead can flip between two postures every cycle where the
        leg works at a joint limit (the knee by 16 deg); this start depends on t only."""
        ts = self.kick_check_ts
        k = int(np.clip(np.searchsorted(ts, t) - 1, 0, len(ts) - 2))
        u = float(np.clip((t - ts[k]) / (ts[k + 1] - ts[k]), 0.0, 1.0))
        return blend_poses(self.kick_pelvises[k], self.kick_pelvises[k + 1], u)

    def sole_on_kick_curve(self, t: float) -> np.ndarray:
        """Kicking sole pose (4x4, S) with the striking point at kick_curve(t), swung by
        swing_rad(t)."""
        strike = self.kick_curve(t)
        rotation = swing_rotation(self.direction, self.swing_rad(t)) @ rot_z(self.foot_yaw)
        return transform(rotation, strike - rotation @ self.strike_offset)


def largest_slowdown(timing: KickTiming, duration: float, asked: KickTiming,
                     asked_duration: float) -> tuple[float, float]:
    """How many times longer than `asked` (over `asked_duration` s) `timing` (over `duration`
    s) takes for the same stretch of curve, at most; and the curve parameter there. Compared
    over the intervals between `timing`'s samples."""
    u = timing.parameters
    taken = np.diff(timing.fractions) * duration
    planned = np.diff([asked.fraction_at(float(x)) for x in u]) * asked_duration
    ratios = taken / np.maximum(planned, 1e-12)
    k = int(np.argmax(ratios))
    return float(ratios[k]), float(0.5 * (u[k] + u[k + 1]))


def over_windows(values: np.ndarray, window: int, reduce) -> np.ndarray:
    """`reduce` (e.g. np.median) of `values` over the `window` samples (along the first axis)
    centred on each sample (fewer at the ends)."""
    lo = window // 2
    return np.array([reduce(values[max(0, k - lo):k + window - lo]) for k in range(len(values))])


def turning(t: float, window: tuple[float, float]) -> float:
    """Share of the foot's turn done at parameter t of a carry (Raise or Return, whose
    parameter runs by the smoothstep time law): smooth in *time*, from none at the window's
    first phase fraction to all of it at its last. Smoothed over the parameter instead (none
    in the first and last fifth of t), the turn came in 0.15 s of a 0.35 s Raise, at up to
    7 rad/s of the sole for a 37 deg turn, past what HipYawPitch can turn (4.2 rad/s), and
    the support sole spun on the ground under it (up to 13 deg: bench kick seed 0, #3 toward
    -45 with the left foot, whose kick then missed the ball)."""
    start, end = window
    elapsed = inverse_time_law("smoothstep", t)
    return time_law("smoothstep", (elapsed - start) / max(end - start, 1e-9))


def raise_anchor_weight(t: float, start: float) -> float:
    """How much of the way from the ankle to the striking point the kicking sole is anchored
    at parameter t of the raise curve (0: the ankle, as in Return; 1: the striking point, as
    on the kick curve): none up to `start`, then eased in to all of it at the curve's start.
    The Raise is checked and executed with the same weights."""
    if t <= start:
        return 0.0
    return time_law("smoothstep", min(1.0, (t - start) / max(1.0 - start, 1e-9)))


def swing_rotation(direction: float, angle: float) -> np.ndarray:
    """Rotation (3x3, S) by `angle` (rad) about the horizontal axis square to the kick
    `direction` (rad), positive turning the top of the striking face toward the target (for a
    front kick: toes down). A face whose normal points along the direction keeps that
    normal's horizontal part, and so the kick's direction, whatever the angle."""
    axis = np.array([-math.sin(direction), math.cos(direction), 0.0])
    k = np.array([[0.0, -axis[2], axis[1]], [axis[2], 0.0, -axis[0]], [-axis[1], axis[0], 0.0]])
    return np.eye(3) + math.sin(angle) * k + (1.0 - math.cos(angle)) * (k @ k)


def wrap(angle: float) -> float:
    return (angle + math.pi) % (2.0 * math.pi) - math.pi


FACE_EDGE_M = 0.01  # a shifted striking point stays this far from the ends of its face


def strike_point(polygon: np.ndarray, foot_orientation: float, face_height: float,
                 shift_m: float = 0.0, inner_side: float = 1.0) -> np.ndarray:
    """Where the ray from the sole's centre toward `foot_orientation` leaves the sole's
    bounding rectangle (the sole box), at `face_height` above the sole (sole frame, m). It is
    then moved `shift_m` along the face (within it): toward the toes on a side face, toward the
    inner side (y sign `inner_side`: +1 for the right foot) on the front face."""
    centre = polygon.mean(axis=0)
    direction = np.array([math.cos(foot_orientation), math.sin(foot_orientation)])
    lo, hi = polygon.min(axis=0), polygon.max(axis=0)
    with np.errstate(divide="ignore"):
        reach = np.where(np.abs(direction) > 1e-12,
                         np.maximum((lo - centre) / direction, (hi - centre) / direction), np.inf)
    xy = centre + direction * float(reach.min())
    if abs(direction[1]) > abs(direction[0]):  # a side face
        xy[0] = float(np.clip(xy[0] + shift_m, lo[0] + FACE_EDGE_M, hi[0] - FACE_EDGE_M))
    elif direction[0] > 0.0:  # the front face
        xy[1] = float(np.clip(xy[1] + inner_side * shift_m, lo[1] + FACE_EDGE_M, hi[1] - FACE_EDGE_M))
    return np.array([xy[0], xy[1], face_height])


def kick_curve(ball: np.ndarray, direction: float, t1: Table1, degree: int,
               ball_radius: float) -> tuple[BezierCurve, float]:
    """The striking point's curve: from `a` behind the ball's near surface to `b` past it, along
    the direction, heights hP0..hP3; and the curve parameter of contact."""
    d = np.array([math.cos(direction), math.sin(direction)])
    start = ball[:2] - (ball_radius + t1.a) * d
    end = ball[:2] + (t1.b - ball_radius) * d
    heights = {1: [t1.hP0, t1.hP3], 2: [t1.hP0, t1.hP1, t1.hP3],
               3: [t1.hP0, t1.hP1, t1.hP2, t1.hP3]}[degree]
    fractions = np.linspace(0.0, 1.0, degree + 1)
    points = [np.append(start + f * (end - start), h) for f, h in zip(fractions, heights)]
    return BezierCurve(points), t1.a / (t1.a + t1.b)


class KickPlanner:
    """Plans and checks kicks for one robot body and one kick configuration."""

    def __init__(self, spec: KickSpec, body: KickBody, ball_radius: float) -> None:
        self.spec, self.body, self.ball_radius = spec, body, ball_radius
        self.face_height = body.sole_thickness / 2
        self._yaw_speed = float(body.model.max_velocity[HIP_YAW_PITCH])  # rad/s

    def com_target(self, support: str) -> np.ndarray:
        centre = self.body.soles[support].mean(axis=0)
        dx, dy = self.spec.planning.com_offset_m
        return centre + np.array([dx, dy if support == "left" else -dy])

    def plan(self, support: str, pelvis: np.ndarray, kick_sole: np.ndarray, joints: np.ndarray,
             ball: np.ndarray, direction: float, table1: Table1,
             com_target: np.ndarray | None = None,
             min_run_scale: float | None = None) -> KickPlan | Refusal:
        """Plan a kick of the ball at `ball` (S, m) toward `direction` (rad, S) with the foot
        that is not `support`, from the pelvis and kicking sole poses given (S), the CoM kept
        at `com_target` (S, m; default :meth:`com_target`), the run-up shortened to no less
        than `min_run_scale` of Table 1's (None: any of planning.run_scales)."""
        refusal = self._refuse_early(support, ball)
        if refusal is not None:
            return refusal
        start_yaw = float(np.arctan2(kick_sole[1, 0], kick_sole[0, 0]))
        if table1.foot_orientation_deg == "auto":
            candidates = self._allowed_faces(
                [math.radians(c) for c in self.spec.planning.candidate_orientations_deg],
                direction, start_yaw, support)
        else:
            candidates = [math.radians(table1.foot_orientation_deg)]
        # Least foot turning first: the turn the shared HipYawPitch must make.
        candidates.sort(key=lambda fo: abs(wrap(direction - fo - start_yaw)))
        # The part of the face that strikes: the configured point first, then the others.
        shifts = [table1.strike_shift_m] + [
            a for a in self.spec.planning.other_strike_shifts_m if a != table1.strike_shift_m]
        reasons = []
        # The contact pose depends on the face, the striking point and where along the curve's
        # heights the contact falls (a / (a + b)), not on the curve's length otherwise: a pose
        # that cannot meet the ball is dropped at once, not checked at every such length.
        contact_problems: dict[tuple[float, float, float], str | None] = {}
        contact_misses: list[tuple[np.ndarray, float]] = []  # see _check_contact
        # A plan whose foot passes the ball with only foot_clearance_m is kept while the other
        # faces, striking points and lengths are tried for ball_margin_m.
        near_ball: KickPlan | None = None
        # Striking points that a face's shifts put at the same place (the heel is not shifted)
        # make the same plan: it is checked once.
        tried: set[tuple[float, ...]] = set()
        for scale, follow_through, scaled in self._curve_lengths(table1, min_run_scale):
            for fo in candidates:
                for shift in shifts:
                    shifted = scaled.model_copy(update={"strike_shift_m": shift})
                    plan = self._plan_with(support, kick_sole, ball, direction, shifted, fo,
                                           start_yaw, com_target)
                    candidate = (scaled.a, scaled.b, fo, *np.round(plan.strike_offset, 9))
                    if candidate in tried:
                        continue
                    tried.add(candidate)
                    key = (fo, shift, round(plan.contact_fraction, 9))
                    if key not in contact_problems:
                        contact_problems[key] = self._check_contact(plan, pelvis, joints,
                                                                    contact_misses)
                    problem = contact_problems[key] or self._check_and_route(plan, pelvis, joints)
                    if problem is None:
                        problem = self._fit_to_joint_speeds(plan, joints)
                    if problem is None:
                        if scale != 1.0:
                            kept = ("follow-through kept" if follow_through else
                                    f"follow-through {scaled.b * 1000:.0f} mm")
                            plan.notes.append(f"curve shortened to {scale:.0%} to fit the "
                                              f"workspace ({kept})")
                        if plan.raise_ball_margin_m >= self.spec.planning.ball_margin_m:
                            return plan
                        near_ball = near_ball or plan
                    if scale == self.spec.planning.run_scales[0] and follow_through and shift == shifts[0]:
                        reasons.append(f"footOrientation {math.degrees(fo):.0f} deg: {problem}")
        if near_ball is not None:
            near_ball.notes.append(f"the foot passes the ball with {near_ball.raise_ball_margin_m * 1000:.0f} mm "
                                   f"to spare: no route keeps {self.spec.planning.ball_margin_m * 1000:.0f} mm")
            return near_ball
        if table1.foot_orientation_deg == "auto" and len(candidates) < len(
                self.spec.planning.candidate_orientations_deg):
            reasons.append(f"the inner side strikes only kicks "
                           f"{self.spec.planning.side_face_min_deg:g} deg or more from the "
                           f"foot's axis")
        held = min_run_scale is not None and any(
            scale < min_run_scale - 1e-9 for scale in self.spec.planning.run_scales)
        shortened = (f"even with the run-up shortened to {min_run_scale:.0%}" if held else
                     "even with the curve shortened")
        return Refusal(f"no foot orientation gives a feasible path, {shortened} "
                       "(full length: " + "; ".join(reasons) + ")", held_run_up=held)

    def _allowed_faces(self, candidates: list[float], direction: float, start_yaw: float,
                       support: str) -> list[float]:
        """The foot orientations (rad) that may strike toward `direction` (rad, S) from a
        kicking foot standing at `start_yaw` (rad, S) beside the `support` foot: the inner side
        (the face toward the support foot) only for kicks at least `side_face_min_deg` from the
        foot's forward axis."""
        inner = math.pi / 2 if support == "left" else -math.pi / 2
        if abs(wrap(direction - start_yaw)) >= math.radians(self.spec.planning.side_face_min_deg):
            return list(candidates)
        return [fo for fo in candidates if not math.isclose(wrap(fo), inner, abs_tol=1e-6)]

    def _curve_lengths(self, table1: Table1, min_run_scale: float | None = None
                       ) -> list[tuple[float, bool, Table1]]:
        """(run scale, whether the follow-through is kept, Table 1 shortened so) in the order
        the planner tries them: every scale of the run-up with the whole follow-through first, then the shorter
        scales with the follow-through shortened too (the reach the plan had before); lengths
        that give the same curve are tried once. Where `min_kick_duration_s` stops a shorter
        curve's phase from getting shorter, its foot goes slower: the faster lengths go first
        (a 0.1 s kick with a 25 % run-up and the whole follow-through was planned to meet the
        ball at 0.82 m/s, with 75 % and the follow-through shortened at 1.15). Scales below
        `min_run_scale` are left out."""
        scales = [scale for scale in self.spec.planning.run_scales
                  if min_run_scale is None or scale >= min_run_scale - 1e-9]
        order = [(scale, True) for scale in scales] + [(scale, False) for scale in scales
                                                       if scale < 1.0]
        seen, lengths = set(), []
        for scale, kept in order:
            t1 = self._shortened(table1, scale, kept)
            if (round(t1.a, 9), round(t1.b, 9)) not in seen:
                seen.add((round(t1.a, 9), round(t1.b, 9)))
                lengths.append((scale, kept, t1))
        # a stable sort: where no phase is held at the shortest, every length keeps the speed
        lengths.sort(key=lambda length: -round((length[2].a + length[2].b) / length[2].duration_s, 6))
        return lengths

    def _shortened(self, table1: Table1, scale: float, follow_through: bool = True) -> Table1:
        """Table 1 with the run-up `a` scaled by `scale`, and the follow-through `b` kept
        (`follow_through`) or scaled too (down to `min_follow_through_m`); the Kick phase's
        duration goes with the curve's length (down to the minimum duration), so that the foot
        keeps its speed as long as it can. The foot pushes the ball for about 0.1 s after the
        first touch, and a curve that ends sooner lets it go slower: with `b` scaled, the balls
        of the kicks toward +-45 deg that needed a shortened curve left at 0.37 to 0.42 m/s
        (mean 0.40) against 0.41 to 0.45 (0.43) with the whole curve (bench kick seed 0)."""
        shortest = min(table1.duration_s, self.spec.planning.min_kick_duration_s)
        # Shortened, b keeps a minimum: the servos lag the plan by a centimetre or two at kick
        # speed, and a curve ending just past the ball's surface may never reach it.
        b = table1.b if follow_through else max(
            table1.b * scale, min(table1.b, self.spec.planning.min_follow_through_m))
        length = (table1.a * scale + b) / (table1.a + table1.b)
        return table1.model_copy(update={"a": table1.a * scale, "b": b,
                                         "duration_s": max(table1.duration_s * length, shortest)})

    def _refuse_early(self, support: str, ball: np.ndarray) -> Refusal | None:
        polygon = self.body.soles[support]
        if polygon_margin(ball[:2], polygon) > -(self.ball_radius + self.spec.planning.foot_clearance_m):
            return Refusal("the ball is at the support foot")
        distance = float(np.linalg.norm(ball[:2] - polygon.mean(axis=0)))
        if distance > self.spec.planning.max_reach_m:
            return Refusal(f"the ball is out of reach ({distance:.2f} m from the support foot)")
        return None

    def _plan_with(self, support: str, kick_sole: np.ndarray, ball: np.ndarray, direction: float,
                   table1: Table1, fo: float, start_yaw: float,
                   com_target: np.ndarray | None = None) -> KickPlan:
        kick_side = other(support)
        if com_target is None:
            com_target = self.com_target(support)
        strike = strike_point(self.body.soles[kick_side], fo, self.face_height,
                              table1.strike_shift_m, 1.0 if kick_side == "right" else -1.0)
        curve, contact = kick_curve(ball, direction, table1, DEGREES[self.spec.curve],
                                    self.ball_radius)
        foot_yaw = wrap(direction - fo)
        rotation = rot_z(foot_yaw)
        first_sole = curve(0.0) - rotation @ strike
        last_sole = curve(1.0) - rotation @ strike
        home = kick_sole[:3, 3]
        raise_curve = next(self._carry_routes(home, first_sole, ball, kick_side, support))
        above_home = home + [0, 0, self.spec.phases.lift_height_m]
        return_curve = next(self._carry_routes(last_sole, above_home, ball, kick_side, support,
                                               forward_first=False))
        ph = self.spec.phases
        return KickPlan(support, fo, foot_yaw, start_yaw, strike, curve, raise_curve,
                        return_curve, contact, np.asarray(ball, float), direction, table1,
                        kick_timing=KickTiming.of_time_law(self.spec.time_law,
                                                          ramp=self.spec.cruise_ramp),
                        raise_turn=tuple(ph.raise_turn), return_turn=tuple(ph.return_turn),
                        com_target=np.asarray(com_target, float),
                        raise_s=self.carry_duration(raise_curve))

    def carry_duration(self, route: CompositePath) -> float:
        """Seconds for the Raise's carry along `route` (S, m): phases.raise_s, or longer where
        the route is longer than phases.carry_speed_mps covers in it. Carried 17 cm in 0.35 s
        (the side kick from #1, sideways first, then forward), the leg's swing pitched the
        torso 4.6 deg forward and back, and the support sole turned by up to 3.6 deg before
        the Kick phase began (bench kick, seed 0); the ball's distance went with that turn."""
        ph = self.spec.phases
        return max(ph.raise_s, route.length() / ph.carry_speed_mps)

    def _carry_routes(self, start: np.ndarray, end: np.ndarray, ball: np.ndarray,
                      kick_side: str, support: str, forward_first: bool = True
                      ) -> Iterator[CompositePath]:
        """Candidate paths through the air from `start` to `end` (sole positions, S), best
        guess first: diagonal, along x then sideways, sideways then along x; each low, then
        high enough to pass over the support foot's toe, then over the ball. (Built as they
        are asked for: most plans need only the first.)"""
        lift = self.spec.phases.lift_height_m
        heights = [lift, self._toe_height(support), self._carry_height(start, end, ball, kick_side)]
        heights = sorted({h for h in heights if h > 0.0})
        orders = [None, forward_first, not forward_first]
        return (self._carry_path(start, end, h, order) for h in heights for order in orders)

    def _carry_path(self, start: np.ndarray, end: np.ndarray, carry: float,
                    forward_first: bool | None) -> CompositePath:
        """The foot's path through the air between two sole positions (S, m), `carry` above the
        start. Where the straight way passes the support foot's heel, the foot goes along x
        first and sideways then (forward_first), or sideways first and along x then."""
        top = max(start[2], end[2], min(start[2], end[2]) + carry)
        lifted = np.array([start[0], start[1], top])
        if forward_first is None:
            return CompositePath([BezierCurve([start, lifted, np.append(end[:2], top), end])])
        corner = (np.array([end[0], start[1], top]) if forward_first
                  else np.array([start[0], end[1], top]))
        if np.linalg.norm((corner - lifted)[:2]) < 1e-6 or np.linalg.norm((end - corner)[:2]) < 1e-6:
            return CompositePath([BezierCurve([start, lifted, np.append(end[:2], top), end])])
        first = BezierCurve([start, lifted, lifted + 0.5 * (corner - lifted), corner])
        second = BezierCurve([corner, corner + 0.5 * (np.append(end[:2], top) - corner),
                              np.append(end[:2], top), end])
        return CompositePath([first, second])

    def _carry_height(self, home, first_sole, ball, kick_side) -> float:
        """Sole height needed to carry the foot over the ball on the way to the curve start."""
        a, b, c = home[:2], first_sole[:2], ball[:2]
        s = np.clip(np.dot(c - a, b - a) / max(np.dot(b - a, b - a), 1e-12), 0.0, 1.0)
        miss = float(np.linalg.norm(a + s * (b - a) - c))
        foot_radius = float(np.linalg.norm(np.ptp(self.body.soles[kick_side], axis=0))) / 2
        if miss > self.ball_radius + foot_radius:
            return 0.0
        return 2 * self.ball_radius + self.spec.planning.ball_clearance_m

    def _toe_height(self, support: str) -> float:
        """Sole height that passes over the support foot's lowest block."""
        planning = self.spec.planning
        lowest = min(b.height for b in planning.support_foot_blocks)
        return lowest + 2 * planning.foot_clearance_m

    # --- timing ---------------------------------------------------------------------------

    def _kick_joint_path(self, plan: KickPlan, joints: np.ndarray, steps: int) -> np.ndarray:
        """The joint angles (rad, steps + 1 rows) at `steps` equal shares of the Kick phase as
        the plan times it: the IK along the curve, solved as the executed kick solves it.
        HipYawPitch starts at rest at the checked value (the Raise holds the foot at the
        curve's start), stays within what its motor reaches from the samples before
        (:func:`hip_yaw_pitch_window`) and keeps to the checked postures' values where others
        do no better. Solved each on its own, the samples could take the other branch of the
        leg (HipYawPitch -0.6 rad against the checked 0.44, AnklePitch 2 rad away) for a few
        samples: a jump the executed kick never makes, which refused the whole curve as
        needing to be 10 times slower, or slowed its phase, and the plan then used a shorter
        or slower curve (kicks toward +45 deg after a walk, bench kick)."""
        p = self.spec.planning
        duration = plan.table1.duration_s
        start = plan.planned_hip_yaw_pitch("kick", 0.0)
        history = [] if start is None else [(-1.0, start), (0.0, start)]
        path = []
        for s in np.linspace(0.0, 1.0, steps + 1):
            t = plan.kick_parameter(float(s))
            window = hip_yaw_pitch_window(history, float(s) * duration, self._yaw_speed,
                                          p.hip_yaw_pitch_max_acceleration_radps2)
            posture = self.body.solve(plan.support, plan.kick_warm_start(t),
                                      plan.sole_on_kick_curve(t), joints,
                                      plan.com_target, p.com_iterations,
                                      p.yaw_iterations, anchor=plan.strike_offset,
                                      yaw_window=window,
                                      yaw_hold=plan.planned_hip_yaw_pitch("kick", t))
            if history:
                history.append((float(s) * duration, float(posture.legs.hip_yaw_pitch)))
            path.append(posture.joints)
        return np.array(path)

    def _steps(self, duration: float) -> int:
        return max(2, int(math.ceil(duration / self.spec.planning.joint_speed_step_s)))

    def _window(self, steps: int, duration: float) -> int:
        return min(steps, max(1, int(round(self.spec.planning.joint_speed_window_s * steps / duration))))

    def kick_joint_speeds(self, plan: KickPlan, joints: np.ndarray) -> np.ndarray:
        """Peak speed (rad/s) of each joint (JOINT_NAMES order) in the Kick phase as planned:
        the IK along the curve, sampled every `joint_speed_step_s` of the phase through the
        plan's timing. A joint's speed at a sample is the median of its step speeds over
        `joint_speed_window_s` around it: a one-step jump of the IK solution (where a limit
        starts to bind) is caught up by the servo in a step or two whatever the duration, a
        sustained overspeed is not. (The planner slows the phase by the same measure; this is
        the check of its result.)"""
        duration = plan.table1.duration_s
        steps = self._steps(duration)
        speeds = np.abs(np.diff(self._kick_joint_path(plan, joints, steps), axis=0)) / (duration / steps)
        medians = over_windows(speeds, self._window(steps, duration), lambda w: np.median(w, axis=0))
        return np.max(medians, axis=0)

    def _fit_to_joint_speeds(self, plan: KickPlan, joints: np.ndarray) -> str | None:
        """Slow the Kick phase down where a joint would be asked for more than
        `joint_speed_fraction` of its speed limit, and only there: a servo that cannot keep up
        leaves the foot behind and below its path. Where no joint limits it the foot keeps
        Table 1's timing, and so it does at contact unless a joint limits it there too (at
        0.25 s the ankle does, a little: the smoothstep forward kick's phase went to about
        0.29 s, the contact speed then set by the ankle's limit; 0.32 s was hardly slowed).
        Stretching the whole phase instead made the contact speed hang on the one joint's peak
        anywhere on the curve: the forward kicks from #1 went 0.94 to 1.70 m. Each step of the
        phase is lengthened to what its fastest joint needs, taken as the median over
        `joint_speed_window_s` (a one-step jump of the IK is caught up by the servo whatever
        the duration), and the slowed stretch widened by that window on either side. None
        when that is done; what is
        wrong when some part of the curve would have to run more than `max_kick_lengthening`
        times slower than asked: then the joints' path jumps there (the IK switches between
        postures), which no timing makes followable, or the duration asked is far too short."""
        p = self.spec.planning
        limits = p.joint_speed_fraction * self.body.model.max_velocity
        planned, asked = plan.table1.duration_s, plan.kick_timing
        for _ in range(4):  # the window and the steps move with the timing
            duration = plan.table1.duration_s
            steps = self._steps(duration)
            path = self._kick_joint_path(plan, joints, steps)
            step_s = duration / steps
            need = np.max(np.abs(np.diff(path, axis=0)) / limits, axis=1) / step_s  # stretch per step
            window = self._window(steps, duration)
            stretch = np.maximum(1.0, over_windows(need, window, np.median))
            stretch = over_windows(stretch, window, np.max)
            if np.all(stretch <= 1.0 + 1e-3):
                break
            times = np.concatenate([[0.0], np.cumsum(stretch * step_s)])
            parameters = [plan.kick_parameter(float(x)) for x in np.linspace(0.0, 1.0, steps + 1)]
            plan.kick_timing = KickTiming(times / times[-1], np.array(parameters))
            plan.table1 = plan.table1.model_copy(update={"duration_s": float(times[-1])})
            slowdown, where = largest_slowdown(plan.kick_timing, plan.table1.duration_s, asked, planned)
            if slowdown > p.max_kick_lengthening:
                return (f"kick curve: the joints would need it {slowdown:.1f} times slower than "
                        f"asked near curve parameter {where:.2f} (more than "
                        f"{p.max_kick_lengthening:g}: a jump of the posture along the curve, or "
                        f"a Kick phase of {planned:.2f} s far too short for the speed limits)")
        if plan.table1.duration_s > planned:
            plan.notes.append(f"Kick phase slowed from {planned:.3f} s to "
                              f"{plan.table1.duration_s:.3f} s where the joints' speed limits bind")
        return None

    # --- checking -------------------------------------------------------------------------

    def _check_contact(self, plan: KickPlan, pelvis: np.ndarray, joints: np.ndarray,
                       misses: list[tuple[np.ndarray, float]] | None = None) -> str | None:
        """What is wrong with the kicking sole's pose at contact (the striking face on the
        ball), solved from the pelvis given, or None: a quick test that no run scale can pass
        when it fails (the contact pose is the same at every scale with the same a / (a + b)).

        `misses` (optional) holds the contact poses (S) checked before from the same pelvis,
        each with how far (m) the kicking ankle fell short of its target in the solve's first
        pass (:attr:`Posture.first_kick_miss_m`); this pose's is added. A pose turned as one of
        them and nearer to it than that shortfall less `give_up_miss_m` is out of reach
        without a solve: the first pass solves the legs from the pelvis given, and the distance
        from an ankle target to the leg's reachable positions changes by at most as much as
        the target moves, so its first pass would fall short by more than `give_up_miss_m`,
        which ends the solve out of reach. (This holds as far as the IK finds the nearest
        reachable position. A shortfall after the later passes is no such bound: there, 2 mm
        of target moved it by 3.5 cm.) Far balls' refused kicks spent most of their planning
        solving contact poses a few millimetres apart, one per run scale and striking point,
        each given up in its first pass."""
        contact = plan.sole_on_kick_curve(plan.contact_fraction)
        if misses is not None and self._beyond_reach(contact, misses):
            return f"kick curve at contact: {OUT_OF_REACH}"
        postures: list[Posture] = []
        problem, _, _ = self._check_poses(plan, [contact], pelvis, joints, on_kick_curve=False,
                                          max_tilts_deg=np.array([self.spec.planning.max_sole_tilt_deg]),
                                          anchor=plan.strike_offset, postures=postures)
        if misses is not None:
            misses.append((contact, postures[0].first_kick_miss_m))
        return None if problem is None else f"kick curve at contact: {problem.removeprefix('point 0 ')}"

    def _beyond_reach(self, sole: np.ndarray, misses: list[tuple[np.ndarray, float]]) -> bool:
        """Whether kicking sole pose `sole` (S) lies out of reach by the first-pass shortfalls
        (m) `misses` of other sole poses (S; see :meth:`_check_contact`)."""
        give_up = self.spec.planning.give_up_miss_m
        return any(np.allclose(sole[:3, :3], checked[:3, :3], rtol=0.0, atol=1e-12)
                   and miss - float(np.linalg.norm(sole[:3, 3] - checked[:3, 3])) > give_up
                   for checked, miss in misses)

    def _check_and_route(self, plan: KickPlan, pelvis: np.ndarray, joints: np.ndarray
                         ) -> str | None:
        """Check the kick curve, then the whole single-support motion in the order it is
        executed: the first raise route that passes, the kick curve again, the first return
        route that passes. None when it is feasible, else what is wrong.

        The first look at the kick curve refuses a curve that cannot be reached at all (each
        posture on its own). In the ordered check each posture's HipYawPitch stays within what
        its motor can reach from the postures before (:func:`hip_yaw_pitch_window`, at the
        times the phases reach the check points), as the executed kick keeps it: checked pose
        by pose, HipYawPitch jumped from 0.2 to 0.6 rad between two check points of a Raise
        (another branch, about as good), which the executed motion could not follow, and the
        foot met the ball turned a few degrees off (bench kick seed 0, #2 toward +45)."""
        ts = np.linspace(0.0, 1.0, self.spec.planning.path_check_points)
        kick_poses = [plan.sole_on_kick_curve(t) for t in ts]
        # The sole must be flat (up to the kick's tilt limit) only near contact, where its face
        # meets the ball; before and after, it may tilt as much as while carried.
        p = self.spec.planning
        near_contact = np.abs(ts - plan.contact_fraction) <= p.flat_sole_window
        tilts = np.where(near_contact, p.max_sole_tilt_deg, p.max_carry_tilt_deg)
        plan.kick_check_ts, plan.kick_pelvises, plan.checked_hip_yaw_pitch = ts, [], {}
        problem, _, _ = self._check_poses(plan, kick_poses, pelvis, joints, on_kick_curve=True,
                                          max_tilts_deg=tilts, keep_pelvises=False)
        if problem is not None:
            return f"kick curve: {problem}"
        times = self._check_times(plan, ts)  # the raise's are redone for each route tried
        start = float(joints[HIP_YAW_PITCH])
        history = [(-1.0, start), (0.0, start)]  # at rest at the Raise's start
        home, first = plan.raise_curve(0.0), plan.sole_on_kick_curve(0.0)[:3, 3]
        # On its way to the curve's start the foot keeps ball_margin_m from the ball if some
        # route can, else foot_clearance_m: the routes are tried with each in turn.
        problem, history, worst = self._route(plan, "raise", home, first, pelvis, joints,
                                              times["raise"], history)
        if problem is not None:
            return f"raise: {problem}"
        times = self._check_times(plan, ts)  # the raise route chosen sets when the Kick starts
        before = len(history)
        problem, _, clearance = self._check_poses(
            plan, kick_poses, pelvis, joints, on_kick_curve=True, max_tilts_deg=tilts,
            yaw_times=times["kick"], yaw_history=history)
        if problem is not None:
            return f"kick curve (from the raise's end): {problem}"
        plan.checked_hip_yaw_pitch["kick"] = np.array([yaw for _, yaw in history[before:]])
        worst = min(worst, clearance)
        last, above_home = plan.sole_on_kick_curve(1.0)[:3, 3], plan.return_curve(1.0)
        problem, _, clearance = self._route(plan, "return", last, above_home, pelvis, joints,
                                            times["return"], history)
        if problem is not None:
            return f"return: {problem}"
        plan.check_margin_m = float(min(worst, clearance))
        return None

    def _check_times(self, plan: KickPlan, ts: np.ndarray) -> dict[str, list[float]]:
        """When (s from the Raise's start) the Raise, Kick and Return phases reach the curve
        parameters `ts`, the Kick at Table 1's timing. The check comes before the Kick phase is
        slowed for the joints' speeds (:meth:`_fit_to_joint_speeds`, 0.25 to 0.29 s for a
        fast forward kick), so the Kick's end and the Return are checked up to tens of ms earlier
        than they run; replayed cycle by cycle, the executed HipYawPitch stayed within 0.02 rad
        of the checked values (measured while the motors' targets stepped at each cycle's start,
        configs/sim.yaml)."""
        ph = self.spec.phases
        kick_start = plan.raise_s + ph.raise_hold_s
        return_start = kick_start + plan.table1.duration_s
        return {
            "raise": [plan.raise_s * inverse_time_law("smoothstep", float(t)) for t in ts],
            "kick": [kick_start + plan.table1.duration_s * plan.kick_timing.fraction_at(float(t))
                     for t in ts],
            "return": [return_start + ph.return_s * inverse_time_law("smoothstep", float(t))
                       for t in ts]}

    def _route(self, plan: KickPlan, name: str, start: np.ndarray, end: np.ndarray,
               pelvis: np.ndarray, joints: np.ndarray, times: list[float],
               history: list[tuple[float, float]]
               ) -> tuple[str | None, list[tuple[float, float]], float]:
        """The first carry route (raise or return) from `start` to `end` that passes, set on the
        plan: (problem or None, HipYawPitch history after it, least clearance). The raise keeps
        ball_margin_m from the ball on some route if it can, else foot_clearance_m."""
        p = self.spec.planning
        forward = name == "raise"
        margins = sorted({p.ball_margin_m, p.foot_clearance_m}, reverse=True) if forward else [None]
        ts = plan.kick_check_ts
        problem = None
        failed: dict[tuple[float, ...], str] = {}  # route points -> what failed it
        for margin in margins:
            for route in self._carry_routes(start, end, plan.ball, plan.kick, plan.support,
                                            forward):
                route_key = tuple(np.round(route.points, 12).ravel())
                known = self._fails_at_any_margin(failed, route_key)
                if known is not None:
                    problem = known
                    continue
                setattr(plan, f"{name}_curve", route)
                if forward:  # the route's length sets the carry's duration
                    plan.raise_s = self.carry_duration(route)
                    times = self._check_times(plan, ts)["raise"]
                poses = [getattr(plan, f"sole_on_{name}_curve")(t) for t in ts]
                weights = ([raise_anchor_weight(t, p.raise_anchor_from) for t in ts]
                           if forward else None)
                after = list(history)
                problem, _, clearance = self._check_poses(
                    plan, poses, pelvis, joints, on_kick_curve=False, ball_margin_m=margin,
                    anchor=plan.strike_offset if forward else None, anchor_weights=weights,
                    miss_m=p.carry_miss_m, yaw_times=times, yaw_history=after)
                if problem is None:
                    plan.checked_hip_yaw_pitch[name] = np.array(
                        [yaw for _, yaw in after[len(history):]])
                    if forward:
                        plan.raise_ball_margin_m = float(margin)
                    return None, after, clearance
                failed[route_key] = problem
        return problem, history, 0.0

    @staticmethod
    def _fails_at_any_margin(failed: dict[tuple[float, ...], str],
                             route_key: tuple[float, ...]) -> str | None:
        """What failed the route `route_key` (its points) at a larger ball margin, if that
        fails it at every margin: a reason other than the ball. The postures do not depend on
        the margin, and at each point the ball is checked last, with a margin that only
        shrinks with `ball_margin_m` (:meth:`_touches_ball`), so the points before passed at
        the smaller margin too. (A route that doubles another is so not solved again.)"""
        problem = failed.get(route_key)
        return None if problem is None or problem.endswith(TOUCHES_BALL) else problem

    def _check_poses(self, plan: KickPlan, poses: list[np.ndarray], pelvis: np.ndarray,
                     joints: np.ndarray, on_kick_curve: bool, ball_margin_m: float | None = None,
                     max_tilts_deg: np.ndarray | None = None, anchor: np.ndarray | None = None,
                     anchor_weights: list[float] | None = None, miss_m: float = 0.0,
                     yaw_times: list[float] | None = None,
                     yaw_history: list[tuple[float, float]] | None = None,
                     keep_pelvises: bool = True, postures: list[Posture] | None = None
                     ) -> tuple[str | None, np.ndarray, float]:
        """(problem or None, the last pelvis, the least clearance) for kicking sole poses: each
        must be reachable with the sole tilted at most its limit (`max_tilts_deg`, one per
        pose; by default the carry limit), clear of the support foot and, with
        `ball_margin_m`, of the ball (:meth:`_touches_ball`). On the kick curve
        the postures' pelvises are kept in the plan and the striking point is the IK's anchor
        (as it is with `anchor`, each pose weighted by `anchor_weights`: see
        :meth:`KickBody.solve`). The kicking foot may fall short of a pose by up to `miss_m`
        (the support foot may not): the clearances are those of the sole it reaches. With
        `yaw_times` (s, one per pose) and `yaw_history` (see :func:`hip_yaw_pitch_window`;
        each posture's (time, HipYawPitch) is appended to it) each posture's HipYawPitch is
        kept within what its motor can reach from the ones before, and at the last value
        where others do no better.
        `keep_pelvises` False: a look at the kick curve that does not set its warm starts.
        Each posture solved is appended to `postures` when it is given."""
        p = self.spec.planning
        target = plan.com_target
        if max_tilts_deg is None:
            max_tilts_deg = np.full(len(poses), p.max_carry_tilt_deg)
        current, worst = pelvis, np.inf
        if on_kick_curve and keep_pelvises:
            plan.kick_pelvises = []
        for k, sole in enumerate(poses):
            max_tilt = math.radians(float(max_tilts_deg[k]))
            window = hold = None
            if yaw_times is not None:
                window = hip_yaw_pitch_window(yaw_history, yaw_times[k], self._yaw_speed,
                                              p.hip_yaw_pitch_max_acceleration_radps2)
                hold = yaw_history[-1][1] if yaw_history else None
            posture = self.body.solve(plan.support, current, sole, joints, target,
                                      p.com_iterations, p.yaw_iterations,
                                      anchor=plan.strike_offset if on_kick_curve else anchor,
                                      give_up_miss_m=p.give_up_miss_m,
                                      anchor_weight=1.0 if anchor_weights is None
                                      else anchor_weights[k], yaw_window=window, yaw_hold=hold)
            current = posture.pelvis
            if postures is not None:
                postures.append(posture)
            if on_kick_curve and keep_pelvises:
                plan.kick_pelvises.append(current)
            if yaw_times is not None:
                yaw_history.append((yaw_times[k], float(posture.legs.hip_yaw_pitch)))
            kick_solution = getattr(posture.legs, plan.kick)
            support_solution = getattr(posture.legs, plan.support)
            if (not support_solution.position_reachable
                    or kick_solution.position_error_m > max(miss_m, POSITION_TOLERANCE_M)):
                return f"point {k} {OUT_OF_REACH}", current, worst
            if kick_solution.tilt_error_rad > max_tilt:
                return (f"point {k} needs the sole tilted by "
                        f"{math.degrees(kick_solution.tilt_error_rad):.1f} deg", current, worst)
            reached = self.body.reached_sole(kick_solution, current)
            clearance = self._feet_clearance(plan, reached)
            worst = min(worst, clearance)
            if clearance < p.foot_clearance_m:
                return f"point {k} brings the feet within {1000 * clearance:.0f} mm", current, worst
            if ball_margin_m is not None and self._touches_ball(plan, reached, poses[0],
                                                                ball_margin_m):
                return f"point {k} {TOUCHES_BALL}", current, worst
        return None, current, worst

    def _touches_ball(self, plan: KickPlan, sole: np.ndarray, home: np.ndarray,
                      margin_m: float) -> bool:
        """Whether the kicking foot (sole box, pose in S) comes near the ball, seen from above,
        while not `ball_clearance_m` above it. Near means within `foot_clearance_m` where the
        foot stands (`home`, a sole pose in S), growing with the foot's way from there up to
        `margin_m`: carried, the foot strays from its path as the robot sways."""
        corners = self.body.soles[plan.kick]
        bottom = np.column_stack([corners, np.zeros(len(corners))])
        lowest = float((bottom @ sole[:3, :3].T)[:, 2].min()) + sole[2, 3]
        p = self.spec.planning
        if lowest > 2 * self.ball_radius + p.ball_clearance_m:
            return False
        away = float(np.linalg.norm(sole[:2, 3] - home[:2, 3]))
        margin = min(margin_m, p.foot_clearance_m + away)
        outline = (sole[:2, :2] @ corners.T).T + sole[:2, 3]
        return -polygon_margin(plan.ball[:2], outline) < self.ball_radius + margin

    def _feet_clearance(self, plan: KickPlan, sole: np.ndarray) -> float:
        """Clearance (m) of the kicking sole (4x4 pose in S) from the support foot's blocks:
        the horizontal distance to each block it is not far enough above."""
        corners = self.body.soles[plan.kick]
        box = np.array([[x, y, z] for x, y in corners for z in (0.0, self.body.sole_thickness)])
        world = (sole[:3, :3] @ box.T).T + sole[:3, 3]
        outline, lowest = convex_hull(world[:, :2]), float(world[:, 2].min())
        support = self.body.soles[plan.support]
        y_lo, y_hi = support[:, 1].min(), support[:, 1].max()
        clearance = np.inf
        for block in self.spec.planning.support_foot_blocks:
            if lowest - block.height >= self.spec.planning.foot_clearance_m:
                continue
            x_lo, x_hi = block.x_range
            rectangle = np.array([[x_lo, y_lo], [x_hi, y_lo], [x_hi, y_hi], [x_lo, y_hi]])
            clearance = min(clearance, polygon_distance(outline, rectangle))
        return clearance


def polygon_distance(a: np.ndarray, b: np.ndarray) -> float:
    """Distance (m) between convex CCW polygons a and b; minus the penetration depth (along the
    best separating axis) when they overlap."""
    depth = np.inf
    for polygon in (a, b):
        edges = np.roll(polygon, -1, axis=0) - polygon
        for edge in edges:
            axis = np.array([-edge[1], edge[0]]) / np.linalg.norm(edge)
            pa, pb = a @ axis, b @ axis
            overlap = min(pa.max(), pb.max()) - max(pa.min(), pb.min())
            if overlap <= 0.0:  # a separating axis: they do not overlap
                return min(min(-polygon_margin(p, b) for p in a),
                           min(-polygon_margin(p, a) for p in b))
            depth = min(depth, overlap)
    return -float(depth)
