"""The search space: Table 1 values between bounds, in normalised coordinates.

A point x in [0, 1]^n maps to the physical value low + x (high - low) of each parameter (m, s;
see configs/kick_schema.Table1). The result is placed in a KickSpec for one kick direction,
measured as the kick measures it: from the kicking foot's forward axis toward the support foot
(deg; `inward_deg`).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from behaviors.kick.power import NUMERIC, table1_for_direction
from behaviors.kick.reposition import inward_deg
from configs.kick_schema import KickSpec, Table1Override
from configs.optimize_schema import OptimizeSpec

__all__ = ["SearchSpace", "inward_deg", "place_table1", "hand_tuned"]


@dataclass(frozen=True)
class SearchSpace:
    names: tuple[str, ...]
    low: np.ndarray
    high: np.ndarray

    @classmethod
    def from_spec(cls, spec: OptimizeSpec) -> "SearchSpace":
        names = tuple(spec.parameters)
        bounds = np.array([spec.parameters[n] for n in names], float)
        return cls(names, bounds[:, 0], bounds[:, 1])

    @property
    def unit_bounds(self) -> np.ndarray:
        """The bounds CMA-ES sees: [0, 1] for every parameter (shape n x 2)."""
        return np.tile([0.0, 1.0], (len(self.names), 1))

    def physical(self, x) -> dict[str, float]:
        """Table 1 values (m, s) of the normalised point `x`."""
        values = self.low + np.asarray(x, float) * (self.high - self.low)
        return {name: float(v) for name, v in zip(self.names, values)}

    def normalised(self, values: dict[str, float]) -> np.ndarray:
        """The normalised point of Table 1 values; ValueError naming any value out of bounds."""
        outside = [f"{n} = {values[n]:g} not in [{lo:g}, {hi:g}]"
                   for n, lo, hi in zip(self.names, self.low, self.high)
                   if not lo <= values[n] <= hi]
        if outside:
            raise ValueError("the hand-tuned Table 1 lies outside configs/optimize.yaml's "
                             "parameters bounds: " + "; ".join(outside))
        return np.array([(values[n] - lo) / (hi - lo)
                         for n, lo, hi in zip(self.names, self.low, self.high)])


def hand_tuned(kick: KickSpec, inward: float, names) -> dict[str, float]:
    """The Table 1 values `names` that `kick` uses for a kick `inward` deg (interpolated)."""
    table1 = table1_for_direction(kick, inward)
    return {name: float(getattr(table1, name)) for name in names}


def place_table1(kick: KickSpec, inward: float, values: dict[str, float]) -> KickSpec:
    """`kick` with Table 1 set to `values` for kicks `inward` deg: in `table1` for 0 deg (the
    other directions' entries first filled in with the old table1's values, so that they do not
    change), else as the `table1_by_direction` entry at `inward` (replacing one there)."""
    if inward == 0.0:
        old = kick.table1
        entries = [o.model_copy(update={k: getattr(old, k) for k in NUMERIC
                                        if getattr(o, k) is None})
                   for o in kick.table1_by_direction]
        return kick.model_copy(update={"table1": old.model_copy(update=values),
                                       "table1_by_direction": entries})
    entry = Table1Override(inward_deg=inward, **values)
    others = [o for o in kick.table1_by_direction if o.inward_deg != inward]
    entries = sorted(others + [entry], key=lambda o: o.inward_deg)
    return kick.model_copy(update={"table1_by_direction": entries})
