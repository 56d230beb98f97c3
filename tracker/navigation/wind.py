"""The wind, seen from the aircraft: the truth from its state, and the estimate a
ground-referenced law uses (``tracker.wind_estimate``).

The wind triangle: ground velocity = air velocity + wind. The estimate low-passes the
measured horizontal wind, GPS ground velocity minus the measured airspeed along the measured
heading (the air velocity of level, unslipped flight):
    w_meas = v_g - V_a (cos psi, sin psi),     w^[k+1] = w^[k] + a (w_meas[k] - w^[k]),
with a = 1 - exp(-T/tau) for the control period T, a first-order low-pass of time constant
tau whatever the rate. Its first output is the first measurement.
"""

from __future__ import annotations

import math

from tracker.messages import AircraftState, NavEstimate


def air_velocity_ned(s: AircraftState) -> tuple[float, float, float]:
    """The air-relative velocity of the state in NED [m/s]: airspeed, alpha and beta in body
    axes, (V cos a cos b, V sin b, V sin a cos b), rotated body -> NED by the 3-2-1 attitude
    (phi, theta, psi). A state without alpha, beta or attitude (the kinematic aircraft: NaN)
    flies level and unslipped along its heading. Written out in floats: it runs every control
    sample, for the log."""
    isfinite, cos, sin = math.isfinite, math.cos, math.sin
    v = s.airspeed_mps
    a = s.alpha_rad if isfinite(s.alpha_rad) else 0.0
    b = s.beta_rad if isfinite(s.beta_rad) else 0.0
    phi = s.phi_rad if isfinite(s.phi_rad) else 0.0
    th = s.theta_rad if isfinite(s.theta_rad) else 0.0
    u, vb, w = v * cos(a) * cos(b), v * sin(b), v * sin(a) * cos(b)
    cf, sf, ct, st = cos(phi), sin(phi), cos(th), sin(th)
    cp, sp = cos(s.psi_rad), sin(s.psi_rad)
    return (
        ct * cp * u + (sf * st * cp - cf * sp) * vb + (cf * st * cp + sf * sp) * w,
        ct * sp * u + (sf * st * sp + cf * cp) * vb + (cf * st * sp - sf * cp) * w,
        -st * u + sf * ct * vb + cf * ct * w,
    )


def true_wind_ne(s: AircraftState) -> tuple[float, float]:
    """The horizontal wind the aircraft flies in [m/s]: ground velocity minus air velocity."""
    n, e, _ = air_velocity_ned(s)
    return s.v_north_mps - n, s.v_east_mps - e


def measured_wind_ne(nav: NavEstimate) -> tuple[float, float]:
    """w_meas = v_g - V_a (cos psi, sin psi) from a measurement (module docstring)."""
    return (
        nav.v_north_mps - nav.airspeed_mps * math.cos(nav.psi_rad),
        nav.v_east_mps - nav.airspeed_mps * math.sin(nav.psi_rad),
    )


def lowpass_gain(period_s: float, tau_s: float) -> float:
    """A = 1 - exp(-T/tau): the discrete first-order low-pass of time constant tau at T."""
    return 1.0 - math.exp(-period_s / tau_s)


def lowpass_step(
    w_hat: tuple[float, float] | None, w_meas: tuple[float, float], a: float
) -> tuple[float, float]:
    """One update of the estimate; None (no estimate yet) starts at the measurement."""
    if w_hat is None:
        return w_meas
    return w_hat[0] + a * (w_meas[0] - w_hat[0]), w_hat[1] + a * (w_meas[1] - w_hat[1])


class WindEstimator:
    """A navigation block that adds the low-passed wind to its inner block's measurement."""

    def __init__(self, inner, tau_s: float, period_s: float):
        """``period_s``: the control period it is queried at (1 / f_c)."""
        self.inner = inner
        self.per_step = inner.per_step
        self.on_step = inner.on_step  # the inner block's own predict, every aircraft step
        self._a = lowpass_gain(period_s, tau_s)
        self._w: tuple[float, float] | None = None
        self._seen: NavEstimate | None = None  # the inner block's last output, and ours
        self._out: NavEstimate | None = None

    def measure(self, state: AircraftState) -> NavEstimate:
        """The inner measurement with the wind; when the inner block has nothing new (the
        same object), the low-pass still steps and the same output object is returned."""
        nav = self.inner.measure(state)
        self._w = lowpass_step(self._w, measured_wind_ne(nav), self._a)
        if nav is self._seen:
            return self._out
        self._seen = nav
        self._out = nav._replace(wind_north_mps=self._w[0], wind_east_mps=self._w[1])
        return self._out


class KnownWind:
    """A navigation block that adds a known wind (``tracker.wind_estimate: truth``: the
    scenario's steady wind; gusts are not known)."""

    def __init__(self, inner, wind_ne_mps: tuple[float, float]):
        self.inner = inner
        self.per_step = inner.per_step
        self.on_step = inner.on_step  # the inner block's own predict, every aircraft step
        self._wind = wind_ne_mps
        self._seen: NavEstimate | None = None
        self._out: NavEstimate | None = None

    def measure(self, state: AircraftState) -> NavEstimate:
        nav = self.inner.measure(state)
        if nav is not self._seen:  # the same object: nothing new (WindEstimator.measure)
            w_n, w_e = self._wind
            self._seen, self._out = nav, nav._replace(wind_north_mps=w_n, wind_east_mps=w_e)
        return self._out
