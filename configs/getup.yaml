# Fall detection, safe fall (behaviors/fall.py) and get-up keyframes (behaviors/getup.py).
# Schema: configs/walk_schema.py (GetupConfig). Angles in degrees by joint name, manufacturer signs.
fall:
  falling_tilt_deg: 30.0          # a tilt beyond this that is still growing ...
  falling_tilt_rate_radps: 0.5    # ... faster than this means a fall is under way
  certain_tilt_deg: 45.0          # beyond this the robot is falling whatever the rate
  lying_tilt_deg: 60.0            # lying: tilted beyond this ...
  lying_still_radps: 0.3          # ... and turning slower than this ...
  lying_still_s: 0.1              # ... for this long. 0.3 before: after a back fall the robot
  # rocks on its seat for about 0.9 s and the get-up waited 0.3 s more; with 0.1, bench walk's get-ups
  # (seeds 0-7, 320) took 5.50 s on average instead of 5.77 (back 6.33 s instead of 6.53), none failed.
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
  # On the front with the IMU tilt beyond this: flat on the chest, so front_flat plays before
  # front. Measured IMU tilts on trial seeds 2000-2019, 2500-2519: landed from a front fall
  # 79.8-86.9 degrees (propped on the forearms); flat on the chest after a failed attempt 92.6-101
  # (the back get-up does not decide by the tilt: see there).
  front_flat_tilt_deg: 90.0
  # Lying on the front (chest down): push-up on the forearms (the front safe-fall posture lands
  # the robot propped on them), frog the legs in under the body with HipYawPitch, squat, stand.
  # Tuned in the simulator: first by a (1+1) evolution strategy on frames four on, then (issue 5,
  # second round) all frames' angles and durations by a (1+1) evolution strategy scoring success
  # and time of the whole get-up on ground truth after bench walk's forward pushes (seeds 0-4, 8),
  # then (issue 5, third round) all frames again by a (1+1) evolution strategy with small steps,
  # scored on forward pushes with trial seeds 2010-2017, 3008, 3011 (most of them failures before:
  # falling onto the face in the squat) together with the whole back get-up (seeds 2500-2503),
  # which chains this motion. With the angles as stored here (rounded to 0.1 degree): 19/20 on
  # trial seeds 2000-2019, 20/20 on 3000-3019 (mean 4.5 s); with front_flat for the retries (fourth
  # round) 20/20 on both (4.9 s, 4.5 s); bench walk in the back motion's comment.
  # Fifth round, when the simulator's motors came to interpolate each cycle's target over the
  # cycle (configs/sim.yaml motors.target_interpolation; these frames had been evolved against
  # targets reached at once, and bench walk --seed 0 fell to 36/40, mean 7.6 s): the frog, arms
  # push, wide squat and squat frames (angles and durations, 36 numbers) by a (1+1) evolution
  # strategy (steps 2 deg and 0.03 s, one-fifth rule) scoring success within 12 s and time on
  # ground truth after backward pushes (trial seeds 2500-2511) and forward ones (2000-2005);
  # 67 candidates, the best 18/18 in 5.55 s on average (10/18, 12.9 s before), kept over the best
  # of 125 (5.40 s): on held-out seeds faster on average (5.34 against 5.53 s) and in the worst
  # case (10.3 against 16.5 s; bench walk in the back motion's comment).
  # The first frame sets every leg and head joint, so that the start does not depend on how the
  # robot landed (after the back roll the hips can be twisted). Angles within the joint limits of
  # shared/reference/nao_h25_v50.json. From a flat prone posture (a failed attempt) this motion
  # alone does not get up: front_flat (below) first lifts the chest onto the forearms.
  front:
    # push-up on bent elbows (the safe-fall posture already props the chest); head, hip twist and roll, ankle roll reset
    - duration_s: 0.392
      joints_deg: {HeadPitch: -18.6, LAnklePitch: 10.7, LElbowRoll: -78.6, LElbowYaw: -89.1, LHipPitch: -4.0, LKneePitch: -5.2, LShoulderPitch: 50.9, LShoulderRoll: 35.4, RAnklePitch: 8.4, RElbowRoll: 84.1, RElbowYaw: 94.5, RHipPitch: 0.0, RKneePitch: -3.1, RShoulderPitch: 58.0, RShoulderRoll: -38.7, HeadYaw: -5.2, LHipYawPitch: -1.2, RHipYawPitch: 1.8, LHipRoll: 1.2, RHipRoll: 2.8, LAnkleRoll: -0.6, RAnkleRoll: -4.3}
    # arms in under the shoulders
    - duration_s: 0.351
      joints_deg: {LShoulderRoll: -2.3, RShoulderRoll: -12.2}
    # elbows extend, chest up
    - duration_s: 0.527
      joints_deg: {LElbowRoll: -2.1, LShoulderPitch: 28.8, RElbowRoll: 2.1, RShoulderPitch: 25.4}
    # frog: hips rotated out (HipYawPitch), knees and feet pulled in
    - duration_s: 0.465
      joints_deg: {LAnklePitch: -46.3, LHipPitch: -76.1, LHipRoll: 43.8, LHipYawPitch: -65.6, LKneePitch: 85.2, RAnklePitch: -45.5, RHipPitch: -63.2, RHipRoll: -43.4, RHipYawPitch: -65.6, RKneePitch: 88.7}
    # arms push
    - duration_s: 0.234
      joints_deg: {LShoulderPitch: 57.7, RShoulderPitch: 64.9}
    # feet under the body, hips flexed: a wide squat
    - duration_s: 0.503
      joints_deg: {LHipPitch: -88.0, LHipRoll: 42.8, LHipYawPitch: -37.2, LShoulderPitch: 54.0, RHipPitch: -87.0, RHipRoll: -38.8, RHipYawPitch: -45.6, RShoulderPitch: 47.9}
    # legs in, torso up: the squat
    - duration_s: 0.107
      joints_deg: {LAnklePitch: 7.5, LHipPitch: -84.8, LHipRoll: 19.9, LHipYawPitch: -4.4, LKneePitch: 61.0, LShoulderPitch: 64.3, RAnklePitch: -14.1, RHipPitch: -84.9, RHipRoll: -18.5, RHipYawPitch: 9.2, RKneePitch: 61.3, RShoulderPitch: 77.9}
    # stand up
    - duration_s: 1.072
      joints_deg: {HeadPitch: -3.2, LAnklePitch: -32.0, LElbowRoll: -22.2, LElbowYaw: -94.2, LHipPitch: -24.4, LHipRoll: 0.1, LHipYawPitch: 3.3, LKneePitch: 51.6, LShoulderPitch: 99.5, LShoulderRoll: -6.9, RAnklePitch: -22.6, RElbowRoll: 18.7, RElbowYaw: 74.6, RHipPitch: -26.6, RHipRoll: 0.2, RHipYawPitch: -5.2, RKneePitch: 50.0, RShoulderPitch: 95.6, RShoulderRoll: -8.0}
  # Lying on the front flat on the chest (a failed attempt, which ends in the stand-up frame's
  # posture face down; or the back get-up's roll): lift the chest onto the forearms, into the
  # posture the front get-up starts from, then the front frames follow in the same motion
  # (behaviors/getup.py). Arms out to the sides with the legs nearly straight (so that the arms can
  # go overhead along the ground from along the body), the arms swept overhead while still out
  # to the sides, then in over the head, then the shoulders pitch
  # down while the elbows bend: the chest rises onto the forearms (the shoulders' 1.3 N*m suffice
  # with the elbows as pivots). The sweep (the second frame) came in the fifth round of the front
  # motion (see there and the frame's comment); the figures below were measured before it, with
  # the motors' targets reached at once. The last two frames are the ones the back get-up ended with in the
  # third round, found there by a (1+1) evolution strategy (see the back motion's comment; without
  # their head yaw, the overhead frame now 0.30 s instead of 0.245 s); the first is hand-made. Checked (issue 5, fourth
  # round) on front pushes whose first attempt was made to fail in the test script (hips flexed to
  # -60 in the squat frame: it falls flat on the chest): the get-up then succeeds in 40/40 (trial
  # seeds 2000-2019, 3000-3019, mean 10.1 s from the fall); with the overhead and lift frames
  # alone 0/6. With the hips flexed in the stand-up frame instead (it falls onto the back, then
  # the back get-up): 10/10 (2000-2009). Quicker arms-out and overhead frames do not clear the
  # arms from under the body: 0.15 s / 0.20 s without hold and 0.245 s overhead: 1/20, 2/20 on
  # 3000-3019; 0.25 s + 0.05 s hold and 0.30 s: 39/40; as stored (0.30 s + 0.05 s, 0.30 s): 40/40.
  front_flat:
    # arms out to the sides, elbows nearly straight, legs nearly straight, head and ankle roll reset
    - duration_s: 0.3
      hold_s: 0.05
      joints_deg: {HeadYaw: 0.0, HeadPitch: -20.0, LShoulderPitch: 0.0, RShoulderPitch: 0.0, LShoulderRoll: 75.0, RShoulderRoll: -75.0, LElbowYaw: -45.0, RElbowYaw: 45.0, LElbowRoll: -10.0, RElbowRoll: 10.0, LHipYawPitch: 0.0, RHipYawPitch: 0.0, LHipRoll: 0.0, RHipRoll: 0.0, LHipPitch: 0.0, RHipPitch: 0.0, LKneePitch: 30.0, RKneePitch: 30.0, LAnklePitch: 0.0, RAnklePitch: 0.0, LAnkleRoll: 0.0, RAnkleRoll: 0.0}
    # arms still out to the sides, shoulders pitched overhead: the arms sweep along the ground
    # beside the body before they come in (added in the fifth round of the front motion: with
    # the roll and the pitch turning together, the right arm stayed under the chest after the
    # back roll and the lift failed, traced in a back push of bench walk --seed 0 that failed;
    # 4 of its 20 back get-ups failed and 10 more needed a second or third attempt)
    - duration_s: 0.3
      joints_deg: {LShoulderPitch: -113.1, RShoulderPitch: -72.7}
    # arms in over the head, elbows nearly straight
    - duration_s: 0.3
      joints_deg: {HeadPitch: -15.9, LShoulderPitch: -113.1, RShoulderPitch: -72.7, LShoulderRoll: 18.4, RShoulderRoll: 8.6, LElbowYaw: -43.2, RElbowYaw: 54.0, LElbowRoll: -25.1, RElbowRoll: 28.4, LHipYawPitch: 19.9, RHipYawPitch: 0.7, LHipRoll: -21.7, RHipRoll: -23.6, LHipPitch: -35.8, RHipPitch: 19.5, LKneePitch: 42.2, RKneePitch: 50.3, LAnklePitch: -21.2, RAnklePitch: -30.9}
    # shoulders pitched down with the elbows bending: the chest rises onto the forearms, as after a front fall
    - duration_s: 0.28
      hold_s: 0.09
      joints_deg: {HeadPitch: -38.5, LShoulderPitch: -37.4, RShoulderPitch: -12.1, LShoulderRoll: 52.6, RShoulderRoll: 17.4, LElbowYaw: -60.3, RElbowYaw: 78.6, LElbowRoll: -71.9, RElbowRoll: 64.4, LHipYawPitch: 11.9, RHipYawPitch: -15.3, LHipRoll: 3.9, RHipRoll: -10.2, LHipPitch: 27.7, RHipPitch: -5.1, LKneePitch: 82.6, RKneePitch: 56.4, LAnklePitch: -31.0, RAnklePitch: 4.3}
  # Lying on the back (chest up): roll over onto the front, flat on the chest, then front_flat
  # (above: arms out, swept overhead, in, lift onto the forearms) follows as part of the same motion
  # (behaviors/getup.py), then the front get-up follows within the same attempt (a motion that
  # leaves the robot on another side is followed by that side's motion). A sit-up does not work
  # with these motors (3 N*m at the hips: the torso rose to about 35 degrees, never over the feet).
  # The three roll frames were found by random search then a (1+1) evolution strategy on ground
  # truth after bench walk's backward pushes (score: reaching the front, and how fast): alone, they
  # roll 20 of 20 pushes (seeds 500-519) onto the front within about 1 s. In the third round of
  # issue 5 the frames after the roll (limbs out, arms out, overhead, lift) were found by a (1+1)
  # evolution strategy over those four frames and the last roll frame's duration (roll angles kept),
  # started from a hand-made overhead-then-lift pair, scored on the success and time of the whole
  # get-up on ground truth (trial seeds 2500-2505); then the front motion was retuned with this one
  # in the loop (see above). In the fourth round the overhead and lift frames moved to front_flat
  # (one copy, shared with the retries from flat on the chest), whose arms-out frame replaced this
  # motion's own (0.08 s); the roll does not hand over by the IMU tilt (right after it the tilt reads
  # 84-88 degrees, like a front landing) but always goes on with front_flat.
  # With the frames as stored: 20/20 on trial seeds 2500-2519 (mean 6.6 s), 20/20 on 3500-3519
  # (mean 6.6 s); before the fourth round 19/20 and 18/20 (6.2 s): the retries now recover, and
  # the slower arms-out frame (0.35 s with its hold, before 0.08 s) and overhead frame cost about
  # 0.35 s.
  # bench walk (20 forward + 20 backward pushes): --seed 0: front 20/20 (4.6 s; two get up in
  # their second attempt, 9.0 s), back 20/20 (6.6 s), overall 40/40 = 1.00, mean 5.6 s, max 9.0 s;
  # --seed 1 (held out): front 20/20 (4.1 s), back 20/20 (6.6 s), overall 1.00, mean 5.3 s. Before
  # the fourth round: 0.90 (5.2 s) and 0.95 (5.1 s). The back alone takes longer than 6 s.
  # With the motors interpolating each cycle's target (fifth round of the front motion, and
  # front_flat's arms sweeping out before they come in): --seed 0 36/40, 7.6 s before, now
  # 40/40, mean 5.37 s (front 4.3 s, back 6.5 s), max 10.3 s; --seed 1 40/40, 5.18 s (3.9 s,
  # 6.5 s), max 8.9 s; the get-up part of --seed 0 to 3 (160 get-ups; --seed 2's trial seeds
  # include the 18 it was evolved on): 160/160, mean 5.2 to 5.5 s.
  back:
    # roll, 1/3: right knee to the chest, legs spread and twisted, head turned: wind up
    - duration_s: 0.150
      joints_deg: {RHipPitch: -86.8, RKneePitch: 109.9, RAnklePitch: -52.7, LHipPitch: -76.0, LKneePitch: 53.2, LAnklePitch: -35.7, RShoulderPitch: 19.5, RShoulderRoll: -6.2, LShoulderPitch: -20.4, LShoulderRoll: 56.1, RHipYawPitch: 38.5, LHipYawPitch: -5.7, RHipRoll: -44.2, LHipRoll: 37.1, RElbowRoll: 2.1, LElbowRoll: -2.1, HeadYaw: -83.0, LElbowYaw: 0.0, RElbowYaw: 0.0}
    # roll, 2/3: the legs swing and the arms fold: the pelvis and chest turn onto the side
    - duration_s: 0.183
      joints_deg: {RHipPitch: -1.3, RKneePitch: 103.6, RAnklePitch: -41.7, LHipPitch: 27.0, LKneePitch: 85.2, LAnklePitch: -44.0, RShoulderPitch: -41.3, RShoulderRoll: -14.7, LShoulderPitch: 82.4, LShoulderRoll: 4.9, RHipYawPitch: -30.7, LHipYawPitch: 35.7, RHipRoll: -32.5, LHipRoll: 24.1, RElbowRoll: 71.3, LElbowRoll: -83.8, HeadYaw: -42.1, LElbowYaw: 0.0, RElbowYaw: 0.0}
    # roll, 3/3: right arm swept back, head turned fully: over the side onto the front
    - duration_s: 0.287
      joints_deg: {RHipPitch: -47.6, RKneePitch: -5.0, RAnklePitch: 32.3, LHipPitch: 4.5, LKneePitch: 88.2, LAnklePitch: 9.3, RShoulderPitch: 119.0, RShoulderRoll: 17.9, LShoulderPitch: 65.1, LShoulderRoll: -8.3, RHipYawPitch: 42.0, LHipYawPitch: -44.0, RHipRoll: 9.0, LHipRoll: -18.1, RElbowRoll: 37.6, LElbowRoll: -18.3, HeadYaw: -119.0, LElbowYaw: 0.0, RElbowYaw: 0.0}
    # limbs out from under the body, head turned
    - duration_s: 0.224
      joints_deg: {HeadYaw: 96.7, HeadPitch: -24.9, LShoulderPitch: -95.5, RShoulderPitch: -16.0, LShoulderRoll: -8.6, RShoulderRoll: -42.2, LElbowYaw: -47.9, RElbowYaw: -108.4, LElbowRoll: -22.0, RElbowRoll: 45.0, LHipYawPitch: -19.8, RHipYawPitch: 20.6, LHipRoll: -21.7, RHipRoll: -1.6, LHipPitch: -24.7, RHipPitch: 7.5, LKneePitch: 59.1, RKneePitch: 37.3, LAnklePitch: 37.3, RAnklePitch: 16.3, LAnkleRoll: 0.0, RAnkleRoll: 0.0, LWristYaw: 0.0, RWristYaw: 0.0}
  # Lying on a side: roll onto the back by swinging the upper arm and leg over.
  side_roll:
    - duration_s: 0.5
      joints_deg: {LShoulderPitch: 90.0, RShoulderPitch: 90.0, LShoulderRoll: 60.0, RShoulderRoll: -60.0,
                   LHipPitch: -40.0, RHipPitch: -40.0, LKneePitch: 40.0, RKneePitch: 40.0}
    - duration_s: 0.5
      hold_s: 0.5
      joints_deg: {LShoulderRoll: 10.0, RShoulderRoll: -10.0, LHipPitch: 0.0, RHipPitch: 0.0, LKneePitch: 0.0, RKneePitch: 0.0}
