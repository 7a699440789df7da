"""The kick's parameters for one kick: Table 1 for the direction asked, scaled for the
distance asked.

* Direction: configs/kick.yaml's `table1` is the forward kick's; `table1_by_direction` gives
  Table 1 for other directions (measured from the kicking foot's forward axis toward the support
  foot, so the same table serves both feet). In between, every value is interpolated linearly;
  beyond the last entry it is held.
* Power: a requested rolling distance picks the forward kick's duration and curve lengths a
  and b by linear interpolation in the calibration table (`power`, measured by
  `run_agent.py bench kick-power`); another direction's values are scaled by the ratios of
  those values to the Table 1 the table was measured with.
  An entry may also set Table 1 values of the forward kick (heights, striking point, sole
  swing: a kick optimised for distance). Such entries count with a weight that falls from 1 at
  0 deg to 0 at the first `table1_by_direction` entry: a kick across the body takes its power
  from the flat-sole calibration and keeps its own Table 1. That calibration is
  `power_across` when given (its ratios taken against the Table 1 it was measured with: the
  forward kick's own may then differ, as its follow-through does), else the entries of
  `power` that set nothing else.
"""
from __future__ import annotations

import numpy as np

from configs.kick_schema import POWER_SET_KEYS, KickSpec, PowerMeasuredWith, PowerPoint, Table1

NUMERIC = ("a", "b", "hP0", "hP1", "hP2", "hP3", "duration_s", "strike_shift_m", "sole_swing_deg",
           "aim_offset_deg")
POWER_KEYS = ("duration_s", "a", "b")  # scaled by a calibration's ratios (table1_for)


def table1_for_distance(table1: Table1, power: list[PowerPoint], distance_m: float) -> Table1:
    """`table1` with the power table's values (duration_s, a, b, and those of POWER_SET_KEYS an
    entry gives) for `distance_m`, clamped to the table's range."""
    if not np.isfinite(distance_m) or distance_m <= 0:
        raise ValueError(f"a kick distance must be a positive number of metres, got {distance_m!r}")
    distances = [p.distance_m for p in power]

    def at(point: PowerPoint, key: str) -> float:
        value = getattr(point, key)
        return getattr(table1, key) if value is None else value

    values = {key: float(np.interp(distance_m, distances, [at(p, key) for p in power]))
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
    weight = forward_weight(spec, inward_deg)
    forward = table1_for_distance(spec.table1, spec.power, distance_m)
    across, measured_with = _across_calibration(spec, distance_m)
    update = {}
    for key in POWER_KEYS:
        ratio = (weight * _ratio(forward, spec.table1, key)
                 + (1.0 - weight) * _ratio(across, measured_with, key))
        update[key] = getattr(table1, key) * ratio
    update.update({key: getattr(table1, key) - getattr(spec.table1, key)
                   + weight * getattr(forward, key) + (1.0 - weight) * getattr(across, key)
                   for key in POWER_SET_KEYS})
    return table1.model_copy(update=update)


def _ratio(point: Table1, measured_with: Table1 | PowerMeasuredWith, key: str) -> float:
    """How much a power point scales Table 1's `key` (1 where the calibration's value is 0)."""
    reference = getattr(measured_with, key)
    return getattr(point, key) / reference if reference > 0 else 1.0


def _across_calibration(spec: KickSpec, distance_m: float
                        ) -> tuple[Table1, Table1 | PowerMeasuredWith]:
    """The flat-sole calibration's values for `distance_m` and the Table 1 it was measured
    with: `power_across` when the spec has one (the forward kick's own table then serves the
    forward kick only), else the flat entries of `power`, measured with `table1`."""
    if spec.power_across is not None:
        return (table1_for_distance(spec.table1, spec.power_across.points, distance_m),
                spec.power_across.measured_with)
    flat_entries = [p for p in spec.power if p.flat] or spec.power
    return table1_for_distance(spec.table1, flat_entries, distance_m), spec.table1


def forward_weight(spec: KickSpec, inward_deg: float) -> float:
    """How much of the power table's change to the forward kick's Table 1 a kick `inward_deg`
    takes: 1 at 0 deg, falling linearly to 0 at the nearest direction entry's angle (either
    side: outward kicks strike with the outer side)."""
    angles = [abs(o.inward_deg) for o in spec.table1_by_direction if o.inward_deg != 0]
    if not angles:
        return 1.0
    return float(np.clip(1.0 - abs(inward_deg) / min(angles), 0.0, 1.0))
