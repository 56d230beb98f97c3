"""A reference trajectory sampled once and read at any time: the pose at a virtual time.

A coordinated vehicle's reference runs on its own clock gamma (``tracker.coordination``), so it
is read at arbitrary gamma rather than streamed: ``SampledReference`` integrates eq. (29) once
(``ReferenceGenerator``, the same solver and f_s) over a horizon and interpolates between its
samples, x_r and y_r by cubic Hermite with their derivatives from eqs. (5)-(6), psi_r linearly
(exact where omega_r is constant). At a sample time it returns the generator's own pose. The
small interface (``pose_at``, ``length_m``, ``end_s``, ``end``) is what a path can replace.
"""

from __future__ import annotations

import math

import numpy as np

from tracker.reference.generator import ReferenceGenerator


class SampledReference:
    """Poses of ``generator`` at every f_s step from 0 to ``horizon_s``; ``end_s`` is the
    time the path ends (its last segment's end), ``length_m`` the path's length to there."""

    def __init__(self, generator: ReferenceGenerator, horizon_s: float):
        if generator.k != 0:
            raise ValueError("a sampled reference starts from a generator at tick 0")
        n = max(1, math.ceil(horizon_s * generator.fs_hz))
        poses = [generator.pose()] + [generator.advance() for _ in range(n)]
        arr = np.array([(p.x_m, p.y_m, p.psi_rad, p.v_mps) for p in poses])
        self._x, self._y, self._psi = arr[:, 0].tolist(), arr[:, 1].tolist(), arr[:, 2].tolist()
        v = arr[:, 3]
        self._dx = (v * np.cos(arr[:, 2])).tolist()
        self._dy = (v * np.sin(arr[:, 2])).tolist()
        self._u = generator.u
        self._fs, self._h, self._last = generator.fs_hz, generator.dt_s, n
        self.end_s = float(sum(s.duration_s for s in generator.u.segments))
        self.length_m = float(
            sum(
                s.duration_s * (s.v_r_mps + s.v_r_mps + s.changes()[0]) / 2
                for s in self._u.segments
            )
        )
        self.end = self.pose_at(min(self.end_s, n * self._h))

    def pose_at_index(self, i: int) -> tuple[float, float, float, float, float]:
        """The pose at the generator's step i (time i / f_s), exactly as it streamed it."""
        i = min(i, self._last)
        v, w = self._u(i * self._h)
        return self._x[i], self._y[i], self._psi[i], v, w

    def pose_at(self, gamma_s: float) -> tuple[float, float, float, float, float]:
        """(x_r, y_r, psi_r, V_r, omega_r) at time gamma_s (clamped to the horizon)."""
        g = min(max(gamma_s, 0.0), self._last * self._h)
        f = g * self._fs
        i = min(int(f), self._last - 1)
        s = f - i
        v, w = self._u(g)
        if s == 0.0:
            return self._x[i], self._y[i], self._psi[i], v, w
        s2, s3, h = s * s, s * s * s, self._h
        h00, h10, h01, h11 = 2 * s3 - 3 * s2 + 1, s3 - 2 * s2 + s, -2 * s3 + 3 * s2, s3 - s2
        j = i + 1
        x = h00 * self._x[i] + h10 * h * self._dx[i] + h01 * self._x[j] + h11 * h * self._dx[j]
        y = h00 * self._y[i] + h10 * h * self._dy[i] + h01 * self._y[j] + h11 * h * self._dy[j]
        return x, y, self._psi[i] + s * (self._psi[j] - self._psi[i]), v, w
