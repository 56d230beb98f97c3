"""Vector-field path following (``tracker.law: vector_field``).

D. R. Nelson, D. B. Barber, T. W. McLain and R. W. Beard, "Vector Field Path Following for
Miniature Air Vehicles", IEEE Trans. Robotics 23(3), 2007; in the form of R. Beard and
T. McLain, *Small Unmanned Aircraft* (2012), ch. 10. The field is a commanded COURSE:

    straight line (course chi_q, cross-track e, positive right of it):
        chi_d = chi_q - chi_inf (2/pi) atan(k_path e)
    orbit (centre c, radius rho, direction lambda = +1 clockwise, aircraft at distance d and
    angle gamma from c):
        chi_d = gamma + lambda (pi/2 + atan(k_orbit (d - rho) / rho))

so chi_d is the path's course on the path and turns toward it, by up to chi_inf on a line
(by up to 90 deg on an orbit), the farther the aircraft is. For a general reference path the
law uses the nearest-point form: the line field about the tangent at the foot of the
perpendicular (``tracker.laws.path``). On an orbit it is the orbit field exactly when
chi_inf = pi/2 and k_path = k_orbit / rho (the tangent at the foot is gamma + lambda pi/2 and
the cross-track error is lambda (rho - d)); a test checks it. The course is flown through the
heading autopilot: psi_c = chi_d - asin(W_right / V_a) (the wind triangle with the wind
estimate), with the path's turn rate fed forward, kappa max(v_g . t^, 0) / (1 - kappa e) (on
the 500 m circle 0.05 rad/s, which the heading loop would otherwise lag).

Linearised on a line, e' = -V_g chi_inf (2/pi) k_path e: a lateral bandwidth V_g chi_inf
(2/pi) k_path. Defaults from the identified bandwidths: that bandwidth set to the paper's
k_y V_r (eq. 25; with ``gains: auto`` half of B_psi / 5, eq. 27), so k_path = (pi/2) k_y /
chi_inf, with chi_inf = pi/2: then the line field is eq. (23)'s atan(k_y y_e) written on the
path and on the course instead of the heading.

Uses from ``NavEstimate``: position, GPS ground velocity (course), airspeed and the wind
estimate (the crab angle; NaN wind: calm air).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from tracker.angles import unwrap_near
from tracker.laws.base import Envelope, LawOutput
from tracker.laws.error import tracking_error
from tracker.laws.guidance import heading_for_course, heading_rate_radps, motion, speed_command
from tracker.laws.params import VectorFieldParams  # its keys: validated without this module
from tracker.laws.path import PathPoint, ReferencePath
from tracker.messages import NavEstimate, ReferencePose

MIN_RADIUS_M = 0.5  # smallest effective radius of the path frame (as NPFG's)


def line_course(chi_q_rad: float, cross_m: float, chi_inf_rad: float, k_per_m: float) -> float:
    """The straight-line field: chi_q - chi_inf (2/pi) atan(k e)."""
    return chi_q_rad - chi_inf_rad * (2.0 / math.pi) * math.atan(k_per_m * cross_m)


def orbit_course(gamma_rad: float, d_m: float, rho_m: float, lam: int, k_orbit: float) -> float:
    """The orbit field: gamma + lambda (pi/2 + atan(k_orbit (d - rho) / rho))."""
    return gamma_rad + lam * (math.pi / 2 + math.atan(k_orbit * (d_m - rho_m) / rho_m))


def path_turn_rate(foot: PathPoint, v_north_mps: float, v_east_mps: float) -> float:
    """The rate at which the path's course turns for an aircraft at the foot's distance moving
    along it, kappa max(v_g . t^, 0) / (1 - kappa e) [rad/s]."""
    kappa = foot.curvature_1pm
    kappa_pf = kappa / max(1.0 - kappa * foot.cross_m, abs(kappa) * MIN_RADIUS_M)
    along = v_north_mps * math.cos(foot.chi_rad) + v_east_mps * math.sin(foot.chi_rad)
    return kappa_pf * max(along, 0.0)


@dataclass(frozen=True, slots=True)
class VectorField:
    """The nearest-point vector field on ``path`` with resolved parameters."""

    path: ReferencePath
    envelope: Envelope
    chi_inf_rad: float
    k_path_per_m: float
    turn_rate_feedforward: bool
    speed_loop: bool
    k_s_per_s: float
    window_s: float
    name: str = "vector_field"

    def __call__(
        self, ref: ReferencePose, nav: NavEstimate, psi_cmd_prev_rad: float | None
    ) -> LawOutput:
        """Position, ground velocity, airspeed and wind estimate of ``nav``."""
        m = motion(nav)
        foot = self.path.nearest(nav.x_m, nav.y_m, ref.t_s, self.window_s)
        chi_d = line_course(foot.chi_rad, foot.cross_m, self.chi_inf_rad, self.k_path_per_m)
        va = nav.airspeed_mps if math.isfinite(nav.airspeed_mps) else m.airspeed_mps
        psi_c = heading_for_course(chi_d, va, m.wind_north_mps, m.wind_east_mps)
        prev = ref.psi_rad if psi_cmd_prev_rad is None else psi_cmd_prev_rad
        ff = 0.0
        if self.turn_rate_feedforward:  # the heading turns at chi' (v_a . v_g) / V_a^2 in wind
            chi_rate = path_turn_rate(foot, m.v_north_mps, m.v_east_mps)
            v_a = (m.v_north_mps - m.wind_north_mps, m.v_east_mps - m.wind_east_mps)
            ff = heading_rate_radps(chi_rate, (m.v_north_mps, m.v_east_mps), v_a)
        v_c, v_unsat = speed_command(
            ref, m, foot, self.path, self.k_s_per_s, self.envelope, self.speed_loop
        )
        return LawOutput(tracking_error(ref, nav), v_c, v_unsat, unwrap_near(psi_c, prev), ff)

    def params(self) -> dict[str, float]:
        return {
            "chi_inf_rad": self.chi_inf_rad,
            "k_path_per_m": self.k_path_per_m,
            "turn_rate_feedforward": float(self.turn_rate_feedforward),
            "speed_loop": float(self.speed_loop),
            "k_s_per_s": self.k_s_per_s,
            "window_s": self.window_s,
        }


def make_vector_field(
    p: VectorFieldParams,
    path: ReferencePath,
    envelope: Envelope,
    ky: float,
    kx: float,
    turn_rate_feedforward: bool = True,
) -> VectorField:
    """Resolve the defaults: k_path = (pi/2) k_y / chi_inf, k_s = k_x (module docstring), the
    feedforward the scenario's ``turn_rate_feedforward`` unless the law's key says."""
    ff = p.turn_rate_feedforward if p.turn_rate_feedforward is not None else turn_rate_feedforward
    k = p.k_path_per_m if p.k_path_per_m is not None else 0.5 * math.pi * ky / p.chi_inf_rad
    k_s = p.k_s_per_s if p.k_s_per_s is not None else kx
    return VectorField(path, envelope, p.chi_inf_rad, k, ff, p.speed_loop, k_s, p.window_s)
