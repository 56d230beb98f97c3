"""A path's geometry: lines and arcs joined G1-continuously, every query in closed form.

A piece starts at (x0, y0) on course chi0 and has a constant curvature kappa [1/m] (0: a
line; positive turns right, clockwise seen from above, as a positive omega_r = V_r kappa in
eqs. 5-7). At arc length u into it the course is chi0 + kappa u and the position is the chord
of length u sinc(kappa u / 2) along chi0 + kappa u / 2, exact for lines and arcs alike.
Arcs are split into pieces of at most MAX_PIECE_TURN_RAD, so that the foot of the
perpendicular on a piece is unambiguous. Beyond its ends the path goes on straight along its
end tangents (a law looks ahead past the end, an aircraft may start behind the start).

``nearest_many`` finds the feet of N positions, each searched within +-window of its own hint
arc length (the scheduled point: laps that overlap and paths that cross are told apart by the
schedule), in O(N) vectorised numpy passes over the few pieces a window holds. Frames: x north,
y east, courses clockwise from north (eqs. 1-2).
"""

from __future__ import annotations

import bisect
import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

MAX_PIECE_TURN_RAD = 0.5 * math.pi
FAR_M = 1.0e7  # the straight extensions before the start and beyond the end
TIE_BREAK = 1.0e-2  # m of distance per m of arc length from the hint: where branches meet


class PathPoint(NamedTuple):
    """The foot of the perpendicular from a position to the path."""

    x_m: float
    y_m: float
    chi_rad: float  # the path's course at the foot (continuous along the path)
    curvature_1pm: float  # positive turns right
    cross_m: float  # signed distance of the position from the path, positive to its right
    s_m: float  # arc length from the path's start (negative before it)
    index: int  # the piece the foot lies on (of the extended path)
    u_m: float  # arc length into that piece


class Feet(NamedTuple):
    """The feet of many positions (``nearest_many``), one array each."""

    s_m: np.ndarray
    x_m: np.ndarray
    y_m: np.ndarray
    chi_rad: np.ndarray
    cross_m: np.ndarray  # signed, positive right of the path


def _sinc(h):
    return np.sinc(h / math.pi)


@dataclass(frozen=True, eq=False)
class PathGeometry:
    """The pieces of a path, with a straight extension before the first and after the last."""

    s0_m: np.ndarray  # each piece's start arc length; [0] = -FAR_M (the extension before)
    len_m: np.ndarray
    x0_m: np.ndarray
    y0_m: np.ndarray
    chi0_rad: np.ndarray
    kappa_1pm: np.ndarray
    length_m: float  # of the path itself, without the extensions

    @classmethod
    def from_pieces(
        cls, x_m: float, y_m: float, chi_rad: float, pieces: Sequence[tuple[float, float]]
    ) -> PathGeometry:
        """The path from a start pose and (length [m], curvature [1/m]) pieces (a speed ramp
        on a line, drawn in many steps, is one line here)."""
        merged: list[list[float]] = []  # consecutive pieces of one curvature are one piece
        for length, kappa in pieces:
            if not length > 0:
                raise ValueError(f"a piece's length must be positive, got {length}")
            if merged and merged[-1][1] == kappa:
                merged[-1][0] += length
            else:
                merged.append([float(length), float(kappa)])
        split: list[tuple[float, float]] = []
        for length, kappa in merged:
            n = max(1, math.ceil(abs(kappa) * length / MAX_PIECE_TURN_RAD - 1e-9))
            split += [(length / n, kappa)] * n
        s, x, y, chi = 0.0, float(x_m), float(y_m), float(chi_rad)
        rows = [(-FAR_M, FAR_M, x - FAR_M * math.cos(chi), y - FAR_M * math.sin(chi), chi, 0.0)]
        for length, kappa in split:
            rows.append((s, length, x, y, chi, kappa))
            x, y, chi = _advance(x, y, chi, kappa, length)
            s += length
        rows.append((s, FAR_M, x, y, chi, 0.0))
        cols = np.array(rows, dtype=float).T
        return cls(*cols, s)

    @property
    def n_pieces(self) -> int:
        """Pieces of the extended path (the two extensions included)."""
        return int(self.s0_m.size)

    def piece_at(self, s_m: float) -> int:
        i = bisect.bisect_right(self._starts, s_m) - 1
        return min(max(i, 0), self.n_pieces - 1)

    @property
    def _starts(self) -> list[float]:
        return self.__dict__.setdefault("_starts_list", self.s0_m.tolist())

    def pose_at(self, s_m: float) -> tuple[float, float, float, float]:
        """(x [m], y [m], course [rad], curvature [1/m]) at arc length s (closed form)."""
        i = self.piece_at(s_m)
        k = float(self.kappa_1pm[i])
        x, y, chi = _advance(
            float(self.x0_m[i]),
            float(self.y0_m[i]),
            float(self.chi0_rad[i]),
            k,
            s_m - self._starts[i],
        )
        return x, y, chi, k

    def poses_at(self, s_m: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(x, y, course) at many arc lengths."""
        s = np.asarray(s_m, float)
        i = np.clip(np.searchsorted(self.s0_m, s, side="right") - 1, 0, self.n_pieces - 1)
        return self._at(i, s - self.s0_m[i])

    def _at(self, i: np.ndarray, u: np.ndarray):
        k, chi0 = self.kappa_1pm[i], self.chi0_rad[i]
        h = 0.5 * k * u
        c = u * _sinc(h)
        return (
            self.x0_m[i] + c * np.cos(chi0 + h),
            self.y0_m[i] + c * np.sin(chi0 + h),
            chi0 + k * u,
        )

    @property
    def _derived(self) -> tuple[np.ndarray, ...]:
        """Per piece, once: cos and sin of chi0, the centre (the start for a line), the sign
        and inverse of the curvature (0 for a line), the course at mid-piece."""
        d = self.__dict__.get("_derived_arrays")
        if d is None:
            k, chi0 = self.kappa_1pm, self.chi0_rad
            c, s = np.cos(chi0), np.sin(chi0)
            inv = np.divide(1.0, k, out=np.zeros_like(k), where=k != 0.0)
            d = (c, s, self.x0_m - s * inv, self.y0_m + c * inv, np.sign(k), inv)
            d += (chi0 + 0.5 * k * self.len_m,)
            self.__dict__["_derived_arrays"] = d
        return d

    def _foot_on(self, i: np.ndarray, px: np.ndarray, py: np.ndarray) -> np.ndarray:
        """The arc length into piece i of the point nearest (px, py) on it: the projection on
        a line; on an arc, the turn from mid-piece to where p is abeam, over the curvature."""
        c, s, cx, cy, sg, inv, mid = (a[i] for a in self._derived)
        length = self.len_m[i]
        dx, dy = px - cx, py - cy
        u_line = dx * c + dy * s
        chi_p = np.arctan2(sg * dx, -sg * dy)  # the course where p is abeam (arcs)
        turn = np.remainder(chi_p - mid + math.pi, 2 * math.pi) - math.pi
        u = np.where(sg == 0.0, u_line, 0.5 * length + turn * inv)
        return np.clip(u, 0.0, length)

    def nearest_many(self, x_m, y_m, s_hint_m, window_m: float) -> Feet:
        """The feet of the positions (x, y), each searched on the pieces within +-window_m of
        its hint arc length (module docstring)."""
        px, py = np.asarray(x_m, float), np.asarray(y_m, float)
        hint = np.broadcast_to(np.asarray(s_hint_m, float), px.shape)
        ends = self.s0_m + self.len_m
        lo = np.clip(np.searchsorted(ends, hint - window_m, side="left"), 0, self.n_pieces - 1)
        hi = np.clip(np.searchsorted(self.s0_m, hint + window_m, side="right") - 1, lo, None)
        best = np.full(px.shape, np.inf)
        bi, bu = lo.copy(), np.zeros(px.shape)
        for j in range(int((hi - lo).max(initial=0)) + 1):
            i = np.minimum(lo + j, hi)
            u = self._foot_on(i, px, py)
            fx, fy, _ = self._at(i, u)
            cost = np.hypot(px - fx, py - fy) + TIE_BREAK * np.abs(self.s0_m[i] + u - hint)
            better = cost < best
            best = np.where(better, cost, best)
            bi, bu = np.where(better, i, bi), np.where(better, u, bu)
        fx, fy, chi = self._at(bi, bu)
        d = np.hypot(px - fx, py - fy)
        side = np.cos(chi) * (py - fy) - np.sin(chi) * (px - fx)
        return Feet(self.s0_m[bi] + bu, fx, fy, chi, np.where(side >= 0.0, d, -d))

    def nearest(self, x_m: float, y_m: float, s_hint_m: float, window_m: float) -> PathPoint:
        """The foot of one position (``nearest_many``), with its piece and curvature."""
        ends = self.s0_m + self.len_m
        lo = max(0, min(int(np.searchsorted(ends, s_hint_m - window_m)), self.n_pieces - 1))
        hi = max(lo, int(np.searchsorted(self.s0_m, s_hint_m + window_m, side="right")) - 1)
        i = np.arange(lo, hi + 1)
        pxs, pys = np.full(i.shape, x_m), np.full(i.shape, y_m)
        u = self._foot_on(i, pxs, pys)
        fx, fy, chi = self._at(i, u)
        cost = np.hypot(pxs - fx, pys - fy) + TIE_BREAK * np.abs(self.s0_m[i] + u - s_hint_m)
        j = int(np.argmin(cost))
        fxj, fyj, chij = float(fx[j]), float(fy[j]), float(chi[j])
        d = math.hypot(x_m - fxj, y_m - fyj)
        side = math.cos(chij) * (y_m - fyj) - math.sin(chij) * (x_m - fxj)
        k = float(self.kappa_1pm[i[j]])
        s = float(self.s0_m[i[j]] + u[j])
        return PathPoint(fxj, fyj, chij, k, d if side >= 0 else -d, s, int(i[j]), float(u[j]))

    def point_ahead(self, x_m: float, y_m: float, foot: PathPoint, dist_m: float):
        """The first point of the path after ``foot`` at distance ``dist_m`` from (x, y), as
        (x, y), or None if the path does not leave that circle within the extended path. Needs
        |foot.cross_m| < dist_m (the foot is inside the circle, so the path leaves it ahead)."""
        u0 = foot.u_m
        for i in range(foot.index, self.n_pieces):
            u = _circle_exit(self, i, u0, x_m, y_m, dist_m)
            if u is not None:
                x, y, _ = self._at(np.array([i]), np.array([u]))
                return float(x[0]), float(y[0])
            u0 = 0.0
        return None


def _advance(x: float, y: float, chi: float, kappa: float, u: float):
    """The pose u along a piece of curvature kappa from (x, y, chi)."""
    h = 0.5 * kappa * u
    c = u * (math.sin(h) / h if abs(h) > 1e-8 else 1.0 - h * h / 6.0)
    return x + c * math.cos(chi + h), y + c * math.sin(chi + h), chi + kappa * u


def _circle_exit(g: PathGeometry, i: int, u0: float, px: float, py: float, r: float):
    """The smallest u >= u0 on piece i where the piece crosses the circle of radius r about
    P, or None."""
    k, length = float(g.kappa_1pm[i]), float(g.len_m[i])
    x0, y0, chi0 = float(g.x0_m[i]), float(g.y0_m[i]), float(g.chi0_rad[i])
    if k == 0.0:  # |A + u t - P| = r: the larger root is where a line leaves the circle
        ex, ey = x0 - px, y0 - py
        b = ex * math.cos(chi0) + ey * math.sin(chi0)
        disc = b * b - (ex * ex + ey * ey - r * r)
        if disc < 0.0:
            return None
        u = -b + math.sqrt(disc)
        return u if u0 <= u <= length else None
    rho = 1.0 / abs(k)
    cx, cy = x0 - math.sin(chi0) / k, y0 + math.cos(chi0) / k
    dx, dy = px - cx, py - cy
    d = math.hypot(dx, dy)
    if d == 0.0 or d > rho + r or d < abs(rho - r):
        return None
    a = (rho * rho - r * r + d * d) / (2.0 * d)  # the circles' radical line
    h = math.sqrt(max(rho * rho - a * a, 0.0))
    mx, my = cx + a * dx / d, cy + a * dy / d
    best = None
    for sgn in (1.0, -1.0):
        qx, qy = mx - sgn * h * dy / d, my + sgn * h * dx / d
        chi_q = math.atan2(k * (qx - cx) * rho, -k * (qy - cy) * rho)
        turn = math.remainder(chi_q - chi0 - 0.5 * k * length, 2 * math.pi) + 0.5 * k * length
        u = turn / k
        if u0 <= u <= length and (best is None or u < best):
            best = u
    return best
