"""The kick's parameters for one kick: Table 1 for the direction asked, scaled for the
distance asked.

* Direction: configs/kick.yaml's `table1` is the forward kick's; `table1_by_direction` gives
  Table 1 for other directions (measured from the kicking foot's forward axis toward the support
  foot, so the same table serves both feet). In between, every value is interpolated linearly;
  beyond the last entry it is held.
* Power: a requested rolling distance picks the forward kick's duration and curve lengths a
  and b by linear interpolation in the calibration table (`power`, measured by
  `run_agent.py bench kick-power`); another direction's values are scaled by the same ratios.
  The table's sole swing (a faster foot within the joints' speed limits) is set as it is.
"""
from __future__ import annotations

import numpy as np

from configs.kick_schema import KickSpec, PowerPoint, Table1

NUMERIC = ("a", "b", "hP0", "hP1", "hP2", "hP3", "duration_s", "strike_shift_m", "sole_swing_deg")
POWER_KEYS = ("duration_s", "a", "b")  # scaled by the forward kick's ratios
POWER_SET_KEYS = ("sole_swing_deg",)  # set


def table1_for_distance(table1: Table1, power: list[PowerPoint], distance_m: float) -> Table1:
    """`table1` with duration_s, a, b and the sole swing set for `distance_m` (clamped to the
    table's range)."""
    if not np.isfinite(distance_m) or distance_m <= 0:
        raise ValueError(f"a kick distance must be a positive number of metres, got {distance_m!r}")
    distances = [p.distance_m for p in power]
    values = {key: float(np.interp(distance_m, distances, [getattr(p, key) for p in power]))
              for key in POWER_KEYS + POWER_SET_KEYS}
    return table1.model_copy(update=values)


def table1_for_direction(spec: KickSpec, inward_deg: float) -> Table1:
    """Table 1 for a kick `inward_deg` (deg) from the kicking foot's forward axis toward the
    support foot."""
    if not spec.table1_by_direction:
        return spec.table1
    nodes = sorted([(0.0, spec.table1)] + [
        (o.inward_deg, spec.table1.model_copy(update={
            k: v for k, v in o.model_dump().items() if k in NUMERIC and v is not None}))
        for o in spec.table1_by_direction], key=lambda node: node[0])
    angles = [angle for angle, _ in nodes]
    return spec.table1.model_copy(update={
        key: float(np.interp(inward_deg, angles, [getattr(t, key) for _, t in nodes]))
        for key in NUMERIC})


def table1_for(spec: KickSpec, inward_deg: float, distance_m: float | None = None) -> Table1:
    """Table 1 for a kick toward `inward_deg` (see table1_for_direction) and, when given, a
    rolling distance of `distance_m` (m)."""
    table1 = table1_for_direction(spec, inward_deg)
    if distance_m is None:
        return table1
    forward = table1_for_distance(spec.table1, spec.power, distance_m)
    update = {key: getattr(table1, key) * getattr(forward, key) / getattr(spec.table1, key)
              for key in POWER_KEYS if getattr(spec.table1, key) > 0}
    update.update({key: getattr(forward, key) for key in POWER_SET_KEYS})
    return table1.model_copy(update=update)
