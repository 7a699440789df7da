"""Schema of configs/kick.yaml: the omnidirectional kick's parameters (the paper's Table 1),
its phases, its stability loop and its power calibration."""
from __future__ import annotations

from typing import Annotated, Literal

from pydantic import Field, model_validator

from configs.keyframe_schema import OrbitSpec, SteadySpec
from configs.schema import Strict


class Table1(Strict):
    """The paper's Table 1. Lengths and heights in metres, the duration in seconds."""

    a: float = Field(gt=0, description="distance from the ball to the curve start")
    b: float = Field(ge=0, description="distance from the ball to the curve end")
    hP0: float = Field(ge=0)
    hP1: float = Field(ge=0)
    hP2: float = Field(ge=0)
    hP3: float = Field(ge=0)
    duration_s: float = Field(gt=0, description="of the Kick phase")
    foot_orientation_deg: float | Literal["auto"] = Field(
        description="angle from the foot's forward axis to the ball-to-target vector: 0 strikes "
                    "with the front, +-90 with a side, 180 with the heel; auto chooses")
    strike_shift_m: float = Field(
        default=0.0, description="not in the paper: how far the striking point is from the centre "
                                 "of its face, toward the toes on a side face, toward the inner "
                                 "side (the big toe) on the front face")
    sole_swing_deg: float = Field(
        default=0.0, ge=0.0, le=60.0,
        description="not in the paper: how much the sole turns over the kick curve about the "
                    "horizontal axis square to the kick (deg), flat at contact, the striking "
                    "face's top leading before it: the ankle then turns less than the hip and "
                    "knee, and the foot can be faster within the joints' speed limits")
    aim_offset_deg: float = Field(
        default=0.0, ge=-15.0, le=15.0,
        description="not in the paper: a calibration; the kick is aimed this much (deg) less "
                    "far toward the support foot than asked, because the ball goes that much "
                    "farther than the face points (measured, `bench kick`)")


class Table1Override(Strict):
    """Table 1 for one kick direction. The direction is measured from the kicking foot's
    forward axis toward the support foot (deg: +90 for the right foot kicking to the left), so
    that one table serves both feet. Values left out are those of `table1` (the 0 deg kick)."""

    inward_deg: float = Field(ge=-180, le=180)
    a: float | None = Field(default=None, gt=0)
    b: float | None = Field(default=None, ge=0)
    hP0: float | None = Field(default=None, ge=0)
    hP1: float | None = Field(default=None, ge=0)
    hP2: float | None = Field(default=None, ge=0)
    hP3: float | None = Field(default=None, ge=0)
    duration_s: float | None = Field(default=None, gt=0)
    strike_shift_m: float | None = None
    sole_swing_deg: float | None = Field(default=None, ge=0.0, le=60.0)
    aim_offset_deg: float | None = Field(default=None, ge=-15.0, le=15.0)


class Phases(Strict):
    lean_s: float = Field(gt=0)
    raise_s: float = Field(gt=0, description="the Raise's carry to the curve start, at least")
    carry_speed_mps: float = Field(gt=0, description=(
        "the carry's mean speed along its route, at most: a longer route takes longer than "
        "raise_s"))
    raise_hold_s: float = Field(ge=0, description="the foot held at the curve start after Raise")
    return_s: float = Field(gt=0)
    unraise_s: float = Field(gt=0)
    unraise_foot_share: float = Field(gt=0, lt=1, description="of UnRaise spent putting the foot "
                                      "down before the CoM moves back between the feet")
    touchdown_load_n: float = Field(gt=0, description=(
        "a kicking foot's sole load (N) that ends its way down in UnRaise early: the CoM then "
        "moves back between the feet at once"))
    raise_turn: tuple[float, float] = Field(description=(
        "fractions of the Raise's carry (time) between which the foot turns to its kicking yaw"))
    return_turn: tuple[float, float] = Field(description=(
        "fractions of the Return (time) between which the foot turns back"))
    lift_height_m: float = Field(gt=0, description="of the sole while the foot is carried")
    pelvis_height_m: float = Field(gt=0, description="above the support sole in single support")
    command_lead_s: float = Field(ge=0, description="targets sent this far ahead in single support")

    @model_validator(mode="after")
    def _turn_windows(self) -> "Phases":
        for name in ("raise_turn", "return_turn"):
            start, end = getattr(self, name)
            if not 0.0 <= start < end <= 1.0:
                raise ValueError(f"{name} must be two phase fractions 0 <= start < end <= 1, "
                                 f"got [{start}, {end}]")
        return self


class StabilitySpec(Strict):
    required_margin_m: float = Field(ge=0)
    release_margin_m: float = Field(ge=0)

    arm_step_deg: float = Field(gt=0)
    arm_max_deg: float = Field(gt=0)
    tilt_step_deg: float = Field(gt=0)
    tilt_max_deg: float = Field(ge=0)
    release_fraction: float = Field(ge=0, le=1)
    ankle_gain: float = Field(ge=0, description="support ankle turn per torso tilt (rad/rad)")
    ankle_damping_s: float = Field(ge=0, description="... per torso tilt rate (rad per rad/s)")

    @model_validator(mode="after")
    def _release_above_required(self) -> "StabilitySpec":
        if self.release_margin_m < self.required_margin_m:
            raise ValueError("release_margin_m must not be below required_margin_m")
        return self


class PlanningSpec(Strict):
    hip_yaw_pitch_max_acceleration_radps2: float = Field(gt=0, description=(
        "how fast an executed kick may change HipYawPitch's speed (rad/s^2)"))
    candidate_orientations_deg: list[float] = Field(min_length=1)
    ik_twist_weight: float = Field(gt=0, description=(
        "how much the leg IK weighs a twist of the kicking sole about its normal against a "
        "tilt of the normal, where the limits allow neither to be exact"))
    side_face_min_deg: float = Field(ge=0, le=180, description=(
        "the inner side (the face toward the support foot) strikes only kicks at least this far "
        "(deg) from the kicking foot's forward axis"))
    run_scales: list[Annotated[float, Field(gt=0, le=1)]] = Field(min_length=1)
    min_kick_duration_s: float = Field(gt=0)
    min_follow_through_m: float = Field(ge=0, description=(
        "b is not shortened below this, where it is shortened at all"))
    other_strike_shifts_m: list[float] = Field(
        default_factory=list, description="striking points tried after Table 1's strike_shift_m")
    path_check_points: int = Field(ge=2)
    joint_speed_fraction: float = Field(gt=0, le=1, description="share of each joint's speed "
                                        "limit the Kick phase may ask for")
    joint_speed_window_s: float = Field(gt=0, description="joint speeds are averaged over this "
                                        "(a servo catches up a one-step jump)")
    joint_speed_step_s: float = Field(gt=0, description="time step of the joint speed check")
    max_kick_lengthening: float = Field(ge=1, description="a kick curve any part of which must "
                                        "run more than this many times slower than asked is refused")
    max_sole_tilt_deg: float = Field(ge=0, description="accepted sole tilt on the kick curve "
                                     "near contact")
    flat_sole_window: float = Field(ge=0, le=1, description="curve parameter either side of "
                                    "contact where max_sole_tilt_deg holds")
    max_carry_tilt_deg: float = Field(ge=0, description="accepted sole tilt while carried")
    support_foot_blocks: list["FootBlock"] = Field(
        min_length=1, description="the support foot's volume the kicking foot must keep out of")
    ball_clearance_m: float = Field(ge=0, description="over the ball when carried past it")
    ball_margin_m: float = Field(ge=0, description="beside the ball, seen from above, while "
                                                   "carried to the kick curve's start")
    carry_miss_m: float = Field(ge=0, description="how far the carried foot may fall short of "
                                "its raise or return route (m)")
    raise_anchor_from: float = Field(ge=0, lt=1, description="raise curve parameter from which "
                                     "the striking point is eased in as the IK's anchor")
    max_reach_m: float = Field(gt=0, description="balls farther from the support sole are refused")
    foot_clearance_m: float = Field(ge=0, description="between the feet, seen from above")
    replan_threshold_m: float = Field(gt=0, description="ball displacement that triggers it")
    contact_prediction_tolerance_m: float = Field(gt=0, description=(
        "a rolling ball planned for where it would be at a contact time other than the plan's "
        "own is planned for again when the two predictions differ by more than this"))
    max_ball_speed_mps: float = Field(gt=0, description="faster balls are not kicked")
    rest_speed_mps: float = Field(ge=0, description="slower balls are taken to be at rest")
    com_offset_m: tuple[float, float] = Field(description="CoM target from the support sole centre (m), y to the left for the left foot, mirrored for the right")
    com_iterations: int = Field(ge=1)
    yaw_iterations: int = Field(ge=1)
    give_up_miss_m: float = Field(gt=0, description="a checked pose missed by more (m) after any solver pass is out of reach")

    @model_validator(mode="after")
    def _carry_miss_below_give_up(self) -> "PlanningSpec":
        # a pose missed by more than give_up_miss_m is solved no further: its pelvis and CoM
        # would be unconverged, so a carried foot's allowed miss must stay below it
        if self.carry_miss_m >= self.give_up_miss_m:
            raise ValueError(f"carry_miss_m ({self.carry_miss_m}) must be less than "
                             f"give_up_miss_m ({self.give_up_miss_m})")
        return self


class FootBlock(Strict):
    """A slab of the support foot: its x extent in the sole frame and its height (m)."""

    x_range: tuple[float, float]
    height: float = Field(gt=0)


# Table 1 values a power entry may set for the forward kick besides duration_s, a and b.
POWER_SET_KEYS = ("hP0", "hP1", "hP2", "hP3", "strike_shift_m", "sole_swing_deg",
                  "aim_offset_deg")


class PowerPoint(Strict):
    distance_m: float = Field(gt=0)
    duration_s: float = Field(gt=0)
    a: float = Field(gt=0)
    b: float = Field(ge=0)
    # Optional: Table 1 values this power sets for the forward kick (None: table1's); their
    # change fades out toward the first table1_by_direction entry (behaviors/kick/power.py).
    hP0: float | None = Field(default=None, ge=0)
    hP1: float | None = Field(default=None, ge=0)
    hP2: float | None = Field(default=None, ge=0)
    hP3: float | None = Field(default=None, ge=0)
    strike_shift_m: float | None = None
    sole_swing_deg: float | None = Field(default=None, ge=0.0, le=60.0)
    aim_offset_deg: float | None = Field(default=None, ge=-15.0, le=15.0)

    @property
    def flat(self) -> bool:
        """An entry of the flat-sole calibration: it sets no Table 1 value but the power's (a
        key of POWER_SET_KEYS given, even at 0, makes it not one)."""
        return all(getattr(self, key) is None for key in POWER_SET_KEYS)


class PowerMeasuredWith(Strict):
    """The Table 1 values a power calibration was measured with (the Kick phase's duration,
    s; the run-up a and the follow-through b, m): a direction's Table 1 is scaled by each
    point's values over these."""

    duration_s: float = Field(gt=0)
    a: float = Field(gt=0)
    b: float = Field(ge=0)


class PowerAcross(Strict):
    """The flat-sole power calibration that kicks across the body take (behaviors/kick/power.py):
    its points, none setting a Table 1 value but the power's, and the Table 1 they were
    measured with."""

    measured_with: PowerMeasuredWith
    points: list[PowerPoint] = Field(min_length=2)

    @model_validator(mode="after")
    def _flat_and_sorted(self) -> "PowerAcross":
        distances = [p.distance_m for p in self.points]
        if distances != sorted(distances):
            raise ValueError("points: expected increasing distance_m")
        for index, point in enumerate(self.points):
            if not point.flat:
                keys = [key for key in POWER_SET_KEYS if getattr(point, key) is not None]
                raise ValueError(f"points[{index}]: sets {', '.join(keys)}; expected only "
                                 f"distance_m, duration_s, a and b (a flat-sole calibration)")
        return self


class BallSpot(Strict):
    """Where the ball should lie for a kick `inward_deg` from the right foot's forward axis
    toward the support foot (robot frame, m; mirrored in y for the left foot)."""

    inward_deg: float = Field(ge=-180, le=180)
    x: float
    y: float


class LeanToSpotSpec(Strict):
    """How far the far kick's Lean may shift the CoM target along the support sole's x axis
    toward a ball found ahead of or behind `LongKickSpec.ball_spot` (m)."""

    ahead_max_m: float = Field(ge=0, le=0.05, description="shift forward, for a ball ahead of "
                               "the spot, at most this (m)")
    behind_max_m: float = Field(ge=0, le=0.05, description="shift back, for a ball behind the "
                                "spot, at most this (m)")


class LongKickSpec(Strict):
    """A kick asked farther than `beyond_m` first walks so that the ball lies at `ball_spot`;
    within `within_deg` of straight ahead the walk keeps the heading, farther to a side it also
    turns round the ball until the kick goes `turn_to_deg` to a side (without `turn_to_deg`
    such a kick is taken from where the robot stands). Kicks asked beyond
    `spot_tolerance_beyond_m` walk to within `spot_tolerance_m` of the spot, twice if need be."""

    beyond_m: float = Field(gt=0, description="the flat-sole kick's farthest (m)")
    within_deg: float = Field(ge=0, le=90, description="up to this far to a side the far kick "
                              "walks without turning")
    ball_spot: tuple[float, float] | None = Field(default=None, description=(
        "where the far kick wants the ball (robot frame, m, right foot; mirrored for the "
        "left), default the direction's reposition spot"))
    turn_to_deg: float | None = Field(default=None, ge=0, le=90, description=(
        "a far kick asked more than within_deg to a side first turns around the ball until "
        "it goes this far to a side (None: no turn; it is kicked as asked, flat-soled)"))
    spot_tolerance_m: float | None = Field(default=None, gt=0, description=(
        "the far kick's distance falls off within centimetres of its spot: its walk (turning "
        "or not) stops within this of it, and a ball found farther from it after the walk is "
        "walked to again while reposition.attempts last (None: the reposition walk's "
        "tolerance, no second walk)"))
    spot_tolerance_beyond_m: float = Field(default=0.0, ge=0, description=(
        "spot_tolerance_m holds for kicks asked farther than this (m); nearer far kicks walk "
        "with the reposition walk's tolerance and once"))
    inward_within_deg: float | None = Field(default=None, ge=0, description=(
        "a far kick within within_deg of straight ahead is kicked by the foot for which it "
        "goes outward (away from the support foot), or straight, unless it is within this "
        "of straight ahead, where either foot may (None: either foot always)"))
    lean_to_spot: LeanToSpotSpec | None = Field(default=None, description=(
        "the far kick's Lean shifts the CoM (and the hips with it) toward a ball left off "
        "ball_spot, so that the leg meets it as at the spot (None: no shift)"))

    @model_validator(mode="after")
    def _angles_within_the_straight_range(self) -> "LongKickSpec":
        why = {"turn_to_deg": "the turn must end where no turn is needed",
               "inward_within_deg": "either foot may kick only where no turn is needed"}
        for name, reason in why.items():
            value = getattr(self, name)
            if value is not None and value > self.within_deg:
                raise ValueError(f"{name} ({value}) must be at most within_deg "
                                 f"({self.within_deg}): {reason}")
        return self


class RepositionSpec(Strict):
    """Not in the paper: a short walk before a kick that cannot be done from here."""

    enabled: bool
    ball_spots: list[BallSpot] = Field(min_length=1, description="by increasing inward_deg")
    min_inward_deg: float = Field(ge=-180, le=180, description="a foot is walked to only for "
                                  "kicks at least this far toward its support foot")
    max_walk_m: float = Field(gt=0, description="farther walks are refused")
    max_turn_walk_m: float = Field(gt=0, description="... and farther walks that also turn the "
                                   "robot round the ball")
    max_direction_deg: float = Field(gt=0, le=180, description="kicks farther to a side turn "
                                     "the robot by the excess first")
    orbit: OrbitSpec = Field(description="a walk that turns goes around the ball")
    steady: SteadySpec = Field(description="after a walk, the kick waits for a still torso")
    max_ball_speed_mps: float = Field(ge=0, description="no walk toward a ball rolling faster")
    walk_to_pose: dict[str, float] = Field(
        default_factory=dict, description="walk_to_pose settings (configs/walk.yaml) that this "
                                          "walk replaces: a kick needs centimetres")
    attempts: int = Field(ge=1, description="walks before the kick gives up")
    retry_tolerance_m: float | None = Field(default=None, gt=0, description=(
        "a kick refused after a walk that left the ball within the walk's tolerance of its "
        "spot walks again to within this (m; None: it gives up)"))
    long_kick: LongKickSpec | None = Field(default=None, description="far kicks walk to their "
                                           "ball spot first (None: never)")
    min_run_scale: float | None = Field(default=None, gt=0, le=1, description=(
        "a kick walks to its ball spot rather than shorten its run-up below this share of a "
        "(planning.run_scales), while its walks last and a walk can help; then it may (None: "
        "every run scale from the start)"))

    @property
    def position_tolerance_m(self) -> float | None:
        return self.walk_to_pose.get("position_tolerance_m")

    @model_validator(mode="after")
    def _retry_walks_closer(self) -> "RepositionSpec":
        walk = self.position_tolerance_m
        if self.retry_tolerance_m is not None and walk is not None \
                and self.retry_tolerance_m >= walk:
            raise ValueError(f"reposition.retry_tolerance_m: {self.retry_tolerance_m:g} m is not "
                             f"below the walk's position_tolerance_m ({walk:g} m); expected less")
        return self

    @model_validator(mode="after")
    def _known_walk_settings(self) -> "RepositionSpec":
        from configs.walk_schema import WalkToPoseSpec

        unknown = sorted(set(self.walk_to_pose) - set(WalkToPoseSpec.model_fields))
        if unknown:
            raise ValueError(f"walk_to_pose: unknown settings {unknown} (known: "
                             f"{sorted(WalkToPoseSpec.model_fields)})")
        return self

    @model_validator(mode="after")
    def _spots_sorted(self) -> "RepositionSpec":
        directions = [s.inward_deg for s in self.ball_spots]
        if directions != sorted(set(directions)):
            raise ValueError("ball_spots: inward_deg must increase")
        return self


class KickSpec(Strict):
    table1: Table1
    table1_by_direction: list[Table1Override] = Field(
        default_factory=list, description="Table 1 for other directions, interpolated between")
    curve: Literal["linear", "quadratic", "cubic"]
    time_law: Literal["linear", "smoothstep", "minimum_jerk", "cruise"]
    cruise_ramp: float | None = Field(None, gt=0.0, le=0.5, description=(
        "the cruise time law's rise and fall, each a share of the Kick phase; only with it"))
    phases: Phases
    stability: StabilitySpec
    planning: PlanningSpec
    power: list[PowerPoint] = Field(min_length=2, description="requested distance -> parameters")
    power_across: PowerAcross | None = Field(None, description=(
        "the flat-sole calibration kicks across the body take (None: the flat entries of "
        "`power`, measured with `table1`)"))
    reposition: RepositionSpec

    @model_validator(mode="after")
    def _ramp_with_the_cruise_law(self) -> "KickSpec":
        if (self.time_law == "cruise") != (self.cruise_ramp is not None):
            raise ValueError("cruise_ramp: give it with time_law cruise, and only then "
                             f"(time_law is {self.time_law!r})")
        return self

    @model_validator(mode="after")
    def _min_run_scale_among_the_run_scales(self) -> "KickSpec":
        least = self.reposition.min_run_scale
        if least is not None and not any(abs(s - least) < 1e-9 for s in self.planning.run_scales):
            raise ValueError(f"reposition.min_run_scale: {least:g} is not one of "
                             f"planning.run_scales {self.planning.run_scales}; expected one of them")
        return self

    @model_validator(mode="after")
    def _power_sorted(self) -> "KickSpec":
        distances = [p.distance_m for p in self.power]
        if distances != sorted(distances):
            raise ValueError("power: points must be in increasing distance_m")
        return self

    @model_validator(mode="after")
    def _long_kick_starts_where_the_flat_kick_ends(self) -> "KickSpec":
        """Asked between the flat-sole kick's farthest and `long_kick.beyond_m`, a kick would
        swing its sole (the power table blends toward the swinging entries) from the flat
        kick's spot, where the swinging kick was not made to go."""
        long_kick = self.reposition.long_kick
        flat = [p.distance_m for p in self.power if p.flat]
        if long_kick is None or not flat:
            return self
        flat_top = max(flat)
        for index, point in enumerate(self.power):
            if not point.flat and point.distance_m <= flat_top:
                keys = [key for key in POWER_SET_KEYS if getattr(point, key) is not None]
                raise ValueError(
                    f"power[{index}]: the entry at {point.distance_m:g} m sets {', '.join(keys)} "
                    f"(an entry that sets any of {', '.join(POWER_SET_KEYS)}, even at 0, is "
                    f"not of the flat-sole calibration) at or below the flat-sole entry at "
                    f"{flat_top:g} m; expected every flat-sole entry nearer than every other, "
                    f"as the far kick's walk (reposition.long_kick) begins where the flat "
                    f"kick ends")
        if long_kick.beyond_m > flat_top + 1e-9:
            raise ValueError(f"reposition.long_kick.beyond_m: {long_kick.beyond_m:g} m is beyond "
                             f"the flat-sole kick's farthest power entry ({flat_top:g} m); "
                             f"expected at most that")
        return self

    @model_validator(mode="after")
    def _directions_sorted(self) -> "KickSpec":
        directions = [o.inward_deg for o in self.table1_by_direction]
        if directions != sorted(set(directions)) or 0.0 in directions:
            raise ValueError("table1_by_direction: inward_deg must increase, without 0 (that is "
                             "table1)")
        return self


PlanningSpec.model_rebuild()
KickSpec.model_rebuild()
