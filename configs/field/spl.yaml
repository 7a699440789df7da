# RoboCup Standard Platform League field (2020s rules): 9 x 6 m inside the lines.
name: spl
length: 9.0
width: 6.0
border: 0.7
line_width: 0.05
centre_circle_radius: 0.75
centre_circle_segments: 16
goal: {width: 1.5, height: 0.8, depth: 0.5, post_radius: 0.05}
goal_area: {length: 0.6, width: 2.2}
penalty_area: {length: 1.65, width: 4.0}
# The 3D league's vision reports corner flags; on this field they are thin posts at the corners.
corner_flag_height: 0.4
