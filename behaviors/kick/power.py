"""Kick power: a requested rolling distance picks the Table 1 parameters that set the foot's
speed (the Kick phase's duration and the curve lengths a and b), by linear interpolation in the
calibration table of configs/kick.yaml (measured by `run_agent.py bench kick-power`)."""
from __future__ import annotations

import numpy as np

from configs.kick_schema import PowerPoint, Table1


def table1_for_distance(table1: Table1, power: list[PowerPoint], distance_m: float) -> Table1:
    """`table1` with duration_s, a and b set for `distance_m` (clamped to the table's range)."""
    if not np.isfinite(distance_m) or distance_m <= 0:
        raise ValueError(f"a kick distance must be a positive number of metres, got {distance_m!r}")
    distances = [p.distance_m for p in power]
    values = {key: float(np.interp(distance_m, distances, [getattr(p, key) for p in power]))
              for key in ("duration_s", "a", "b")}
    return table1.model_copy(update=values)
