# The omnidirectional walk (behaviors/walk) and walk-to-pose (behaviors/walk_to_pose.py).
# Schema: configs/walk_schema.py. SI units unless a key says otherwise (*_deg).
walk:
  # Commanded velocities are clipped to these maxima (and combinations scaled, see below)
  # and approached with these accelerations (per axis; slowing down may be faster).
  limits:
    max_forward_mps: 0.35
    max_backward_mps: 0.25
    max_sideways_mps: 0.2
    max_turn_radps: 1.4
    acceleration_mps2: 0.5
    angular_acceleration_radps2: 1.0
    deceleration_factor: 1.5     # deceleration = this x acceleration
    combination_norm: 1.0        # combined commands: |vx/max|^p + |vy/max|^p + |w/max|^p <= 1
  timing:
    step_duration_s: 0.25        # one step (double support + swing)
    double_support_fraction: 0.1 # of each step, both feet down while the ZMP moves across
    start_delay_s: 0.4           # from rest, the first step waits this long, so that the preview
                                 # controller sees the ZMP shift coming (no outward ZMP swing)
    start_shift_s: 0.3           # first double support from rest: the CoM moves over the support foot
    start_hold_s: 0.1            # ... and stays on the support foot this long before the first lift
    stop_shift_s: 0.3            # after the last step: the ZMP returns between the feet
    rest_settle_s: 0.2           # then the walk waits this long before reporting rest
    start_blend_s: 0.4           # from the measured joints to the walk's posture when starting
  stance:
    foot_separation_m: 0.10      # nominal distance between the sole centres (hip joints: 0.10)
    pelvis_height_m: 0.235       # pelvis above the ground (stand posture: 0.229)
    torso_pitch_deg: 0.0         # forward lean of the torso
    torso_pitch_per_mps_deg: 0 # extra lean per m/s of forward speed
    zmp_offset_x_m: 0.015        # ZMP reference ahead of the ankle, sole frame (the sole spans
                                 # -0.048..+0.088 m; the walk's falls are backward tips: at 0.01
                                 # 0.33 m/s forward held on 5 of 8 seeds, here 7 of 8, at 0.02 none)
    zmp_inward_m: 0.01          # ZMP reference toward the other foot, sole frame
  swing:
    height_m: 0.02              # swing foot lift
    height_per_mps: 0.01         # extra lift per m/s of walking speed
    landing_fraction: 0.85        # horizontal motion ends at this fraction of the swing
    touchdown_fraction: 0.9      # the foot is down (on its footstep) from this fraction of the swing
    height_shape: 0.5            # height = lift * sin(pi s)^shape (s: swing phase); < 1 lifts faster
  # Kajita's preview control of the cart-table model (zmp_preview.py).
  preview:
    horizon_s: 1.2               # preview window
    gravity_mps2: 9.81
    error_weight: 1.0            # Q: weight of the ZMP error
    input_weight: 1e-6         # R: weight of the CoM jerk
    riccati_max_iterations: 100000
    riccati_tolerance: 1.0e-10   # relative change of P at convergence
    com_model_iterations: 1      # Pinocchio CoM updates of the pelvis->CoM offset per cycle
  # IMU feedback: joint corrections (rad) per rad/s of the filtered torso angular rate, and
  # per rad of torso tilt beyond a dead band; beyond give_way_tilt_deg the walk may be
  # interrupted at once (the fall behavior takes over).
  balance:
    gyro_filter: 0.5             # low-pass: weight of the new sample
    ankle_pitch_per_radps: 0.03
    ankle_roll_per_radps: 0.07
    ankle_roll_sideways_extra_per_radps: 0.0  # added in proportion to the sideways speed
    hip_pitch_per_radps: 0
    hip_roll_per_radps: 0
    tilt_pitch_gain: 0
    tilt_roll_gain: 0
    tilt_deadband_deg: 0
    give_way_tilt_deg: 35.0
    # Step adjustment (capture-point-like, while the foot swings; the footstep moves in its own
    # sole frame): along the foot by the pitch gains times the torso pitch beyond the lean
    # (less step_pitch_deadband_deg) and its rate, at most step_adjust_max_m; and sideways
    # toward the side the torso rolls to (only outward, away from the support foot) by the roll
    # gains, at most step_adjust_max_lateral_m, weighted by the planned sideways speed:
    # |vy| / step_roll_full_sideways_mps, at most 1 (off walking straight or turning on the
    # spot: there it made the 0.33 m/s forward walk fall on 3 of 4 seeds). The pitch adjustment
    # is off: at 0.2 m/rad (even beyond a 4 deg dead band) that walk fell on 7 of 8 seeds (3 of 8
    # without it).
    step_pitch_gain_m_per_rad: 0
    step_pitch_rate_gain_m_per_radps: 0
    step_adjust_max_m: 0.03
    step_pitch_deadband_deg: 0
    step_roll_gain_m_per_rad: 0.07
    step_roll_rate_gain_m_per_radps: 0   # the filtered rate made it worse (tried 0.01-0.03)
    step_adjust_max_lateral_m: 0.03
    step_roll_full_sideways_mps: 0.05
    # Heading hold: the IMU heading is steered toward the integral of the commanded turn rate
    # (feet slip in yaw), adding at most heading_correction_max_radps to the turn command.
    heading_gain_per_s: 1.0
    heading_correction_max_radps: 0.3
    heading_hold_max_turn_radps: 0.1   # only for commands turning slower than this
  # Foot force sensors for step timing: a swing foot that meets the ground (load above
  # contact_n) after this fraction of its swing ends the step early.
  foot_forces:
    enabled: true
    contact_n: 5.0
    earliest_landing_fraction: 0.8
  arms:
    shoulder_pitch_deg: 90.0
    shoulder_roll_deg: 10.0
    elbow_roll_deg: 30.0
    swing_per_m: 2.0             # shoulder pitch (rad) per m of foot offset (opposite leg)

walk_to_pose:
  position_tolerance_m: 0.05     # done within this distance ...
  angle_tolerance_deg: 10.0      # ... and this heading error
  position_gain_per_s: 1.5       # commanded speed per m of remaining distance
  angle_gain_per_s: 1.5          # commanded turn rate per rad of heading error
  slow_down_distance_m: 0.4      # below this distance the speed limit falls linearly ...
  min_speed_fraction: 0.25       # ... to this fraction of the maximum
  face_target_beyond_m: 0.8      # farther than this, turn toward the target while walking
  align_within_m: 0.3            # nearer than this, turn to the final heading
  hysteresis: 2.0                # once done, restart only beyond this factor of the tolerances
  # Keeping clear of other robots, when the caller gives them (the match's players do): 12 of
  # the 14 falls in the first half of the default match (seed 0) came with another robot's
  # centre within 0.39-0.50 m: two players at the ball, or one walking into a robot that was
  # getting up. The approach to a robot is reduced from obstacle_influence_m and stopped at
  # obstacle_stop_m (centre to centre); what is taken out becomes a sidestep round it.
  obstacle_stop_m: 0.4
  obstacle_influence_m: 0.8

# `python run_agent.py bench walk`: measured on the simulator's ground truth.
bench:
  field: sim3d                   # the 30 x 20 m pitch: long walks stay clear of the goals
  settle_s: 1.0                  # stand still before each trial
  ramp_s: 3.0                    # walk this long before the measurement window (acceleration)
  hold_s: 10.0                   # each speed must be held this long without a fall
  # Commands tried for each maximum (the highest measured speed without a fall is reported).
  forward_commands_mps: [0.3, 0.33, 0.35]
  backward_commands_mps: [0.2, 0.25]
  sideways_commands_mps: [0.15, 0.175, 0.2]
  turn_commands_radps: [1.2, 1.3, 1.4]
  soak_s: 300.0                  # random-command soak (--soak-s shortens it)
  soak_change_min_s: 2.0         # a new random command every 2 to 5 s ...
  soak_change_max_s: 5.0
  soak_stop_probability: 0.15    # ... which is "stand still" with this probability
  getup_trials_per_side: 20      # pushed over forward, and backward
  push_min_radps: 3.0            # the push: an angular velocity about the feet, drawn in this range
  push_max_radps: 4.5
  push_spread_deg: 20.0          # push direction within this angle of straight forward / backward
  getup_timeout_s: 20.0          # a get-up must be done within this time of the fall
  upright_tilt_deg: 15.0         # up = torso tilt below this ...
  upright_height_fraction: 0.85  # ... with the torso at least this fraction of its standing height ...
  upright_hold_s: 1.0            # ... for this long
