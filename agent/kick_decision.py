"""A decision for kick experiments: stand and look at the ball, then kick once; where the kick
cannot be done from here, walk a little first (`behaviors.kick.reposition`) and kick from there."""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from behaviors.ball_approach import pose_from_waypoint, robot_in_kick_frame
from behaviors.base import BehaviorManager
from behaviors.kick.reposition import (Reposition, long_kick_foot, long_kick_spot,
                                       plan_reposition)
from behaviors.walk.footsteps import wrap_angle
from configs.keyframe_schema import SteadySpec
from configs.kick_schema import LongKickSpec, RepositionSpec
from world_model.world_model import WorldModel


@dataclass
class KickDecision:
    """What every kick experiment's decision shares: the kick asked for (direction in the
    robot frame at the first request, deg; distance m; foot), the ball settle before deciding,
    and the heading change since the decision (IMU), which turns the direction as the robot
    walks."""

    direction_deg: float
    distance_m: float | None
    foot: str
    settle_s: float
    max_ball_sigma_m: float  # decide once the ball estimate is this certain
    kick_time_s: float | None = None  # when the kick was decided (agent time)
    # when the kick behavior that was played was last asked for (agent time): after the
    # walks its first request led to, if any
    kick_request_s: float | None = None
    # the foot ("left" or "right") of the kick behavior asked for, once it is known: the omni
    # kick's plan's, the keyframe kick's own (the kick may still be refused or dropped)
    kicked_foot: str | None = None
    finished: bool = False  # the kick is over: done, or given up
    turned_rad: float = 0.0  # the robot's heading change since the decision (IMU)
    _seen_since: float | None = field(default=None, repr=False)
    _heading0: float | None = field(default=None, repr=False)
    _steady_since: float | None = field(default=None, repr=False)
    # each kicker's own steps, from "settle"; "kick" once the kick behavior has been asked for
    _state: str = field(default="settle", repr=False)

    @property
    def kicking(self) -> bool:
        """The kick behavior has been asked for: from here on the kick is played or refused;
        before, the decision may still drop it."""
        return self._state == "kick"

    @property
    def ball_seen_since(self) -> float | None:
        """Agent time (s) since which the ball has been tracked without a break, or None."""
        return self._seen_since

    def _ball_settled(self, world: WorldModel, behaviors: BehaviorManager) -> bool:
        """Stand until the ball has been tracked for `settle_s` with its estimate within
        `max_ball_sigma_m` (and the stand is done); True once it has."""
        if not world.ball.known:
            self._seen_since = None
            behaviors.request("stand")
            return False
        if self._seen_since is None:
            self._seen_since = world.time_s
        settling = (world.time_s - self._seen_since < self.settle_s
                    or world.ball.position_sigma_m > self.max_ball_sigma_m)
        if settling or not behaviors.current.done():
            behaviors.request("stand")
            return False
        return True

    def _steady(self, world: WorldModel, spec: SteadySpec) -> bool:
        """The torso has been steady (IMU tilt and rate about x and y) for `spec.hold_s`."""
        still = (world.orientation.tilt <= math.radians(spec.max_tilt_deg)
                 and math.hypot(world.gyro_radps[0], world.gyro_radps[1]) <= spec.max_rate_radps)
        if not still:
            self._steady_since = None
            return False
        if self._steady_since is None:
            self._steady_since = world.time_s
        return world.time_s - self._steady_since >= spec.hold_s

    def _track_heading(self, world: WorldModel) -> None:
        """The heading change since the first kick request: the torso's yaw in the IMU's
        orientation filter (the gyroscope integrated, a few tenths of a degree of drift over a
        sidestep). The body frame's heading is not used: it follows the support foot, and
        jumps by degrees at each change of support while walking."""
        if self.kick_time_s is None:
            return
        rotation = world.orientation.rotation
        yaw = math.atan2(rotation[1, 0], rotation[0, 0])
        if self._heading0 is None:
            self._heading0 = yaw
        self.turned_rad = wrap_angle(yaw - self._heading0)

    def _direction_now(self) -> float:
        """The kick direction (deg) in the robot frame now: the first request's, less the
        heading change since (the walks turn the robot a little)."""
        return math.degrees(wrap_angle(math.radians(self.direction_deg) - self.turned_rad))


@dataclass
class KickOnce(KickDecision):
    """Stand until the ball has been tracked for `settle_s` and its estimate is within
    `max_ball_sigma_m`, then kick toward `direction_deg` (robot frame) with `distance_m` and
    `foot`; stand again afterwards. With `reposition` (enabled), a kick refused from here is
    followed by a walk that puts the ball at a ball spot of the kicking foot, a new settle, and
    the kick again (at most `reposition.attempts` walks). While walks are left the kick is
    held to at least `reposition.min_run_scale` of its run-up; a kick refused so where no walk
    can help is asked again at once with any run-up (`held_refusal`). Steps: settle, kick,
    walk."""

    reposition: RepositionSpec | None = None
    walks: list[Reposition] = field(default_factory=list)  # the walks done before kicking
    first_refusal: str | None = None  # why the kick was refused before the first walk
    walk_s: float = 0.0  # time spent walking to ball spots (s)
    _walk_started: float = field(default=0.0, repr=False)
    _kick_foot: str | None = field(default=None, repr=False)
    _walk_target: np.ndarray | None = field(default=None, repr=False)  # a turning walk's (ball frame)
    _long_walked: bool = field(default=False, repr=False)  # the last walk went to the far kick's spot
    # the refusal, held to reposition.min_run_scale, after which the kick was asked again
    # with any run-up because no walk could help (None: none; once set, any run-up)
    held_refusal: str | None = None

    def decide(self, world: WorldModel, behaviors: BehaviorManager) -> None:
        self._track_heading(world)
        if self.finished:
            if behaviors.current_name == "kick" and behaviors.current.done():
                behaviors.request("stand")
            return
        if self._state == "kick":
            self._after_kick(world, behaviors)
        elif self._state == "walk":
            self._walking(world, behaviors)
        else:
            self._settle(world, behaviors)

    def _settle(self, world: WorldModel, behaviors: BehaviorManager) -> None:
        if not self._ball_settled(world, behaviors):
            return
        if self.walks and not self._steady(world, self.reposition.steady):
            return  # after a walk the body sways for a while: kick from a still stance
        long_walk = self._long_kick_walk(world)
        if long_walk is not None:
            if self.kick_time_s is None:  # the kick was decided: its walk counts in its time
                self.kick_time_s = world.time_s
            self._long_walked = True
            self._start_walk(*long_walk, world, behaviors)
            return
        arguments = {"direction_deg": self._direction_now(), "foot": self._kick_foot or self.foot}
        if self.distance_m is not None:
            arguments["distance_m"] = self.distance_m
        min_run_scale = self._min_run_scale()
        if min_run_scale is not None:
            arguments["min_run_scale"] = min_run_scale
        behaviors.request("kick", **arguments)
        if self.kick_time_s is None:
            self.kick_time_s = world.time_s
        self.kick_request_s = world.time_s
        self._state = "kick"

    def _after_kick(self, world: WorldModel, behaviors: BehaviorManager) -> None:
        if behaviors.current_name != "kick":
            return  # the request is taken at the next cycle
        kick = behaviors.current
        if kick.log.plan is not None:  # planned: its foot is the one that kicks
            self.kicked_foot = kick.log.plan.kick
        if not kick.done():
            return
        refused = kick.log.refused
        walk, tolerance = None, None
        if refused is not None and self.reposition is not None and self.reposition.enabled \
                and len(self.walks) < self.reposition.attempts and world.ball.known \
                and world.ball.speed <= self.reposition.max_ball_speed_mps:
            # after the far kick's walk its foot may kick outward, which the direction's
            # spots do not take (min_inward_deg): walk it to the nearest one it may
            outward_ok = (-self.reposition.long_kick.within_deg
                          if self._long_walked and self.reposition.long_kick is not None else None)
            walk = plan_reposition(self.reposition, world.ball.position, self._direction_now(),
                                   self._kick_foot or self.foot, min_inward_deg=outward_ok)
            if walk is None and self.walks and not self._long_walked \
                    and self.reposition.retry_tolerance_m is not None:
                # the last walk left the ball within its tolerance of a spot whose feasible
                # area is narrower than that: walk again, closer (not after the far kick's
                # walk: its spot is another, and from the flat kick's it went 2.3 m, not 2.8,
                # configs/kick.yaml long_kick)
                tolerance = self.reposition.retry_tolerance_m
                walk = plan_reposition(self.reposition, world.ball.position,
                                       self._direction_now(), self._kick_foot or self.foot,
                                       tolerance_m=tolerance)
        if walk is None and refused is not None and kick.log.refused_held_run_up:
            # refused with the run-up held to a minimum, and no walk can help: kick from here
            # with whatever run-up fits
            self.held_refusal = refused
            self._state = "settle"
            return
        if walk is None:
            self.finished = True
            behaviors.request("stand")
            return
        if self.first_refusal is None:
            self.first_refusal = refused
        self._long_walked = False  # this walk goes to the direction's spot: no spot correction
        self._start_walk(walk, tolerance, world, behaviors)

    def _min_run_scale(self) -> float | None:
        """The shortest run-up (share of Table 1's) the next kick request may plan: the
        reposition's `min_run_scale` while walks are left and a walk could help, after that
        None (any). A run-up cut to a quarter or a third strayed by 8.6 % (rms) about its
        cell's median, the whole one by 3.6 % (configs/kick.yaml reposition)."""
        spec = self.reposition
        if (spec is None or not spec.enabled or spec.min_run_scale is None
                or self.held_refusal is not None or len(self.walks) >= spec.attempts):
            return None
        return spec.min_run_scale

    def _long_kick_walk(self, world: WorldModel) -> tuple[Reposition, float | None] | None:
        """Before the first request of a kick farther than the flat-sole kick reaches, a walk that
        puts the ball at the far kick's spot (`long_kick.ball_spot`, where the swung sole was
        optimised; else the direction's) and the position tolerance of that walk
        (`spot_tolerance_m`; None: the reposition walk's own).
        Asked more than `within_deg` to a side, the walk also turns round the ball until the
        kick goes `turn_to_deg` to a side (when the spec gives it): across the body the kick
        cannot swing its sole and goes about 1 m. A kick asked farther than
        `spot_tolerance_beyond_m` walks within `spot_tolerance_m` of the spot, and after its
        walk a ball farther than that from the spot is walked to again (`_spot_correction`)."""
        long = self.reposition.long_kick if self.reposition is not None else None
        if (long is None or not self.reposition.enabled or self.distance_m is None
                or self.distance_m <= long.beyond_m or not world.ball.known
                or world.ball.speed > self.reposition.max_ball_speed_mps):
            return None
        tolerance = (long.spot_tolerance_m if self.distance_m > long.spot_tolerance_beyond_m
                     else None)
        if self.walks:
            return None if tolerance is None else self._spot_correction(world, long)
        direction = self._direction_now()
        if abs(direction) <= long.within_deg:
            asked = self._kick_foot or self.foot
            foot = long_kick_foot(self.reposition, direction, asked)
            walk = plan_reposition(self.reposition, world.ball.position, direction, foot,
                                   spot_right=long.ball_spot, tolerance_m=tolerance,
                                   min_inward_deg=-long.within_deg)
            if walk is None and foot != asked:
                if self._near_spot(world, direction, foot, tolerance):
                    self._kick_foot = foot  # at that foot's spot already: kick with it
                    return None
                # that foot's spot is out of the walk's range: the nearer one, kicked inward
                walk = plan_reposition(self.reposition, world.ball.position, direction, asked,
                                       spot_right=long.ball_spot, tolerance_m=tolerance)
            return None if walk is None else (walk, tolerance)
        if long.turn_to_deg is None:
            return None
        walk = plan_reposition(self.reposition, world.ball.position, direction,
                               self._kick_foot or self.foot, max_direction_deg=long.turn_to_deg,
                               spot_right=long.ball_spot)
        return None if walk is None else (walk, tolerance)

    def _near_spot(self, world: WorldModel, direction_deg: float, foot: str,
                   tolerance_m: float | None) -> bool:
        """The ball lies within `tolerance_m` (None: the reposition walk's) of `foot`'s far
        kick spot."""
        spot = long_kick_spot(self.reposition, direction_deg, foot)
        offset = np.asarray(world.ball.position[:2], float) - spot
        tolerance = self.reposition.position_tolerance_m if tolerance_m is None else tolerance_m
        return float(np.hypot(*offset)) <= (tolerance or 0.0)

    def _spot_correction(self, world: WorldModel, long: LongKickSpec
                         ) -> tuple[Reposition, float] | None:
        """A second walk, keeping the heading the robot has now, when the far kick's walk left
        the ball farther than `long.spot_tolerance_m` from its spot (the walk stops within
        it, but its last steps move the robot on by 1 to 4 cm). Within the tolerance the
        kick's Lean shifts the hips toward the ball along the foot, by up to 3 cm forward and
        1 cm back (`long_kick.lean_to_spot`): a ball 1 to 2 cm behind the spot is kicked
        with part of its offset left (configs/kick.yaml)."""
        tolerance = long.spot_tolerance_m
        if (tolerance is None or not self._long_walked or self._kick_foot is None
                or len(self.walks) >= self.reposition.attempts):
            return None
        spot = long_kick_spot(self.reposition, self._direction_now(), self._kick_foot)
        offset = np.asarray(world.ball.position[:2], float) - spot
        if not tolerance < float(np.hypot(*offset)) <= self.reposition.max_walk_m:
            return None
        walk = Reposition(self._kick_foot, spot, np.append(offset, 0.0),
                          heading_rad=self.turned_rad)
        return walk, tolerance

    def _start_walk(self, walk: Reposition, tolerance_m: float | None, world: WorldModel,
                    behaviors: BehaviorManager) -> None:
        """Walk so that the ball lies at the walk's spot, within `tolerance_m` (None: the
        reposition walk's own position tolerance)."""
        self.walks.append(walk)
        self._kick_foot = walk.foot
        settings = dict(self.reposition.walk_to_pose)
        if tolerance_m is not None:
            settings["position_tolerance_m"] = tolerance_m
        # The walk is steered by the ball estimate (vision), not by odometry, which drifts
        # by centimetres over a sidestep: the target is the ball at the spot, in a frame on the
        # ball with the first request's heading (`_pose_from_ball`); the robot keeps that
        # heading, or the walk's own `heading_rad`, or turns by `turn_rad`.
        x, y, theta = walk.pose_from_ball(self.turned_rad)
        if walk.turn_rad == 0.0:
            behaviors.request("walk_to_pose", x=x, y=y, theta=theta,
                              pose_estimate=self._pose_from_ball, settings=settings)
        else:  # a turn goes round the ball, through the orbit's waypoints
            self._walk_target = np.array([x, y, theta])
            behaviors.request("walk_to_pose", x=0.0, y=0.0, theta=0.0,
                              pose_estimate=self._pose_from_orbit_waypoint, settings=settings)
        self._walk_started = world.time_s
        self._state = "walk"

    def _pose_from_ball(self, world: WorldModel) -> tuple[float, float, float]:
        """The robot's pose (x, y m, theta rad) in a frame at the ball, with the heading of the
        first kick request, from the ball estimate (robot frame) and the heading change."""
        x, y, theta = robot_in_kick_frame(world.ball.position, self.turned_rad)
        return float(x), float(y), float(theta)

    def _pose_from_orbit_waypoint(self, world: WorldModel) -> tuple[float, float, float]:
        """The robot's pose in the frame of the current waypoint around the ball toward the
        turning walk's target (`behaviors.ball_approach.waypoint`); walk_to_pose walks to
        that frame's origin."""
        robot = robot_in_kick_frame(world.ball.position, self.turned_rad)
        return pose_from_waypoint(self.reposition.orbit, robot, self._walk_target)

    def _walking(self, world: WorldModel, behaviors: BehaviorManager) -> None:
        if behaviors.current_name == "walk_to_pose" and behaviors.current.done():
            self.walk_s += world.time_s - self._walk_started
            self._seen_since = None
            self._state = "settle"
            behaviors.request("stand")


def reposition_summary(decision: KickOnce) -> dict:
    """JSON-ready account of the walks before the kick."""
    return {"walks": len(decision.walks),
            "walk_m": round(sum(w.distance_m for w in decision.walks), 4),
            "walk_s": round(decision.walk_s, 3),
            "first_refusal": decision.first_refusal,
            "held_refusal": decision.held_refusal,
            "walk_foot": decision.walks[-1].foot if decision.walks else None}

