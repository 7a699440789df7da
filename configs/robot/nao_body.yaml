# Our modelling choices for the simulated NAO body (not manufacturer figures):
# simple collision shapes that keep the physics fast and stable, visual colours, and the
# extra frames the software needs. Lengths in metres, angles in radians, link frames.
#
# Shapes: box {size: [x, y, z]}, sphere {radius}, capsule {radius, length} (length of the
# cylinder part, along the shape's z axis; rpy turns it). Each shape is used for both
# collision and visual unless `visual_only: true`.

# The sole box: its front face is at the foot bumpers (x = 0.0876 m in the ankle frame), the
# same margin is kept behind the rear force sensors, and it is `side_margin` wider than the
# force sensors on each side. Its bottom face is the sole frame (z = -0.04511 m).
sole:
  side_margin: 0.008
  thickness: 0.022

team_colours:
  blue: [0.15, 0.35, 0.95, 1.0]
  red: [0.90, 0.15, 0.15, 1.0]

body_colour: [0.93, 0.93, 0.93, 1.0]
joint_colour: [0.45, 0.45, 0.48, 1.0]

# Links that wear the team colour (chest plate, shins, upper arms).
team_coloured_links: [torso, LTibia, RTibia, LBicep, RBicep]

shapes:
  torso:
    - {box: {size: [0.085, 0.13, 0.175]}, xyz: [-0.008, 0.0, 0.025]}
    - {box: {size: [0.07, 0.12, 0.04]}, xyz: [-0.01, 0.0, -0.07], colour: joint}
  Head:
    - {sphere: {radius: 0.058}, xyz: [-0.005, 0.0, 0.058]}
  Neck:
    - {capsule: {radius: 0.018, length: 0.02}, xyz: [0.0, 0.0, -0.025], colour: joint, visual_only: true}
  LBicep:
    - {capsule: {radius: 0.024, length: 0.07}, xyz: [0.05, 0.0, 0.0], rpy: [0.0, 1.5708, 0.0]}
  RBicep:
    - {capsule: {radius: 0.024, length: 0.07}, xyz: [0.05, 0.0, 0.0], rpy: [0.0, 1.5708, 0.0]}
  LForeArm:
    - {capsule: {radius: 0.02, length: 0.04}, xyz: [0.03, 0.0, 0.0], rpy: [0.0, 1.5708, 0.0]}
  RForeArm:
    - {capsule: {radius: 0.02, length: 0.04}, xyz: [0.03, 0.0, 0.0], rpy: [0.0, 1.5708, 0.0]}
  l_wrist:
    - {box: {size: [0.06, 0.035, 0.04]}, xyz: [0.04, 0.0, 0.0], colour: joint}
  r_wrist:
    - {box: {size: [0.06, 0.035, 0.04]}, xyz: [0.04, 0.0, 0.0], colour: joint}
  LThigh:
    - {capsule: {radius: 0.034, length: 0.045}, xyz: [0.0, 0.0, -0.05]}
  RThigh:
    - {capsule: {radius: 0.034, length: 0.045}, xyz: [0.0, 0.0, -0.05]}
  LTibia:
    - {capsule: {radius: 0.03, length: 0.05}, xyz: [0.0, 0.0, -0.05]}
  RTibia:
    - {capsule: {radius: 0.03, length: 0.05}, xyz: [0.0, 0.0, -0.05]}
  LAnklePitch:
    - {sphere: {radius: 0.02}, xyz: [0.0, 0.0, 0.0], colour: joint, visual_only: true}
  RAnklePitch:
    - {sphere: {radius: 0.02}, xyz: [0.0, 0.0, 0.0], colour: joint, visual_only: true}
  # l_ankle / r_ankle get the sole box computed from the sensor frames (see `sole` above),
  # plus this upper foot block.
  l_ankle:
    - {box: {size: [0.09, 0.055, 0.02]}, xyz: [0.015, 0.003, -0.015], visual_only: true}
  r_ankle:
    - {box: {size: [0.09, 0.055, 0.02]}, xyz: [0.015, -0.003, -0.015], visual_only: true}

# Frames added as massless fixed links (see sim/nao_urdf.py for how "massless" is modelled).
# The pelvis frame of the paper's Fig. 4: midway between the hip joint centres, torso axes.
extra_frames:
  pelvis: {parent_link: torso, xyz: [0.0, 0.0, -0.085], rpy: [0.0, 0.0, 0.0]}
