# Fall detection, safe fall (behaviors/fall.py) and get-up keyframes (behaviors/getup.py).
# Schema: configs/walk_schema.py (GetupConfig). Angles in degrees by joint name, manufacturer signs.
fall:
  falling_tilt_deg: 30.0          # a tilt beyond this that is still growing ...
  falling_tilt_rate_radps: 0.5    # ... faster than this means a fall is under way
  certain_tilt_deg: 45.0          # beyond this the robot is falling whatever the rate
  lying_tilt_deg: 60.0            # lying: tilted beyond this ...
  lying_still_radps: 0.3          # ... and turning slower than this ...
  lying_still_s: 0.3              # ... for this long
  max_fall_s: 3.0                 # the safe fall gives up waiting after this
  posture_blend_s: 0.15           # time to reach the protective posture
  # Falling forward: arms forward and bent to take the impact, head back, hips and knees bent.
  front_posture_deg:
    HeadPitch: -30.0
    LShoulderPitch: 0.0
    RShoulderPitch: 0.0
    LShoulderRoll: 10.0
    RShoulderRoll: -10.0
    LElbowYaw: -90.0
    RElbowYaw: 90.0
    LElbowRoll: -45.0
    RElbowRoll: 45.0
  # Falling backward: arms behind with the elbows bent to catch the body, hips and knees bent
  # to land on the seat with the feet on the ground, chin tucked.
  back_posture_deg:
    HeadPitch: 25.0
    LShoulderPitch: 119.0
    RShoulderPitch: 119.0
    LShoulderRoll: 15.0
    RShoulderRoll: -15.0
    LElbowYaw: -90.0
    RElbowYaw: 90.0
    LElbowRoll: -60.0
    RElbowRoll: 60.0
    LHipPitch: -70.0
    RHipPitch: -70.0
    LKneePitch: 100.0
    RKneePitch: 100.0
    LAnklePitch: -40.0
    RAnklePitch: -40.0

getup:
  success_tilt_deg: 20.0          # upright at the end when the IMU tilt is below this
  retry_limit: 2                  # further attempts after a failed one
  # Lying on the front (chest down): push-up on the forearms (the front safe-fall posture lands
  # the robot propped on them), frog the legs in under the body with HipYawPitch, squat, stand.
  # Tuned in the simulator: frames from the fourth on by a (1+1) evolution strategy on
  # ground-truth success from simulated forward falls (bench walk's pushes).
  front:
    - duration_s: 0.4   # push-up on bent elbows (the safe-fall posture already props the chest)
      joints_deg: {HeadPitch: -20.0, LAnklePitch: 0.0, LElbowRoll: -88.0, LElbowYaw: -90.0, LHipPitch: 0.0, LKneePitch: 0.0, LShoulderPitch: 60.0, LShoulderRoll: 40.0, RAnklePitch: 0.0, RElbowRoll: 88.0, RElbowYaw: 90.0, RHipPitch: 0.0, RKneePitch: 0.0, RShoulderPitch: 60.0, RShoulderRoll: -40.0}
    - duration_s: 0.4   # arms in under the shoulders
      joints_deg: {LShoulderRoll: 10.0, RShoulderRoll: -10.0}
    - duration_s: 0.6   # elbows extend, chest up
      joints_deg: {LElbowRoll: -2.0, LShoulderPitch: 30.0, RElbowRoll: 2.0, RShoulderPitch: 30.0}
    - duration_s: 0.584   # frog: hips rotated out (HipYawPitch), knees and feet pulled in
      joints_deg: {LAnklePitch: -42.9, LHipPitch: -62.4, LHipRoll: 45.3, LHipYawPitch: -65.6, LKneePitch: 88.8, RAnklePitch: -42.9, RHipPitch: -62.4, RHipRoll: -45.3, RHipYawPitch: -65.6, RKneePitch: 88.8}
    - duration_s: 0.226   # arms push
      joints_deg: {LShoulderPitch: 48.0, RShoulderPitch: 48.0}
    - duration_s: 0.719   # feet under the body, hips flexed: a wide squat
      joints_deg: {LHipPitch: -88.0, LHipRoll: 41.7, LHipYawPitch: -42.6, LShoulderPitch: 52.0, RHipPitch: -88.0, RHipRoll: -41.7, RHipYawPitch: -42.6, RShoulderPitch: 52.0}
    - duration_s: 0.112   # legs in, torso up: the squat
      joints_deg: {LAnklePitch: -0.4, LHipPitch: -86.7, LHipRoll: 20.0, LHipYawPitch: -10.9, LKneePitch: 63.5, LShoulderPitch: 64.2, RAnklePitch: -0.4, RHipPitch: -86.7, RHipRoll: -20.0, RHipYawPitch: -10.9, RKneePitch: 63.5, RShoulderPitch: 64.2}
    - duration_s: 1.06   # stand up
      joints_deg: {HeadPitch: 0.0, LAnklePitch: -25.0, LElbowRoll: -30.0, LElbowYaw: -70.0, LHipPitch: -25.0, LHipRoll: 0.0, LHipYawPitch: 0.0, LKneePitch: 50.0, LShoulderPitch: 90.0, LShoulderRoll: 8.0, RAnklePitch: -25.0, RElbowRoll: 30.0, RElbowYaw: 70.0, RHipPitch: -25.0, RHipRoll: 0.0, RHipYawPitch: 0.0, RKneePitch: 50.0, RShoulderPitch: 90.0, RShoulderRoll: -8.0}
  # Lying on the back (chest up): a momentum sit-up. Status: does NOT work yet -- the torso rises
  # to about 35 degrees but never gets over the feet (see the closing notes of issue 5).
  back:
    - duration_s: 0.3   # legs up, arms forward
      joints_deg: {HeadPitch: 25.0, LShoulderPitch: 60.0, RShoulderPitch: 60.0, LShoulderRoll: 5.0, RShoulderRoll: -5.0, LElbowYaw: 0.0, RElbowYaw: 0.0, LElbowRoll: -2.0, RElbowRoll: 2.0, LHipPitch: -88.0, RHipPitch: -88.0, LKneePitch: 0.0, RKneePitch: 0.0, LAnklePitch: 0.0, RAnklePitch: 0.0}
    - duration_s: 0.2   # legs swing down fast, arms push behind: the torso rises
      joints_deg: {LShoulderPitch: 119.0, RShoulderPitch: 119.0, LHipPitch: 0.0, RHipPitch: 0.0}
    - duration_s: 0.3   # tuck: knees to the chest, arms forward
      joints_deg: {LKneePitch: 121.0, RKneePitch: 121.0, LAnklePitch: -68.0, RAnklePitch: -68.0, LHipPitch: -88.0, RHipPitch: -88.0, LShoulderPitch: 0.0, RShoulderPitch: 0.0}
    - duration_s: 0.5   # squat
      joints_deg: {LHipPitch: -60.0, RHipPitch: -60.0}
    - duration_s: 1.0   # stand up
      joints_deg: {LShoulderPitch: 90.0, RShoulderPitch: 90.0, LShoulderRoll: 8.0, RShoulderRoll: -8.0, LElbowYaw: -70.0, RElbowYaw: 70.0, LElbowRoll: -30.0, RElbowRoll: 30.0, LHipPitch: -25.0, RHipPitch: -25.0, LKneePitch: 50.0, RKneePitch: 50.0, LAnklePitch: -25.0, RAnklePitch: -25.0, HeadPitch: 0.0, LHipYawPitch: 0.0, RHipYawPitch: 0.0, LHipRoll: 0.0, RHipRoll: 0.0, LAnkleRoll: 0.0, RAnkleRoll: 0.0}
  # Lying on a side: roll onto the back by swinging the upper arm and leg over.
  side_roll:
    - duration_s: 0.5
      joints_deg: {LShoulderPitch: 90.0, RShoulderPitch: 90.0, LShoulderRoll: 60.0, RShoulderRoll: -60.0,
                   LHipPitch: -40.0, RHipPitch: -40.0, LKneePitch: 40.0, RKneePitch: 40.0}
    - duration_s: 0.5
      hold_s: 0.5
      joints_deg: {LShoulderRoll: 10.0, RShoulderRoll: -10.0, LHipPitch: 0.0, RHipPitch: 0.0, LKneePitch: 0.0, RKneePitch: 0.0}
