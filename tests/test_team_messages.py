"""Team messages: the 20-character encoding round trip, and teammates heard."""
from __future__ import annotations

import math

import numpy as np
import pytest

from configs import CONFIG_DIR, load
from configs.world_model_schema import WorldModelSpec
from world_model.players import PlayerTracker
from world_model.team_messages import (INTENTIONS, MESSAGE_CHARS, TeamMessage, decode, encode)


def test_round_trip_within_the_quantisation():
    rng = np.random.default_rng(0)
    for _ in range(500):
        ball = None if rng.random() < 0.2 else tuple(rng.uniform(-15, 15, 2))
        message = TeamMessage(
            pose=(*rng.uniform(-15, 15, 2), rng.uniform(-math.pi, math.pi)),
            ball=ball, ball_velocity=tuple(rng.uniform(-3, 3, 2)),
            ball_age_s=float(rng.uniform(0, 7)), intention=str(rng.choice(INTENTIONS)),
            fallen=bool(rng.random() < 0.5), localised=bool(rng.random() < 0.5))
        text = encode(message)
        assert len(text) == MESSAGE_CHARS <= 20
        assert text.isprintable() and " " not in text and "(" not in text and ")" not in text
        back = decode(text)
        assert back is not None
        assert back.pose[0] == pytest.approx(message.pose[0], abs=0.005 + 1e-9)
        assert back.pose[1] == pytest.approx(message.pose[1], abs=0.005 + 1e-9)
        assert abs(math.remainder(back.pose[2] - message.pose[2], 2 * math.pi)) <= math.pi / 1024
        if ball is None:
            assert back.ball is None and back.ball_age_s == math.inf
        else:
            assert back.ball == pytest.approx(ball, abs=0.005 + 1e-9)
            assert back.ball_age_s == pytest.approx(message.ball_age_s, abs=0.25 + 1e-9)
        assert back.ball_velocity == pytest.approx(message.ball_velocity, abs=0.025 + 1e-9)
        assert (back.intention, back.fallen, back.localised) == (
            message.intention, message.fallen, message.localised)


def test_values_beyond_the_ranges_are_clamped():
    back = decode(encode(TeamMessage(pose=(100.0, -100.0, 0.0), ball=(0.0, 0.0),
                                     ball_velocity=(10.0, -10.0), ball_age_s=100.0)))
    assert back.pose[0] == pytest.approx(20.47) and back.pose[1] == pytest.approx(-20.48)
    assert back.ball_velocity == pytest.approx((3.15, -3.2))
    assert back.ball_age_s == pytest.approx(7.0)


def test_foreign_or_corrupted_messages_are_refused():
    text = encode(TeamMessage(pose=(1.0, 2.0, 0.5)))
    assert decode(text[:-1]) is None
    assert decode("hello") is None
    assert decode("") is None
    corrupted = text[:5] + ("A" if text[5] != "A" else "B") + text[6:]
    assert decode(corrupted) is None
    assert decode("X" + text[1:]) is None
    with pytest.raises(ValueError):
        TeamMessage(pose=(0, 0, 0), intention="dance")


def test_teammates_heard_and_their_ball():
    spec = load(WorldModelSpec, CONFIG_DIR / "world_model.yaml").players
    tracker = PlayerTracker(spec)
    heard = [(2, encode(TeamMessage(pose=(-1.0, 0.5, 0.2), ball=(1.0, 1.0),
                                    ball_velocity=(0.5, 0.0), ball_age_s=0.0,
                                    intention="go_to_ball"))),
             (3, "not ours"),
             (4, encode(TeamMessage(pose=(2.0, -1.0, 3.0), ball=(5.0, 5.0), ball_age_s=3.0)))]
    tracker.hear(heard, 10.0, None)
    mates = tracker.teammates
    assert set(mates) == {2, 4}
    assert mates[2].message.intention == "go_to_ball"
    np.testing.assert_allclose(mates[2].position_field, [-1.0, 0.5])
    ball = tracker.heard_ball(10.2)  # the freshest ball, carried by its velocity
    np.testing.assert_allclose(ball, [1.1, 1.0], atol=0.011)
    tracker.predict(10.0 + spec.heard_forget_after_s + 0.1)
    assert not tracker.teammates and tracker.heard_ball(13.0) is None
