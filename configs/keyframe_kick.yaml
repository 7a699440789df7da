# The keyframe kick (behaviors/keyframe_kick.py), the baseline the omnidirectional kick is
# measured against (`bench compare-kicks`), and its preparation (behaviors/ball_approach.py).
# Schema: configs/keyframe_schema.py. Angles in degrees by joint name (manufacturer signs).
#
# The motion kicks with the right foot, standing on the left (mirrored for the left foot). Its
# leg angles were first solved with the leg IK (behaviors/kick/body.py) for these sole poses in
# the support sole's frame, the CoM kept 1 cm inward of the support sole's centre and the pelvis
# 0.21 m high: lean (both feet down), lift (kicking sole 5 cm back, 5 cm up), strike (10 cm
# ahead, 3.5 cm up), return (4 cm up), then tuned in the simulator.
motion:
  - duration_s: 0.6          # lean: the CoM over the left foot
    joints_deg: {LHipYawPitch: 0.0, LHipRoll: -19.1, LHipPitch: -27.1, LKneePitch: 61.0, LAnklePitch: -33.8, LAnkleRoll: 19.1,
                 RHipYawPitch: 0.0, RHipRoll: -19.1, RHipPitch: -27.1, RKneePitch: 61.0, RAnklePitch: -33.8, RAnkleRoll: 19.1}
  - duration_s: 0.3          # lift the right foot, drawn back
    hold_s: 0.1
    joints_deg: {LHipYawPitch: 1.2, LHipRoll: -19.5, LHipPitch: -25.3, LKneePitch: 59.8, LAnklePitch: -35.4, LAnkleRoll: 19.5,
                 RHipYawPitch: 1.2, RHipRoll: -26.1, RHipPitch: -16.5, RKneePitch: 87.7, RAnklePitch: -68.0, RAnkleRoll: 22.8}
  - duration_s: 0.12         # strike (no balance feedback: it would move the foot off its path)
    interpolation: linear
    balance: false
    joints_deg: {LHipYawPitch: -5.0, LHipRoll: -19.5, LHipPitch: -29.6, LKneePitch: 60.9, LAnklePitch: -29.5, LAnkleRoll: 19.5,
                 RHipYawPitch: -5.0, RHipRoll: -27.3, RHipPitch: -61.4, RKneePitch: 53.2, RAnklePitch: 8.7, RAnkleRoll: 22.8}
  - duration_s: 0.35         # return above its place
    joints_deg: {LHipYawPitch: 0.1, LHipRoll: -19.1, LHipPitch: -27.9, LKneePitch: 61.0, LAnklePitch: -33.2, LAnkleRoll: 19.1,
                 RHipYawPitch: 0.1, RHipRoll: -24.6, RHipPitch: -44.1, RKneePitch: 94.5, RAnklePitch: -50.4, RAnkleRoll: 22.8}
  - duration_s: 0.35         # foot down
    joints_deg: {LHipYawPitch: 0.0, LHipRoll: -19.1, LHipPitch: -27.1, LKneePitch: 61.0, LAnklePitch: -33.8, LAnkleRoll: 19.1,
                 RHipYawPitch: 0.0, RHipRoll: -19.1, RHipPitch: -27.1, RKneePitch: 61.0, RAnklePitch: -33.8, RAnkleRoll: 19.1}
  - duration_s: 0.6          # back to the stand posture
    joints_deg: {LHipYawPitch: 0.0, LHipRoll: 0.0, LHipPitch: -25.0, LKneePitch: 50.0, LAnklePitch: -25.0, LAnkleRoll: 0.0,
                 RHipYawPitch: 0.0, RHipRoll: 0.0, RHipPitch: -25.0, RKneePitch: 50.0, RAnklePitch: -25.0, RAnkleRoll: 0.0}

# Aligned: the ball at (ball_x_m, ball_y_m) in the robot frame (right foot; y mirrored for the
# left), within the window, and the robot facing the kick direction within the tolerance.
# Teams align to about 5 degrees and a few centimetres.
alignment:
  ball_x_m: 0.17
  ball_y_m: -0.05
  window_x_m: 0.025
  window_y_m: 0.012
  angle_tolerance_deg: 5.0
  aim_offset_deg: -2.5        # the kick goes this much left of the foot's heading: aim right

# The walk to the alignment (behaviors/ball_approach.py): around the ball at orbit_radius_m,
# facing it, while more than direct_within_deg (bearing seen from the ball) from the aligned
# pose, then straight in; walk_to_pose settings (configs/walk.yaml) for this walk.
approach:
  orbit:
    orbit_radius_m: 0.3
    direct_within_deg: 30.0
    orbit_step_deg: 40.0
  smoothing_s: 0.5             # two steps: one sway to each side
  # The walk stops as soon as the smoothed pose is aligned within this fraction of the window
  # and the heading tolerance (the stop itself moves the robot by a centimetre or two); the
  # alignment is then checked standing. Without it the walk crept for up to 25 s trying to
  # close the last 1.5 cm in x while its heading swayed by +-5 deg.
  stop_within_fraction: 0.6
  walk_to_pose:
    position_tolerance_m: 0.012
    angle_tolerance_deg: 3.0
    position_gain_per_s: 1.5
    angle_gain_per_s: 1.0
    slow_down_distance_m: 0.15
    min_speed_fraction: 0.1
    face_target_beyond_m: 5.0     # never turn away from the ball: walk omnidirectionally
    align_within_m: 5.0
    hysteresis: 5.0               # once there, stop (and check the alignment standing)
  max_attempts: 6
  timeout_s: 25.0
# The kick starts only once the torso is steady (IMU) for hold_s: started while the body
# still swayed from the walk's stop, the open-loop motion fell.
steady:
  max_tilt_deg: 3.0
  max_rate_radps: 0.1
  hold_s: 0.3
# Teams' keyframe motions balance on the gyroscope; this one turns the support ankle against
# the torso's tilt and its rate, as the omnidirectional kick does outside its swing (same
# gains). Open loop, 1 kick in 10 from the ideal place fell over the support foot's outer
# edge after the foot came down (bench compare-kicks, straight trials, seed 0).
balance:
  ankle_gain: 0.3
  ankle_damping_s: 0.03
foot: auto
