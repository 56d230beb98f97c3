"""Kanayama's tracking law for nonholonomic vehicles (``tracker.law: kanayama``).

Y. Kanayama, Y. Kimura, F. Miyazaki and T. Noguchi, "A Stable Tracking Control Method for an
Autonomous Mobile Robot", IEEE ICRA 1990. With the error of eq. (8) (x_e along, y_e across,
theta_e = theta_r - theta) to the time-stamped reference:

    v     = V_r cos(theta_e) + k_x x_e
    omega = omega_r + V_r (k_y y_e + k_psi sin(theta_e))

(the velocity part is eq. (22) of the paper; the turn part commands a turn RATE where eq. (23)
commands a heading). V = (x_e^2 + y_e^2)/2 + (1 - cos theta_e)/k_y has
V' = -k_x x_e^2 - V_r k_psi sin^2(theta_e) / k_y <= 0 on the unicycle x' = v cos theta,
y' = v sin theta, theta' = omega (a test checks it). Linearised about zero error at constant
V_r: y_e'' + V_r k_psi y_e' + V_r^2 k_y y_e = 0, omega_n = V_r sqrt(k_y), damping
k_psi / (2 sqrt(k_y)); Kanayama et al. choose critical damping, k_psi = 2 sqrt(k_y).

The unicycle is the GROUND track: theta is the course (GPS ground velocity) and v the ground
speed, exact for a fixed-wing aircraft in a steady wind (x' = V_g cos chi), which a heading and
airspeed form cannot be (it would need a standing error to hold the crab, as eqs. 22-23 do).
v is flown through the wind triangle (airspeed |v c^ - W^| with the wind estimate), omega as
the bank of the lateral acceleration V_g omega (bank = atan(V_g omega / g): exact in calm air;
in wind the turn is air-relative and the bank differs by cos(crab), 2 % at 11 deg, which the
feedback absorbs).

Defaults from the identified bandwidths: omega_n = the paper's lateral bandwidth k_y V_r
(eq. 25, as the design gives it; with ``gains: auto`` half of B_psi / 5, eq. 27) and critical
damping: k_y = (k_y,paper)^2, k_psi = 2 k_y,paper; k_x = the design's k_x (eq. 26).

Uses from ``NavEstimate``: position, GPS ground velocity (course, ground speed) and the wind
estimate (NaN: calm air). ``/tracker`` logs the course-frame error it used and psi_r as psi_c.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from tracker.angles import unwrap_near
from tracker.laws.base import Envelope, LawOutput
from tracker.laws.error import tracking_error
from tracker.laws.guidance import airspeed_for, bank_for_accel, motion
from tracker.laws.params import KanayamaParams  # its keys: validated without this module
from tracker.messages import NavEstimate, PoseMeasurement, ReferencePose, TrackingError


def kanayama_commands(
    err: TrackingError, v_r_mps: float, omega_r_radps: float, k_x: float, k_y: float, k_psi: float
) -> tuple[float, float]:
    """(v [m/s], omega [rad/s]) of the law (module docstring)."""
    v = v_r_mps * math.cos(err.psi_e_rad) + k_x * err.x_e_m
    omega = omega_r_radps + v_r_mps * (k_y * err.y_e_m + k_psi * math.sin(err.psi_e_rad))
    return v, omega


def lyapunov(err: TrackingError, k_y: float) -> float:
    """Kanayama's V = (x_e^2 + y_e^2)/2 + (1 - cos theta_e)/k_y."""
    return 0.5 * (err.x_e_m**2 + err.y_e_m**2) + (1.0 - math.cos(err.psi_e_rad)) / k_y


@dataclass(frozen=True, slots=True)
class Kanayama:
    """Kanayama's law on the ground track with resolved gains."""

    envelope: Envelope
    k_x_per_s: float
    k_y_per_m2: float
    k_psi_per_m: float
    name: str = "kanayama"

    def __call__(
        self, ref: ReferencePose, nav: NavEstimate, psi_cmd_prev_rad: float | None
    ) -> LawOutput:
        """Position, GPS ground velocity and the wind estimate of ``nav``."""
        m = motion(nav)
        err = tracking_error(ref, PoseMeasurement(nav.x_m, nav.y_m, m.chi_rad))
        v, omega = kanayama_commands(
            err, ref.v_mps, ref.omega_radps, self.k_x_per_s, self.k_y_per_m2, self.k_psi_per_m
        )
        v_air = airspeed_for(v, m.chi_rad, m.wind_north_mps, m.wind_east_mps)
        prev = ref.psi_rad if psi_cmd_prev_rad is None else psi_cmd_prev_rad
        bank = bank_for_accel(m.ground_speed_mps * omega)
        return LawOutput(
            err, self.envelope.clip(v_air), v_air, unwrap_near(ref.psi_rad, prev), 0.0, bank
        )

    def params(self) -> dict[str, float]:
        return {
            "k_x_per_s": self.k_x_per_s,
            "k_y_per_m2": self.k_y_per_m2,
            "k_psi_per_m": self.k_psi_per_m,
        }


def make_kanayama(p: KanayamaParams, envelope: Envelope, ky: float, kx: float) -> Kanayama:
    """Resolve the defaults: k_y = ky^2, k_psi = 2 zeta ky, k_x = kx (module docstring)."""
    k_y = p.k_y_per_m2 if p.k_y_per_m2 is not None else ky * ky
    k_psi = p.k_psi_per_m if p.k_psi_per_m is not None else 2.0 * p.zeta * math.sqrt(k_y)
    k_x = p.k_x_per_s if p.k_x_per_s is not None else kx
    return Kanayama(envelope, k_x, k_y, k_psi)
