"""The match decision: play modes, roles, positioning and the active player's ball play.

Every cycle, from the world model only (`agent.situation`): in the referee's beam modes the
player beams to its formation place and stands; in the opponents' set plays it keeps away from
the ball; otherwise the team's roles are worked out (`agent.roles`: the player soonest at the
ball is active, number 1 keeps goal, the others support) and

* the active player walks to the ball (steered by its vision estimate; near it, to where the
  kick it plans can be played from: `agent.approach`), chooses a pass, a shot
  or carrying the ball forward (`agent.ball_play`, the reason logged), and kicks: with the
  omnidirectional kick toward the target from wherever it stands (`agent.kick_decision`), or,
  in a keyframe team, after walking around the ball to the keyframe kick's alignment
  (`agent.keyframe_kick_decision`); a pass not kicked yet is dropped when an opponent comes
  within `blocked_m` of its line (one at the ball, within `contest_m` of it, only when it
  stands in the ball's way);
* the goalkeeper and the supporters walk to their places (field pose from the localisation);
  while a teammate says it is passing, the supporters stand where they are (the pass is
  aimed there).

Team talk every `say_every_s`: pose, ball and intention. Wrapped in `FallGuard` by the match,
so a fallen player gets up first.
"""
from __future__ import annotations

import math
from dataclasses import asdict, dataclass, field

import numpy as np

from agent.approach import aimed_approach_pose, aimed_end_in_robot_frame, facing_ball_pose
from agent.ball_play import Option, choose, kick_direction_deg, line_clear, straight_carry_option
from agent.keyframe_kick_decision import KeyframeKickOnce
from agent.kick_decision import KickOnce
from agent.roles import (ACTIVE, GOALKEEPER, active_player, goalkeeper_target, mate_is_passing,
                         role_of, supporter_index, supporter_target)
from agent.situation import Situation, situation_from
from behaviors.base import BehaviorManager
from behaviors.walk.footsteps import relative, wrap_angle
from configs.keyframe_schema import KeyframeKickSpec
from configs.kick_schema import RepositionSpec
from configs.soccer_schema import SoccerSpec
from world_model.world_model import WorldModel

GAME_OVER = "GameOver"
BEAM_MODES = ("BeforeKickOff", "Goal_Left", "Goal_Right", "HalfTime")
KICKERS = ("omni", "keyframe")


def set_play_owner(play_mode: str, side: str) -> str | None:
    """'own' or 'opponent' for a set play (the mode's name ends with the side it is for, as
    in the league: KickOff_Left, corner_kick_right, ...), None in open play."""
    if play_mode in BEAM_MODES or play_mode in ("PlayOn", GAME_OVER):
        return None
    suffix = play_mode.rsplit("_", 1)[-1].lower()
    if suffix not in ("left", "right"):
        return None
    return "own" if suffix == side else "opponent"


@dataclass
class KickRecord:
    """One kick the active player decided on, for the match's events and the pass drill."""

    time_s: float
    kind: str
    target: tuple[float, float]  # field frame (m)
    receiver: int | None
    distance_m: float
    direction_deg: float  # robot frame at the decision
    reason: str
    finished_s: float | None = None
    kicked: bool | None = None
    dropped: str | None = None  # why the decision dropped it before the kick, if it did
    # when the kick behavior that was played was asked for (agent time): after the walks
    # that its first request led to, if any
    requested_s: float | None = None
    foot: str | None = None  # the foot ("left" or "right") that kicked, when it was played

    def as_dict(self) -> dict:
        return asdict(self)


@dataclass
class SoccerDecision:
    spec: SoccerSpec
    number: int
    formation_pose: tuple[float, float, float]  # field frame: where it beams
    kicker: str = "omni"
    reposition: RepositionSpec | None = None  # the omnidirectional kick's walks
    keyframe: KeyframeKickSpec | None = None  # the keyframe kick's alignment
    placed: bool = False  # set up at formation_pose by the experiment (as after a beam)
    kicks: list[KickRecord] = field(default_factory=list)
    role: str = "supporter"
    intention: str = "none"
    _active: int | None = field(default=None, repr=False)
    _state: str = field(default="play", repr=False)  # play | kick
    _sub: object | None = field(default=None, repr=False)
    _sub_started: float = field(default=0.0, repr=False)
    _field_target: np.ndarray = field(default_factory=lambda: np.zeros(3), repr=False)
    _has_target: bool = field(default=False, repr=False)
    _aim: Option | None = field(default=None, repr=False)  # the kick the approach is aimed for
    _beam: tuple | None = field(default=None, repr=False)
    _beamed_in: str | None = field(default=None, repr=False)
    _say: str | None = field(default=None, repr=False)
    _last_say_s: float = field(default=-math.inf, repr=False)
    _situation: Situation | None = field(default=None, repr=False)
    _refusals: list = field(default_factory=list, repr=False)  # (time s, ball xy, direction deg)

    def __post_init__(self) -> None:
        if self.kicker not in KICKERS:
            raise ValueError(f"kicker must be one of {KICKERS}, got {self.kicker!r}")

    # --- the Decision protocol ------------------------------------------------------------

    def outgoing(self) -> tuple[str | None, tuple | None]:
        say, beam = self._say, self._beam
        self._say = self._beam = None
        return say, beam

    def decide(self, world: WorldModel, behaviors: BehaviorManager) -> None:
        if self.placed:  # the pose is known as after a beam (drills without set plays)
            self.placed = False
            world.notify_beam(*self.formation_pose)
        s = situation_from(world, self.number)
        self._situation = s
        self._talk(world)
        if s.play_mode == GAME_OVER:
            self._reset(behaviors)
            return
        if s.play_mode in BEAM_MODES:
            self._beam_to_formation(world, behaviors, s.play_mode)
            return
        self._beamed_in = None
        if self._state == "kick":  # committed: finish the kick whatever the roles say
            self._kicking(world, behaviors)
            return
        self._active = active_player(s, self.spec.roles, self._active)
        owner = set_play_owner(s.play_mode, s.side)
        self.role = role_of(s, self.spec.roles, self._active)
        if owner == "opponent" or (owner == "own" and self.role != ACTIVE):
            self._keep_away(s, behaviors)
        elif self.role == ACTIVE:
            self._play_ball(world, behaviors, s)
        elif self.role == GOALKEEPER:
            self.intention = "goalkeeper"
            self._walk_to(goalkeeper_target(s, self.spec.support), behaviors)
        elif self.spec.support.hold_while_mate_passes and mate_is_passing(s):
            self.intention = "receive"
            behaviors.request("stand")
        else:
            self.intention = "support"
            index = supporter_index(s, self.spec.roles, self._active)
            self._walk_to(supporter_target(s, self.spec.support, index), behaviors)

    # --- modes ----------------------------------------------------------------------------

    def _reset(self, behaviors: BehaviorManager) -> None:
        self._state, self._sub, self.intention = "play", None, "none"
        self._has_target = False
        behaviors.request("stand")

    def _beam_to_formation(self, world: WorldModel, behaviors: BehaviorManager, mode: str) -> None:
        if self._beamed_in != mode:
            self._beamed_in = mode
            self._beam = tuple(float(v) for v in self.formation_pose)
            world.notify_beam(*self._beam)
        self._reset(behaviors)

    def _keep_away(self, s: Situation, behaviors: BehaviorManager) -> None:
        """The other team's set play (or ours, taken by the active player): stand off."""
        self.intention = "wait"
        if s.ball is None:
            behaviors.request("stand")
            return
        keep = self.spec.set_play_keep_away_m
        if self.role == GOALKEEPER:
            target = goalkeeper_target(s, self.spec.support)
        else:
            target = supporter_target(s, self.spec.support, supporter_index(s, self.spec.roles, None))
        offset = target[:2] - s.ball
        if np.linalg.norm(offset) < keep:
            away = offset / max(float(np.linalg.norm(offset)), 1e-9)
            target = np.array([*(s.ball + keep * away), target[2]])
        self._walk_to(target, behaviors)

    def _talk(self, world: WorldModel) -> None:
        if world.time_s - self._last_say_s >= self.spec.say_every_s:
            self._last_say_s = world.time_s
            self._say = world.team_message(self.intention)

    # --- positioning ------------------------------------------------------------------------

    def _walk_to(self, target: np.ndarray, behaviors: BehaviorManager) -> None:
        """Walk to a field pose; the target may move without restarting the walk, and is
        updated only once it has moved `retarget_m` or turned `retarget_deg`."""
        target = np.asarray(target, float)
        moved = float(np.hypot(*(target[:2] - self._field_target[:2])))
        turned = abs(math.degrees(wrap_angle(target[2] - self._field_target[2])))
        if not self._has_target or moved > self.spec.retarget_m or turned > self.spec.retarget_deg:
            self._field_target, self._has_target = target, True
        behaviors.request("walk_to_pose", x=0.0, y=0.0, theta=0.0,
                          pose_estimate=self._pose_from_field_target,
                          obstacles=self._other_robots)

    def _other_robots(self, world: WorldModel) -> list[np.ndarray]:
        """Teammates and opponents as this player sees them, in its robot frame (m): the walk
        keeps clear of them (behaviors/walk_to_pose.py)."""
        s = self._situation
        if s is None:
            return []
        points = [mate.xy for mate in s.mates.values()] + list(s.opponents)
        return [np.asarray(relative(world.pose, [p[0], p[1], 0.0])[:2]) for p in points]

    def _pose_from_field_target(self, world: WorldModel) -> tuple[float, float, float]:
        x, y, theta = relative(self._field_target, world.pose)
        return float(x), float(y), float(theta)

    # --- ball play ----------------------------------------------------------------------------

    def _ball_robot(self, world: WorldModel, s: Situation) -> np.ndarray | None:
        """The ball in the robot frame: own estimate, else the field estimate (heard)."""
        if world.ball.known:
            return np.asarray(world.ball.position[:2], float)
        if s.ball is None:
            return None
        x, y, _ = relative(s.pose, [s.ball[0], s.ball[1], 0.0])
        return np.array([x, y])

    def _play_ball(self, world: WorldModel, behaviors: BehaviorManager, s: Situation) -> None:
        ball = self._ball_robot(world, s)
        if ball is None:
            self.intention = "search"
            behaviors.request("stand")
            return
        distance = float(np.hypot(*ball))
        self._aim = self._approach_aim(s, distance)
        arrived = (getattr(behaviors, "current_name", None) == "walk_to_pose"
                   and behaviors.current.arrived)
        if self._ready(ball, distance, s, arrived) and world.ball.known and s.ball is not None:
            self._start_kick(world, behaviors, s)
            return
        self.intention = "go_to_ball"
        behaviors.request("walk_to_pose", x=0.0, y=0.0, theta=0.0,
                          pose_estimate=self._pose_from_ball_target,
                          settings=dict(self.spec.approach.walk_to_pose),
                          obstacles=self._other_robots)

    def _ready(self, ball: np.ndarray, distance_m: float, s: Situation,
               arrived: bool = False) -> bool:
        """Whether the walk to the ball is over (ball: robot frame, m): for the keyframe kicker
        within its handover distance (its kick walks round the ball itself); with a planned
        kick at the aimed approach's end pose, or once the walk has `arrived` (it then stands
        until the error exceeds its hysteresis, beyond ready_within_*) with the ball in the
        ready window; else with the ball in the ready window."""
        a = self.spec.approach
        if self.kicker == "keyframe":
            return distance_m <= a.keyframe_handover_m
        near_x, far_x, half_y = a.ready_window_m
        in_window = near_x <= ball[0] <= far_x and abs(ball[1]) <= half_y
        if self._aim is None:
            return in_window
        end = aimed_end_in_robot_frame(ball, *self._aimed_end_inputs(ball, s))
        at_end = (float(np.hypot(*end[:2])) <= a.aim.ready_within_m
                  and abs(math.degrees(end[2])) <= a.aim.ready_within_deg)
        return at_end or (arrived and in_window)

    def _approach_aim(self, s: Situation, distance_m: float) -> Option | None:
        """The option the player would choose now, once within `approach.aim.within_m` of the
        ball, if of a kind in `aim.kinds`; else None (and without `aim` in the config, or with
        it not enabled)."""
        aim = self.spec.approach.aim
        if aim is None or not aim.enabled or distance_m > aim.within_m or s.ball is None:
            return None
        option, _ = choose(s, self.spec.ball_play)
        return option if option.kind in aim.kinds else None

    def _aimed_end_inputs(self, ball: np.ndarray, s: Situation) -> tuple[float, list, float]:
        """(kick direction rad, robot frame; the ball spots at the end; the heading tolerance
        rad) of the planned kick: a far kick (beyond `long_kick.beyond_m`, omni kicker) ends
        with the ball at its spot ahead of either foot and the heading along the kick (the
        far kick keeps its heading within `long_kick.within_deg`, else turns round the ball
        itself), so that its own walk to that spot (3 to 8 s) is at most a correction of a
        few centimetres; any other with the ball `stop_distance_m` straight ahead within
        `aim.tolerance_deg`. The keyframe kicker's walk ends so too until its handover."""
        a = self.spec.approach
        target = relative(s.pose, [self._aim.target[0], self._aim.target[1], 0.0])
        direction = math.atan2(target[1] - ball[1], target[0] - ball[0])
        long = self.reposition.long_kick if self.reposition is not None else None
        if (self.kicker == "omni" and long is not None and long.ball_spot is not None
                and self._aim.distance_m > long.beyond_m):
            x, y = long.ball_spot
            return direction, [(x, y), (x, -y)], 0.0
        return direction, [(a.stop_distance_m, 0.0)], math.radians(a.aim.tolerance_deg)

    def _pose_from_ball_target(self, world: WorldModel) -> tuple[float, float, float]:
        """The robot's pose in the frame of the walk's target by the ball (from the ball
        estimate, robot frame): `stop_distance_m` short of it facing it, or, with a planned
        kick (`_approach_aim`), turned round it toward the kick (`agent.approach`)."""
        s = self._situation
        ball = self._ball_robot(world, s) if s is not None else None
        if ball is None:
            return 0.0, 0.0, 0.0
        a = self.spec.approach
        if self._aim is None:
            return facing_ball_pose(ball, a.stop_distance_m)
        return aimed_approach_pose(ball, *self._aimed_end_inputs(ball, s), a.aim.orbit)

    def _start_kick(self, world: WorldModel, behaviors: BehaviorManager, s: Situation) -> None:
        option, options = choose(s, self.spec.ball_play)
        direction = kick_direction_deg(s, option.target)
        refused = self._recent_refusals(world, s)
        if refused:
            option, options = self._other_than(refused, options, s)
            if option is None:  # every option was just refused from here: wait
                behaviors.request("stand")
                return
            direction = kick_direction_deg(s, option.target)
        reason = " > ".join(o.describe() for o in options)
        self.kicks.append(KickRecord(world.time_s, option.kind, tuple(float(v) for v in option.target),
                                     option.receiver, option.distance_m, round(direction, 1), reason))
        k = self.spec.kick
        if self.kicker == "omni":
            self._sub = KickOnce(direction, option.distance_m, "auto", k.settle_s,
                                 k.max_ball_sigma_m, reposition=self.reposition)
        else:
            self._sub = KeyframeKickOnce(direction, None, "auto", k.settle_s, k.max_ball_sigma_m,
                                         spec=self.keyframe)
        self._sub_started = world.time_s
        self._state = "kick"
        self.intention = "pass" if option.kind == "pass" else "kick"
        self._kicking(world, behaviors)

    def _kicking(self, world: WorldModel, behaviors: BehaviorManager) -> None:
        if self._pass_blocked():
            self._end_kick(world, False, "an opponent came into the line")
            behaviors.request("stand")
            return
        self._sub.decide(world, behaviors)
        over = self._sub.finished and behaviors.current.done()
        if over:
            self._end_kick(world, self._sub_kicked(behaviors))
        elif world.time_s - self._sub_started > self.spec.kick.give_up_s:
            self._end_kick(world, False, f"not done within {self.spec.kick.give_up_s:g} s")

    def fell(self, world: WorldModel, behaviors: BehaviorManager) -> None:
        """Called by FallGuard when this player falls: a kick in progress is over (a walk
        toward its ball spot would never finish, and the ball will have moved by the time the
        player is up); played if the kick behavior had been asked for and not refused. Before
        this, a shot stood 30 s with the player up and the ball 1.4 m away (default match,
        seed 0, tree 729f1fd: none of its 6 shots kicked)."""
        if self._state != "kick":
            return
        # the kick behavior takes a request at the next cycle: until then its log is the last kick's
        started = self._sub.kicking and behaviors.current_name in ("kick", "keyframe_kick")
        played = bool(started and self._sub_kicked(behaviors))
        self._end_kick(world, played, None if played else "the player fell")
        self.intention = "none"

    def _end_kick(self, world: WorldModel, kicked: bool, dropped: str | None = None) -> None:
        """Close the kick in progress: its record (when, whether it was played, why it was
        dropped) and back to play."""
        record = self.kicks[-1]
        record.finished_s, record.kicked = world.time_s, kicked
        record.requested_s = self._sub.kick_request_s if self._sub is not None else None
        record.foot = self._sub.kicked_foot if self._sub is not None and kicked else None
        if dropped is not None:
            record.dropped = dropped
        s = self._situation
        if kicked:
            self._refusals.clear()
        elif dropped is None and s is not None and s.ball is not None:  # refused
            self._refusals.append((world.time_s, s.ball.copy(), record.direction_deg))
        self._state, self._sub = "play", None

    def _recent_refusals(self, world: WorldModel, s: Situation) -> list[float]:
        """The directions (deg, robot frame) of the kicks refused within `refusal_memory_s`
        with the ball still within `refusal_ball_moved_m` of where it lay."""
        k = self.spec.kick
        self._refusals = [r for r in self._refusals if s.ball is not None
                          and world.time_s - r[0] <= k.refusal_memory_s
                          and float(np.hypot(*(s.ball - r[1]))) <= k.refusal_ball_moved_m]
        return [direction for _, _, direction in self._refusals]

    def _other_than(self, refused: list[float], options: list, s: Situation):
        """(the best option, all) among those more than `refusal_same_deg` from every refused
        direction, a carry straight ahead among them (unless it goes back toward the own
        goal); (None, []) when none is left."""
        k, b = self.spec.kick, self.spec.ball_play
        note = "straight ahead: " + ", ".join(f"{d:.0f}" for d in refused) + " deg just refused"
        carry = straight_carry_option(s, b, note)
        candidates = options + ([carry] if carry is not None else [])

        def fresh(option) -> bool:
            direction = kick_direction_deg(s, option.target)
            return all(abs(wrap_angle(math.radians(direction - d))) > math.radians(k.refusal_same_deg)
                       for d in refused)

        left = sorted((o for o in candidates if fresh(o)), key=lambda o: -o.utility)
        return (left[0], left) if left else (None, [])

    def _pass_blocked(self) -> bool:
        """A pass not kicked yet whose line from the ball to its target an opponent has come
        within `blocked_m` of (as this player sees them now); an opponent within `contest_m`
        of the ball contests it (a carry instead would go into it) and counts only within
        `contest_clearance_m` of the line, in the ball's way."""
        record, s = self.kicks[-1], self._situation
        if record.kind != "pass" or self._sub.kicking or s is None or s.ball is None:
            return False
        b = self.spec.ball_play
        return not line_clear(s, s.ball, record.target, b.blocked_m, near_m=b.contest_m,
                              near_clearance_m=b.contest_clearance_m)

    def _sub_kicked(self, behaviors: BehaviorManager) -> bool:
        """Whether the kick was played (not refused, not given up)."""
        if isinstance(self._sub, KeyframeKickOnce):
            return self._sub.given_up is None
        return behaviors.behaviors["kick"].log.refused is None



@dataclass
class StandAndTalk:
    """A teammate that only stands (facing where it was placed) and tells the team where it
    is: the receiver of the pass drill."""

    pose: tuple[float, float, float]
    say_every_s: float
    _placed: bool = field(default=False, repr=False)
    _last_say_s: float = field(default=-math.inf, repr=False)
    _say: str | None = field(default=None, repr=False)

    def decide(self, world: WorldModel, behaviors: BehaviorManager) -> None:
        if not self._placed:
            self._placed = True
            world.notify_beam(*self.pose)
        if world.time_s - self._last_say_s >= self.say_every_s:
            self._last_say_s = world.time_s
            self._say = world.team_message("receive")
        behaviors.request("stand")

    def outgoing(self) -> tuple[str | None, tuple | None]:
        say, self._say = self._say, None
        return say, None
