# The knees-bent ready posture, in degrees by joint name (manufacturer sign conventions).
# Legs: hip pitch + knee + ankle pitch = 0 keeps the soles flat under an upright torso.
posture_deg:
  HeadYaw: 0.0
  HeadPitch: 0.0
  LHipYawPitch: 0.0
  LHipRoll: 0.0
  LHipPitch: -25.0
  LKneePitch: 50.0
  LAnklePitch: -25.0
  LAnkleRoll: 0.0
  RHipYawPitch: 0.0
  RHipRoll: 0.0
  RHipPitch: -25.0
  RKneePitch: 50.0
  RAnklePitch: -25.0
  RAnkleRoll: 0.0
  LShoulderPitch: 90.0
  LShoulderRoll: 8.0
  LElbowYaw: -70.0
  LElbowRoll: -30.0
  LWristYaw: 0.0
  RShoulderPitch: 90.0
  RShoulderRoll: -8.0
  RElbowYaw: 70.0
  RElbowRoll: 30.0
  RWristYaw: 0.0
# The move to the posture is timed so that no joint exceeds this fraction of its maximum speed,
# and lasts at least min_transition_s; it follows a minimum-jerk profile.
transition_speed_fraction: 0.25
min_transition_s: 0.6
