# RoboCup 3D Simulation League field: 30 x 20 m, goals 2.1 m wide and 0.8 m high.
name: sim3d
length: 30.0
width: 20.0
border: 1.0
line_width: 0.05
centre_circle_radius: 2.0
centre_circle_segments: 10
goal: {width: 2.1, height: 0.8, depth: 0.6, post_radius: 0.05}
# The 3D league's only box in front of each goal (its "penalty area").
goal_area: {length: 1.8, width: 3.9}
corner_flag_height: 0.4
