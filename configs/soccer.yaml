# The match decision layer: roles, positions and the active player's choice
# (agent/roles.py, agent/ball_play.py, agent/soccer_decision.py). Schema: configs/soccer_schema.py.
roles:
  goalkeeper_number: 1
  walk_speed_mps: 0.25           # time to the ball, as every player estimates it for all
  turn_speed_radps: 1.0
  fallen_penalty_s: 8.0          # a fallen player needs about 6 s to get up
  active_hysteresis_s: 2.0       # the active player keeps the ball unless another is 2 s sooner
  keeper_clears_within_m: 1.2

support:
  # Attacking direction +x: the first supporter ahead and to one side of the ball, the second
  # behind and to the other (y mirrored to the ball's far side from the nearer touch line).
  offsets_m: [[1.2, 1.0], [-1.0, -1.2], [0.0, 2.0]]
  field_margin_m: 0.3
  keep_from_ball_m: 0.8
  keep_from_mate_m: 0.7
  open_shift_m: 0.5
  goalkeeper_line_m: 0.25
  goalkeeper_follow: 0.5
  # A pass is aimed at where its receiver stood at the decision, and the kick takes 1 to 7 s
  # (walks round the ball included): supporters walking on meanwhile were 0.9 to 1.9 m from
  # the ball's path in the default match (seed 0, 0 of 6 passes completed).
  hold_while_mate_passes: true

ball_play:
  # A shot is worth more the nearer the goal and the more of its mouth is open. It fell
  # linearly to 0 at shot_range_m before: in the default match (seed 0, tree 9ef1e4e) no shot
  # was taken in 6 minutes; a wide open goal about 2.64 m away (0.12) lost to the carry
  # (0.18), one about 1.77 m away with 4 of 7 points open (0.41) to a 1.8 m pass 1.1 m
  # forward (0.58). With the weights below those shots are worth 0.60 and 0.61 (the second
  # beats that pass by 0.03); a goal 1 of 7 open 2.6 m away 0.35, above the carry. Beyond
  # the range no shot is considered: 2.7 m, below the farthest kick (max_kick_distance_m,
  # 2.87 to 2.97 m measured with the smoothstep time law, 3.01 and 3.04 with cruise, on
  # Bullet's ball-ground contact; on the own one the cap is 3.5 m, the far kick 7.5 m) by the goal's off-centre points in front of the goal (2.77 m to
  # the farthest one sampled); from the side they lie farther (up to 3.3 m near the goal
  # line), and a shot there at the nearest open point may stop short. Checked on loading: at
  # most max_kick_distance_m.
  shot_range_m: 2.7
  shot_utility: 1.0
  shot_distance_weight: 0.15
  shot_closed_weight: 0.3
  # Shots were all kicked at max_kick_distance_m: the far kick, which first walks to its own
  # spot and turns round the ball; in the default match (seed 0, tree 3c13fc8) its shots from
  # 1.2 to 2.6 m took 15 to 22 s from the decision to the kick. Kicked 1.2 times the distance
  # to the target point, a shot from up to 1.3 m is the flat kick (configs/kick.yaml power:
  # up to 1.56 m forward on the own ball-ground contact, 1.45 m on Bullet's since the 7 cm
  # follow-through; 1.27 and 1.53 m before), from where
  # the player stands (its distance's spread: up to 8% of it
  # forward and at +-45 deg in bench kick, more to the sides).
  shot_power_margin: 1.2
  shot_samples: 7
  shot_post_margin_m: 0.15
  # A teammate 1 m straight ahead of the passer is 0.8 m beyond the ball: with 0.8 here the
  # perceived distance fell below it and the pass drill's 1 m, 0 deg trial carried the ball
  # instead (bench pass, tree 455f568). The power table starts at 0.5 m.
  pass_min_m: 0.6
  pass_max_m: 3.5
  pass_utility: 0.4
  pass_progress_weight: 0.25
  pass_distance_weight: 0.05
  open_m: 0.35
  # Walking round the ball before a far pass takes seconds: in the default match (seed 0) an
  # opponent walked into the line meanwhile and the pass hit it.
  blocked_m: 0.2
  # The far pass's walks take 5 to 10 s, and opponents come to the ball meanwhile: in the
  # default match (seed 0, tree 694def2) all 7 passes decided were dropped, 5 of them for an
  # opponent within 0.27 m of the ball (at it, beside it or behind it), none completed.
  # Such an opponent still drops the pass when it stands in the ball's way: nearer the line
  # than the ball's radius and a foot.
  contest_m: 0.3
  contest_clearance_m: 0.1
  # Below a 3 m sideways pass: 0.4 - 0.05 * 3.0 - 0.25 * 0.2 = 0.20 with the ball 0.2 m ahead
  # of the passer (the pass goes 0.2 m back); with 0.2 here the carry won by 3e-4 (bench pass,
  # 3 m at +-90 deg). Passes are preferred.
  dribble_utility: 0.18
  # A carry rolls about as far as the flat-sole kick goes (1.56 m, configs/kick.yaml power, on
  # the own ball-ground contact; 1.45 m on Bullet's; 1.53 m with the 5 cm follow-through;
  # 1.49 m with the smoothstep time law, 1.65 m until the motors' targets were interpolated
  # over the cycle): the keyframe kick has
  # one power and its carries rolled 2.6 m toward the goal on Bullet's contact; with 0.8 m the omni team lost 0-4
  # over `bench match --half-duration 120` (10 matches), with 1.6 m (and far kicks walked to
  # their own spot, reposition.long_kick.ball_spot) it drew 1-1. Asked farther than the flat
  # kick, a carry would walk to the far kick's spot first.
  dribble_distance_m: 1.56
  kick_power_margin: 1.1
  # Passes and shots are asked at most this far. It was the power table's farthest (2.9 m)
  # on Bullet's ball-ground contact; on the own one the far kick goes 7.5 m (configs/
  # kick.yaml), but the shot range and the pass utilities were tuned for kicks up to 2.9 m.
  # 3.5 m: a pass to a receiver 3 m away (the ball 2.8 m from it) is asked 1.1 times that,
  # and capped at 2.9 m the table before fell short of 6 of the 7 such passes of bench pass
  # seed 1; 3.5 m is the far kick at 0.15 s (configs/kick.yaml power).
  max_kick_distance_m: 3.5

approach:
  stop_distance_m: 0.17
  ready_window_m: [0.12, 0.24, 0.10]
  keyframe_handover_m: 0.45
  walk_to_pose:
    position_tolerance_m: 0.03
    angle_tolerance_deg: 8.0
    slow_down_distance_m: 0.4
    hysteresis: 3.0
  # Within within_m of the ball the player plans its kick every cycle and, for the kinds in
  # `kinds`, ends the walk with the kick's direction within tolerance_deg of its heading,
  # circling the ball (orbit, as the keyframe kick's walk: behaviors/ball_approach.py) when
  # far round it; a far kick (configs/kick.yaml reposition.long_kick) ends with the ball at its
  # spot and the heading along the kick (agent/approach.py). The walk is over within
  # ready_within_m and ready_within_deg of that end pose, or once it has arrived (within its
  # tolerances, walk_to_pose above) with the ball in ready_window_m. The keyframe team's walk
  # is aimed so too, until its handover. Facing the ball instead, and kicking once it was in
  # ready_window_m, 7 of the 10 passes decided in the default match (seed 0, tree 379361b)
  # went 77 to 123 deg off the heading, beyond the kick from where the robot stands (-75 to
  # +75 deg with the ball straight ahead, but for a gap at -60), 8 were asked beyond the flat
  # kick (1.52 to 2.9 m) and walked to the far kick's spot first, and 6 were dropped for an
  # opponent in the line.
  # On for passes and shots (tree d33f266; aa40dbb's code with this config): the default match
  # (seed 0) 0-1 with 7 of 7 passes completed and 1 shot (facing the ball: 1-0, 1 of 1), seed 1
  # 0-0 with 8 of 10, seed 2 1-3 with 1 of 2 (facing: 0-1 with 2 of 5, 1-0 with 1 of 2); `bench
  # match --half-duration 120` omni 3 - keyframe 0 (3 wins, 7 draws), passes omni 11 of 12,
  # keyframe 2 of 2, 24 shots (facing, tree 9c57b6a: 6 - 4, 10 of 15, 33 shots; both teams'
  # walks were changed, the keyframe team's until its handover); `bench pass` 18 of 21,
  # below its 0.9 (facing: 19 of 21; the misses are 3 m far kicks). Tried: passes only
  # (tree ce35d76): default match 0-0 with 6 of 7 passes, `bench match` 4 - 6, `bench pass`
  # 18 of 21; every kind, carries too (an earlier form of the far kick's end pose, not run
  # since): `bench match` 2 - 2, the drill 20 of 21, the default match 2-0 with 2 of 2 passes.
  # Goals are few in these samples. With the far kick's lean and outward foot (tree 25611ed,
  # configs/kick.yaml long_kick; another install, which plays other games): `bench pass` 20,
  # 19, 20 of 21 on seeds 0 to 2, `bench match` 3 - 2, the default match 1-2 with 2 of 3.
  aim:
    enabled: true
    within_m: 1.0
    tolerance_deg: 35.0
    kinds: [pass, shot]
    ready_within_m: 0.04
    ready_within_deg: 10.0
    orbit: {orbit_radius_m: 0.3, direct_within_deg: 30.0, orbit_step_deg: 40.0}

kick:
  settle_s: 0.4
  max_ball_sigma_m: 0.02
  give_up_s: 30.0
  # A kick refused from where the player stands, with the ball already at its spot (so that no
  # walk can help), was decided again at once: a carry at 48 deg was decided and refused every
  # 0.64 s for 140 s (default match, seed 1, with the walks keeping clear of other robots).
  # Within refusal_memory_s of a refusal, the ball not moved, the best option more than
  # refusal_same_deg from the refused directions is decided instead, a carry straight ahead
  # (the front kick, whose spot a walk reaches) among them unless it goes back toward the own
  # goal; with none left the player stands until the memory has passed.
  refusal_memory_s: 3.0
  refusal_ball_moved_m: 0.05
  refusal_same_deg: 10.0

say_every_s: 0.2
# Supporters and the goalkeeper follow the ball; their places are updated in steps so that the
# walk's command does not change every cycle (the walk falls most after command changes). In
# the default match (seed 0) the falls stayed about the same: 26 before, 24 after.
retarget_m: 0.4
retarget_deg: 30.0
set_play_keep_away_m: 1.0
