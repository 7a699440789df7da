# The world model's estimators (schema: configs/world_model_schema.py).
# The field when the agent is not given its geometry: a preset name, or auto (recognised from
# the distances between the first landmarks seen together, among configs/field/*.yaml).
field: auto

body_frame:
  # Each cycle the torso tilt (the orientation filter's, propagated by its increments) moves this
  # fraction toward the tilt of the loaded sole, assumed flat on the ground. Walking in the
  # simulator: tilt error 1.4 deg mean (p95 3.2) against 16 deg for the IMU filter alone, whose
  # accelerometer correction is defeated by the walk's accelerations.
  tilt_gain: 0.2
  # The odometry's rotation: the support sole's yaw change (kinematic), the IMU heading's (imu),
  # or the gyroscope's yaw rate from cycle to cycle pulled toward the kinematic yaw by yaw_gain
  # per cycle (fused). Walking in the simulator, error over 3 cycles / 0.5 s / 1 s: kinematic
  # 2.7 / 3.1 / 5.5 deg (the support foot pivots), gyroscope 0.75 / 4.6 / 9.5 (sampled at the end
  # of each cycle, it misses half of a steady turn), fused 0.7 / 2.0 / 3.6.
  odometry_yaw: fused
  yaw_gain: 0.02
  # Standing, the joint sensors' noise makes the odometry jitter by a fraction of a millimetre
  # (bounded); motion is passed on once it exceeds this dead band, so standing still is exact.
  odometry_deadband_m: 0.0015
  odometry_deadband_deg: 0.15

ball:
  radius: 0.042            # the league's ball (m)
  # How a ball observation becomes a ground position (world_model/body_frame.py compares the
  # three on synthetic data: the measured point is best with the league's precise distances).
  on_ground_method: distance
  # Deceleration of the simulator's rolling ball vs its speed, fitted piecewise linear to rolls at
  # 0.3-6 m/s (`python run_agent.py bench world-model --measure-ball`, the own ground contact of
  # configs/sim.yaml, its spin no longer capped at 100 rad/s): stopping distances predicted
  # within 1.6 % (0.54 m from 0.3 m/s, 8.5 m from 1.5 m/s, 37 m from 6 m/s).
  rolling:
    speeds_mps:        [0.0, 0.05, 0.1, 0.2, 0.3, 0.5, 0.75, 1.0, 1.5, 2.0, 3.0, 4.0, 6.0]
    deceleration_mps2: [0.0768, 0.0784, 0.08, 0.0839, 0.0882, 0.0986, 0.1153, 0.1349, 0.1864, 0.2505, 0.4258, 0.6577, 1.2824]
  acceleration_sigma_mps2: 0.05
  acceleration_sigma_per_speed: 0.15
  distance_sigma_percent: 0.15
  angle_sigma_deg: 0.15
  tilt_sigma_deg: 0.3
  floor_sigma_m: 0.006
  odometry_translation_fraction: 0.1
  odometry_rotation_fraction: 0.05
  initial_speed_sigma_mps: 1.0
  gate_chi2: 16.0
  max_rejections: 3
  max_speed_mps: 12.0
  lost_after_s: 10.0
  # While walking and localised, the ball's robot frame moves by the pose estimate's change (the
  # odometry's yaw misses the torso's wobble, vision sees it), unless that change departs from
  # the odometry by more than this (a relocalisation).
  frame_jump_m: 0.05
  frame_jump_deg: 3.0

localisation:
  # Noise of a seen point put in the robot frame (landmarks, line ends).
  vision: {distance_sigma_percent: 0.15, angle_sigma_deg: 0.2, tilt_sigma_deg: 0.5,
           floor_sigma_m: 0.01}
  # Odometry noise per cycle: sigma = base + fraction * motion (base only while moving).
  # Walking in the simulator the kinematic odometry errs by 3 deg and 2 cm over 0.5 s: the torso
  # wobbles in yaw and the support foot pivots.
  odometry_translation_fraction: 0.25
  odometry_rotation_fraction: 0.5
  odometry_base_sigma_m: 0.001
  odometry_base_sigma_deg: 0.5
  landmark_gate_chi2: 25.0
  line_gate_chi2: 20.0
  line_min_length_m: 0.15
  line_max_distance_m: 0.5
  line_max_angle_deg: 15.0
  line_max_range_m: 5.0
  line_max_count: 6
  line_every_updates: 4
  line_end_margin_m: 0.3
  # Relocalisation: landmarks of the last window, aligned with the field.
  relocalise_window_s: 2.0
  relocalise_max_residual_m: 0.15
  relocalise_min_spread_m: 1.0
  lost_after_rejected_updates: 4
  reset_sigma_m: 0.05
  reset_sigma_deg: 2.0
  after_fall_sigma_m: 0.2
  after_fall_sigma_deg: 20.0
  localised_max_sigma_m: 0.3

players:
  vision: {distance_sigma_percent: 0.15, angle_sigma_deg: 0.2, tilt_sigma_deg: 0.5,
           floor_sigma_m: 0.03}
  merge_distance_m: 0.3
  forget_after_s: 3.0
  heard_forget_after_s: 2.0

head:
  # Track: the camera axis this far above the ball (the 120 deg view then holds the ball low and
  # the horizon, where posts and flags are).
  ball_pitch_offset_deg: 25.0
  ball_lost_after_s: 0.6
  # Glance: when fewer than min_landmarks were in the last recent_views vision updates, or the
  # localisation is unsure, turn the head to the direction that shows the most landmarks
  # (keeping the ball in view when it can), hold, and come back.
  min_landmarks: 2
  recent_views: 8
  glance_period_s: 1.5
  glance_hold_s: 0.15
  glance_timeout_s: 1.0
  arrive_tolerance_deg: 6.0
  view_half_angle_deg: 50.0
  localisation_sigma_m: 0.08
  # Scan: ball unknown or robot lost.
  scan_speed_radps: 0.8
  # The targets never move faster than this: a fast head throws the walking robot off balance.
  max_speed_radps: 1.0
  scan_yaw_deg: 110.0
  scan_pitch_deg: [29.0, 0.0]   # first sweep as low as the head goes: a ball at the feet (0.14 m ahead) is in view
  max_yaw_deg: 119.0
  pitch_limits_deg: [-38.0, 29.0]
