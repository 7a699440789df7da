"""The referee: game clock and halves, play modes, set plays, goals and score, who may beam when.

Play modes carry the RoboCup 3D Simulation League's names (BeforeKickOff, KickOff_Left, PlayOn,
KickIn_Right, corner_kick_left, goal_kick_right, Goal_Left, GameOver, ...) plus ``HalfTime``
between the halves. The referee is pure logic on ground truth: each cycle the simulator gives it
the ball's position, who touched the ball during the cycle and where the players stand; it
answers with the play mode, where the ball must be held (``ball_hold``), which opponents stand
where they may not (``intrusions``) and the events of the cycle.

Two ways to build one:

* ``Referee(field, ball_radius, duration_s)``: **free play**, for experiments (kick trials,
  benchmarks): BeforeKickOff turns into PlayOn at once, one period of ``duration_s``, goals are
  counted (the ball goes back to the centre spot and play goes on), no set plays.
* ``Referee.for_match(field, ball_radius, rules)``: the league's rules from a
  :class:`~configs.schema.RefereeSpec` (``configs/match.yaml``'s ``referee:`` section), with
  ``halves``, ``half_duration_s`` and ``first_kick_off`` overridable.

The match's flow with rules::

    BeforeKickOff --kick_off_delay_s--> KickOff_X --touch by X / timeout--> PlayOn
    PlayOn --ball in a goal--> Goal_S --goal_pause_s--> KickOff_(conceding side)
    PlayOn --over a touch line--> KickIn_(side that did not touch it last)
    PlayOn --over a goal line--> goal_kick_(defenders) or corner_kick_(attackers), by last touch
    set play --touch by its team / timeout--> PlayOn
    end of a half --> HalfTime --half_time_pause_s--> KickOff_(the side that did not kick off
    the previous half);  end of the last half --> GameOver

The game clock stands still in BeforeKickOff, HalfTime and GameOver and runs in every other
mode, as in the 3D league's server; the second half's clock continues from the first's end.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Iterable, Sequence

import numpy as np

from configs.schema import FieldSpec, RefereeSpec

BEFORE_KICK_OFF = "BeforeKickOff"
PLAY_ON = "PlayOn"
HALF_TIME = "HalfTime"
GAME_OVER = "GameOver"
KICK_OFF = {"left": "KickOff_Left", "right": "KickOff_Right"}
KICK_IN = {"left": "KickIn_Left", "right": "KickIn_Right"}
CORNER_KICK = {"left": "corner_kick_left", "right": "corner_kick_right"}
GOAL_KICK = {"left": "goal_kick_left", "right": "goal_kick_right"}
GOAL = {"left": "Goal_Left", "right": "Goal_Right"}  # Goal_Left: the left side scored
BEAM_ALLOWED = {BEFORE_KICK_OFF, HALF_TIME, GOAL["left"], GOAL["right"]}

# Set plays by their event kind: the mode names per side and the timeout's key in RefereeSpec.
SET_PLAYS = {"kick_off": (KICK_OFF, "kick_off_s"), "kick_in": (KICK_IN, "kick_in_s"),
             "corner": (CORNER_KICK, "corner_kick_s"), "goal_kick": (GOAL_KICK, "goal_kick_s")}
EVENT_KINDS = ("kick_off", "goal", "kick_in", "goal_kick", "corner", "half_time", "game_over")
_EPS = 1e-9


def other(side: str) -> str:
    return "right" if side == "left" else "left"


@dataclass(frozen=True)
class RefereeEvent:
    """Something the referee decided. ``side`` is the team concerned: the scorer of a goal, the
    team given a kick-off or set play; None for half time and game over."""

    time_s: float  # game time
    kind: str  # one of EVENT_KINDS
    side: str | None
    team: str | None  # the team's name on that side, when the simulator told the referee
    score_left: int
    score_right: int
    half: int
    play_mode: str  # the mode the event started
    ball_xy: tuple[float, float] | None = None  # where the ball was placed, if it was

    @property
    def score(self) -> dict[str, int]:
        return {"left": self.score_left, "right": self.score_right}

    @property
    def scoring_side(self) -> str | None:  # the former GoalEvent's name
        return self.side if self.kind == "goal" else None

    def as_dict(self) -> dict:
        return {"time_s": round(self.time_s, 3), "kind": self.kind, "side": self.side,
                "team": self.team, "score": self.score, "half": self.half,
                "play_mode": self.play_mode,
                "ball_xy_m": None if self.ball_xy is None else [round(v, 3) for v in self.ball_xy]}

    def text(self) -> str:
        who = self.team or self.side
        score = f"{self.score_left}-{self.score_right}"
        where = "" if self.ball_xy is None else f" at ({self.ball_xy[0]:.2f}, {self.ball_xy[1]:.2f})"
        if self.kind == "goal":
            return f"GOAL for {who} ({self.side}): {score}"
        if self.kind == "half_time":
            return f"half time: {score}"
        if self.kind == "game_over":
            return f"game over: {score}"
        return f"{self.kind.replace('_', ' ')} {who} ({self.play_mode}){where}"


@dataclass(frozen=True)
class PlayerState:
    """What the referee sees of one player: its side, number and ground position (torso, m)."""

    side: str
    number: int
    xy: tuple[float, float]


@dataclass(frozen=True)
class Intrusion:
    """A player standing where the current set play forbids; ``target_xy`` is the nearest place
    where it would be allowed (the simulator may move it there)."""

    side: str
    number: int
    xy: tuple[float, float]
    target_xy: tuple[float, float]
    reason: str  # "free_kick_distance", "centre_circle" or "own_half"


class Referee:
    """Judges one game. Call :meth:`update` once per agent cycle, after the physics."""

    def __init__(self, field: FieldSpec, ball_radius: float, duration_s: float,
                 rules: RefereeSpec | None = None, *, halves: int = 1,
                 first_kick_off: str = "left") -> None:
        if halves < 1 or duration_s <= 0:
            raise ValueError("a game needs at least one half and a positive duration")
        if first_kick_off not in ("left", "right"):
            raise ValueError(f"first_kick_off: 'left' or 'right', got {first_kick_off!r}")
        self.field, self.ball_radius, self.rules = field, ball_radius, rules
        self.duration_s, self.halves = float(duration_s), int(halves)
        self.half_duration_s = self.duration_s / self.halves
        self.first_kick_off = first_kick_off
        self.team_names: dict[str, str] = {}
        self.play_mode = BEFORE_KICK_OFF
        self.game_time_s = 0.0
        self.mode_time_s = 0.0  # simulated time since the play mode began
        self.half = 1
        self.score = {"left": 0, "right": 0}
        self.events: list[RefereeEvent] = []
        self.last_touch: tuple[str, int] | None = None  # (side, number), ground truth
        self.set_play: tuple[str, str] | None = None  # (kind, side) while one is being taken
        # (x, y) where the ball must stay, or None: with rules, at the centre spot until kick-off
        self.ball_hold: np.ndarray | None = None if rules is None else np.zeros(2)
        self.intrusions: list[Intrusion] = []
        self._previous_ball: np.ndarray | None = None
        self._read = 0

    @classmethod
    def for_match(cls, field: FieldSpec, ball_radius: float, rules: RefereeSpec, *,
                  halves: int | None = None, half_duration_s: float | None = None,
                  first_kick_off: str | None = None) -> "Referee":
        """A referee with the league's rules; `halves`, `half_duration_s` and `first_kick_off`
        default to `rules`' (the match runner's --halves / --half-duration override them)."""
        halves = rules.halves if halves is None else halves
        half_s = rules.half_duration_s if half_duration_s is None else half_duration_s
        return cls(field, ball_radius, halves * half_s, rules, halves=halves,
                   first_kick_off=first_kick_off or rules.first_kick_off)

    # --- what the runner and the agents read ------------------------------------------------

    @property
    def free_play(self) -> bool:
        return self.rules is None

    @property
    def goals(self) -> list[RefereeEvent]:
        return [e for e in self.events if e.kind == "goal"]

    @property
    def finished(self) -> bool:
        return self.play_mode == GAME_OVER

    def new_events(self) -> list[RefereeEvent]:
        """The events recorded since the previous call (all of them at the first call)."""
        fresh = self.events[self._read:]
        self._read = len(self.events)
        return fresh

    def beam_allowed(self) -> bool:
        return self.play_mode in BEAM_ALLOWED

    def kick_off_side(self, half: int | None = None) -> str:
        """The side kicking off at the start of `half` (1-based): the sides alternate."""
        half = self.half if half is None else half
        return self.first_kick_off if half % 2 == 1 else other(self.first_kick_off)

    # --- judging ----------------------------------------------------------------------------

    def update(self, cycle_s: float, ball_position: np.ndarray,
               touches: Iterable[tuple[str, int]] = (),
               players: Sequence[PlayerState] = ()) -> list[RefereeEvent]:
        """Advance the clock by one cycle and judge it; returns the events it raised.

        `touches`: the players (side, number) that touched the ball during the cycle, in the order
        they did (the last is the last touch). `players`: where everyone stands, for the
        exclusion zones of set plays (only needed with rules)."""
        if self.play_mode == GAME_OVER:
            return []
        ball = np.asarray(ball_position, dtype=float)
        touches = list(touches)
        if touches:
            self.last_touch = (touches[-1][0], int(touches[-1][1]))
        before = len(self.events)
        self.mode_time_s += cycle_s
        if self._clock_runs():
            self.game_time_s += cycle_s
        self.intrusions = []
        end_of_half = self.half * self.half_duration_s
        if self._clock_runs() and self.game_time_s >= end_of_half - _EPS:
            self.game_time_s = end_of_half
            self._end_half()
        elif self.free_play:
            self._judge_free_play(ball)
        else:
            self._judge(ball, {side for side, _ in touches}, players)
        self._previous_ball = ball.copy()
        return self.events[before:]

    def _clock_runs(self) -> bool:
        return self.play_mode not in (BEFORE_KICK_OFF, HALF_TIME, GAME_OVER)

    def _judge_free_play(self, ball: np.ndarray) -> None:
        self.ball_hold = None
        if self.play_mode == BEFORE_KICK_OFF:
            self._set_mode(PLAY_ON)
        side = self.goal_side(ball)
        if side is not None:
            self._score(other(side))
            self.ball_hold = np.zeros(2)  # back to the centre spot for this cycle; play goes on
            self._record("goal", other(side), self.play_mode, self.ball_hold)

    def _judge(self, ball: np.ndarray, touched_by: set[str], players: Sequence[PlayerState]) -> None:
        rules, mode = self.rules, self.play_mode
        if mode == BEFORE_KICK_OFF:
            if self.mode_time_s >= rules.kick_off_delay_s - _EPS:
                self._kick_off(self.kick_off_side())
        elif mode == HALF_TIME:
            if self.mode_time_s >= rules.half_time_pause_s - _EPS:
                self.half += 1
                self._kick_off(self.kick_off_side())
        elif mode in (GOAL["left"], GOAL["right"]):
            if self.mode_time_s >= rules.goal_pause_s - _EPS:
                scorer = "left" if mode == GOAL["left"] else "right"
                self._kick_off(other(scorer))
        elif self.set_play is not None:
            kind, side = self.set_play
            timeout = getattr(rules.set_play_timeout_s, SET_PLAYS[kind][1])
            if side in touched_by or self.mode_time_s >= timeout - _EPS:
                self.set_play, self.ball_hold = None, None
                self._set_mode(PLAY_ON)
            else:
                self.intrusions = self.find_intrusions(players)
        elif mode == PLAY_ON:
            self._judge_ball(ball)

    def _judge_ball(self, ball: np.ndarray) -> None:
        """In PlayOn: a goal, or the ball out over a touch line or a goal line."""
        half_length, half_width = self.field.length / 2, self.field.width / 2
        r = self.ball_radius
        side = self.goal_side(ball)
        if side is not None:
            scorer = other(side)
            self._score(scorer)
            self.ball_hold = np.zeros(2)
            self._set_mode(GOAL[scorer])
            self._record("goal", scorer, self.play_mode, self.ball_hold)
            return
        last = self.last_touch[0] if self.last_touch is not None else None
        if abs(ball[0]) >= half_length + r:  # over a goal line, not in the goal
            defending = "left" if ball[0] < 0 else "right"
            sx = -1.0 if defending == "left" else 1.0
            if last == defending:  # the defenders put it out: a corner for the attackers
                sy = 1.0 if self._exit_point(ball, axis=0)[1] >= 0 else -1.0
                inset = self.rules.corner_inset_m
                spot = (sx * (half_length - inset), sy * (half_width - inset))
                self._start_set_play("corner", other(defending), spot)
            else:
                spot = (sx * (half_length - self.rules.goal_kick_distance_m), 0.0)
                self._start_set_play("goal_kick", defending, spot)
        elif abs(ball[1]) >= half_width + r:  # over a touch line
            exit_x = float(np.clip(self._exit_point(ball, axis=1)[0], -half_length, half_length))
            sy = 1.0 if ball[1] > 0 else -1.0
            spot = (exit_x, sy * (half_width - self.rules.kick_in_inset_m))
            # Nobody touched it yet (a test's rolled ball): the kick-in goes to the side whose half
            # it left from.
            last = last or ("right" if exit_x < 0 else "left")
            self._start_set_play("kick_in", other(last), spot)

    def _exit_point(self, ball: np.ndarray, axis: int) -> np.ndarray:
        """Where the ball's path of the last cycle crossed the outer line across `axis`
        (0: a goal line, 1: a touch line); the ball itself if it was not seen inside before."""
        line = (self.field.length if axis == 0 else self.field.width) / 2
        prev = self._previous_ball
        if prev is None or abs(prev[axis]) > line or abs(ball[axis] - prev[axis]) < _EPS:
            return ball[:2].copy()
        sign = 1.0 if ball[axis] > 0 else -1.0
        s = float(np.clip((sign * line - prev[axis]) / (ball[axis] - prev[axis]), 0.0, 1.0))
        return (prev + s * (ball - prev))[:2]

    def goal_side(self, ball_position: np.ndarray) -> str | None:
        """'left' or 'right' if the ball is wholly inside that goal, else None."""
        half = self.field.length / 2
        x, y, z = ball_position
        inside_mouth = abs(y) < self.field.goal.width / 2 and z < self.field.goal.height
        if not inside_mouth or abs(x) < half + self.ball_radius:
            return None
        return "left" if x < 0 else "right"

    # --- set plays and their exclusion zones ------------------------------------------------

    def find_intrusions(self, players: Sequence[PlayerState]) -> list[Intrusion]:
        """Players standing where the current set play forbids, with where they should be.

        Kick-off: both teams in their own half; the kicking-off team may also be inside the
        centre circle, the other team must stay outside it. Kick-in, corner, goal kick: the
        opponents of the team taking it at least `free_kick_exclusion_radius_m` from the ball."""
        if self.set_play is None or self.ball_hold is None:
            return []
        kind, side = self.set_play
        rules, found = self.rules, []
        clearance = rules.intruder_clearance_m
        for p in players:
            xy = np.asarray(p.xy, dtype=float)
            if kind == "kick_off":
                target, reason = self._kick_off_target(p.side, p.side == side, xy, clearance)
            elif p.side != side and np.linalg.norm(xy - self.ball_hold) < \
                    rules.free_kick_exclusion_radius_m:
                target = self._push_out(xy, self.ball_hold,
                                        rules.free_kick_exclusion_radius_m + clearance,
                                        toward=self._own_goal(p.side))
                reason = "free_kick_distance"
            else:
                continue
            if target is not None:
                limit = np.array([self.field.length / 2 + self.field.border,
                                  self.field.width / 2 + self.field.border])
                target = np.clip(target, -limit, limit)
                found.append(Intrusion(p.side, p.number, (float(xy[0]), float(xy[1])),
                                       (float(target[0]), float(target[1])), reason))
        return found

    def _kick_off_target(self, side: str, kicking: bool, xy: np.ndarray, clearance: float):
        radius = self.field.centre_circle_radius
        own = -1.0 if side == "left" else 1.0  # the sign of x in this side's own half
        in_circle = float(np.linalg.norm(xy)) < radius
        target, reason = xy.copy(), None
        if own * xy[0] < 0 and not (kicking and in_circle):  # in the opponents' half
            target[0], reason = own * clearance, "own_half"
        if not kicking and float(np.linalg.norm(target)) < radius:
            target = self._push_out(target, np.zeros(2), radius + clearance,
                                    toward=self._own_goal(side))
            reason = "centre_circle"
        return (target, reason) if reason is not None else (None, None)

    def _own_goal(self, side: str) -> np.ndarray:
        return np.array([(-1.0 if side == "left" else 1.0) * self.field.length / 2, 0.0])

    @staticmethod
    def _push_out(xy: np.ndarray, centre: np.ndarray, radius: float,
                  toward: np.ndarray) -> np.ndarray:
        """The point at `radius` from `centre` straight out through `xy` (toward `toward`
        when `xy` is on the centre)."""
        away = xy - centre
        if float(np.linalg.norm(away)) < 1e-6:
            away = toward - centre
        return centre + radius * away / float(np.linalg.norm(away))

    # --- transitions ------------------------------------------------------------------------

    def _set_mode(self, mode: str) -> None:
        self.play_mode, self.mode_time_s = mode, 0.0

    def _score(self, side: str) -> None:
        self.score[side] += 1

    def _kick_off(self, side: str) -> None:
        self._start_set_play("kick_off", side, (0.0, 0.0))

    def _start_set_play(self, kind: str, side: str, spot) -> None:
        self.set_play = (kind, side)
        self.ball_hold = np.array(spot, dtype=float)
        self._set_mode(SET_PLAYS[kind][0][side])
        self._record(kind, side, self.play_mode, self.ball_hold)

    def _end_half(self) -> None:
        self.set_play, self.intrusions = None, []
        if self.half >= self.halves:
            self.ball_hold = None
            self._set_mode(GAME_OVER)
            self._record("game_over", None, GAME_OVER, None)
        else:
            self.ball_hold = np.zeros(2)
            self.last_touch = None
            self._set_mode(HALF_TIME)
            self._record("half_time", None, HALF_TIME, self.ball_hold)

    def _record(self, kind: str, side: str | None, mode: str, ball_xy) -> None:
        xy = None if ball_xy is None else (float(ball_xy[0]), float(ball_xy[1]))
        self.events.append(RefereeEvent(
            self.game_time_s, kind, side, self.team_names.get(side) if side else None,
            self.score["left"], self.score["right"], self.half, mode, xy))
