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


def time_law(name: str, s: float) -> float:
    """Curve parameter for the phase fraction s in [0, 1]: `linear`, `smoothstep` (zero speed at
    both ends, 1.5 times the mean speed in the middle) or `minimum_jerk` (also zero acceleration
    at both ends, 1.875 times the mean speed in the middle)."""
    s = min(max(s, 0.0), 1.0)
    if name == "linear":
        return s
    if name == "smoothstep":
        return s * s * (3.0 - 2.0 * s)
    if name == "minimum_jerk":
        return s * s * s * (10.0 - 15.0 * s + 6.0 * s * s)
    raise ValueError(f"unknown time law {name!r}")


def inverse_time_law(name: str, u: float, tolerance: float = 1e-9) -> float:
    """The phase fraction s at which the time law reaches the curve parameter u (bisection)."""
    lo, hi = 0.0, 1.0
    while hi - lo > tolerance:
        mid = 0.5 * (lo + hi)
        if time_law(name, mid) < u:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)
