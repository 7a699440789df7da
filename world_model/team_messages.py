"""Team talk: a player's pose, ball estimate and intention in at most 20 printable characters.

Layout (bits, most significant first), packed into base-64 characters of the alphabet
``A-Z a-z 0-9 + -`` (no spaces, quotes or parentheses, which the league's `say` forbids):

====================  ====  ============================================================
field                 bits  encoding
====================  ====  ============================================================
magic/version            6  the character ``N``
pose x, y            12+12  field frame, 1 cm, range [-20.48, 20.47] m
pose theta              10  2 pi / 1024 (0.35 deg)
ball x, y            12+12  field frame, 1 cm (ignored when the ball age code is 15)
ball vx, vy           7+7   5 cm/s, range [-3.2, 3.15] m/s
ball age                 4  0.5 s steps, 0..7 s; 15 = ball unknown
intention                4  index in INTENTIONS
fallen, localised      1+1
checksum                 6  sum of the payload characters mod 64
====================  ====  ============================================================

That is 16 characters. :func:`encode` clamps values to their ranges; :func:`decode` returns None
for anything that is not a valid message (other teams' chatter, truncation, corruption).
"""
from __future__ import annotations

import math
from dataclasses import dataclass

ALPHABET = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+-"
_INDEX = {c: i for i, c in enumerate(ALPHABET)}
MAGIC = "N"
INTENTIONS = ("none", "go_to_ball", "dribble", "kick", "pass", "receive", "support", "defend",
              "goalkeeper", "search", "get_up", "position", "mark", "block", "wait", "other")
_FIELDS = (  # name, bits
    ("x", 12), ("y", 12), ("theta", 10), ("bx", 12), ("by", 12), ("bvx", 7), ("bvy", 7),
    ("age", 4), ("intention", 4), ("fallen", 1), ("localised", 1),
)
PAYLOAD_BITS = sum(b for _, b in _FIELDS)
PAYLOAD_CHARS = math.ceil(PAYLOAD_BITS / 6)
MESSAGE_CHARS = 1 + PAYLOAD_CHARS + 1
POSITION_STEP_M = 0.01
SPEED_STEP_MPS = 0.05
AGE_STEP_S = 0.5
AGE_UNKNOWN = 15


@dataclass(frozen=True)
class TeamMessage:
    """What a player tells its team; field frame, SI units."""

    pose: tuple[float, float, float]  # x m, y m, theta rad
    ball: tuple[float, float] | None = None  # x m, y m; None when not known
    ball_velocity: tuple[float, float] = (0.0, 0.0)
    ball_age_s: float = 0.0  # how old the speaker's ball estimate is
    intention: str = "none"
    fallen: bool = False
    localised: bool = True

    def __post_init__(self) -> None:
        if self.intention not in INTENTIONS:
            raise ValueError(f"unknown intention {self.intention!r} (one of {INTENTIONS})")


def _quantise(value: float, step: float, bits: int, signed: bool = True) -> int:
    half = 1 << (bits - 1)
    q = int(round(value / step))
    if signed:
        return min(max(q, -half), half - 1) + half
    return min(max(q, 0), (1 << bits) - 1)


def _unquantise(code: int, step: float, bits: int) -> float:
    return (code - (1 << (bits - 1))) * step


def encode(message: TeamMessage) -> str:
    """The message as 16 printable characters."""
    x, y, theta = message.pose
    ball_known = message.ball is not None
    bx, by = message.ball if ball_known else (0.0, 0.0)
    age = (min(int(math.floor(message.ball_age_s / AGE_STEP_S + 0.5)), AGE_UNKNOWN - 1)
           if ball_known else AGE_UNKNOWN)
    values = {
        "x": _quantise(x, POSITION_STEP_M, 12), "y": _quantise(y, POSITION_STEP_M, 12),
        "theta": int(round((theta % (2 * math.pi)) / (2 * math.pi) * 1024)) % 1024,
        "bx": _quantise(bx, POSITION_STEP_M, 12), "by": _quantise(by, POSITION_STEP_M, 12),
        "bvx": _quantise(message.ball_velocity[0], SPEED_STEP_MPS, 7),
        "bvy": _quantise(message.ball_velocity[1], SPEED_STEP_MPS, 7),
        "age": max(age, 0), "intention": INTENTIONS.index(message.intention),
        "fallen": int(message.fallen), "localised": int(message.localised),
    }
    bits = 0
    for name, width in _FIELDS:
        bits = (bits << width) | values[name]
    bits <<= PAYLOAD_CHARS * 6 - PAYLOAD_BITS
    payload = "".join(ALPHABET[(bits >> (6 * (PAYLOAD_CHARS - 1 - i))) & 63]
                      for i in range(PAYLOAD_CHARS))
    return MAGIC + payload + ALPHABET[sum(_INDEX[c] for c in payload) % 64]


def decode(text: str) -> TeamMessage | None:
    """The message in `text`, or None if it is not one of ours."""
    if not isinstance(text, str) or len(text) != MESSAGE_CHARS or text[0] != MAGIC:
        return None
    payload, check = text[1:-1], text[-1]
    if any(c not in _INDEX for c in text) or ALPHABET[sum(_INDEX[c] for c in payload) % 64] != check:
        return None
    bits = 0
    for c in payload:
        bits = (bits << 6) | _INDEX[c]
    bits >>= PAYLOAD_CHARS * 6 - PAYLOAD_BITS
    values = {}
    for name, width in reversed(_FIELDS):
        values[name] = bits & ((1 << width) - 1)
        bits >>= width
    ball_known = values["age"] != AGE_UNKNOWN
    theta = values["theta"] / 1024 * 2 * math.pi
    if theta >= math.pi:
        theta -= 2 * math.pi
    return TeamMessage(
        pose=(_unquantise(values["x"], POSITION_STEP_M, 12),
              _unquantise(values["y"], POSITION_STEP_M, 12), theta),
        ball=((_unquantise(values["bx"], POSITION_STEP_M, 12),
               _unquantise(values["by"], POSITION_STEP_M, 12)) if ball_known else None),
        ball_velocity=(_unquantise(values["bvx"], SPEED_STEP_MPS, 7),
                       _unquantise(values["bvy"], SPEED_STEP_MPS, 7)),
        ball_age_s=values["age"] * AGE_STEP_S if ball_known else math.inf,
        intention=INTENTIONS[values["intention"]],
        fallen=bool(values["fallen"]), localised=bool(values["localised"]),
    )
