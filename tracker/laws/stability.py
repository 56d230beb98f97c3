"""Linear stability of the cascaded tracking loop: the boundary eqs. (26)-(28) approximate.

The error dynamics (9) linearised about the reference (Proposition 2, eqs. 18-19), with the
inner loops (3)-(4) as transfer functions instead of perfect (V, psi) inputs, and the law
(22)-(23) sampled and held at f_c (zero-order hold):

    x_e' =  omega_r y_e - dV            dV   = G_v(s)   dV_c,    dV_c   = k_x x_e(t_k)
    y_e' = -omega_r x_e - V_r dpsi      dpsi = G_psi(s) dpsi_c,  dpsi_c = k_y y_e(t_k)

(dV = V - V_r, dpsi = psi - psi_r; the reference's turn rate adds only a constant heading lag,
a forcing, not a change of stability). The loop is stable when the spectral radius of the
sampled closed loop is below 1. With first-order inner loops and no sampling the loop is stable
for every k_x, k_y > 0 (each axis is a damped second-order system): the boundary comes from the
hold, the inner loops' higher order and their delays. ``first_order_kx_boundary`` is the closed
form of the sampled case (Jury's test), the check of the general computation.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

BISECT_RTOL = 1e-4
PADE_ORDER = 3  # a delay as a 3rd-order Pade approximant, as the kinematic aircraft's


@dataclass(frozen=True)
class InnerLoop:
    """A continuous-time inner loop (commanded -> achieved), unit DC gain: numerator and
    denominator coefficients in descending powers of s, and a pure delay [s]."""

    num: tuple[float, ...]
    den: tuple[float, ...]
    delay_s: float = 0.0

    @classmethod
    def first_order(cls, bandwidth_radps: float, delay_s: float = 0.0) -> InnerLoop:
        return cls((bandwidth_radps,), (1.0, bandwidth_radps), delay_s)

    def state_space(self) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """(A, B, C, D) of the loop, its delay as a Pade approximant."""
        import control  # python-control is heavy to import: only when a boundary is computed

        g = control.tf(list(self.num), list(self.den))
        if self.delay_s > 0:
            g = g * control.tf(*control.pade(self.delay_s, PADE_ORDER))
        s = control.tf2ss(g)
        return (np.atleast_2d(s.A), np.atleast_2d(s.B), np.atleast_2d(s.C), np.atleast_2d(s.D))


@dataclass(frozen=True)
class TrackingLoop:
    """The plant of the outer loop: states [x_e, y_e, G_v's, G_psi's], inputs [dV_c, dpsi_c]."""

    a: np.ndarray
    b: np.ndarray

    @classmethod
    def of(
        cls, v_loop: InnerLoop, psi_loop: InnerLoop, v_r_mps: float, omega_r_radps: float = 0.0
    ) -> TrackingLoop:
        av, bv, cv, dv = v_loop.state_space()
        ap, bp, cp, dp = psi_loop.state_space()
        nv, npsi = av.shape[0], ap.shape[0]
        n = 2 + nv + npsi
        a, b = np.zeros((n, n)), np.zeros((n, 2))
        iv, ip = slice(2, 2 + nv), slice(2 + nv, n)
        a[0, 1], a[1, 0] = omega_r_radps, -omega_r_radps
        a[0, iv], b[0, 0] = -cv[0], -dv[0, 0]
        a[1, ip], b[1, 1] = -v_r_mps * cp[0], -v_r_mps * dp[0, 0]
        a[iv, iv], b[iv, 0] = av, bv[:, 0]
        a[ip, ip], b[ip, 1] = ap, bp[:, 0]
        return cls(a, b)

    def _gain(self, kx: float, ky: float) -> np.ndarray:
        k = np.zeros((2, self.a.shape[0]))
        k[0, 0], k[1, 1] = kx, ky
        return k

    def spectral_radius(self, kx: float, ky: float, fc_hz: float) -> float:
        """Max |eigenvalue| of the law sampled and held at ``fc_hz``: stable below 1."""
        from scipy.linalg import expm  # scipy's import is start-up cost: only here

        n, t = self.a.shape[0], 1.0 / fc_hz
        m = np.zeros((n + 2, n + 2))
        m[:n, :n], m[:n, n:] = self.a, self.b
        e = expm(m * t)
        ad, bd = e[:n, :n], e[:n, n:]
        return float(np.max(np.abs(np.linalg.eigvals(ad + bd @ self._gain(kx, ky)))))

    def continuous_abscissa(self, kx: float, ky: float) -> float:
        """Max real part of the closed loop's eigenvalues without sampling [1/s]."""
        return float(np.max(np.linalg.eigvals(self.a + self.b @ self._gain(kx, ky)).real))

    def stable(self, kx: float, ky: float, fc_hz: float | None) -> bool:
        if fc_hz is None:
            return self.continuous_abscissa(kx, ky) < 0.0
        return self.spectral_radius(kx, ky, fc_hz) < 1.0


def _bisect(stable_at, lo: float, hi: float, increasing_unstable: bool = True) -> float:
    """The boundary of ``stable_at`` in [lo, hi] (geometric bisection): inf (or 0 for a lower
    boundary) when the whole interval is stable, nan when the whole interval is unstable."""
    s_lo, s_hi = stable_at(lo), stable_at(hi)
    if increasing_unstable:
        if s_hi:
            return math.inf
        if not s_lo:
            return math.nan
    else:
        if s_lo:
            return 0.0
        if not s_hi:
            return math.nan
    while hi / lo > 1.0 + BISECT_RTOL:
        mid = math.sqrt(lo * hi)
        if stable_at(mid) == increasing_unstable:
            lo = mid
        else:
            hi = mid
    return math.sqrt(lo * hi)


def kx_boundary(loop: TrackingLoop, ky: float, fc_hz: float | None, lo: float, hi: float):
    """The largest stable k_x [1/s] at ``ky`` (inf: stable up to ``hi``)."""
    return _bisect(lambda kx: loop.stable(kx, ky, fc_hz), lo, hi)


def ky_boundary(loop: TrackingLoop, kx: float, fc_hz: float | None, lo: float, hi: float):
    """The largest stable k_y [1/m] at ``kx`` (inf: stable up to ``hi``)."""
    return _bisect(lambda ky: loop.stable(kx, ky, fc_hz), lo, hi)


def fc_boundary_hz(loop: TrackingLoop, kx: float, ky: float, lo_hz: float, hi_hz: float):
    """The lowest stable control rate [Hz] at (k_x, k_y) (0: stable down to ``lo_hz``)."""
    return _bisect(lambda fc: loop.stable(kx, ky, fc), lo_hz, hi_hz, increasing_unstable=False)


def first_order_kx_boundary(bandwidth_radps: float, fc_hz: float) -> float:
    """Closed form: the largest stable k_x for a first-order airspeed loop a/(s + a), the law
    held at f_c, omega_r = 0. The sampled loop x_e(z)/dV_c(z) = -ZOH{a / (s (s + a))} gives
    z^2 + (c b1 - 1 - p) z + (p + c b0) = 0 with p = exp(-aT), b1 = aT - 1 + p,
    b0 = 1 - p - aT p, c = k_x / a; Jury's conditions give c < (1 - p)/b0 and
    c < 2 (1 + p)/(b1 - b0). The lateral axis is the same with a = B_psi and k_x -> k_y V_r."""
    a, t = bandwidth_radps, 1.0 / fc_hz
    p = math.exp(-a * t)
    b1, b0 = a * t - 1.0 + p, 1.0 - p - a * t * p
    return a * min((1.0 - p) / b0, 2.0 * (1.0 + p) / (b1 - b0))
