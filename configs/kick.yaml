# The omnidirectional kick (Ferreira et al., sections 2.1 to 2.4).
# Lengths and heights in metres, durations in seconds, angles in degrees.

# The paper's Table 1. The curve runs, in the ground plane, along the line from the target
# through the ball: it starts `a` behind the ball's near surface and ends `b` past it. Heights
# hP0..hP3 are those of the striking point (the centre of the striking face of the foot) at the
# four control points.
table1:
  a: 0.08
  # The follow-through: 7 cm (5 cm until the 25th session; the kicks from 45 deg on keep 5,
  # table1_by_direction), the Kick phase 0.42 s (0.34): about 7 % slower in the cruise, which
  # keeps the default kick near 1.15 m (at the same speed, 0.392 s, it went 1.29 m). The
  # forward kick with the ball at (0.15, -0.05), no jitter, 20 sensor-noise seeds: std 48.7
  # mm with 5 cm, 26.2 mm with 5 cm and no camera calibration error, 26.0 mm with 7 cm; the
  # ball placed a few millimetres off spreads the kick only with the short follow-through
  # (why is a guess: the foot pushes the ball about 4.6 cm, and cruises 3.9 cm after
  # contact with 5 cm). bench kick's forward cells from #1 / #2 / #3 per axis, seeds 0, 1, 2:
  # 39 / 28 / 28, 46 / 35 / 28, 36 / 23 / 19 mm against 50 / 34 / 34, 41 / 40 / 35, 58 / 43 /
  # 47 with 5 cm (trees 01d8620, 6dab470); b79ade3, whose plans differed from these by up to
  # 1.2 ms, gave 20 / 32 / 28 on seed 0: the ball's roll on Bullet's ground contact spread a
  # kick too (these figures are all on it; on the own contact of the 26th session the roll
  # follows the exit speed: docs/measurements.md).
  b: 0.07
  hP0: 0.06
  hP1: 0.04
  hP2: 0.04
  hP3: 0.05
  # About 1.15 m forward with the cruise time law (below; the power table: 1.24 m at 0.40 s).
  # Faster, the joints' speed limits bind around contact and the distance depends on where the
  # ball lies: 0.25 s went 1.37 m on average with cell spreads (std) up to 220 mm (bench kick,
  # seeds 0 to 3, smoothstep, before the motors' targets were interpolated over the cycle,
  # configs/sim.yaml).
  duration_s: 0.42
  foot_orientation_deg: auto
  strike_shift_m: 0.0   # ours: where on its face the foot strikes (see planning.other_strike_shifts_m)
  # Ours: the sole turns by this much over the kick curve, flat at contact (kick_schema.Table1).
  # A forward kick optimised for distance swings 25 deg (`optimize kick --objective distance`);
  # the entries below hold it at 0 from 45 deg on (with 33 deg at +45 and +90, three kicks of
  # four were refused and the fourth went 60 deg off).
  sole_swing_deg: 0.0
  # Ours, a calibration: the ball goes this much (deg) farther toward the support foot than the
  # striking face points (the plan's face normal is within 0.1 deg of the direction asked; the
  # rest happens in the contact). Fitted on `bench kick --seed 1`: the mean signed error of the
  # kicks of each direction, both feet mirrored, added to the offsets of that run (first fit,
  # without offsets: +0.7 at 0 deg, +1.0 at 45, -0.4 at 90; refitted when the Kick phase came
  # to be slowed only where a joint limit binds, whose seed-1 run left +0.43, +0.94 and +0.21);
  # `bench kick` with its default seed 0, and seed 2, are the held-out measurements.
  # Refitted (seed 1) when the motors' targets came to be interpolated over the cycle
  # (configs/sim.yaml): the foot's speed no longer saws within each cycle, and most of the
  # offsets went (with the offsets before, 1.1 / 1.9 / -0.2 deg at 0 / 45 / 90 deg, the
  # kicks went 0.74 and 2.02 deg less and 0.21 deg more toward the support foot than asked).
  # Refitted (seed 1) for the cruise time law: with the offsets before (0.35 / -0.1 / 0.0)
  # the kicks went 0.47 deg less, 0.08 more and 0.33 less toward the support foot. On seed 0
  # with -0.12 / -0.02 / -0.33: +0.02, -0.10 and +0.57 (median +0.23; the side kicks' single
  # errors spread by 1.6 to 1.9 deg, so 60 kicks fix their mean to about 0.2): the 90 deg
  # offset is the mean of the two seeds' fits (-0.33 and +0.24), seed 2 held out.
  aim_offset_deg: -0.12

# Table 1 for other directions (the paper tuned its parameters by hand for each test). The
# direction is measured from the kicking foot's forward axis toward the support foot (+90: the
# right foot kicks to the left, with its inner side). Values not given are those of `table1`;
# between entries every value is interpolated, beyond the last one held. Up to 45 deg the
# forward parameters serve (struck with the centre of the face); a kick straight across the
# body has a short curve, because the NAO's leg reaches only about 6 cm outward of its stance,
# and strikes with the front part of the inner side, which keeps the ankle nearer the hip.
table1_by_direction:
  # outward kicks (the outer side, or the front turned outward) are not calibrated: aim_offset 0.
  # From 45 deg on (either side) the kicks keep the 5 cm follow-through and 0.34 s the forward
  # kick had until the 25th session (their power: power_across); with the forward kick's 7 cm
  # and 0.42 s, #1 toward -45 / +45 and #2 toward -45 spread 40 / 56 / 42 mm against 25.5 /
  # 42.6 / 33 (bench kick seed 0, tree 99ec133 against 880492d).
  - {inward_deg: -45, b: 0.05, duration_s: 0.34, aim_offset_deg: 0.0}
  - {inward_deg: 45, b: 0.05, duration_s: 0.34, strike_shift_m: 0.0, sole_swing_deg: 0.0, aim_offset_deg: -0.02}
  # (duration: 0.14 s scaled with the forward kick's 0.25 -> 0.32 s; 0.14 and 0.22 s were no
  # steadier: bench kick seed 0, #1 and #2 toward +-90, 10 kicks each, 0.8 to 1.5 m; with the
  # cruise time law, seed 0, #1 toward +90 and -90 and #2 toward -90: 0.22 s spread 189 / 99
  # / 46 mm against 275 / 158 / 58 at 0.18 s, but went 0.78 / 0.86 / 0.87 m against 1.00 /
  # 1.06 / 1.02, which would take the mean distance of bench kick below 1.0 m). Asked a
  # distance, it is scaled by power_across's duration over the 0.34 s it was measured with
  # (at 90 deg: 0.24 s for 1.2 m, 0.14 s beyond 1.73 m; beyond 1.53 m on Bullet's
  # ball-ground contact).
  # The follow-through b: 7 cm (4 cm until the 20th session, then 5; the phase lengthened
  # with it at the same speed, 0.457 m/s in the cruise). The foot pushes the ball for about
  # 0.1 s after the first touch (4.6 cm at that speed), the ball rolling at the foot's speed
  # by the end of it (per-step probe, 22nd session). The foot cruises b less the last ramp
  # (8.8 % of the curve's length) after contact: 6.1 cm with 7 cm, 4.3 with 5. With 5 cm the
  # push ran into that ramp, where a later contact meets a slowing foot. (Kicks between 45
  # and 90 deg take b in between: 5.7 cm at 60.) The six side cells
  # spread 30 to 59 mm per axis on seed 0 and 31 to 83 on seed 1 with 5 cm (bench kick),
  # 34 to 60 and 34 to 81 with 7 cm (bench kick's jobs), the worst a mix of standing and
  # walked kicks (#1 toward +90) and of curves shortened to 3.5 cm (#3 toward -90), and 34
  # to 60 and 34 to 59 with 7 cm and planning.min_follow_through_m 5 cm (bench kick); 4 cm
  # had spread 38 to 170 mm (10 kicks a cell).
  - {inward_deg: 90, a: 0.03, b: 0.07, hP0: 0.045, hP1: 0.045, hP2: 0.045, hP3: 0.045, duration_s: 0.2575, strike_shift_m: 0.035, sole_swing_deg: 0.0, aim_offset_deg: -0.05}

curve: cubic            # linear | quadratic | cubic (quadratic uses hP0, hP1 and hP3)
# How the curve parameter runs in time during the Kick phase: linear | smoothstep |
# minimum_jerk | cruise (ours: the speed rises over the first cruise_ramp of the phase, holds,
# and falls over the last). With smoothstep the foot met the ball where its speed was still
# changing (contact at 58% of the phase, 1.5 times the mean speed at the middle), and the
# servos' lag and the perceived ball's millimetres moved that speed: forward kicks from
# #1 / #2 / #3 (bench kick, 20 trials each, seeds 0 and 1, 0.32 s) went 1.31 / 1.21 / 1.10 m
# with rest-point spreads (std) of 85 / 74 / 63 mm; with cruise (ramp 0.15, 0.34 s) 1.12 /
# 1.15 / 1.13 m, 59 / 32 / 31 mm (ramp 0.25: 68 / 44 / 40; linear, 0.30 s: 64 / 38 / 39).
time_law: cruise
cruise_ramp: 0.15

phases:
  lean_s: 0.7           # shift the CoM over the support foot
  raise_s: 0.35         # lift the kicking foot to the curve start
  # ... taking longer where the carry's route is longer than this covers in raise_s (m/s,
  # mean along the route): 8 to 13 cm for most kicks, 17 cm for the side kick from #1 (about
  # 0.5 s), whose leg swing in 0.35 s pitched the torso 4.6 deg and turned the support sole
  # by up to 3.6 deg before the Kick phase. bench kick, #1 toward +90 / -90, seeds 0 and 1:
  # 121 / 49 and 91 / 60 mm spread against 181 / 56 and 133 / 250 with 0.35 s (trees 8927403,
  # efbbef6); #2 toward +90, whose routes are 12 to 13 cm, 88 and 86 against 64 and 55.
  carry_speed_mps: 0.35
  raise_hold_s: 0.06    # ... and hold it there: the servos lag, and without the hold the Kick
                        # phase started with the foot 12 mm below the curve (bench path, cubic)
  return_s: 0.6        # back above its place, not touching the ground
  # foot down, CoM back between the feet. All 3 falls of `bench kick` (seed 0, 150 kicks,
  # each after a walk) came 0.5 s into an UnRaise of 0.9 s: the body leaning 3-7 deg toward
  # the foot in the air, the foot landed and the robot toppled over the support foot's outer
  # edge. With 1.3 s: 1 fall (#3 at +45), the kicks themselves the same.
  unraise_s: 1.3
  unraise_foot_share: 0.45  # the foot goes down first; the CoM moves only once it is down
  # ... or once its sole carries this load (N, foot force sensors), if that is sooner: with the
  # body tilted toward it after a walk, the foot met the ground before its plan did, and the
  # rest of its way down pushed the robot over the support foot's outer edge (bench kick,
  # seed 0: 3 falls in 150, each after a walk, each as the foot landed). The rest of the way
  # down is then spread over the CoM's move.
  touchdown_load_n: 8.0
  # The kicking foot turns to its kicking yaw between these fractions of the Raise's carry
  # (the plan's raise_s: phases.raise_s or longer, carry_speed_mps) and back between these of the Return, smoothly in time. The turn was once
  # squeezed into 0.15 s of the Raise (up to 7 rad/s of the sole, past what HipYawPitch can
  # turn) and the support sole spun on the ground under it, by up to 13 deg before the strike.
  raise_turn: [0.2, 1.0]    # from once the foot is off the ground to the curve's start
  return_turn: [0.0, 0.8]   # done before the foot comes down
  lift_height_m: 0.04
  pelvis_height_m: 0.21 # above the support sole in single support (stand: 0.229): more reach
  command_lead_s: 0.02  # the servos lag their targets: send each target this much earlier

# The paper's Stability module: while the CoM's ground projection is less than
# required_margin_m inside the support sole, the support-side arm opens by arm_step_deg per
# cycle up to arm_max_deg, then the support hip and ankle roll tilt by tilt_step_deg per cycle.
# The tilt is off (tilt_max_deg 0): it holds its lean once the danger has passed, and in
# `bench kick` across the body (+45, +90 deg; 60 kicks, seeds 0 and 1) it made falls twice as
# likely (24 against 11 with arm and ankle strategy only). Without the arm: 21.
stability:
  required_margin_m: 0.02
  release_margin_m: 0.03
  arm_step_deg: 5.0
  arm_max_deg: 45.0
  tilt_step_deg: 1.0
  tilt_max_deg: 0.0
  release_fraction: 0.05
  # Not in the paper: an ankle strategy on the IMU. Outside the Kick phase (and fading out in
  # UnRaise) the support ankle turns against the torso's tilt (roll and pitch) and its rate.
  # Measured as above: gain 0 gave 32 falls, 0.15 gave 13, 0.3 gave 6, 0.5 gave 11, 0.8 gave 16.
  ankle_gain: 0.3
  ankle_damping_s: 0.03

planning:
  # A kick changes HipYawPitch's speed by at most this (rad/s^2): the IK keeps it within
  # what that allows from the last two postures where it can, cycle by cycle in the executed
  # kick (behaviors/kick/omni_kick.py) and point by point in the planner's check (planner.py).
  # The Raise's turn needs up to about 30; the leg's swing about the yaw
  # axis turns the robot on its support sole, which spun where HipYawPitch went a full
  # motor turn per cycle back and forth (about 400).
  hip_yaw_pitch_max_acceleration_radps2: 60.0
  candidate_orientations_deg: [0, 90, -90, 180]   # front, left side, right side, heel
  # Where the joint limits keep the kicking sole from its planned orientation, the IK trades a
  # twist about the sole's normal against a tilt of the normal, weighing the twist this many
  # times more: the twist turns the striking face, and the ball with it; the tilt does not
  # (within max_sole_tilt_deg). With the geodesic angle (1) the soles at contact were twisted
  # 3.4 to 5 deg toes-out kicking from #1 toward +90 and 3 to 4 deg toward +45, and those cells
  # went 2.9 and 3.9 deg off on average (bench kick, seed 0); with 10, within 0.1 deg (the
  # tilt 5.8 -> 8.9 deg).
  ik_twist_weight: 10.0
  # The inner side (toward the support foot) strikes only kicks at least this far from the
  # foot's forward axis: at 45 deg it (the foot turned 45 deg outward) kicked 0.3 to 0.9 m and
  # 0.2 to 80 deg off (bench kick, seed 0: #2 and #3 toward +45, 13 kicks; the front face
  # after a walk: 1.1 to 1.8 m, within 3.9 deg). The ball spots switch faces between 52.5 and
  # 55 deg likewise (reposition). The outer side is not restricted (not measured).
  side_face_min_deg: 50.0
  # Where the curve does not fit the leg's workspace, it is shortened: its run-up a is scaled
  # by these factors in turn, the Kick phase's duration with the curve's length (the foot
  # keeps its speed), the follow-through b kept; only where no scale fits so, b is scaled too
  # (down to min_follow_through_m). The foot pushes the ball for about 0.1 s after the first
  # touch: with b scaled at once, the balls of the shortened kicks toward +-45 deg left about
  # 8% slower on average, and those cells spread 37 to 69 mm (per axis) against 25 to 43
  # (bench kick seed 0).
  run_scales: [1.0, 0.75, 0.5, 0.35, 0.25]
  min_kick_duration_s: 0.1   # a shortened Kick phase lasts at least this long
  # b is not shortened below this (m past the ball's near surface; the forward kick's b).
  # Shortened to 3.5 cm, three side kicks of ten went 0.06 to 0.17 m shorter than the mean
  # of their cell's other seven (bench kick seed 1, #3 toward -90); a kick that fits only so
  # is refused, and the player walks first.
  min_follow_through_m: 0.05
  # Where Table 1's striking point does not fit, these are tried (m along the face: toward the
  # toes on a side face, toward the big toe on the front, kept 1 cm from the face's ends): a
  # ball near the support foot is struck with the inner part of the toes, one far out with the
  # outer part.
  other_strike_shifts_m: [0.0, 0.025, -0.025]
  path_check_points: 15       # points of each curve (raise, kick, return) checked with the IK
  # The motors have speed limits (configs/robot: 4.2 rad/s for the rolls and HipYawPitch,
  # 6.4 rad/s for the pitches). A Kick phase that asks for more lags its path: across the
  # body the hip roll was asked for 6.7 rad/s, the foot fell 3 cm behind and below its path,
  # hit the ground and missed the ball. The Kick phase is slowed where a joint would be asked
  # for more than this share of its limit, and only there (speeds: the median over the window
  # of the step speeds along the curve). Stretching the whole phase instead (until this tree)
  # made the speed at contact hang on one joint's peak anywhere on the curve: the forward
  # kicks from #1 (bench kick, seed 0) had Kick phases of 0.32 to 0.44 s, set by the knee's
  # turn where the ankle leaves its limit early on the curve, and went 0.94 to 1.70 m.
  joint_speed_fraction: 0.9
  joint_speed_window_s: 0.03
  joint_speed_step_s: 0.005
  # Where the IK switches between two postures along the curve, the joints jump: that speed
  # does not fall with the duration (the Kick phase was once lengthened to 31 s, the foot
  # crawling past the ball without touching it). Such a curve is rejected and the next
  # candidate tried: one that some part of the curve would have to run more than this many
  # times slower than asked (the phase is slowed locally, so its total says little).
  max_kick_lengthening: 3.0
  # Where a flat sole is out of the joint limits the IK tilts it (position first). A tilt in
  # roll or pitch leaves a flat face's horizontal normal, and so the kick direction, unchanged;
  # it only moves the striking point a little.
  max_sole_tilt_deg: 20.0     # on the kick curve, within flat_sole_window of contact
  flat_sole_window: 0.25      # (curve parameter) elsewhere on the curve max_carry_tilt_deg holds
  max_carry_tilt_deg: 25.0    # while the foot is carried to the curve start and back
  # The support foot's volume, as slabs along its length (sole frame): a low toe and the
  # heel with the ankle and shin above it. The kicking foot keeps foot_clearance_m away from
  # them, seen from above, unless its lowest point is that far above the slab.
  support_foot_blocks:
    - {x_range: [0.035, 0.0876], height: 0.025}
    - {x_range: [-0.0476, 0.035], height: 0.09}
  foot_clearance_m: 0.008
  ball_clearance_m: 0.02      # the foot is carried this high over the ball to reach the start
  # ... or keeps this far beside it, seen from above (foot_clearance_m where it stands, growing
  # with its way from there): carried on the plan's path with 8 mm to spare, the foot clipped
  # the ball in 2 of 10 kicks from #1 toward +90 (bench kick, seed 0: 0.35 m at 40 deg, 0.80 m
  # at 59 deg); with this margin the foot goes sideways first, then forward. Where no route
  # keeps it (#2 toward +45), they are tried again with foot_clearance_m.
  ball_margin_m: 0.02
  # Carried to the curve's start, the sole is held by its ankle (as checked against the ball
  # and the other foot), then, from this raise curve parameter on, eased over to being held by
  # the striking point, as on the kick curve. Anchored all the way instead, the foot went 10 mm
  # nearer the ball than checked and clipped it (bench kick seed 2, #1 toward -90).
  raise_anchor_from: 0.6
  # Carried to the curve's start or back, the foot may fall short of its route by this much
  # (the IK's nearest pose; the clearances are checked where it actually goes): held by the
  # striking point near the curve's start, the leg's reach ends about 1 cm short of the route
  # in some kicks toward +45 (from #1), which were executed so before the Raise was checked so.
  carry_miss_m: 0.015
  max_reach_m: 0.35           # balls farther than this from the support sole are refused
  replan_threshold_m: 0.03    # during Lean; once the foot is off the ground the plan holds
  # A rolling ball is planned for where it will be at contact, which the plan itself sets
  # (its Raise lasts 0.35 to about 0.55 s, its Kick phase may be slowed): planned with another
  # plan's timing, it is planned once more with its own when the two differ by more than this.
  contact_prediction_tolerance_m: 0.01
  max_ball_speed_mps: 0.6
  rest_speed_mps: 0.05        # below this the estimate's velocity is noise: no prediction
  com_offset_m: [0.0, -0.01]    # where the CoM is kept: from the support sole's centre (y mirrored for the right foot)
  com_iterations: 4
  yaw_iterations: 6
  # A checked pose whose ankle misses by more than this after any pass is out of reach: the
  # pelvis then moves by millimetres per iteration, and solving it five times more (the IK's
  # nearest solution is its slowest case, ~70 ms) took half the planner's time.
  give_up_miss_m: 0.03

# Kick power: a requested distance picks the Kick phase's duration and the curve lengths by
# linear interpolation in this table: the points of `run_agent.py bench kick-power --calibrate
# --params P` (P: this file), seed 0, 5 kicks per duration, from position #2 toward 0 deg,
# with table1's 7 cm follow-through, on the own ball-ground contact (configs/sim.yaml; 26th
# session): 1.41/1.57/1.56/1.50/1.57/1.23/0.82/0.50/0.31/0.20 m at
# 0.14/0.18/0.22/0.26/0.32/0.40/0.50/0.65/0.85/1.10 s; 0.5 and 1.0 m are its fit's
# interpolations (on Bullet's contact: 1.31/1.45/1.45/1.41/1.46/1.24/0.87/0.37/0.26/0.19 m).
# Below 0.32 s the distance no longer grows with a flat sole (the planner slows a faster Kick
# phase for the joints' speed limits; a guess, not checked); farther kicks swing the sole
# (the last entries), up to 45 deg from straight ahead.
# (With the 5 cm follow-through the sweep went 1.88/1.73/1.67/1.33/1.19/0.94/0.62/0.39/0.25/0.15
# m at 0.14 to 1.10 s: power_across, below.)
power:
  - {distance_m: 0.5, duration_s: 0.648, a: 0.08, b: 0.07}
  - {distance_m: 0.82, duration_s: 0.50, a: 0.08, b: 0.07}
  - {distance_m: 1.0, duration_s: 0.457, a: 0.08, b: 0.07}
  - {distance_m: 1.23, duration_s: 0.40, a: 0.08, b: 0.07}
  # The plateau (1.50 to 1.57 m from 0.18 to 0.32 s): its slow end (1.57 m, entered as 1.56
  # so that the distances increase) is the flat kick's top. (Its fast end, 0.18 s, was the
  # top until the slowed far kick below: the values interpolated between it and the far kick
  # at 0.19 s, asked 2.0 m, went 2.79 m, farther than either: bench kick-power, 1a64857;
  # its JSON was overwritten by the rerun on bb24be5.)
  - {distance_m: 1.56, duration_s: 0.32, a: 0.08, b: 0.07}
  # Farther: the far kick (last entry, below) slowed. Its Kick phase at 0.28 / 0.25 / 0.22 /
  # 0.19 / 0.17 / 0.15 / 0.13 / 0.11 s went 1.44, 1.43, 1.36 / 1.62, 1.74, 1.62 / 1.95, 1.93,
  # 2.05 / 2.41, 2.38, 2.20 / 2.57, 2.70, 2.49 / 3.76, 3.15, 3.47 / 4.63, 4.61, 4.22 / 6.26,
  # 5.88, 6.77 m from #2 without a walk (`kick --ball 0.15,-0.05 --direction 0 --distance
  # 7.49 --no-walk --seed K --params P`, K = 0, 1, 2, P this file with that duration), and
  # 1.43, 1.56, 1.49 / 1.86, 1.89, 1.62 / 2.19, 2.12, 2.03 / 2.32, 2.41, 2.37 / 3.13, 2.83,
  # 2.51 / 3.82, 4.05, 2.78 / 5.29, 5.52, 4.16 / 5.98, 5.93, 6.52 m after the walk from a ball
  # 0.2 m ahead between the feet (`kick --ball 0.2,0 ...` without --no-walk); each entry's
  # distance is the mean of its six (the last entry's, below, of its three). (Before, these
  # entries interpolated the flat kick's
  # values toward the far kick's: 2.9 m asked went 2.93 / 3.31 / 3.22 m from #2 but 2.72 /
  # 2.81 / 2.79 after the walk, and the 3 m passes of `bench pass` fell short: 6 of 7 on seed
  # 1.) Between 1.56 and 1.73 m the flat kick's values and the far kick's are interpolated.
  - {distance_m: 1.73, duration_s: 0.25, a: 0.046, b: 0.067, hP0: 0.027, hP1: 0.027, hP2: 0.043, hP3: 0.076, strike_shift_m: -0.018, sole_swing_deg: 34.7, aim_offset_deg: 0.0}
  - {distance_m: 2.05, duration_s: 0.22, a: 0.046, b: 0.067, hP0: 0.027, hP1: 0.027, hP2: 0.043, hP3: 0.076, strike_shift_m: -0.018, sole_swing_deg: 34.7, aim_offset_deg: 0.0}
  - {distance_m: 2.35, duration_s: 0.19, a: 0.046, b: 0.067, hP0: 0.027, hP1: 0.027, hP2: 0.043, hP3: 0.076, strike_shift_m: -0.018, sole_swing_deg: 34.7, aim_offset_deg: 0.0}
  - {distance_m: 2.7, duration_s: 0.17, a: 0.046, b: 0.067, hP0: 0.027, hP1: 0.027, hP2: 0.043, hP3: 0.076, strike_shift_m: -0.018, sole_swing_deg: 34.7, aim_offset_deg: 0.0}
  - {distance_m: 3.5, duration_s: 0.15, a: 0.046, b: 0.067, hP0: 0.027, hP1: 0.027, hP2: 0.043, hP3: 0.076, strike_shift_m: -0.018, sole_swing_deg: 34.7, aim_offset_deg: 0.0}
  - {distance_m: 4.74, duration_s: 0.13, a: 0.046, b: 0.067, hP0: 0.027, hP1: 0.027, hP2: 0.043, hP3: 0.076, strike_shift_m: -0.018, sole_swing_deg: 34.7, aim_offset_deg: 0.0}
  - {distance_m: 6.22, duration_s: 0.11, a: 0.046, b: 0.067, hP0: 0.027, hP1: 0.027, hP2: 0.043, hP3: 0.076, strike_shift_m: -0.018, sole_swing_deg: 34.7, aim_offset_deg: 0.0}
  # The far kick: the forward kick optimised for distance (`optimize kick --objective distance
  # --budget 384 --seed 0`, then `--budget 192` from it when the motors' targets came to be
  # interpolated over the cycle; 0.09 s with the cruise time law). It swings the sole by 35
  # deg and strikes lower; that change to Table 1 fades out toward 45 deg. Its aim is not
  # calibrated (aim_offset_deg 0: the offsets of Table 1 were fitted on the flat-sole kick).
  # On the own ball-ground contact it went 7.27 / 7.84 / 7.37 m, errors -0.9 / -0.5 / -0.7
  # deg (`kick --ball 0.15,-0.05 --direction 0 --distance D --no-walk --seed K`, K = 0, 1, 2,
  # D its entry's distance); on Bullet's, 3.01 / 3.04 m (seeds 0, 1).
  - {distance_m: 7.49, duration_s: 0.09, a: 0.046, b: 0.067, hP0: 0.027, hP1: 0.027, hP2: 0.043, hP3: 0.076, strike_shift_m: -0.018, sole_swing_deg: 34.7, aim_offset_deg: 0.0}

# The power of kicks across the body (taken with a weight rising from 0 at 0 deg to 1 at 45,
# behaviors/kick/power.py): the forward kick's flat-sole calibration with the 5 cm
# follow-through that the kicks from 45 deg on keep (table1_by_direction), scaled by its
# ratios to the Table 1 it was measured with (`bench kick-power --calibrate --params P`, P this
# file with table1's b 0.05 and duration 0.34 s, seed 0, on the own ball-ground contact:
# 1.88/1.73/1.67/1.33/1.19/0.94/0.62/0.39/0.25/0.15 m at
# 0.14/0.18/0.22/0.26/0.32/0.40/0.50/0.65/0.85/1.10 s; the table stops at 0.18 s, as on
# Bullet's contact, where it went 1.49/1.53/1.44/1.26/1.19/0.98/0.58/0.30 m at 0.14 to 0.65
# s). The kicks across the body were never calibrated on their own.
power_across:
  measured_with: {duration_s: 0.34, a: 0.08, b: 0.05}
  points:
    - {distance_m: 0.5, duration_s: 0.578, a: 0.08, b: 0.05}
    - {distance_m: 0.62, duration_s: 0.50, a: 0.08, b: 0.05}
    - {distance_m: 0.94, duration_s: 0.40, a: 0.08, b: 0.05}
    - {distance_m: 1.19, duration_s: 0.32, a: 0.08, b: 0.05}
    - {distance_m: 1.33, duration_s: 0.26, a: 0.08, b: 0.05}
    - {distance_m: 1.67, duration_s: 0.22, a: 0.08, b: 0.05}
    - {distance_m: 1.73, duration_s: 0.18, a: 0.08, b: 0.05}

# Not in the paper: a kick refused from here for where the ball lies (outside the single-support
# workspace for the direction asked: `behaviors/kick/reposition.py`) is done after a short walk
# (walk_to_pose, heading kept) that puts the ball at the spot of the kicking foot for the
# direction, in the robot frame (m), given for the right foot by inward direction (from its
# forward axis toward the support foot) and mirrored in y for the left foot; either foot may
# take it under foot: auto (the shorter walk). The spots are the middles of the feasible areas
# the planner finds from the standing posture (grid of 2 cm; see the test of these spots).
reposition:
  enabled: true
  ball_spots:
    - {inward_deg: 0, x: 0.16, y: -0.06}
    - {inward_deg: 45, x: 0.19, y: 0.015}   # the front face: the inner side (x 0.15, y -0.04) kicked 0.3 to 0.9 m, 7 to 69 deg off
    # From 55 deg the inner side. Between 45 and 90 the spots of the two faces do not overlap:
    # interpolated from one to the other (as before these entries) the spot at 60 deg lay
    # outside both areas and the kick was refused after every walk (bench pass, +-60 deg).
    # The change of face is kept away from 45 deg, where the heading's drift during the walk
    # would make a kick asked at 45 deg flip between the two spots.
    # (y 0.03, not 0.02, since the IK's anchor fix: there the front face's feasible area at
    # 52.5 deg is a thin diagonal band on a 1 cm grid, and 0.02 fell off it; the spot test
    # in tests/test_kick_reposition.py checks every spot and the interpolation between them)
    - {inward_deg: 52.5, x: 0.19, y: 0.03}
    - {inward_deg: 55, x: 0.155, y: -0.03}
    - {inward_deg: 60, x: 0.16, y: -0.02}
    - {inward_deg: 75, x: 0.165, y: 0.02}
    - {inward_deg: 90, x: 0.15, y: 0.03}
  # Kicks away from the support foot (outer side, inward < 0) have small workspaces: 1 to 2 cm
  # across at -45 deg (x 0.18 to 0.19, y -0.13 to -0.14); walks to them ended refused 8 times
  # in 10 (bench kick, #3 at -45). Such kicks are walked to with the other foot's inner side.
  min_inward_deg: 0
  max_walk_m: 0.3
  # A walk that turns round the ball goes along a chord of the circle on which the robot stands
  # about the ball: a kick straight back with the ball 0.24 m ahead needs 0.33 m, and refused
  # with 0.3 m a player decided the same backward pass 50 times in 33 s (default match, seed 0).
  max_turn_walk_m: 0.5
  # Kicks more than this far to a side (behind the robot: the heel kick's workspace is empty
  # for a ball ahead) are refused from where the robot stands; the walk then also turns the
  # robot toward the target by the excess, and the kick goes at this angle.
  max_direction_deg: 90
  orbit:                        # ... around the ball (behaviors/ball_approach.py): walked
    orbit_radius_m: 0.25        # straight, the turn toward +-135 deg touched the ball in 4 of
    direct_within_deg: 30.0     # 20 trials (bench compare-kicks)
    orbit_step_deg: 40.0
  steady:                       # after a walk the kick waits for a still torso (IMU), as the
    max_tilt_deg: 3.0           # keyframe kick does: 7 of 20 kicks fell after the turning
    max_rate_radps: 0.1         # walk toward +-135 deg (bench compare-kicks, seed 0)
    hold_s: 0.3
  max_ball_speed_mps: 0.05      # a rolling ball is not walked to (the kick follows it or aborts)
  walk_to_pose:                 # configs/walk.yaml's walk_to_pose, for this walk
    position_tolerance_m: 0.02
    angle_tolerance_deg: 5.0
    position_gain_per_s: 3.0
    angle_gain_per_s: 1.0
    slow_down_distance_m: 0.1
    min_speed_fraction: 0.5
    hysteresis: 5.0             # once there, the walk stops: the ball estimate sways with the
                                # pelvis while stepping, and restarts kept the robot stepping
  # (2 until the motors' targets came to be interpolated over the cycle: then two kicks of
  # 150 were refused after two walks, bench kick seed 2, #2 toward -45 and #3 toward +45)
  attempts: 3
  # A kick walks to its spot rather than shorten its run-up below this share (planning.
  # run_scales), while walks are left and a walk can help; then any run-up. Over bench kick's
  # 450 kicks (seeds 0 to 2, tree 6dab470), the distances about the median of the whole
  # run-up's kicks of the same cell: rms 8.6 % for 25 and 35 % (14 kicks, -16 to +13 %), 6.3 %
  # for 50 % (25), 5.3 % for 75 % (50), 3.6 % for the whole (281). Refusing the short ones
  # outright (run_scales down to 0.5) lost a cell: a kick refused after its three walks.
  min_run_scale: 0.5
  # A kick refused after a walk that left the ball within the walk's 2 cm of its spot walked
  # no more: the feasible area of some spots is narrower (#3 toward -45 refused so after one
  # walk, bench kick seeds 1 and 3). It walks again, to within this.
  retry_tolerance_m: 0.01
  # (The distances below, 2.8 and 2.9 m asked, were measured on Bullet's ball-ground contact,
  # where power's last entry, the optimised far kick, went 2.9 to 3.0 m. On the own contact
  # (configs/sim.yaml) that kick goes 7.5 m; asked 1.73 to 7.49 m, it is slowed (0.25 to
  # 0.09 s; between 1.56 and 1.73 m its values and the flat kick's are interpolated: power).
  # The walks, the spot and the lean were not tuned again for it.)
  # A kick asked farther than the flat-sole kick goes (the power table) swings the sole; that
  # kick was optimised with the ball at #2 (ahead of the kicking foot), and from a ball 0.2 m
  # ahead between the feet it rolled 1.5 m, not 2.9 m (bench pass, 3 m straight ahead): such
  # kicks walk to their ball spot first. The swing fades out from 0 to 45 deg (power), so at
  # 30 deg a far kick went 1.65 to 2.0 m instead of 2.9: asked more than within_deg to a side,
  # the far kick first turns round the ball (through the orbit's waypoints, 0.04 to 0.24 m of
  # walking for 15 to 90 deg) until it goes turn_to_deg to a side; across the body the sole
  # cannot swing at all, and the kick went about 1 m.
  # The far kick wants the ball where it was optimised (#2): 2.8 m asked straight ahead, one
  # kick each, from (0.15, -0.05) 2.94 m, (0.145, -0.045) 2.92, (0.15, -0.06) 2.96, (0.14,
  # -0.05) 2.70, but from the flat kick's spot (0.16, -0.06) 2.30 and (0.175, -0.06) 1.90 m.
  long_kick:
    beyond_m: 1.56              # the flat-sole kick's farthest (power; checked on loading)
    within_deg: 10.0
    turn_to_deg: 0.0
    ball_spot: [0.15, -0.05]
    # Without lean_to_spot (below) the far kick's distance fell off within centimetres of the
    # spot (one kick each, 2.8 m asked: 1.9 to 2.3 m with the ball at x 0.17 to 0.18, the Kick
    # phase slowed for the joints' speed limits), and its walks stopped within 1 cm of it,
    # walking again when the last steps had carried the robot on (by 1 to 4 cm). With the
    # lean a walk within 2 cm serves: `bench pass --kickers omni --seed K`, K = 0, 1, 2: 19,
    # 19, 20 of 21 passes, 7.3 to 7.8 s to the kick (tree 745000a; 20, 19, 20 on 25611ed),
    # against 18, 19, 19 and 8.4 to 9.1 s with 1 cm (tree ad6c268). Only for kicks asked beyond spot_tolerance_beyond_m; nearer
    # far kicks walk once, with the reposition walk's tolerance.
    spot_tolerance_m: 0.02
    spot_tolerance_beyond_m: 2.4
    # A ball left off the spot is met as at the spot: the Lean shifts the CoM target (and the
    # hips with it) along the support sole by the ball's offset ahead or behind (the flat
    # kicks keep com_offset_m). `kick --ball X,-0.05 --direction 0 --distance 2.9 --no-walk
    # --seed K`, K = 0 and 1, without / with the shift: x 0.14 2.71, 2.67 / 2.89, 2.84 m; 0.16
    # 2.77, 2.59 / 2.86, 2.78; 0.17 2.34, 2.29 / 2.95, 2.95; 0.18 1.90, 1.93 / 2.95, 2.92. With
    # the ball at 0.13 and the CoM 2 cm back the raise would touch the ball (refused): 1 cm.
    lean_to_spot: {ahead_max_m: 0.03, behind_max_m: 0.01}
    # Kicked toward its support foot the far kick loses distance fast, away from it slower up
    # to about 10 deg
    # (one kick each from the spot, `kick --ball 0.15,-0.05 --distance 2.9 --foot right
    # --no-walk --direction D`, seed 0; inward positive): -15: 2.09 m (seed 1: 1.77), -9:
    # 2.91 (2.73), -5: 3.00, +2.5: 2.81, +5: 2.64, +9: 2.24; at -20 no path. Within within_deg
    # the walk goes to the foot for which the kick goes outward; within this, to either.
    inward_within_deg: 2.5
