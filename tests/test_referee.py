"""The referee's clock, play modes and goal detection."""
from __future__ import annotations

import numpy as np
import pytest

from sim.referee import BEFORE_KICK_OFF, GAME_OVER, PLAY_ON, Referee


def test_goal_needs_the_whole_ball_over_the_line_inside_the_mouth(spl_field):
    ref = Referee(spl_field, 0.042, duration_s=60.0)
    half = spl_field.length / 2
    assert ref.goal_side(np.array([half + 0.03, 0.0, 0.042])) is None  # on the line
    assert ref.goal_side(np.array([half + 0.05, 0.0, 0.042])) == "right"
    assert ref.goal_side(np.array([-half - 0.05, 0.5, 0.042])) == "left"
    assert ref.goal_side(np.array([half + 0.05, 1.0, 0.042])) is None  # wide of the post
    assert ref.goal_side(np.array([half + 0.05, 0.0, 0.9])) is None  # over the bar


def test_clock_play_modes_and_score(spl_field):
    ref = Referee(spl_field, 0.042, duration_s=1.0)
    assert ref.play_mode == BEFORE_KICK_OFF and ref.beam_allowed()
    ref.update(0.02, np.zeros(3))
    assert ref.play_mode == PLAY_ON and not ref.beam_allowed()
    goal = ref.update(0.02, np.array([spl_field.length / 2 + 0.1, 0.0, 0.042]))
    assert goal.scoring_side == "left" and ref.score == {"left": 1, "right": 0}
    for _ in range(60):
        ref.update(0.02, np.zeros(3))
    assert ref.play_mode == GAME_OVER and ref.game_time_s == pytest.approx(1.0, abs=0.03)
