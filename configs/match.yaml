# Default match: 3 vs 3 on the SPL field.
field: spl
team_size: 3
duration_s: 60.0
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
# Passes (sim/match_events.py): completed when the ball, once rolling, passes within
# pass_success_m of the receiver within pass_watch_s after the kick (the issue's 0.3 m).
pass_success_m: 0.3
pass_watch_s: 6.0
rolling_mps: 0.3
record_fps: 15
record_size: [640, 360]
