"""ZMP preview control of the linear inverted pendulum (Kajita et al., ICRA 2003).

The centre of mass moves as a cart on a table of height ``z_c``: its ZMP is ``p = c - z_c/g c''``.
With the state ``x = (c, c', c'')`` and the jerk as input, the discrete system (period ``dt``)

    x[k+1] = A x[k] + B u[k],     p[k] = C x[k]

is controlled by the optimal preview servo of Katayama et al. (1985) that Kajita uses: the
cost ``sum Q e^2 + R u^2`` with the ZMP error ``e = p - p_ref`` is minimised on the system
augmented with the integral of the error; the gains come from the discrete algebraic Riccati
equation, which is solved here by iterating the Riccati difference equation (numpy only):

    u[k] = -G_i sum_{i<=k} e[i] - G_x x[k] - sum_{j=1..N} G_d[j] p_ref[k+j]

The same gains serve both horizontal axes (x and y are independent in the LIPM).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np


def solve_dare(a: np.ndarray, b: np.ndarray, q: np.ndarray, r: np.ndarray,
               max_iterations: int, tolerance: float) -> np.ndarray:
    """P solving P = A'PA - A'PB (R + B'PB)^-1 B'PA + Q, by fixed-point iteration of the
    Riccati difference equation from P = Q. Raises RuntimeError if it does not converge."""
    p = q.copy()
    for _ in range(max_iterations):
        bp = b.T @ p
        gain = np.linalg.solve(r + bp @ b, bp @ a)
        p_next = a.T @ p @ a - a.T @ p @ b @ gain + q
        p_next = 0.5 * (p_next + p_next.T)
        if np.max(np.abs(p_next - p)) <= tolerance * max(1.0, np.max(np.abs(p_next))):
            return p_next
        p = p_next
    raise RuntimeError(f"the Riccati iteration did not converge in {max_iterations} iterations")


@dataclass(frozen=True)
class PreviewGains:
    gi: float  # integral-of-error gain
    gx: np.ndarray  # (3,) state gain
    gd: np.ndarray  # (N,) preview gains for p_ref[k+1..k+N]


class PreviewController:
    """Cart-table preview controller for one horizontal axis, period `dt_s`."""

    def __init__(self, dt_s: float, com_height_m: float, gravity_mps2: float, horizon_steps: int,
                 error_weight: float, input_weight: float, max_iterations: int,
                 tolerance: float) -> None:
        self.dt, self.zc, self.g = dt_s, com_height_m, gravity_mps2
        self.horizon = horizon_steps
        dt = dt_s
        self.A = np.array([[1.0, dt, dt * dt / 2.0], [0.0, 1.0, dt], [0.0, 0.0, 1.0]])
        self.B = np.array([[dt ** 3 / 6.0], [dt * dt / 2.0], [dt]])
        self.C = np.array([[1.0, 0.0, -com_height_m / gravity_mps2]])
        self.gains = self._gains(error_weight, input_weight, max_iterations, tolerance)

    def _gains(self, qe: float, r: float, max_iterations: int, tolerance: float) -> PreviewGains:
        a, b, c = self.A, self.B, self.C
        at = np.zeros((4, 4))  # augmented: (integrated error, state)
        at[0, 0] = 1.0
        at[0, 1:] = (c @ a).ravel()
        at[1:, 1:] = a
        bt = np.vstack([c @ b, b])
        it = np.array([[1.0], [0.0], [0.0], [0.0]])
        ft = np.vstack([c @ a, a])
        qt = np.zeros((4, 4))
        qt[0, 0] = qe
        rr = np.array([[r]])
        p = solve_dare(at, bt, qt, rr, max_iterations, tolerance)
        s = np.linalg.inv(rr + bt.T @ p @ bt)
        gi = float((s @ bt.T @ p @ it)[0, 0])
        gx = (s @ bt.T @ p @ ft).ravel()
        ac = at - bt @ s @ bt.T @ p @ at
        x = -ac.T @ p @ it
        gd = np.zeros(self.horizon)
        gd[0] = -gi
        for j in range(1, self.horizon):
            gd[j] = float((s @ bt.T @ x)[0, 0])
            x = ac.T @ x
        return PreviewGains(gi, gx, gd)

    def zmp(self, state: np.ndarray) -> np.ndarray:
        """ZMP of state(s) (..., 3)."""
        return state[..., 0] - self.zc / self.g * state[..., 2]

    def step(self, state: np.ndarray, error_sum: np.ndarray, preview: np.ndarray):
        """One control period for one or more axes.

        state (3,) or (3, m): (c, c', c''); error_sum (m,): accumulated ZMP error so far
        (including this period's); preview (N, m): p_ref[k+1..k+N].
        Returns (next state, jerk)."""
        g = self.gains
        u = -g.gi * error_sum - g.gx @ state - g.gd @ preview
        return self.A @ state + self.B @ np.atleast_2d(u), u


class PreviewTracker:
    """Both horizontal axes of the CoM driven by one PreviewController; keeps the state and
    the error integral. Feed it the ZMP reference from now to N periods ahead each period."""

    def __init__(self, controller: PreviewController, com_xy: np.ndarray) -> None:
        self.controller = controller
        self.reset(com_xy)

    def reset(self, com_xy, velocity_xy=(0.0, 0.0)) -> None:
        self.state = np.zeros((3, 2))
        self.state[0] = com_xy
        self.state[1] = velocity_xy
        self.error_sum = np.zeros(2)

    def shift(self, offset_xy) -> None:
        """Move the CoM state (and nothing else) by an offset: used when the frame moves."""
        self.state[0] += offset_xy

    @property
    def com(self) -> np.ndarray:
        return self.state[0].copy()

    @property
    def velocity(self) -> np.ndarray:
        return self.state[1].copy()

    @property
    def zmp(self) -> np.ndarray:
        return self.controller.zmp(self.state.T)

    def step(self, reference: np.ndarray) -> np.ndarray:
        """reference (N+1, 2): p_ref[k..k+N]. Advances one period; returns the new CoM."""
        c = self.controller
        self.error_sum += c.zmp(self.state.T) - reference[0]
        self.state, _ = c.step(self.state, self.error_sum, reference[1:c.horizon + 1])
        return self.com
