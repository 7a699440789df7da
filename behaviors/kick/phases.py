"""The kick's execution part: the five phases of the paper's section 2.1 as a timeline.

    Lean     shift the centre of mass over the support foot (both feet on the ground)
    Raise    lift the kicking foot and carry it to the start of the curve
    Kick     the striking point follows the Bézier curve through the ball (Table 1 Duration)
    Return   carry the foot back above its place, without touching the ground
    UnRaise  put the foot down and shift the centre of mass back between the feet

Each phase maps the time since it began to a curve parameter in [0, 1] through a time law.
"""
from __future__ import annotations

from enum import Enum


class Phase(str, Enum):
    LEAN = "Lean"
    RAISE = "Raise"
    KICK = "Kick"
    RETURN = "Return"
    UNRAISE = "UnRaise"
    DONE = "Done"


ORDER = [Phase.LEAN, Phase.RAISE, Phase.KICK, Phase.RETURN, Phase.UNRAISE, Phase.DONE]
SINGLE_SUPPORT = {Phase.RAISE, Phase.KICK, Phase.RETURN}


def next_phase(phase: Phase) -> Phase:
    return ORDER[min(ORDER.index(phase) + 1, len(ORDER) - 1)]


def time_law(name: str, s: float, ramp: float | None = None) -> float:
    """Curve parameter for the phase fraction s in [0, 1]: `linear`, `smoothstep` (zero speed at
    both ends, 1.5 times the mean speed in the middle), `minimum_jerk` (also zero acceleration
    at both ends, 1.875 times the mean speed in the middle) or `cruise` (ours: the speed rises
    smoothly over the first `ramp` of the phase, holds at 1 / (1 - ramp) times the mean speed,
    and falls over the last `ramp`; `ramp` in (0, 0.5] is required for it and only for it)."""
    if (name == "cruise") != (ramp is not None):
        raise ValueError("the cruise time law takes a ramp, the others none")
    s = min(max(s, 0.0), 1.0)
    if name == "linear":
        return s
    if name == "smoothstep":
        return s * s * (3.0 - 2.0 * s)
    if name == "minimum_jerk":
        return s * s * s * (10.0 - 15.0 * s + 6.0 * s * s)
    if name == "cruise":
        return _cruise(s, ramp)
    raise ValueError(f"unknown time law {name!r}")


def _cruise(s: float, ramp: float) -> float:
    """The cruise law: the speed follows a smoothstep from 0 to v over [0, ramp], holds v, and
    mirrors the rise over [1 - ramp, 1]; v = 1 / (1 - ramp) makes the parameter reach 1."""
    if not 0.0 < ramp <= 0.5:
        raise ValueError(f"cruise ramp must be in (0, 0.5], got {ramp}")
    if s > 0.5:
        return 1.0 - _cruise(1.0 - s, ramp)
    speed = 1.0 / (1.0 - ramp)
    if s < ramp:
        x = s / ramp  # the integral of the smoothstep 3x^2 - 2x^3 is x^3 - x^4 / 2
        return speed * ramp * (x ** 3 - x ** 4 / 2.0)
    return speed * (ramp / 2.0 + s - ramp)


def inverse_time_law(name: str, u: float, *, tolerance: float = 1e-9,
                     ramp: float | None = None) -> float:
    """The phase fraction s at which the time law reaches the curve parameter u (bisection)."""
    lo, hi = 0.0, 1.0
    while hi - lo > tolerance:
        mid = 0.5 * (lo + hi)
        if time_law(name, mid, ramp) < u:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)
