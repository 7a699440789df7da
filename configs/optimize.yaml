# Kick parameter optimisation (issue 9): `run_agent.py optimize kick`, sim/optimize/.
# CMA-ES searches the Table 1 parameters of configs/kick.yaml for one kick direction. Lengths
# and heights in metres, durations in seconds, angles in degrees.

# The searched parameters and their bounds [low, high]. CMA-ES works in normalised coordinates
# (each parameter mapped to [0, 1] between its bounds) and never samples outside them. The
# hand-tuned values (table1 and table1_by_direction of configs/kick.yaml) must lie inside: the
# search starts from them. footOrientation is not searched: the planner chooses the face.
parameters:
  a: [0.02, 0.14]
  b: [0.02, 0.10]
  hP0: [0.02, 0.08]
  hP1: [0.02, 0.08]
  hP2: [0.02, 0.08]
  hP3: [0.02, 0.08]
  duration_s: [0.06, 0.50]     # the far kick's is 0.09 s (configs/kick.yaml power)
  strike_shift_m: [-0.04, 0.04]
  sole_swing_deg: [0.0, 45.0]   # ours: the sole turns over the kick curve, flat at contact

cma:
  sigma0: 0.2              # initial step size, in normalised coordinates (a fifth of each range)
  population: 8            # candidates per generation, each asked whole and told whole
  trials_per_candidate: 2  # rollouts per candidate (different ball jitter and sensor noise)

# A candidate's objective from a few noisy rollouts flatters the luckiest: the best sampled
# candidates, the CMA-ES mean of the last generation and the hand-tuned parameters are run again
# on the same `trials` rollouts (same seeds: same ball jitter and sensor noise for each), and the
# best of them is the result (the hand-tuned one if none does better).
selection:
  candidates: 3
  include_mean: true
  trials: 8

# One rollout is one full simulated kick (sim/kick_trial.py) from the robot's own noisy
# perception: the ball at `ball_m` (robot frame) moved by up to `ball_jitter_m` in x and y, the
# kicking foot fixed (the result's Table 1 is placed for this foot's inward direction), no walk
# to a ball spot: a kick the planner refuses from here is a refused rollout.
rollout:
  ball_m: [0.15, -0.05]    # bench kick's position #2, ahead of the right foot
  foot: right
  ball_jitter_m: 0.01
  sensor_noise: true

defaults:
  direction_deg: 0.0
  budget: 96               # rollouts of the CMA-ES generations (the baseline's come on top)
  workers: 2
  baseline_trials: 8       # rollouts of the hand-tuned parameters: initial_objective

# Every pool or Ray job that fails (an exception, or its worker process killed) is run again up
# to this many times; then the optimisation stops with an error naming the job.
retries: 2

# The objectives, minimised. Per rollout:
# accuracy: |direction error| (deg); a rollout that was refused, or moved the ball less than
#   min_distance_m (too short to give a direction), costs refusal_penalty_deg; a fall adds
#   fall_penalty_deg.
# distance: -(distance rolled, m), plus error_weight_m_per_deg per degree of direction error
#   beyond max_error_deg; a refused rollout costs refusal_penalty_m, a fall adds fall_penalty_m.
# A candidate's objective is the mean over its rollouts.
objectives:
  accuracy:
    min_distance_m: 0.3
    refusal_penalty_deg: 45.0
    fall_penalty_deg: 45.0
  distance:
    max_error_deg: 2.0
    error_weight_m_per_deg: 0.1
    refusal_penalty_m: 1.0
    fall_penalty_m: 2.0

# bench optimize-throughput: the same real kick rollouts with each worker count.
throughput:
  rollouts: 16             # two generations: with 8 the last rollouts of uneven length leave a worker idle (ratio 1.3 to 1.9)
  workers: [1, 2]
  goal_ratio: 1.7          # rollouts/s with the most workers over those with one
