"""When to be where on a path: the arc length s(t) of the scheduled point, in closed form.

``SpeedProfile``: V_r linear in arc length between knots (s_k, V_k), held beyond the last
knot (a constant V_r is one knot). On a piece V = V_j + b (s - s_j), so ds/dt = V gives
s(t) = s_j + V_j (exp(b tau) - 1) / b and t(s) = ln(V(s) / V_j) / b (b = 0: V_j tau).
``SegmentTiming``: the ``segments`` reference, V_r linear in TIME within each segment (eq. 29's
input), so s(t) is piecewise quadratic and t(s) its root. Both give s_at, t_at and v_at for
scalars and arrays.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from tracker.reference.generator import Segment

FLAT = 1e-12  # a slope below this is taken as constant


class SpeedProfile:
    """V_r(s) linear between knots (module docstring); knots' s ascending from 0."""

    def __init__(self, knots: Sequence[tuple[float, float]]):
        s = np.array([k[0] for k in knots], float)
        v = np.array([k[1] for k in knots], float)
        if s.size == 0 or s[0] != 0.0 or np.any(np.diff(s) <= 0) or np.any(v <= 0):
            raise ValueError("a speed profile's knots start at s = 0, rise in s, with V_r > 0")
        self.s_m, self.v_mps = s, v
        ds = np.diff(s)
        b = np.diff(v) / np.where(ds > 0, ds, 1.0)
        self.b_per_s = np.concatenate([b, [0.0]])
        flat = np.abs(self.b_per_s[:-1]) < FLAT
        safe = np.where(flat, 1.0, self.b_per_s[:-1])
        dt = np.where(flat, ds / v[:-1], np.log(v[1:] / v[:-1]) / safe)
        self.t_s = np.concatenate([[0.0], np.cumsum(dt)])

    @property
    def v_range_mps(self) -> tuple[float, float]:
        return float(self.v_mps.min()), float(self.v_mps.max())

    def v_at_s(self, s_m):
        return np.interp(s_m, self.s_m, self.v_mps)

    def s_at(self, t_s):
        t = np.asarray(t_s, float)
        j = np.clip(np.searchsorted(self.t_s, t, side="right") - 1, 0, self.s_m.size - 1)
        tau, v0, b = t - self.t_s[j], self.v_mps[j], self.b_per_s[j]
        flat = np.abs(b) < FLAT
        bs = np.where(flat, 1.0, b)
        grow = np.where(flat, v0 * tau, v0 * np.expm1(np.where(flat, 0.0, b * tau)) / bs)
        out = self.s_m[j] + grow
        return float(out) if out.ndim == 0 else out

    def v_at(self, t_s):
        return self.v_at_s(self.s_at(t_s))

    def t_at(self, s_m):
        s = np.asarray(s_m, float)
        j = np.clip(np.searchsorted(self.s_m, s, side="right") - 1, 0, self.s_m.size - 1)
        v0, b = self.v_mps[j], self.b_per_s[j]
        flat = np.abs(b) < FLAT
        v = np.maximum(v0 + b * (s - self.s_m[j]), 1e-9)
        dt = np.where(flat, (s - self.s_m[j]) / v0, np.log(v / v0) / np.where(flat, 1.0, b))
        out = self.t_s[j] + dt
        return float(out) if out.ndim == 0 else out


class SegmentTiming:
    """s(t) of a ``segments`` reference: the integral of its V_r(t) (held after the last)."""

    def __init__(self, segments: Sequence[Segment]):
        t0, s0, v0, a = [0.0], [0.0], [], []
        for seg in segments:
            dv, _ = seg.changes()
            v0.append(seg.v_r_mps)
            a.append(dv / seg.duration_s)
            d = seg.duration_s
            t0.append(t0[-1] + d)
            s0.append(s0[-1] + seg.v_r_mps * d + 0.5 * dv * d)
        last = segments[-1]
        v0.append(last.v_r_mps + last.changes()[0])
        a.append(0.0)
        self.t0_s, self.s0_m = np.array(t0), np.array(s0)
        self.v0_mps, self.a_mps2 = np.array(v0), np.array(a)

    @property
    def v_range_mps(self) -> tuple[float, float]:
        return float(self.v0_mps.min()), float(self.v0_mps.max())

    def _j(self, t):
        return np.clip(np.searchsorted(self.t0_s, t, side="right") - 1, 0, self.t0_s.size - 1)

    def s_at(self, t_s):
        t = np.asarray(t_s, float)
        j = self._j(t)
        tau = np.maximum(t - self.t0_s[j], 0.0)
        out = self.s0_m[j] + self.v0_mps[j] * tau + 0.5 * self.a_mps2[j] * tau * tau
        out = np.where(t < 0.0, self.v0_mps[0] * t, out)
        return float(out) if out.ndim == 0 else out

    def v_at(self, t_s):
        t = np.asarray(t_s, float)
        j = self._j(t)
        out = self.v0_mps[j] + self.a_mps2[j] * np.maximum(t - self.t0_s[j], 0.0)
        return float(out) if out.ndim == 0 else out

    def t_at(self, s_m):
        s = np.asarray(s_m, float)
        j = np.clip(np.searchsorted(self.s0_m, s, side="right") - 1, 0, self.s0_m.size - 1)
        ds, v0, a = s - self.s0_m[j], self.v0_mps[j], self.a_mps2[j]
        flat = np.abs(a) < FLAT
        root = np.sqrt(np.maximum(v0 * v0 + 2.0 * a * ds, 0.0))
        tau = np.where(flat, ds / v0, 2.0 * ds / (v0 + root))  # the stable form of the root
        out = self.t0_s[j] + tau
        return float(out) if out.ndim == 0 else out


def segment_pieces(segments: Sequence[Segment], hold_s: float, step_s: float):
    """(length [m], curvature [1/m]) pieces of the path a ``segments`` reference draws, and
    ``hold_s`` of its held end values: a constant piece is an arc (or a line); a ramp is
    integrated finely, once, in steps of at most ``step_s`` whose lengths (the integral of
    V_r) and turns (the integral of omega_r) are exact, each flown at its mean curvature."""
    out: list[tuple[float, float]] = []
    last = segments[-1]
    v_end, w_end = last.at(last.duration_s)
    held = [Segment(hold_s, v_end, w_end)] if hold_s > 0 else []
    for seg in list(segments) + held:
        dv, dw = seg.changes()
        n = 1 if dv == 0.0 and dw == 0.0 else max(1, math.ceil(seg.duration_s / step_s))
        h = seg.duration_s / n
        for i in range(n):
            (va, wa), (vb, wb) = seg.at(i * h), seg.at((i + 1) * h)
            length = 0.5 * (va + vb) * h
            # the turn: integral of omega_r over the step (linear in t)
            turn = 0.5 * (wa + wb) * h
            out.append((length, turn / length))
    return out
