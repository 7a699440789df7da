# Default match: 3 vs 3 on the SPL field.
field: spl
team_size: 3
progress_every_s: 10.0
teams: [blue, red]
# Kick-off formation of the team on the left side (the other team is mirrored), as fractions of
# the field length (x, own half is negative) and width (y). Slot k is player number k + 1.
formation:
  - {role: goalkeeper, x_fraction: -0.46, y_fraction: 0.0}
  - {role: defender, x_fraction: -0.28, y_fraction: 0.15}
  - {role: striker, x_fraction: -0.06, y_fraction: -0.05}
  - {role: defender, x_fraction: -0.28, y_fraction: -0.2}
  - {role: midfielder, x_fraction: -0.15, y_fraction: 0.3}
  - {role: midfielder, x_fraction: -0.15, y_fraction: -0.3}
# The teams' kicks: the omnidirectional kick, or the keyframe baseline (--opponent).
kickers: [omni, omni]
# The agents of a match are dealt to this many processes (this one and agent_processes - 1
# workers, sim/agent_host.py): the physics cannot overlap with the agents' cycle, but the agents
# can think side by side. The game is the same, to the bit, with any number.
agent_processes: 2
# Pipelined, the physics of a cycle runs while the agents (all in the workers) think about the
# perception taken before it: every Action then acts one cycle (20 ms) after its Perception
# instead of at once. Faster (default match, seed 0: real-time factor 1.52 against 1.27), but not
# the game the benchmarks play: off by default (--pipelined).
pipelined: false
# Passes (sim/match_events.py): completed when the ball, once rolling, passes within
# pass_success_m of the receiver within pass_watch_s after the kick (the issue's 0.3 m).
pass_success_m: 0.3
pass_watch_s: 6.0
rolling_mps: 0.3
# bench pass: a passer with the ball 0.2 m ahead, in its own half facing the opponent goal; the
# receiver at each distance and angle from its heading, standing and talking.
pass_drill:
  field: spl
  passer_pose: [-1.5, 0.0, 0.0]
  ball_ahead_m: 0.2
  distances_m: [1.0, 2.0, 3.0]
  angles_deg: [-90, -60, -30, 0, 30, 60, 90]
  timeout_s: 40.0
# bench match: seeded matches of the two teams, sides swapped every other seed.
match_bench:
  matches: 10
  halves: 2
  half_duration_s: 180.0
  opponents: [omni, keyframe]
# A match's summary reports its memory growth from this much simulated time on (the first
# minute fills caches that fill once).
memory_warm_up_s: 60.0
record_fps: 15
record_size: [640, 360]
# The referee (sim/referee.py), after the RoboCup 3D Simulation League's server. Times are
# simulated seconds, distances metres.
referee:
  halves: 2
  half_duration_s: 180.0
  first_kick_off: left      # the right side kicks off the second half
  kick_off_delay_s: 1.0     # BeforeKickOff: players beam to their formation, the clock waits
  goal_pause_s: 3.0         # Goal_Left/Right, then a kick-off for the conceding team
  half_time_pause_s: 3.0
  set_play_timeout_s:       # the team with the set play has this long to touch the ball
    kick_off_s: 15.0
    kick_in_s: 15.0
    corner_kick_s: 15.0
    goal_kick_s: 15.0
  free_kick_exclusion_radius_m: 1.0   # 3D league: 2 m on its 30 x 20 m field
  move_intruders: true
  intruder_clearance_m: 0.1
  kick_in_inset_m: 0.0      # on the touch line where the ball left
  corner_inset_m: 0.0       # on the corner
  goal_kick_distance_m: 0.6 # the front edge of the spl goal area, on the goal's axis
