"""The PyBullet world: motors within their limits, the ball, the goals, the sensors, Stand."""
from __future__ import annotations

import math

import numpy as np
import pytest

from agent.interface import JOINT_INDEX, JOINT_NAMES
from behaviors.motion.robot_model import RobotModel


def test_cycle_is_divided_into_fixed_physics_steps(sim_spec, world):
    assert sim_spec.physics.cycle_s == pytest.approx(0.020)
    world.step_cycle()
    assert world.time_s == pytest.approx(0.020)


def test_joints_respect_their_speed_limit(world, stand_angles):
    robot = world.add_robot("blue", 1, (0.0, 0.0), 0.0, stand_angles)
    limits = RobotModel().max_velocity
    targets = stand_angles.copy()
    i = JOINT_INDEX["LShoulderPitch"]
    targets[i] = -1.5  # a 2.9 rad swing of the arm
    robot.command(targets)
    peak = 0.0
    for _ in range(40):
        world.step_cycle()
        _, rates = robot.joint_state()
        peak = max(peak, abs(rates[i]))
    angles, _ = robot.joint_state()
    assert angles[i] == pytest.approx(-1.5, abs=0.05)
    assert peak <= limits[i] * 1.05
    assert peak > 0.5 * limits[i]


@pytest.mark.parametrize("interpolation", ["linear", "step"])
def test_a_cycle_target_reaches_the_motor_over_the_cycle(spl_field, sim_spec, stand_angles,
                                                          interpolation):
    """The world drives the motors with the share of the cycle each physics step ends; with
    linear interpolation the head is about half way to a new target half way through the cycle
    (its target is half way: 0.42 measured), with the step nearly there (0.94)."""
    from sim.nao_urdf import load_body
    from sim.world import SimWorld

    motors = sim_spec.motors.model_copy(update={"target_interpolation": interpolation})
    world = SimWorld(spl_field, sim_spec.model_copy(update={"motors": motors}), load_body(), seed=0)
    try:
        robot = world.add_robot("blue", 1, (0.0, 0.0), 0.0, stand_angles)
        i, move = JOINT_INDEX["HeadYaw"], 0.05  # 2.5 rad/s over a cycle: within its limit
        for _ in range(10):
            world.step_cycle()
        start = robot.joint_state()[0][i]
        targets = robot.joint_targets
        targets[i] = start + move
        robot.command(targets)
        calls, drive = [], robot.apply_motors

        def recorded(share):
            calls.append((share, robot.joint_state()[0][i]))  # the angle before this step
            drive(share)

        robot.apply_motors = recorded
        world.step_cycle()
        steps = sim_spec.physics.steps_per_cycle
        assert [share for share, _ in calls] == pytest.approx([(k + 1) / steps for k in range(steps)])
        half_way = (calls[steps // 2][1] - start) / move
        if interpolation == "linear":
            assert 0.3 < half_way < 0.55
        else:
            assert half_way > 0.8
        for _ in range(3):  # no new command: the target is held, not ramped again
            world.step_cycle()
        assert robot.joint_state()[0][i] - start == pytest.approx(move, abs=0.003)
    finally:
        world.close()


def test_targets_are_clipped_to_joint_limits(world, stand_angles):
    robot = world.add_robot("blue", 1, (0.0, 0.0), 0.0, stand_angles)
    targets = stand_angles.copy()
    targets[JOINT_INDEX["HeadYaw"]] = 10.0
    robot.command(targets)
    for _ in range(60):
        world.step_cycle()
    angles, _ = robot.joint_state()
    assert angles[JOINT_INDEX["HeadYaw"]] <= RobotModel().upper[JOINT_INDEX["HeadYaw"]] + 0.01


def test_rolling_ball_slows_down_and_stops(world):
    """The shipped ball: a rolling start of 0.5 m/s stops short of where rolling resistance
    alone would stop it (air drag brakes too), never speeding up (tests/test_ball_ground.py
    checks the contact model itself)."""
    world.place_ball((-3.0, 0.0), (0.5, 0.0))
    speeds = []
    for _ in range(1000):
        world.step_cycle()
        speeds.append(np.linalg.norm(world.ball_velocity()[:2]))
    travelled = world.ball_position()[0] + 3.0
    ball = world.sim.ball
    assert speeds[0] > 0.45 and speeds[-1] < 0.01
    assert np.all(np.diff(speeds) <= 1e-3)  # never speeds up on flat ground
    if ball.ground_contact == "own":
        without_drag = 0.5 ** 2 / (1.2 * ball.rolling_resistance * -world.sim.physics.gravity)
        assert 0.7 * without_drag < travelled < without_drag
    else:  # Bullet's contact: 1.28 m (configs/sim.yaml before the 26th session)
        assert 0.5 < travelled < 3.0
    assert world.ball_position()[2] == pytest.approx(ball.radius, abs=1e-3)


def test_a_contact_watch_records_the_first_and_the_last_touch(world):
    """The watch's times are those of the physics steps at which the two bodies touched: the
    first stays, the last follows the touching until they part."""
    import pybullet as pb

    half = 0.05
    box = pb.createMultiBody(0.3, pb.createCollisionShape(pb.GEOM_BOX, halfExtents=[half] * 3,
                                                          physicsClientId=world.client),
                             basePosition=[0, 0, half - 1e-4], physicsClientId=world.client)
    watch = world.watch_contact(box, world.ground_id)  # (the ball's ground contact is not Bullet's)
    assert watch.first_time_s is None and watch.last_time_s is None
    for _ in range(3):
        world.step_cycle()
    dt = world.sim.physics.time_step_s
    assert watch.first_time_s == pytest.approx(dt)
    assert watch.last_time_s == pytest.approx(world.time_s)
    touching_until = world.time_s
    pb.resetBasePositionAndOrientation(box, [0.0, 0.0, 1.0], [0, 0, 0, 1],
                                       physicsClientId=world.client)  # lifted off the ground
    world.step_cycle()
    assert watch.first_time_s == pytest.approx(dt)
    assert watch.last_time_s == pytest.approx(touching_until)


def test_a_contact_watch_does_not_count_a_near_miss_as_a_touch(world):
    """Bullet reports contact points of bodies within a few millimetres of each other, with
    no force: a ball resting 1 mm from a wall is not touching it; rolled into it, it is."""
    import pybullet as pb

    c, r = world.client, world.sim.ball.radius
    half = 0.05
    wall = pb.createMultiBody(0.0, pb.createCollisionShape(pb.GEOM_BOX, halfExtents=[half] * 3,
                                                           physicsClientId=c),
                              -1, [r + 0.001 + half, 0.0, half], physicsClientId=c)
    world.place_ball((0.0, 0.0))
    watch = world.watch_contact(world.ball_id, wall)
    for _ in range(10):
        world.step_cycle()
    assert pb.getContactPoints(world.ball_id, wall, physicsClientId=c)  # Bullet sees it near
    assert watch.first_time_s is None
    world.place_ball(tuple(world.ball_position()[:2]), (0.3, 0.0))
    for _ in range(10):
        world.step_cycle()
    assert watch.first_time_s is not None


def _ball_speed_after_a_push(world, gap_m: float, foot_speed: float = 1.0) -> float:
    """The ball's top speed after a 0.3 kg box driven at foot_speed (m/s) meets it, the box
    starting gap_m behind the ball's surface (a kicking foot, without the robot)."""
    import pybullet as pb

    c, r = world.client, world.sim.ball.radius
    world.place_ball((0.0, 0.0))
    box = pb.createCollisionShape(pb.GEOM_BOX, halfExtents=[0.05, 0.04, 0.015], physicsClientId=c)
    foot = pb.createMultiBody(0, -1, -1, [-r - 0.05 - gap_m, 0, r], linkMasses=[0.3],
                              linkCollisionShapeIndices=[box], linkVisualShapeIndices=[-1],
                              linkPositions=[[0, 0, 0]], linkOrientations=[[0, 0, 0, 1]],
                              linkInertialFramePositions=[[0, 0, 0]],
                              linkInertialFrameOrientations=[[0, 0, 0, 1]], linkParentIndices=[0],
                              linkJointTypes=[pb.JOINT_PRISMATIC], linkJointAxis=[[1, 0, 0]],
                              physicsClientId=c)
    pb.setJointMotorControl2(foot, 0, pb.VELOCITY_CONTROL, targetVelocity=foot_speed, force=50,
                             physicsClientId=c)
    top = 0.0
    for _ in range(4):
        world.step_cycle()
        top = max(top, world.ball_velocity()[0])
    pb.removeBody(foot, physicsClientId=c)
    return top


def test_a_kicked_ball_leaves_at_the_same_speed_wherever_the_physics_step_meets_it(world):
    # With a rigid contact the solver's penetration recovery made the ball leave at 1.0 to
    # 1.55 times the foot's speed, depending on how deep the foot had got within one step.
    speeds = [_ball_speed_after_a_push(world, gap) for gap in np.linspace(0.001, 0.006, 6)]
    assert np.std(speeds) < 0.05 and 1.0 < np.mean(speeds) < 1.5


def test_ball_bounces_off_a_goal_post(world):
    post_y = world.field.goal.width / 2 + world.field.goal.post_radius
    world.place_ball((4.0, post_y), (3.0, 0.0))
    back = []
    for _ in range(60):
        world.step_cycle()
        back.append(world.ball_velocity()[0])
    assert min(back) < -0.4  # came back (its forward spin then brakes it on the ground)
    assert world.ball_position()[0] < 4.5


def test_standing_robot_sensors(world, stand_angles):
    robot = world.add_robot("blue", 1, (0.0, 0.0), 0.0, stand_angles)
    robot.command(stand_angles)
    for _ in range(50):
        world.step_cycle()
    gyro, accel = robot.imu(0.02)
    assert np.linalg.norm(gyro) < 0.05
    assert accel == pytest.approx([0.0, 0.0, 9.81], abs=0.3)
    feet = robot.foot_forces()
    total = feet["left"].force_n[2] + feet["right"].force_n[2]
    assert total == pytest.approx(RobotModel().total_mass * 9.81, rel=0.03)
    assert feet["left"].force_n[2] > 15 and feet["right"].force_n[2] > 15


@pytest.mark.slow
def test_stand_holds_for_60_seconds_from_straight_legs(world, agent_spec, stand_spec, sim_spec):
    """The issue's bar: 60 s, no fall, torso tilt at most 3 degrees, reached from another pose."""
    from agent.agent import Agent, AgentConfig
    from sim.referee import Referee
    from sim.simulation import Simulation
    from sim.nao_urdf import load_body

    simulation = Simulation(world.field, sim_spec, load_body(),
                            Referee(world.field, 0.042, 100.0), seed=3)
    agent = Agent(AgentConfig(agent_spec, stand_spec, sim_spec.physics.cycle_s))
    player = simulation.add_player("blue", 1, "left", (-1.0, 0.0, 0.0),
                                   np.zeros(len(JOINT_NAMES)), agent)
    simulation.run(60.0)
    assert player.falls == 0
    assert math.degrees(player.max_tilt_rad) <= 3.0
    assert agent.behaviors.current.done()
    angles, _ = player.robot.joint_state()
    body = [i for i, n in enumerate(JOINT_NAMES) if not n.startswith("Head")]  # head control
    assert np.degrees(np.abs(angles - agent.behaviors.current.posture))[body].max() < 2.0
    simulation.close()
