"""The omnidirectional walk: ZMP preview control (zmp_preview), footstep planning (footsteps),
the gait generator (gait) and the Walk behavior (walk)."""
