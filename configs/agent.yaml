# The agent's own estimation settings.
orientation_filter:
  # Each cycle the estimated gravity direction moves this fraction toward the accelerometer's
  # (low: the lean of a kick accelerates the torso sideways for most of a second),
  # but only when the measured acceleration is within this deviation of 1 g (robot not shaken).
  accelerometer_gain: 0.004
  max_accelerometer_deviation_mps2: 1.5
# The robot believes it has fallen when its estimated torso tilt exceeds this angle.
fallen_tilt_deg: 50.0
