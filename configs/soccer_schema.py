"""Schema of configs/soccer.yaml: the match decision layer (agent/roles.py, agent/ball_play.py,
agent/soccer_decision.py). SI units unless a key says otherwise (`*_deg`)."""
from __future__ import annotations

from typing import Literal

from pydantic import Field, model_validator

from configs.keyframe_schema import OrbitSpec
from configs.schema import Strict


class RolesSpec(Strict):
    goalkeeper_number: int = Field(ge=1)
    walk_speed_mps: float = Field(gt=0, description="time to the ball: distance at this speed ...")
    turn_speed_radps: float = Field(gt=0, description="... plus the turn toward it at this rate")
    fallen_penalty_s: float = Field(ge=0, description="... plus this for a fallen player")
    active_hysteresis_s: float = Field(ge=0, description="the active player keeps the ball "
                                       "unless another reaches it this much sooner")
    keeper_clears_within_m: float = Field(gt=0, description="the goalkeeper plays the ball "
                                          "nearer than this to its goal")


class SupportSpec(Strict):
    """Supporters take places relative to the ball (attacking direction +x, y mirrored for
    the second supporter) and keep clear of the ball and of teammates."""

    offsets_m: list[tuple[float, float]] = Field(min_length=1)
    field_margin_m: float = Field(ge=0, description="targets kept this far inside the lines")
    keep_from_ball_m: float = Field(gt=0)
    keep_from_mate_m: float = Field(gt=0)
    open_shift_m: float = Field(ge=0, description="sideways shift away from an opponent that "
                                "blocks the pass from the ball")
    goalkeeper_line_m: float = Field(gt=0, description="the keeper stands this far in front of "
                                     "its goal line ...")
    goalkeeper_follow: float = Field(ge=0, le=1, description="... at this fraction of the "
                                     "ball's y, within the goal's width")
    hold_while_mate_passes: bool = Field(description="supporters stand where they are while a "
                                         "teammate says it is passing")


class BallPlaySpec(Strict):
    """The active player's choice: a pass, a shot or carrying the ball forward, by utility."""

    shot_range_m: float = Field(gt=0, description="balls farther than this from the goal's "
                                "middle (m) have no shot option; at most max_kick_distance_m")
    shot_utility: float = Field(description="a shot from point blank at an open goal ...")
    shot_distance_weight: float = Field(ge=0, description="... minus this per m from the ball "
                                        "to the goal's middle ...")
    shot_closed_weight: float = Field(ge=0, description="... minus this times the share of the "
                                      "goal mouth's sampled points an opponent closes")
    shot_power_margin: float = Field(ge=1.0, description="shots are kicked this factor farther "
                                     "than the goal line's target point (at most "
                                     "max_kick_distance_m)")
    shot_samples: int = Field(ge=2, description="points across the goal mouth tried as targets")
    shot_post_margin_m: float = Field(ge=0)
    pass_min_m: float = Field(gt=0)
    pass_max_m: float = Field(gt=0)
    pass_utility: float = Field(description="a pass's base utility ...")
    pass_progress_weight: float = Field(ge=0, description="... plus this per m the receiver is "
                                        "nearer the opponent goal than the ball ...")
    pass_distance_weight: float = Field(ge=0, description="... minus this per m of pass")
    open_m: float = Field(gt=0, description="a line (pass, shot) is open when no opponent is "
                          "nearer than this to it")
    blocked_m: float = Field(gt=0, description="a pass decided but not yet kicked is dropped "
                             "when an opponent comes this near its line (below open_m: the "
                             "estimates' jitter does not drop it)")
    contest_m: float = Field(ge=0, description="... except that an opponent this near the ball "
                             "contests it (dropping the pass leaves a carry into it): it drops "
                             "the pass only within contest_clearance_m of the line")
    contest_clearance_m: float = Field(ge=0, description="an opponent at the ball this near the "
                                       "line is in the ball's way (the ball's radius and a foot)")
    dribble_utility: float
    dribble_distance_m: float = Field(gt=0)
    kick_power_margin: float = Field(gt=0, description="passes are kicked this factor farther "
                                     "than the receiver (the ball should reach, not stop short)")
    max_kick_distance_m: float = Field(gt=0)

    @model_validator(mode="after")
    def _shots_reach_the_goal(self) -> "BallPlaySpec":
        if self.shot_range_m > self.max_kick_distance_m:
            raise ValueError(f"shot_range_m ({self.shot_range_m} m) must be at most "
                             f"max_kick_distance_m ({self.max_kick_distance_m} m): a shot from "
                             "farther stops short of the goal")
        return self

    @model_validator(mode="after")
    def _blocked_inside_open(self) -> "BallPlaySpec":
        if self.blocked_m >= self.open_m:
            raise ValueError(f"blocked_m ({self.blocked_m}) must be below open_m ({self.open_m}): "
                             "a pass just decided as open would be dropped at once")
        return self


class AimedApproachSpec(Strict):
    """The last part of the walk to the ball, with the kick in mind (agent/approach.py)."""

    enabled: bool = Field(description="false: every walk to the ball faces it")
    within_m: float = Field(gt=0, description="nearer the ball than this, the player plans its "
                            "kick every cycle and walks to where it can play it")
    tolerance_deg: float = Field(ge=0, le=90, description="the walk ends with the kick's "
                                 "direction at most this far off the heading")
    kinds: list[Literal["pass", "shot", "dribble"]] = Field(
        min_length=1, description="the kinds of kick (agent/ball_play.py) aimed for; for the "
        "others the walk faces the ball")
    ready_within_m: float = Field(gt=0, description="the walk is over with the robot this "
                                  "near its end pose ... (or once the walk has arrived with "
                                  "the ball in ready_window_m)")
    ready_within_deg: float = Field(gt=0, description="... and its heading this near")
    orbit: OrbitSpec


class ApproachSpec(Strict):
    """Walking to the ball before a kick: the ball ends this far ahead, between the feet;
    with `aim`, the heading turned toward the kick's direction, else facing the ball."""

    stop_distance_m: float = Field(gt=0)
    ready_window_m: tuple[float, float, float] = Field(description="kick once the ball is at x "
                                                       "in [a, b] ahead, |y| <= c (robot frame)")
    keyframe_handover_m: float = Field(gt=0, description="the keyframe kicker walks around the "
                                       "ball from this distance on")
    walk_to_pose: dict[str, float] = Field(default_factory=dict)
    aim: AimedApproachSpec | None = None


class KickSettleSpec(Strict):
    settle_s: float = Field(ge=0)
    max_ball_sigma_m: float = Field(gt=0)
    give_up_s: float = Field(gt=0, description="a kick not done within this is abandoned")
    refusal_memory_s: float = Field(ge=0, description="a kick refused this recently, the ball "
                                    "still there, is not decided again: the best other option "
                                    "is (a carry straight ahead among them)")
    refusal_ball_moved_m: float = Field(gt=0, description="... unless the ball has moved this "
                                        "far since")
    refusal_same_deg: float = Field(ge=0, description="a kick this near a refused direction "
                                    "counts as the same kick")


class SoccerSpec(Strict):
    roles: RolesSpec
    support: SupportSpec
    ball_play: BallPlaySpec
    approach: ApproachSpec
    kick: KickSettleSpec
    say_every_s: float = Field(gt=0, description="team talk period")
    retarget_m: float = Field(ge=0, description="a place to walk to is updated only when it "
                              "moved this far ...")
    retarget_deg: float = Field(ge=0, description="... or turned this much")
    set_play_keep_away_m: float = Field(gt=0, description="in the opponents' set plays")
