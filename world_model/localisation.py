"""Self-localisation: the robot frame's pose (x m, y m, theta rad) in the field frame.

An extended Kalman filter fuses the odometry of every cycle (world_model.body_frame) with what
vision reports: goal posts and corner flags (named, so each is matched to its field position
directly) and line segments (matched to the nearest field line under the current estimate;
each visible end must lie on it). Every measurement is gated by its Mahalanobis distance.

Global relocalisation, for the start, after a beam to an unknown pose, after a fall or whenever
the filter keeps rejecting what it sees: the landmarks seen over the last `relocalise_window_s`
are carried into one frame by odometry and aligned with their field positions (2D Procrustes);
a fit with a small residual over at least two landmarks far enough apart resets the filter.

The symmetric field: the league's vision names every landmark in the field frame (G1L is always
the +y post of the goal at x < 0), so a landmark fix is never mirrored; which goal is ours comes
from GameState.side (used for the initial guess) and line matching is local to the estimate
(continuity), gated so that a mirrored match is rejected.
"""
from __future__ import annotations

import math
from collections import deque

import numpy as np

from agent.interface import GameState, Vision
from configs.world_model_schema import LocalisationSpec, VisionErrorSpec
from world_model.body_frame import BodyState, compose, inverse, transform_points, wrap_angle
from world_model.field import FieldGeometry


def point_sigmas(spec: VisionErrorSpec, point: np.ndarray, camera: np.ndarray
                 ) -> tuple[float, float]:
    """(radial, tangential) standard deviations (m) on the ground plane of a point seen by the
    camera, robot frame: distance noise, angle noise, the tilt error acting over the height
    difference and the camera height, and a floor (calibration, kinematics)."""
    d = np.asarray(point) - camera
    distance = math.sqrt(float(d @ d))
    tilt = math.radians(spec.tilt_sigma_deg) * (abs(float(d[2])) + float(camera[2]))
    base = spec.floor_sigma_m ** 2 + tilt * tilt
    radial = base + (spec.distance_sigma_percent / 100 * distance) ** 2
    tangential = base + (math.radians(spec.angle_sigma_deg) * distance) ** 2
    return math.sqrt(radial), math.sqrt(tangential)


def align_2d(a: np.ndarray, b: np.ndarray) -> tuple[np.ndarray, float]:
    """The 2D rigid transform (x, y, theta) T minimising sum |T(a_i) - b_i|^2, and the RMS
    residual; a, b (N, 2)."""
    ca, cb = a.mean(axis=0), b.mean(axis=0)
    da, db = a - ca, b - cb
    sxx = float(np.sum(da[:, 0] * db[:, 0] + da[:, 1] * db[:, 1]))
    sxy = float(np.sum(da[:, 0] * db[:, 1] - da[:, 1] * db[:, 0]))
    theta = math.atan2(sxy, sxx)
    c, s = math.cos(theta), math.sin(theta)
    t = cb - np.array([c * ca[0] - s * ca[1], s * ca[0] + c * ca[1]])
    pose = np.array([t[0], t[1], theta])
    residual = transform_points(pose, a)[:, :2] - b
    return pose, float(np.sqrt(np.mean(np.sum(residual ** 2, axis=1))))


class Localisation:
    """EKF of the pose with landmark and line updates, and global relocalisation."""

    def __init__(self, spec: LocalisationSpec, field: FieldGeometry) -> None:
        self.spec, self.field = spec, field
        self.landmarks = {name: p[:2].copy() for name, p in field.landmarks.items()}
        starts = np.array([a[:2] for a, _ in field.lines])
        ends = np.array([b[:2] for _, b in field.lines])
        self._line_a = starts
        self._line_dir = ends - starts
        self._line_len = np.linalg.norm(self._line_dir, axis=1)
        self._line_dir = self._line_dir / self._line_len[:, None]
        self._line_normal = np.stack([-self._line_dir[:, 1], self._line_dir[:, 0]], axis=1)
        self._line_angle = np.arctan2(self._line_dir[:, 1], self._line_dir[:, 0])
        self.pose = np.zeros(3)
        self.P = np.diag([1.0, 1.0, 1.0])
        self.lost = True
        self._initial_guess_done = False
        self.odom = np.zeros(3)  # integrated odometry, an arbitrary frame
        self._buffer: deque[tuple[float, str, np.ndarray]] = deque()
        self._rejected_updates = 0
        self._first_rejected_s = 0.0
        self._updates = 0
        self.time_s = 0.0
        self.relocalisations = 0
        self.last_update_s = -math.inf
        self.accepted = {"landmarks": 0, "lines": 0}
        self.rejected = {"landmarks": 0, "lines": 0}

    # --- state ----------------------------------------------------------------------------

    @property
    def covariance(self) -> np.ndarray:
        return self.P.copy()

    @property
    def position_sigma_m(self) -> float:
        """Root of the largest eigenvalue of the position covariance (m)."""
        a, b, d = float(self.P[0, 0]), float(self.P[0, 1]), float(self.P[1, 1])
        half_trace = 0.5 * (a + d)
        return math.sqrt(max(half_trace + math.sqrt(max(half_trace ** 2 - (a * d - b * b), 0.0)),
                             0.0))

    @property
    def heading_sigma_rad(self) -> float:
        return math.sqrt(max(float(self.P[2, 2]), 0.0))

    @property
    def localised(self) -> bool:
        return not self.lost and self.position_sigma_m <= self.spec.localised_max_sigma_m

    def reset_to(self, pose, sigma_m: float | None = None, sigma_rad: float | None = None) -> None:
        """Set the pose (e.g. after the agent's own beam), with the given uncertainty."""
        s = self.spec
        sm = s.reset_sigma_m if sigma_m is None else sigma_m
        sr = math.radians(s.reset_sigma_deg) if sigma_rad is None else sigma_rad
        self.pose = np.array([pose[0], pose[1], float(wrap_angle(pose[2]))])
        self.P = np.diag([sm * sm, sm * sm, sr * sr])
        self.lost = False
        self._rejected_updates = 0
        self._initial_guess_done = True

    def set_lost(self) -> None:
        """Forget the pose: the next landmark fix relocalises."""
        self.lost = True
        self._rejected_updates = 0

    def after_fall(self) -> None:
        """After getting up: the pose is roughly known, the heading less so."""
        s = self.spec
        self.P[0, 0] += s.after_fall_sigma_m ** 2
        self.P[1, 1] += s.after_fall_sigma_m ** 2
        self.P[2, 2] += math.radians(s.after_fall_sigma_deg) ** 2

    # --- prediction -----------------------------------------------------------------------

    def predict(self, odometry: np.ndarray, time_s: float, game: GameState | None = None) -> None:
        """Move by this cycle's odometry (dx, dy, dtheta in the previous robot frame)."""
        self.time_s = time_s
        if not self._initial_guess_done and game is not None:
            # Until the first fix: in our own half, facing the opponents' goal.
            sign = -1.0 if game.side == "left" else 1.0
            self.pose = np.array([sign * self.field.half_length / 2, 0.0,
                                  0.0 if game.side == "left" else math.pi])
            self._initial_guess_done = True
        dx, dy, dtheta = float(odometry[0]), float(odometry[1]), float(odometry[2])
        spec = self.spec
        moved = dx != 0.0 or dy != 0.0 or dtheta != 0.0
        if moved:
            self.odom = compose(self.odom, odometry)
        theta = float(self.pose[2])
        c, s = math.cos(theta), math.sin(theta)
        a, b = -s * dx - c * dy, c * dx - s * dy  # J = [[1, 0, a], [0, 1, b], [0, 0, 1]]
        if moved:
            self.pose = compose(self.pose, odometry)
        P = self.P
        col = P[:, 2].copy()
        P[0, :] += a * P[2, :]  # J P
        P[1, :] += b * P[2, :]
        P[:, 0] += a * P[:, 2]  # (J P) J^T
        P[:, 1] += b * P[:, 2]
        del col
        translation = math.hypot(dx, dy)
        # the base noise is for a moving robot (its torso sways, its feet slip); standing still,
        # the odometry is exact
        moving = 1.0 if (translation > 0.0 or dtheta != 0.0) else 0.05
        sigma_t = moving * spec.odometry_base_sigma_m + spec.odometry_translation_fraction * translation
        sigma_r = (moving * math.radians(spec.odometry_base_sigma_deg)
                   + spec.odometry_rotation_fraction * abs(dtheta))
        P[0, 0] += sigma_t * sigma_t
        P[1, 1] += sigma_t * sigma_t
        P[2, 2] += sigma_r * sigma_r
        while self._buffer and self._buffer[0][0] < time_s - spec.relocalise_window_s:
            self._buffer.popleft()

    # --- vision ---------------------------------------------------------------------------

    def observe(self, vision: Vision, state: BodyState, motion: np.ndarray) -> None:
        """Fuse one vision update; `state` is the body at the time it describes and `motion`
        the robot frame's motion since then (pose of now in the frame of then)."""
        back = inverse(motion) if np.any(motion != 0.0) else None
        camera = state.camera.position
        spec = self.spec
        names = [n for n in vision.landmarks if n in self.landmarks]
        landmark_seen = landmark_ok = 0
        rows: list[tuple[np.ndarray, np.ndarray, np.ndarray]] = []
        if names:
            points = state.polar_to_robot(np.array([vision.landmarks[n] for n in names]))
            odom_then = compose(self.odom, inverse(motion)) if back is not None else self.odom
            for name, p in zip(names, transform_points(odom_then, points[:, :2])[:, :2]):
                self._buffer.append((vision.time_s, name, p))
            landmark_seen = len(names)
            if not self.lost:
                landmark_ok = self._landmarks(names, points, back, camera, rows)
        self._updates += 1
        if (not self.lost and spec.line_every_updates > 0
                and (self._updates % spec.line_every_updates == 0 or landmark_ok < 2)):
            self._lines(vision, state, back, camera, rows)
        if not self.lost:
            if rows:
                self._fuse(np.concatenate([r[0] for r in rows]),
                           np.concatenate([r[1] for r in rows]),
                           np.concatenate([r[2] for r in rows]))
                self.last_update_s = vision.time_s
            if landmark_seen >= 1 and landmark_ok == 0:
                self._rejected_updates += 1
                if self._rejected_updates == 1:
                    self._first_rejected_s = vision.time_s
                if self._rejected_updates >= spec.lost_after_rejected_updates:
                    # Kidnapped: what was seen before the rejections began is of another place.
                    self.lost = True
                    while self._buffer and self._buffer[0][0] < self._first_rejected_s - 1e-9:
                        self._buffer.popleft()
            elif landmark_ok > 0:
                self._rejected_updates = 0
        if self.lost and landmark_seen:
            self._relocalise()

    def _sigmas(self, points: np.ndarray, camera: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Vectorised :func:`point_sigmas` for (N, 3) robot-frame points."""
        v = self.spec.vision
        d = points - camera
        distance = np.sqrt(np.sum(d * d, axis=1))
        tilt = math.radians(v.tilt_sigma_deg) * (np.abs(d[:, 2]) + camera[2])
        base = v.floor_sigma_m ** 2 + tilt * tilt
        return (base + (v.distance_sigma_percent / 100 * distance) ** 2,
                base + (math.radians(v.angle_sigma_deg) * distance) ** 2)

    def _gate_rows(self, H: np.ndarray, r: np.ndarray, var: np.ndarray, chi2: float
                   ) -> np.ndarray:
        """Mahalanobis gate of measurement pairs: H (N, 2, 3), r (N, 2), var (N, 2) -> mask."""
        S = H @ self.P @ H.transpose(0, 2, 1)
        S[:, 0, 0] += var[:, 0]
        S[:, 1, 1] += var[:, 1]
        det = S[:, 0, 0] * S[:, 1, 1] - S[:, 0, 1] * S[:, 1, 0]
        m2 = (S[:, 1, 1] * r[:, 0] ** 2 - 2 * S[:, 0, 1] * r[:, 0] * r[:, 1]
              + S[:, 0, 0] * r[:, 1] ** 2) / det
        return m2 <= chi2

    def _landmarks(self, names, points, back, camera, rows) -> int:
        """Landmark rows (radial and tangential components of each landmark's position in the
        robot frame); returns how many passed the gate."""
        xy = points[:, :2] if back is None else transform_points(back, points[:, :2])[:, :2]
        field = np.array([self.landmarks[n] for n in names])
        x, y, theta = self.pose
        c, s = math.cos(theta), math.sin(theta)
        dx, dy = field[:, 0] - x, field[:, 1] - y
        hx, hy = c * dx + s * dy, -s * dx + c * dy
        n = len(names)
        Hm = np.empty((n, 2, 3))  # d(h)/d(pose) rows for x and y
        Hm[:, 0, 0], Hm[:, 0, 1], Hm[:, 0, 2] = -c, -s, hy
        Hm[:, 1, 0], Hm[:, 1, 1], Hm[:, 1, 2] = s, -c, -hx
        horizontal = np.maximum(np.hypot(xy[:, 0], xy[:, 1]), 1e-6)
        u = xy / horizontal[:, None]
        w = np.stack([-u[:, 1], u[:, 0]], axis=1)
        rot = np.stack([u, w], axis=1)  # (n, 2, 2): rows u, w
        resid = (rot @ (xy - np.stack([hx, hy], axis=1))[:, :, None])[:, :, 0]
        H = rot @ Hm
        var = np.stack(self._sigmas(points, camera), axis=1)
        ok = self._gate_rows(H, resid, var, self.spec.landmark_gate_chi2)
        k = int(ok.sum())
        self.accepted["landmarks"] += k
        self.rejected["landmarks"] += n - k
        if k:
            rows.append((H[ok].reshape(-1, 3), resid[ok].reshape(-1), var[ok].reshape(-1)))
        return k

    def _lines(self, vision, state, back, camera, rows) -> None:
        """Line rows: each visible end of a segment matched to a field line lies on it."""
        spec = self.spec
        if not vision.lines:
            return
        polar = np.array([[a, b] for a, b in vision.lines]).reshape(-1, 3)
        ends = state.polar_to_robot(polar).reshape(-1, 2, 3)
        e = ends[:, :, :2]
        if back is not None:
            e = transform_points(back, e.reshape(-1, 2))[:, :2].reshape(-1, 2, 2)
        seg = e[:, 1] - e[:, 0]
        keep = ((np.hypot(seg[:, 0], seg[:, 1]) >= spec.line_min_length_m)
                & (np.hypot(e[:, :, 0], e[:, :, 1]).min(axis=1) <= spec.line_max_range_m))
        if not np.any(keep):
            return
        e, ends = e[keep], ends[keep]
        if len(e) > spec.line_max_count:  # the nearest are the most precise
            nearest = np.argsort(np.hypot(e[:, :, 0], e[:, :, 1]).min(axis=1))
            nearest = nearest[:spec.line_max_count]
            e, ends = e[nearest], ends[nearest]
        x, y, theta = self.pose
        c, s = math.cos(theta), math.sin(theta)
        f = np.stack([x + c * e[..., 0] - s * e[..., 1], y + s * e[..., 0] + c * e[..., 1]],
                     axis=-1)  # (N, 2, 2) field frame
        seg_angle = np.arctan2(f[:, 1, 1] - f[:, 0, 1], f[:, 1, 0] - f[:, 0, 0])
        rx = f[:, None, :, 0] - self._line_a[None, :, None, 0]  # (N, L, 2): ends vs lines
        ry = f[:, None, :, 1] - self._line_a[None, :, None, 1]
        nx, ny = self._line_normal[None, :, None, 0], self._line_normal[None, :, None, 1]
        dist = np.abs(rx * nx + ry * ny)
        along = rx * ny - ry * nx  # the direction is (ny, -nx)
        angle = np.abs(wrap_angle(2 * (seg_angle[:, None] - self._line_angle[None, :]))) / 2
        m = spec.line_end_margin_m
        worst = dist.max(axis=2)
        ok = ((angle < math.radians(spec.line_max_angle_deg))
              & (worst < spec.line_max_distance_m)
              & (along.min(axis=2) > -m) & (along.max(axis=2) < self._line_len[None, :] + m))
        cost = np.where(ok, worst, np.inf)
        best = np.argmin(cost, axis=1)
        rows_n = np.arange(len(cost))
        first = cost[rows_n, best]
        cost[rows_n, best] = np.inf
        second = cost.min(axis=1)  # ambiguous: another line fits almost as well
        finite = np.isfinite(first)
        ambiguous = np.isfinite(second) & (np.where(finite, second - np.where(finite, first, 0.0),
                                                    np.inf) < 0.05)
        matched = finite & ~ambiguous
        self.rejected["lines"] += int(np.sum(~matched))
        if not np.any(matched):
            return
        best, e, f, ends = best[matched], e[matched], f[matched], ends[matched]
        normal, a = self._line_normal[best], self._line_a[best]  # (M, 2)
        radial, tangential = self._sigmas(ends.reshape(-1, 3), camera)
        var = 2.0 * np.maximum(radial, tangential).reshape(-1, 2)  # the ends are correlated
        ex, ey = e[..., 0], e[..., 1]
        H = np.empty((len(best), 2, 3))
        H[:, :, 0] = normal[:, None, 0]
        H[:, :, 1] = normal[:, None, 1]
        H[:, :, 2] = normal[:, None, 0] * (-s * ex - c * ey) + normal[:, None, 1] * (c * ex - s * ey)
        resid = -((f[..., 0] - a[:, None, 0]) * normal[:, None, 0]
                  + (f[..., 1] - a[:, None, 1]) * normal[:, None, 1])
        ok = self._gate_rows(H, resid, var, spec.line_gate_chi2)
        k = int(ok.sum())
        self.accepted["lines"] += k
        self.rejected["lines"] += len(ok) - k
        if k:
            rows.append((H[ok].reshape(-1, 3), resid[ok].reshape(-1), var[ok].reshape(-1)))

    def _fuse(self, H: np.ndarray, r: np.ndarray, var: np.ndarray) -> None:
        """Batch EKF update in information form (independent scalar rows)."""
        W = H / var[:, None]
        info = np.linalg.inv(self.P) + H.T @ W
        P = np.linalg.inv(info)
        dx = P @ (W.T @ r)
        self.pose = self.pose + dx
        self.pose[2] = float(wrap_angle(self.pose[2]))
        self.P = 0.5 * (P + P.T)

    # --- relocalisation -------------------------------------------------------------------

    def _relocalise(self) -> bool:
        """Try a landmark fix from the buffer; reset the filter to it on success."""
        spec = self.spec
        if not self._buffer:
            return False
        points: dict[str, list[np.ndarray]] = {}
        for _, name, p in self._buffer:
            points.setdefault(name, []).append(p)
        if len(points) < 2:
            return False
        names = sorted(points)
        a = np.array([np.mean(points[n], axis=0) for n in names])
        b = np.array([self.landmarks[n] for n in names])
        spread = float(np.max(np.linalg.norm(b - b.mean(axis=0), axis=1))) * 2
        if spread < spec.relocalise_min_spread_m:
            return False
        field_from_odom, residual = align_2d(a, b)
        if residual > spec.relocalise_max_residual_m:
            # a landmark moved relative to the others (the robot was moved): keep the newest
            newest = self._buffer[-1][0]
            while self._buffer and self._buffer[0][0] < newest - 1e-9:
                self._buffer.popleft()
            return False
        self.reset_to(compose(field_from_odom, self.odom))
        self.relocalisations += 1
        return True
