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
  chain_limit: 2                  # follow-up motions per attempt after a roll (back -> front)
  # Lying on the front (chest down): push-up on the forearms (the front safe-fall posture lands
  # the robot propped on them), frog the legs in under the body with HipYawPitch, squat, stand.
  # Tuned in the simulator: first by a (1+1) evolution strategy on frames four on, then (issue 5,
  # second round) all frames' angles and durations by a (1+1) evolution strategy scoring success
  # and time of the whole get-up on ground truth after bench walk's forward pushes (seeds 0-4, 8).
  # The first frame sets every leg and head joint, so that the start does not depend on how the
  # robot landed (after the back roll the hips can be twisted). Angles within the joint limits of
  # shared/reference/nao_h25_v50.json.
  front:
    # push-up on bent elbows (the safe-fall posture already props the chest); head, hip twist and roll, ankle roll reset
    - duration_s: 0.400
      joints_deg: {HeadPitch: -22.3, LAnklePitch: 10.4, LElbowRoll: -78.6, LElbowYaw: -89.4, LHipPitch: -5.3, LKneePitch: -5.0, LShoulderPitch: 52.3, LShoulderRoll: 38.1, RAnklePitch: 8.4, RElbowRoll: 88.0, RElbowYaw: 94.5, RHipPitch: 0.0, RKneePitch: -5.0, RShoulderPitch: 59.6, RShoulderRoll: -38.6, HeadYaw: -7.1, LHipYawPitch: 0.0, RHipYawPitch: 3.7, LHipRoll: 0.0, RHipRoll: -2.5, LAnkleRoll: 0.0, RAnkleRoll: -4.6}
    # arms in under the shoulders
    - duration_s: 0.343
      joints_deg: {LShoulderRoll: -0.3, RShoulderRoll: -10.1}
    # elbows extend, chest up
    - duration_s: 0.600
      joints_deg: {LElbowRoll: -2.1, LShoulderPitch: 30.0, RElbowRoll: 2.1, RShoulderPitch: 26.9}
    # frog: hips rotated out (HipYawPitch), knees and feet pulled in
    - duration_s: 0.541
      joints_deg: {LAnklePitch: -50.5, LHipPitch: -71.9, LHipRoll: 45.0, LHipYawPitch: -63.5, LKneePitch: 80.7, RAnklePitch: -42.9, RHipPitch: -58.9, RHipRoll: -45.0, RHipYawPitch: -65.0, RKneePitch: 88.8}
    # arms push
    - duration_s: 0.267
      joints_deg: {LShoulderPitch: 52.7, RShoulderPitch: 57.0}
    # feet under the body, hips flexed: a wide squat
    - duration_s: 0.542
      joints_deg: {LHipPitch: -88.0, LHipRoll: 41.7, LHipYawPitch: -39.9, LShoulderPitch: 56.7, RHipPitch: -86.4, RHipRoll: -43.6, RHipYawPitch: -44.6, RShoulderPitch: 52.0}
    # legs in, torso up: the squat
    - duration_s: 0.112
      joints_deg: {LAnklePitch: 3.6, LHipPitch: -86.7, LHipRoll: 16.5, LHipYawPitch: -6.4, LKneePitch: 61.0, LShoulderPitch: 64.2, RAnklePitch: -8.1, RHipPitch: -87.6, RHipRoll: -14.9, RHipYawPitch: -0.1, RKneePitch: 63.5, RShoulderPitch: 76.7}
    # stand up
    - duration_s: 1.072
      joints_deg: {HeadPitch: -3.8, LAnklePitch: -32.0, LElbowRoll: -25.9, LElbowYaw: -93.3, LHipPitch: -16.5, LHipRoll: -1.6, LHipYawPitch: 2.4, LKneePitch: 46.9, LShoulderPitch: 98.2, LShoulderRoll: -8.7, RAnklePitch: -24.7, RElbowRoll: 18.7, RElbowYaw: 74.4, RHipPitch: -26.6, RHipRoll: 0.0, RHipYawPitch: -3.9, RKneePitch: 50.0, RShoulderPitch: 95.6, RShoulderRoll: -8.0}
  # Lying on the back (chest up): roll over onto the front, then the front get-up follows within
  # the same attempt (behaviors/getup.py: a motion that leaves the robot on another side is
  # followed by that side's motion). A sit-up does not work with these motors (3 N*m at the hips:
  # the torso rose to about 35 degrees, never over the feet). The three roll frames were found by
  # random search then a (1+1) evolution strategy on ground truth after bench walk's backward
  # pushes (score: reaching the front, and how fast): alone, they roll 20 of 20 pushes (seeds
  # 500-519) onto the front within about 1 s. The two flatten frames were searched the same way for
  # a flat prone torso at the end, the last frame by an evolution strategy on the success of the
  # whole get-up after the roll (seeds 500, 503, 507).
  # Status: does NOT get up yet -- bench walk: 0 of 20 after backward pushes. The roll works, but
  # the front get-up fails from the prone posture the roll leaves (arms and legs not where a front
  # fall leaves them): the last frame has to put the robot in the front fall's landing posture.
  back:
    # roll, 1/3: right knee to the chest, legs spread and twisted, head turned: wind up
    - duration_s: 0.150
      joints_deg: {RHipPitch: -86.8, RKneePitch: 109.9, RAnklePitch: -52.7, LHipPitch: -76.0, LKneePitch: 53.2, LAnklePitch: -35.7, RShoulderPitch: 19.5, RShoulderRoll: -6.2, LShoulderPitch: -20.4, LShoulderRoll: 56.1, RHipYawPitch: 38.5, LHipYawPitch: -5.7, RHipRoll: -44.2, LHipRoll: 37.1, RElbowRoll: 2.1, LElbowRoll: -2.1, HeadYaw: -83.0, LElbowYaw: 0.0, RElbowYaw: 0.0}
    # roll, 2/3: the legs swing and the arms fold: the pelvis and chest turn onto the side
    - duration_s: 0.183
      joints_deg: {RHipPitch: -1.3, RKneePitch: 103.6, RAnklePitch: -41.7, LHipPitch: 27.0, LKneePitch: 85.2, LAnklePitch: -44.0, RShoulderPitch: -41.3, RShoulderRoll: -14.7, LShoulderPitch: 82.4, LShoulderRoll: 4.9, RHipYawPitch: -30.7, LHipYawPitch: 35.7, RHipRoll: -32.5, LHipRoll: 24.1, RElbowRoll: 71.3, LElbowRoll: -83.8, HeadYaw: -42.1, LElbowYaw: 0.0, RElbowYaw: 0.0}
    # roll, 3/3: right arm swept back, head turned fully: over the side onto the front
    - duration_s: 0.309
      joints_deg: {RHipPitch: -47.6, RKneePitch: -5.0, RAnklePitch: 32.3, LHipPitch: 4.5, LKneePitch: 88.2, LAnklePitch: 9.3, RShoulderPitch: 119.0, RShoulderRoll: 17.9, LShoulderPitch: 65.1, LShoulderRoll: -8.3, RHipYawPitch: 42.0, LHipYawPitch: -44.0, RHipRoll: 9.0, LHipRoll: -18.1, RElbowRoll: 37.6, LElbowRoll: -18.3, HeadYaw: -119.0, LElbowYaw: 0.0, RElbowYaw: 0.0}
    # flatten, 1/2: the limbs trapped under the body come out
    - duration_s: 0.413
      joints_deg: {RHipPitch: 13.4, RKneePitch: 19.6, RAnklePitch: 38.7, LHipPitch: -10.8, LKneePitch: 71.0, LAnklePitch: 11.2, RShoulderPitch: -34.2, RShoulderRoll: -31.3, LShoulderPitch: -73.7, LShoulderRoll: 16.0, RHipYawPitch: 2.4, LHipYawPitch: 28.0, RHipRoll: -4.3, LHipRoll: 6.0, RElbowRoll: 61.1, LElbowRoll: -37.7, HeadYaw: 103.9, LElbowYaw: -26.7, RElbowYaw: -101.6}
    # flatten, 2/2: arms up and out: the chest settles flat on the ground
    - duration_s: 0.255
      joints_deg: {RHipPitch: 2.9, RKneePitch: -0.0, RAnklePitch: -55.2, LHipPitch: -14.8, LKneePitch: 88.8, LAnklePitch: 2.0, RShoulderPitch: -73.5, RShoulderRoll: -59.5, LShoulderPitch: -41.3, LShoulderRoll: 58.7, RHipYawPitch: -29.8, LHipYawPitch: -57.0, RHipRoll: -14.9, LHipRoll: -8.9, RElbowRoll: 7.8, LElbowRoll: -21.4, HeadYaw: 25.1, LElbowYaw: 15.5, RElbowYaw: -48.7}
    # arms forward under the chest (started from the front safe-fall posture, then tuned): the front get-up follows
    - duration_s: 0.385
      hold_s: 0.017
      joints_deg: {HeadPitch: 17.7, LShoulderPitch: 87.2, RShoulderPitch: 13.3, LShoulderRoll: 10.0, RShoulderRoll: -66.1, LElbowYaw: -106.3, RElbowYaw: 119.0, LElbowRoll: -45.0, RElbowRoll: 88.5, HeadYaw: 11.5, LHipYawPitch: 31.7, RHipYawPitch: -65.6, LHipRoll: 0.0, RHipRoll: -8.9, LHipPitch: -17.1, RHipPitch: 27.7, LKneePitch: 26.7, RKneePitch: 0.0, LAnklePitch: 17.7, RAnklePitch: 28.1, LAnkleRoll: -16.1, RAnkleRoll: 0.0, LWristYaw: -48.3, RWristYaw: -25.8}
  # Lying on a side: roll onto the back by swinging the upper arm and leg over.
  side_roll:
    - duration_s: 0.5
      joints_deg: {LShoulderPitch: 90.0, RShoulderPitch: 90.0, LShoulderRoll: 60.0, RShoulderRoll: -60.0,
                   LHipPitch: -40.0, RHipPitch: -40.0, LKneePitch: 40.0, RKneePitch: 40.0}
    - duration_s: 0.5
      hold_s: 0.5
      joints_deg: {LShoulderRoll: 10.0, RShoulderRoll: -10.0, LHipPitch: 0.0, RHipPitch: 0.0, LKneePitch: 0.0, RKneePitch: 0.0}
