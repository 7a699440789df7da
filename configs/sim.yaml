# The PyBullet world: physics step, motors, surfaces, the ball and the sensor noise model.
physics:
  time_step_s: 0.005       # 4 steps per 20 ms agent cycle
  steps_per_cycle: 4
  solver_iterations: 30
  # How much of a contact's penetration the solver removes per step. PyBullet's default (0.2)
  # leaves a standing NAO chattering on its sole boxes (gyro noise of 0.07 rad/s on average);
  # 0.8 lets it stand still (0.0004 rad/s) at no extra cost.
  contact_erp: 0.8
  gravity: -9.81

# Every joint tracks its position target with its own torque limit (max_torque) and speed
# limit (max_velocity) from configs/robot/nao_h25_v50.yaml: each physics step its motor is
# asked for a speed of position_gain_per_s times the position error, clamped to the limit.
motors:
  position_gain_per_s: 150.0
  # linear: the target a motor tracks runs from the last cycle's target to the new one over
  # the cycle's physics steps (the NAO's DCM interpolates between timed commands likewise);
  # step: the new target at once. With step the motors (time constant 7 ms) reached each
  # target early in the cycle and stopped: the joints moved in a staircase, and a kicking
  # foot's speed went 0.35 -> 0.9 m/s and back every cycle (forward kicks, probe at 5 ms).
  # Retuned for linear: the kick (configs/kick.yaml: timing, aim, power, the far kick) and the
  # get-up (configs/getup.yaml: evolved against the step, it fell to 36 of 40 get-ups; 40 of 40
  # again). Not retuned: the walk (bench walk seed 0: as before but sideways, 0.16 m/s
  # against 0.20).
  target_interpolation: linear

ground: {lateral_friction: 1.0, restitution: 0.0}
foot: {lateral_friction: 1.0, restitution: 0.0}
goal_post: {lateral_friction: 0.5, restitution: 0.6}

# The RoboCup 3D Simulation League ball. Its contact with the ground is our own
# (sim/ball_ground.py: a spring and damper, Coulomb friction, rolling resistance), not
# Bullet's; its contacts with robots and goal posts are Bullet's soft contact below.
# Damping stands for air drag.
ball:
  radius: 0.042
  mass: 0.026
  lateral_friction: 0.6
  # Bullet's ground contact kept up to four points in its manifold and dropped one only when it
  # had drifted 1.45 mm (its contact breaking threshold, 0.02 x 0.0727 m for this ball): a
  # rolling ball's stale points rode up its surface and braked it, so the roll depended on the
  # manifold's history. With it a ball started 0.5 % faster went up to 2.7 % shorter or
  # farther, and the distance grew as v^2.3 below 0.5 m/s and as v^0.6 above (/tmp probe, 26th
  # session: docs/measurements.md); two forward kicks that left the foot at 0.449 and 0.452
  # m/s went 1.090 and 1.156 m. PyBullet's global contactBreakingThreshold (0.2: one point, a
  # smooth roll) was tried in the 20th session and not kept: the robots share it.
  ground_contact: own
  rolling_friction: 0.0        # Bullet's (a lever arm, m): unused by the own contact
  # The own contact's torque c N r against the rolling: a rolling ball slows at 0.6 c g =
  # 0.077 m/s^2. Set so that the default forward kick rolls about as far as it did with
  # Bullet's contact (1.14 against 1.19 m, `kick --ball 0.15,-0.05 --direction 0 --no-walk
  # --seed 0`), which kept the kick's Table 1 and bench kick's positions as they were.
  rolling_resistance: 0.013
  spinning_friction: 0.0003    # a lever arm (m), about the vertical
  restitution: 0.5
  # Bullet's damping of a multibody: a force m v (k + k |v|) and a torque I w (k + k |w|). The
  # linear one, about a ball's air drag (rho Cd A / 2m = 0.06 per metre); the angular one,
  # quadratic in a small ball's fast spin (24 rad/s at 1 m/s), braked a roll as much as the
  # ground and has no physical reason: 0.
  linear_damping: 0.05
  angular_damping: 0.0
  # Bullet caps a body's speeds (its default 100 rad/s: this ball could not roll faster than
  # 4.2 m/s, and the own contact's friction then fought a lasting slip). The far kick's ball
  # left the foot at up to 1.6 m/s, the keyframe kick's at 2.1 m/s (50 rad/s rolling): only
  # bench world-model --measure-ball's 6 m/s roll met the cap.
  max_spin_radps: 1000.0
  # A soft contact (spring and damper) instead of the rigid one. With the rigid contact the
  # solver pushes the ball out of the foot by contact_erp of its penetration per step, and a
  # foot at 1 m/s penetrates up to 5 mm per step: the ball left at 1.0 to 1.55 times the foot's
  # speed, at random (std 0.16; 0.03 with this contact). The damping ratio 0.2 gives a bounce
  # like restitution 0.5 (which only a rigid contact uses). The own ground contact uses the
  # same spring and damper.
  contact_stiffness_npm: 300.0
  contact_damping_ratio: 0.2

sensors:
  enabled: true              # false switches every noise source off, for debugging
  joint_angle_sigma_deg: 0.05
  gyro_sigma_radps: 0.005
  accelerometer_sigma_mps2: 0.05
  force_sigma_n: 0.1
  # After SimSpark's RestrictedVisionPerceptor (the league's defaults): Gaussian noise of
  # distance proportional to distance, small angle noise, and a fixed per-robot calibration
  # error of the camera position drawn once, uniformly within +-calibration_error_m per axis.
  vision:
    update_cycles: 3         # one vision update every 3 cycles (60 ms)
    latency_cycles: 1        # a vision update describes the world one cycle earlier
    field_of_view_deg: 120
    distance_sigma_percent: 0.0965
    horizontal_sigma_deg: 0.1225
    vertical_sigma_deg: 0.1480
    calibration_error_m: 0.005
    max_distance_m: 40.0

say_max_chars: 20
# The referee (and every benchmark) counts a fall when the torso tilts past this angle, and
# the next fall only after the torso was back within upright_tilt_deg: a robot lying against
# another or a post, its tilt going back and forth across 50 deg, was counted 140 times in
# 8 s in a 30-minute match.
fallen_tilt_deg: 50.0
upright_tilt_deg: 30.0
