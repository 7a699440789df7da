# The paper's kick experiments (Table 3, Figs. 7 and 8), as benchmarks.
# Ball positions in the robot's pelvis-ground frame (m; x forward, y left); the right foot
# kicks. The robot stands with its soles centred at y = +-0.05 m and their fronts at x = 0.087 m.
# The positions follow the paper's Fig. 6: #1 ahead-left of the kicking foot (between the
# feet), #2 ahead of it, #3 ahead-right of it. They are 0.15 m ahead: far enough that the curve
# can start behind the ball, near enough for the NAO's leg to reach through it (the ankle
# reaches about 0.15 m ahead of the pelvis with the sole low; see `bench kick` notes).
positions:
  pos1: [0.15, -0.01]
  pos2: [0.15, -0.05]
  pos3: [0.15, -0.09]
nominal_position: pos2      # the forward kick's nominal place (kick power, Fig. 8)
directions_deg: [-90, -45, 0, 45, 90]
trials: 10
ball_jitter_m: 0.01          # each trial's ball start moves by up to this much (uniform, x and y)
# The kick's computational part chooses the kicking foot (issue 4; the nearer foot first,
# then the other): positions are named from the right foot, but a ball between the feet
# kicked to the right (-45, -90 deg) is reached only by the left foot's inner side; the
# right foot would have to start over the support foot. The table says which foot kicked.
foot: auto
# Fig. 8: one forward kick with fixed parameters over a grid of ball positions around the
# kicking foot; x, y ranges (m, robot frame) and step.
sensitivity:
  direction_deg: 0
  foot: right                # one foot's sensitivity, as in Fig. 8
  x_range: [0.10, 0.22]
  y_range: [-0.12, 0.02]
  step_m: 0.02
  accurate_error_deg: 5.0
  accurate_distance_fraction: 0.7   # of the nominal: the distance kicked from the nominal position
  nominal_trials: 5          # the nominal distance is the mean of this many kicks (with the
                             # bench's jitter) from there: one kick varies by about 6%

# One kick experiment (sim/kick_trial.py): the robot looks at the ball until its estimate is
# this certain and has been held this long, then kicks; the trial ends when the ball has been
# slower than rest_speed_mps for rest_hold_s (or at timeout_s). A trial whose ball moved less
# than min_kick_distance_m did not really kick; directions are measured beyond
# min_direction_distance_m. The ball's exit speed is read exit_speed_after_s after its last
# touch of the robot: the foot pushes it for about 0.1 s, often in two touches.
trial:
  settle_s: 0.6
  max_ball_sigma_m: 0.01
  rest_speed_mps: 0.01
  rest_hold_s: 0.5
  # On the own ball-ground contact (configs/sim.yaml) a kick's ball rolls about 5 s (4.7 to
  # 5.6 s from contact to rest in bench kick; a ball sliding off at 0.75 m/s rolled 1.11 m in
  # 5.4 s, on Bullet's contact 1.10 m in 4.8 s), and after a walk the contact comes up to 10 s
  # after the command: with 14 s,
  # 6 of the 150 kicks of `bench kick --seed 0` ended with the ball still rolling.
  timeout_s: 20.0
  keyframe_timeout_s: 40.0   # the keyframe kick first walks around the ball (up to 25 s)
  min_kick_distance_m: 0.3
  min_direction_distance_m: 0.05
  exit_speed_after_s: 0.1

# bench kick-power: requested distances (m), the calibration sweep's Kick durations (s), and
# the accepted relative error.
power:
  distances_m: [0.5, 1.0, 1.5, 2.0]
  sweep_durations_s: [0.14, 0.18, 0.22, 0.26, 0.32, 0.4, 0.5, 0.65, 0.85, 1.1]
  tolerance: 0.2

# bench path (Fig. 5): the ball of the forward kick whose curves are compared, and the kicks
# per curve (seeded sensor noise). One kick per curve is not a measurement: with seed 0 the
# cubic curve's RMS error was 9.0 mm, with seed 1 4.1 mm (linear 1.9 and 4.2 mm).
path_ball_m: [0.15, -0.05]
path_trials: 6

# bench compare-kicks (issue 6): the robot stands with the ball 0.20 m ahead, between its feet;
# both kickers kick toward each direction in the same trials (same ball jitter and seeds).
# The omnidirectional kick walks a little where it cannot kick from here (and turns for
# +-135, see configs/kick.yaml reposition.max_direction_deg); the keyframe kick walks around
# the ball to its alignment (configs/keyframe_kick.yaml). Times run from the decision (the
# ball estimate settled) to the first contact and to the ball's rest.
compare:
  ball_m: [0.20, 0.0]
  directions_deg: [0, 45, -45, 90, -90, 135, -135]
  trials: 10
  ball_jitter_m: 0.01
  success_within_deg: 10.0
  claim_from_deg: 45          # the issue's expectation: for |direction| >= 45 deg ...
  claim_speedup: 3.0          # ... the omnidirectional kick reaches the ball 3 times sooner
  straight_trials: 10         # each kicker from its ideal place, straight ahead: the keyframe
                              # kick must go straight and as far as the omni kick's default
