"""Keyframe motions: joint trajectories through keyframes (configs/keyframe_schema.py).

A motion starts from a posture (usually the measured joint angles) and goes through its
keyframes; each keyframe sets target angles for the joints it names (the others keep the
previous targets), is reached in ``duration_s`` along its interpolation and held ``hold_s``.
:func:`mirror_keyframes` turns a motion of one side (a right-foot kick) into the other's.
"""
from __future__ import annotations

import math

import numpy as np

from agent.interface import JOINT_INDEX
from behaviors.stand import minimum_jerk
from configs.keyframe_schema import KeyframeSpec

# Under the left-right mirror (y -> -y) the manufacturer's roll and yaw angles change sign, the
# pitches do not. HipYawPitch is one motor for both legs whose two names share a sign
# convention: it keeps its sign and only swaps names.
_SIGN_KEPT = ("Pitch", "HipYawPitch")


def interpolate(kind: str, s: float) -> float:
    """Blend 0 -> 1 for the phase s in [0, 1] of a keyframe."""
    s = min(max(s, 0.0), 1.0)
    return minimum_jerk(s) if kind == "minimum_jerk" else s


def mirrored_joint(name: str) -> tuple[str, float]:
    """The mirrored joint's name and the sign its angle takes."""
    if name.startswith("L") or name.startswith("R"):
        twin = ("R" if name[0] == "L" else "L") + name[1:]
    else:
        twin = name  # head
    sign = 1.0 if any(name.endswith(kept) for kept in _SIGN_KEPT) else -1.0
    return twin, sign


def mirror_keyframes(frames: list[KeyframeSpec]) -> list[KeyframeSpec]:
    """The same motion for the other side of the body."""
    mirrored = []
    for frame in frames:
        joints = {}
        for name, value in frame.joints_deg.items():
            twin, sign = mirrored_joint(name)
            joints[twin] = sign * value
        mirrored.append(frame.model_copy(update={"joints_deg": joints}))
    return mirrored


class KeyframeMotion:
    """A keyframe sequence from a start posture (24 joint angles, rad); :meth:`at` gives the
    joint targets (rad) at time t (s) from the motion's start."""

    def __init__(self, frames: list[KeyframeSpec], start: np.ndarray) -> None:
        self.segments: list[tuple[float, KeyframeSpec, np.ndarray, np.ndarray]] = []
        t, current = 0.0, np.asarray(start, float).copy()
        for frame in frames:
            target = current.copy()
            for name, value in frame.joints_deg.items():
                target[JOINT_INDEX[name]] = math.radians(value)
            self.segments.append((t, frame, current, target))
            t += frame.duration_s + frame.hold_s
            current = target
        self.duration_s = t
        self.final = current

    def at(self, t: float) -> np.ndarray:
        for t0, frame, a, b in reversed(self.segments):
            if t >= t0:
                return a + interpolate(frame.interpolation, (t - t0) / frame.duration_s) * (b - a)
        return self.segments[0][2].copy()

    def balancing(self, t: float) -> bool:
        """Whether the keyframe played at time t (s) lets balance feedback act."""
        return self.segments[self.keyframe_index(t)][1].balance

    def keyframe_index(self, t: float) -> int:
        """The index of the keyframe being played at time t (s)."""
        for index in range(len(self.segments) - 1, -1, -1):
            if t >= self.segments[index][0]:
                return index
        return 0
