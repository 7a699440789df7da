# NAO H25 V5.0: the manufacturer's published figures (SI units).
# inertia is [ixx, ixy, ixz, iyy, iyz, izz] about the link's centre of mass, in the link frame.
robot: NAO H25 V5.0
units: metres, kilograms, radians, N*m, rad/s
provenance: Figures as published by the manufacturer for the NAO H25 V5.0 (link offsets, per-link masses, centres of mass
  and inertia tensors about the link CoM, joint limits, maximum joint speeds and torques). Each joint frame is expressed in
  its parent joint's frame; all joints at zero put the legs straight down and the arms straight forward. Copied from shared/reference/nao_h25_v50.json;
  the URDF in this folder is generated from this file by `python -m sim.nao_urdf`.
joints:
- name: HeadYaw
  parent_link: torso
  child_link: Neck
  origin_xyz: [0.0, 0.0, 0.1265]
  axis: [0.0, 0.0, 1.0]
  lower: -2.08567
  upper: 2.08567
  max_torque: 1.547
  max_velocity: 8.26797
- name: HeadPitch
  parent_link: Neck
  child_link: Head
  origin_xyz: [0.0, 0.0, 0.0]
  axis: [0.0, 1.0, 0.0]
  lower: -0.671952
  upper: 0.514872
  max_torque: 1.532
  max_velocity: 7.19407
- name: LHipYawPitch
  parent_link: torso
  child_link: LPelvis
  origin_xyz: [0.0, 0.05, -0.085]
  axis: [0.0, 0.707106, -0.707106]
  lower: -1.14529
  upper: 0.740718
  max_torque: 3.348
  max_velocity: 4.16174
- name: LHipRoll
  parent_link: LPelvis
  child_link: LHip
  origin_xyz: [0.0, 0.0, 0.0]
  axis: [1.0, 0.0, 0.0]
  lower: -0.379435
  upper: 0.79046
  max_torque: 3.348
  max_velocity: 4.16174
- name: LHipPitch
  parent_link: LHip
  child_link: LThigh
  origin_xyz: [0.0, 0.0, 0.0]
  axis: [0.0, 1.0, 0.0]
  lower: -1.53589
  upper: 0.48398
  max_torque: 3.023
  max_velocity: 6.40239
- name: LKneePitch
  parent_link: LThigh
  child_link: LTibia
  origin_xyz: [0.0, 0.0, -0.1]
  axis: [0.0, 1.0, 0.0]
  lower: -0.0923279
  upper: 2.11255
  max_torque: 3.023
  max_velocity: 6.40239
- name: LAnklePitch
  parent_link: LTibia
  child_link: LAnklePitch
  origin_xyz: [0.0, 0.0, -0.1029]
  axis: [0.0, 1.0, 0.0]
  lower: -1.18944
  upper: 0.922581
  max_torque: 3.023
  max_velocity: 6.40239
- name: LAnkleRoll
  parent_link: LAnklePitch
  child_link: l_ankle
  origin_xyz: [0.0, 0.0, 0.0]
  axis: [1.0, 0.0, 0.0]
  lower: -0.397761
  upper: 0.768992
  max_torque: 3.348
  max_velocity: 4.16174
- name: RHipYawPitch
  parent_link: torso
  child_link: RPelvis
  origin_xyz: [0.0, -0.05, -0.085]
  axis: [0.0, 0.707106, 0.707106]
  lower: -1.14529
  upper: 0.740718
  max_torque: 3.348
  max_velocity: 4.16174
- name: RHipRoll
  parent_link: RPelvis
  child_link: RHip
  origin_xyz: [0.0, 0.0, 0.0]
  axis: [1.0, 0.0, 0.0]
  lower: -0.79046
  upper: 0.379435
  max_torque: 3.348
  max_velocity: 4.16174
- name: RHipPitch
  parent_link: RHip
  child_link: RThigh
  origin_xyz: [0.0, 0.0, 0.0]
  axis: [0.0, 1.0, 0.0]
  lower: -1.53589
  upper: 0.48398
  max_torque: 3.0226
  max_velocity: 6.40239
- name: RKneePitch
  parent_link: RThigh
  child_link: RTibia
  origin_xyz: [0.0, 0.0, -0.1]
  axis: [0.0, 1.0, 0.0]
  lower: -0.0923279
  upper: 2.11255
  max_torque: 3.0226
  max_velocity: 6.40239
- name: RAnklePitch
  parent_link: RTibia
  child_link: RAnklePitch
  origin_xyz: [0.0, 0.0, -0.1029]
  axis: [0.0, 1.0, 0.0]
  lower: -1.1863
  upper: 0.932006
  max_torque: 3.0226
  max_velocity: 6.40239
- name: RAnkleRoll
  parent_link: RAnklePitch
  child_link: r_ankle
  origin_xyz: [0.0, 0.0, 0.0]
  axis: [1.0, 0.0, 0.0]
  lower: -0.768992
  upper: 0.397761
  max_torque: 3.348
  max_velocity: 4.16174
- name: LShoulderPitch
  parent_link: torso
  child_link: LShoulder
  origin_xyz: [0.0, 0.098, 0.1]
  axis: [0.0, 1.0, 0.0]
  lower: -2.08567
  upper: 2.08567
  max_torque: 1.329
  max_velocity: 8.26797
- name: LShoulderRoll
  parent_link: LShoulder
  child_link: LBicep
  origin_xyz: [0.0, 0.0, 0.0]
  axis: [0.0, 0.0, 1.0]
  lower: -0.314159
  upper: 1.32645
  max_torque: 1.7835
  max_velocity: 7.19407
- name: LElbowYaw
  parent_link: LBicep
  child_link: LElbow
  origin_xyz: [0.105, 0.015, 0.0]
  axis: [1.0, 0.0, 0.0]
  lower: -2.08567
  upper: 2.08567
  max_torque: 1.547
  max_velocity: 8.26797
- name: LElbowRoll
  parent_link: LElbow
  child_link: LForeArm
  origin_xyz: [0.0, 0.0, 0.0]
  axis: [0.0, 0.0, 1.0]
  lower: -1.54462
  upper: -0.0349066
  max_torque: 1.532
  max_velocity: 7.19407
- name: LWristYaw
  parent_link: LForeArm
  child_link: l_wrist
  origin_xyz: [0.05595, 0.0, 0.0]
  axis: [1.0, 0.0, 0.0]
  lower: -1.82387
  upper: 1.82387
  max_torque: 0.4075
  max_velocity: 24.6229
- name: RShoulderPitch
  parent_link: torso
  child_link: RShoulder
  origin_xyz: [0.0, -0.098, 0.1]
  axis: [0.0, 1.0, 0.0]
  lower: -2.08567
  upper: 2.08567
  max_torque: 1.329
  max_velocity: 8.26797
- name: RShoulderRoll
  parent_link: RShoulder
  child_link: RBicep
  origin_xyz: [0.0, 0.0, 0.0]
  axis: [0.0, 0.0, 1.0]
  lower: -1.32645
  upper: 0.314159
  max_torque: 1.783
  max_velocity: 7.19407
- name: RElbowYaw
  parent_link: RBicep
  child_link: RElbow
  origin_xyz: [0.105, -0.015, 0.0]
  axis: [1.0, 0.0, 0.0]
  lower: -2.08567
  upper: 2.08567
  max_torque: 1.547
  max_velocity: 8.26797
- name: RElbowRoll
  parent_link: RElbow
  child_link: RForeArm
  origin_xyz: [0.0, 0.0, 0.0]
  axis: [0.0, 0.0, 1.0]
  lower: 0.0349066
  upper: 1.54462
  max_torque: 1.532
  max_velocity: 7.19407
- name: RWristYaw
  parent_link: RForeArm
  child_link: r_wrist
  origin_xyz: [0.05595, 0.0, 0.0]
  axis: [1.0, 0.0, 0.0]
  lower: -1.82387
  upper: 1.82387
  max_torque: 0.4075
  max_velocity: 24.6229
links:
  Head:
    mass: 0.60533
    com: [-0.00112, 0.0, 0.05258]
    inertia: [0.000957766, 8.78814e-06, 5.33702e-06, 0.000816836, -2.99579e-05, 0.000984976]
  LAnklePitch:
    mass: 0.13416
    com: [0.00045, 0.00029, 0.00685]
    inertia: [3.22034e-05, -8.83212e-09, 4.27549e-06, 6.7943e-05, 2.84849e-07, 5.48269e-05]
  LBicep:
    mass: 0.15777
    com: [0.02455, 0.00563, 0.0033]
    inertia: [8.7181e-05, -2.53381e-05, -1.4213e-05, 0.000274712, 4.71439e-07, 0.000241812]
  LElbow:
    mass: 0.06483
    com: [-0.02744, 0.0, -0.00014]
    inertia: [5.59588e-06, 4.21e-09, 2.92241e-07, 2.66179e-05, -1.84e-09, 2.76294e-05]
  LForeArm:
    mass: 0.07761
    com: [0.02556, 0.00281, 0.00076]
    inertia: [2.46746e-05, 3.23152e-06, 1.58221e-06, 3.83837e-05, 1.39194e-07, 3.59708e-05]
  LHip:
    mass: 0.14053
    com: [-0.01549, 0.00029, -0.00515]
    inertia: [2.38445e-05, -6.53605e-07, 7.12893e-06, 6.08246e-05, -2.14072e-07, 5.43691e-05]
  LPelvis:
    mass: 0.06981
    com: [-0.00781, -0.01114, 0.02661]
    inertia: [2.3407e-05, 1.07922e-06, -1.76003e-06, 4.76355e-05, 2.76058e-06, 4.97021e-05]
  LShoulder:
    mass: 0.09304
    com: [-0.00165, -0.02663, 0.00014]
    inertia: [1.83025e-05, 2.06011e-06, 1.88776e-09, 1.39005e-05, -3.66592e-07, 2.01862e-05]
  LThigh:
    mass: 0.38968
    com: [0.00138, 0.00221, -0.05373]
    inertia: [0.000509844, 2.11296e-06, 5.64129e-05, 0.000465358, -7.91029e-06, 0.000301098]
  LTibia:
    mass: 0.30142
    com: [0.00453, 0.00225, -0.04936]
    inertia: [0.000446171, 3.70584e-06, -3.09008e-05, 0.000388084, 6.01953e-06, 0.000185516]
  Neck:
    mass: 0.07842
    com: [-1.0e-05, 0.0, -0.02742]
    inertia: [1.60324e-05, 1.57e-09, 3.16276e-09, 1.70394e-05, -5.295e-08, 5.53372e-06]
  RAnklePitch:
    mass: 0.13416
    com: [0.00045, -0.00029, 0.00685]
    inertia: [3.22017e-05, 4.68321e-08, 4.28821e-06, 6.79885e-05, -2.71089e-07, 5.48747e-05]
  RBicep:
    mass: 0.15777
    com: [0.02455, -0.00563, 0.0033]
    inertia: [0.000103401, 5.48849e-05, -1.32643e-05, 0.00027077, 9.16707e-06, 0.000254529]
  RElbow:
    mass: 0.06483
    com: [-0.02744, 0.0, -0.00014]
    inertia: [5.59588e-06, 4.21e-09, 2.92241e-07, 2.66179e-05, -1.84e-09, 2.76294e-05]
  RForeArm:
    mass: 0.07761
    com: [0.02556, -0.00281, 0.00076]
    inertia: [2.47331e-05, -3.2418e-06, 9.06451e-07, 3.84719e-05, -1.38804e-07, 3.59319e-05]
  RHip:
    mass: 0.14053
    com: [-0.01549, -0.00029, -0.00515]
    inertia: [2.38475e-05, 6.12085e-07, 7.10235e-06, 6.0824e-05, 2.12392e-07, 5.43727e-05]
  RPelvis:
    mass: 0.06981
    com: [-0.00781, 0.01114, 0.02661]
    inertia: [3.18766e-05, -1.07152e-06, -1.77295e-06, 5.18361e-05, -7.00664e-06, 5.39657e-05]
  RShoulder:
    mass: 0.09304
    com: [-0.00165, 0.02663, 0.00014]
    inertia: [1.83025e-05, -2.06011e-06, 1.88776e-09, 1.39005e-05, 3.66592e-07, 2.01862e-05]
  RThigh:
    mass: 0.38968
    com: [0.00138, -0.00221, -0.05373]
    inertia: [0.000510607, -2.02799e-06, 5.69893e-05, 0.0004665, 7.09563e-06, 0.000301333]
  RTibia:
    mass: 0.30142
    com: [0.00453, -0.00225, -0.04936]
    inertia: [0.000446921, -3.96872e-06, -3.94009e-05, 0.000387711, -5.00034e-06, 0.000183741]
  l_ankle:
    mass: 0.17184
    com: [0.02542, 0.0033, -0.03239]
    inertia: [8.72911e-05, 8.71925e-06, -2.10563e-06, 0.000353024, 3.73459e-07, 0.000412846]
  l_wrist:
    mass: 0.18533
    com: [0.03434, -0.00088, 0.00308]
    inertia: [6.86477e-05, 1.15465e-07, -2.87254e-06, 0.000135756, 2.67539e-06, 0.000133228]
  r_ankle:
    mass: 0.17184
    com: [0.02542, -0.0033, -0.03239]
    inertia: [8.71513e-05, -8.53992e-06, -2.35184e-06, 0.000352156, -4.81708e-07, 0.000412125]
  r_wrist:
    mass: 0.18533
    com: [0.03434, 0.00088, 0.00308]
    inertia: [6.86477e-05, 1.13165e-05, -2.87254e-06, 0.000135756, 3.68003e-06, 0.000133228]
  torso:
    mass: 1.04956
    com: [-0.00413, 0.0, 0.04342]
    inertia: [0.00308361, 1.43116e-05, -3.30211e-05, 0.0028835, -2.70793e-05, 0.0015924]
frames:
  CameraBottom_frame:
    parent_link: Head
    xyz: [0.05071, 0.0, 0.01774]
    rpy: [0.0, 0.692896, 0.0]
  CameraTop_frame:
    parent_link: Head
    xyz: [0.05871, 0.0, 0.06364]
    rpy: [0.0, 0.0209435, 0.0]
  ImuTorsoAccelerometer_frame:
    parent_link: torso
    xyz: [-0.008, 0.00606, 0.027]
    rpy: [0.0, 0.0, 0.0]
  ImuTorsoGyrometer_frame:
    parent_link: torso
    xyz: [-0.008, 0.006, 0.029]
    rpy: [0.0, 0.0, 0.0]
  LFootBumperLeft_frame:
    parent_link: l_ankle
    xyz: [0.0876, 0.019, -0.0353]
    rpy: [0.0, 0.0, 0.0]
  LFootBumperRight_frame:
    parent_link: l_ankle
    xyz: [0.0876, -0.014, -0.0353]
    rpy: [0.0, 0.0, 0.0]
  LFsrFL_frame:
    parent_link: l_ankle
    xyz: [0.07025, 0.0299, -0.04511]
    rpy: [0.0, 0.0, 0.0]
  LFsrFR_frame:
    parent_link: l_ankle
    xyz: [0.07025, -0.0231, -0.04511]
    rpy: [0.0, 0.0, 0.0]
  LFsrRL_frame:
    parent_link: l_ankle
    xyz: [-0.03025, 0.0299, -0.04511]
    rpy: [0.0, 0.0, 0.0]
  LFsrRR_frame:
    parent_link: l_ankle
    xyz: [-0.02965, -0.0191, -0.04511]
    rpy: [0.0, 0.0, 0.0]
  RFootBumperLeft_frame:
    parent_link: r_ankle
    xyz: [0.0876, 0.014, -0.0353]
    rpy: [0.0, 0.0, 0.0]
  RFootBumperRight_frame:
    parent_link: r_ankle
    xyz: [0.0876, -0.019, -0.0353]
    rpy: [0.0, 0.0, 0.0]
  RFsrFL_frame:
    parent_link: r_ankle
    xyz: [0.07025, 0.0231, -0.04511]
    rpy: [0.0, 0.0, 0.0]
  RFsrFR_frame:
    parent_link: r_ankle
    xyz: [0.07025, -0.0299, -0.04511]
    rpy: [0.0, 0.0, 0.0]
  RFsrRL_frame:
    parent_link: r_ankle
    xyz: [-0.03025, 0.0191, -0.04511]
    rpy: [0.0, 0.0, 0.0]
  RFsrRR_frame:
    parent_link: r_ankle
    xyz: [-0.02965, -0.0299, -0.04511]
    rpy: [0.0, 0.0, 0.0]
  gaze:
    parent_link: Head
    xyz: [0.05871, 0.0, 0.06364]
    rpy: [0.0, 0.0, 0.0]
  l_sole:
    parent_link: l_ankle
    xyz: [0.0, 0.0, -0.04511]
    rpy: [0.0, 0.0, 0.0]
  r_sole:
    parent_link: r_ankle
    xyz: [0.0, 0.0, -0.04511]
    rpy: [0.0, 0.0, 0.0]
