"""The ball's own ground contact (sim/ball_ground.py): rest, rolling, sliding into rolling, a
bounce, and a roll that grows smoothly with the start speed."""
from __future__ import annotations

import numpy as np
import pybullet as pb
import pytest
from pydantic import ValidationError

from configs.schema import BallSpec


@pytest.fixture
def make_world(spl_field, sim_spec):
    """A pitch whose ball takes `ball_update` (BallSpec fields) over the shipped one."""
    from sim.nao_urdf import load_body
    from sim.world import SimWorld

    worlds = []

    def make(**ball_update):
        ball = sim_spec.ball.model_copy(update={"ground_contact": "own", "rolling_friction": 0.0,
                                                **ball_update})
        world = SimWorld(spl_field, sim_spec.model_copy(update={"ball": ball}), load_body())
        worlds.append(world)
        return world

    yield make
    for world in worlds:
        world.close()


def roll(world, speed_mps: float, spin: bool = True, cycles: int = 1500) -> float:
    """Distance (m) a ball started at (-3, 0) along +x rolls until it rests."""
    r = world.sim.ball.radius
    world.place_ball((-3.0, 0.0))
    pb.resetBaseVelocity(world.ball_id, [speed_mps, 0, 0], [0, speed_mps / r if spin else 0, 0],
                         physicsClientId=world.client)
    for _ in range(cycles):
        world.step_cycle()
        if np.linalg.norm(world.ball_velocity()) < 1e-3:
            break
    return world.ball_position()[0] + 3.0


def test_a_resting_ball_sits_on_its_spring_and_stays(make_world):
    world = make_world()
    world.place_ball((1.0, 0.5))
    for _ in range(100):
        world.step_cycle()
    spec = world.sim.ball
    sag = spec.mass * -world.sim.physics.gravity / spec.contact_stiffness_npm
    position = world.ball_position()
    assert position[2] == pytest.approx(spec.radius - sag, abs=1e-4)
    assert position[:2] == pytest.approx([1.0, 0.5], abs=1e-6)
    assert np.linalg.norm(world.ball_velocity()) < 1e-4


def test_a_rolling_ball_stops_where_its_rolling_resistance_says(make_world):
    """Without air drag a rolling hollow ball slows at 0.6 c_rr g: v^2 / (1.2 c_rr g)."""
    world = make_world(rolling_resistance=0.02, linear_damping=0.0, angular_damping=0.0)
    expected = 0.4 ** 2 / (1.2 * 0.02 * -world.sim.physics.gravity)
    assert roll(world, 0.4) == pytest.approx(expected, rel=0.02)


def settled(world, xy=(-3.0, 0.0)):
    """The ball put at `xy` and left to settle on its spring (the normal force then the
    ball's weight)."""
    world.place_ball(xy)
    for _ in range(25):
        world.step_cycle()
    return world


def test_a_ball_started_sliding_ends_rolling_at_three_fifths_of_its_speed(make_world):
    """A hollow sphere (I = 2/3 m r^2) that slides without spin slows at mu g until its spin
    matches its speed, then rolls at 3/5 of its start speed (the angular momentum about the
    contact point is kept; the lever is the centre's height h, a little under r on the
    spring: v = v0 / (1 + I / (m h^2)))."""
    world = settled(make_world(rolling_resistance=0.0, linear_damping=0.0, angular_damping=0.0))
    r, mu, g = world.sim.ball.radius, world.sim.ball.lateral_friction, -world.sim.physics.gravity
    pb.resetBaseVelocity(world.ball_id, [1.0, 0, 0], [0, 0, 0], physicsClientId=world.client)
    world.step_cycle()
    world.step_cycle()  # 0.04 s: still sliding (until about 2/5 v0 / (mu g) = 0.068 s)
    assert world.ball_velocity()[0] == pytest.approx(1.0 - mu * g * 0.04, rel=0.01)
    for _ in range(13):  # 0.3 s in all
        world.step_cycle()
    linear, angular = pb.getBaseVelocity(world.ball_id, physicsClientId=world.client)
    h = world.ball_position()[2]
    assert linear[0] == pytest.approx(1.0 / (1.0 + 2.0 / 3.0 * (r / h) ** 2), rel=1e-3)
    assert linear[0] == pytest.approx(0.6, abs=0.015)
    assert angular[1] * h == pytest.approx(linear[0], rel=1e-3)  # rolling, not slipping
    assert abs(linear[1]) < 1e-6


def test_a_spinning_ball_slows_by_its_spinning_friction(make_world):
    """About the vertical the torque is spinning_friction N: the spin falls at
    spinning_friction m g / I."""
    world = settled(make_world())
    ball, g = world.sim.ball, -world.sim.physics.gravity
    inertia = 2.0 / 3.0 * ball.mass * ball.radius ** 2
    pb.resetBaseVelocity(world.ball_id, [0, 0, 0], [0, 0, 10.0], physicsClientId=world.client)
    for _ in range(10):  # 0.2 s
        world.step_cycle()
    spin = pb.getBaseVelocity(world.ball_id, physicsClientId=world.client)[1][2]
    assert spin == pytest.approx(10.0 - ball.spinning_friction * ball.mass * g / inertia * 0.2,
                                 rel=0.01)


def test_a_fast_ball_rolls_without_slipping(make_world):
    """Bullet caps a body's angular speed (100 rad/s unless max_spin_radps says otherwise):
    a ball at 5 m/s spins at 120 rad/s."""
    world = settled(make_world())
    h = world.ball_position()[2]
    pb.resetBaseVelocity(world.ball_id, [5.0, 0, 0], [0, 5.0 / h, 0], physicsClientId=world.client)
    for _ in range(10):
        world.step_cycle()
    linear, angular = pb.getBaseVelocity(world.ball_id, physicsClientId=world.client)
    assert linear[0] > 4.5
    assert angular[1] * h == pytest.approx(linear[0], rel=0.005)


def test_the_ground_pushes_and_never_pulls(make_world):
    contact = make_world().ball_ground
    r = contact.radius
    assert contact.normal_force(r + 0.001, -1.0) == 0.0  # above the ground
    assert contact.normal_force(r - 0.001, 0.0) == pytest.approx(contact.stiffness * 0.001)
    assert contact.normal_force(r - 0.001, 5.0) == 0.0  # leaving fast: the damper would pull


def test_the_world_models_rolling_table_matches_the_shipped_ball(world):
    """configs/world_model.yaml's deceleration table is fitted to this ball (bench
    world-model --measure-ball): a ball rolled on the shipped pitch stops where it says."""
    from configs import CONFIG_DIR, load
    from configs.world_model_schema import WorldModelSpec
    from world_model.ball_tracker import RollingModel

    model = RollingModel(load(WorldModelSpec, CONFIG_DIR / "world_model.yaml").ball.rolling)
    for speed in (0.3, 0.8):
        assert roll(world, speed) == pytest.approx(model.stop_distance(speed), rel=0.03)


def test_the_roll_grows_smoothly_with_the_start_speed(make_world):
    """What the own contact is for: with Bullet's manifold a 0.5 % faster kick went up to
    2.7 % shorter or farther. Here 0.5 % more speed rolls between 0.4 % and 1 % farther."""
    world = make_world(rolling_resistance=0.013)
    for speed in (0.3, 0.6, 0.9):
        ratio = roll(world, 1.005 * speed, spin=False) / roll(world, speed, spin=False)
        assert 1.004 < ratio < 1.01, speed


def test_a_dropped_ball_bounces_and_settles_on_the_ground(make_world):
    world = make_world()
    pb.resetBasePositionAndOrientation(world.ball_id, [0, 0, 0.3], [0, 0, 0, 1],
                                       physicsClientId=world.client)
    heights = []
    for _ in range(150):
        world.step_cycle()
        heights.append(world.ball_position()[2])
    r = world.sim.ball.radius
    first_low = int(np.argmax(np.array(heights) < r))
    assert max(heights[first_low:]) > r + 0.005  # it bounced
    assert min(heights) > r - 0.02  # it did not sink through
    assert heights[-1] == pytest.approx(r, abs=2e-3)


def test_each_contact_refuses_the_others_rolling_parameter(sim_spec):
    ball = sim_spec.ball.model_dump()
    with pytest.raises(ValidationError, match="rolling_resistance is the own contact's"):
        BallSpec(**{**ball, "ground_contact": "bullet", "rolling_resistance": 0.01})
    with pytest.raises(ValidationError, match="rolling_friction is Bullet's"):
        BallSpec(**{**ball, "ground_contact": "own", "rolling_friction": 0.001})
    with pytest.raises(ValidationError, match="expected contact_stiffness_npm"):
        BallSpec(**{**ball, "ground_contact": "own", "rolling_friction": 0.0,
                    "contact_stiffness_npm": None, "contact_damping_ratio": None})


def test_an_unstable_own_spring_is_refused(sim_spec):
    from configs.schema import SimSpec

    stiff = sim_spec.ball.model_copy(update={"contact_stiffness_npm": 3000.0})
    with pytest.raises(ValidationError, match="spring would be unstable"):
        SimSpec(**{**sim_spec.model_dump(), "ball": stiff.model_dump()})
