"""Nonlinear L1 guidance on the reference path (``tracker.law: l1``).

S. Park, J. Deyst and J. P. How, "A New Nonlinear Guidance Logic for Trajectory Tracking",
AIAA GNC 2004 (and JGCD 30(6), 2007), as ArduPilot's ``AP_L1_Control`` parameterises it
(period P and damping zeta instead of the distance L1):

    L1 = zeta P V_g / pi,     K = 4 zeta^2,     a = K V_g^2 sin(eta) / L1,     bank = atan(a / g)

eta is the angle from the ground velocity to the line of sight to the L1 point: the point of
the path ahead of the aircraft's foot at distance L1 from it (Park's construction, which on a
curved path gives the turn's own acceleration: on a circle of radius R the chord L1 has
sin(eta) = L1 / (2R), so a = K V^2 / (2R), exactly V^2 / R when K = 2, zeta = 1/sqrt(2), the
basic law's 2 V^2 sin(eta) / L1). Linearised on a straight line, with eta = y/L1 + y'/V,

    y'' + 2 zeta omega_n y' + omega_n^2 y = 0,   omega_n = 2 zeta V / L1 = 2 pi / P,

so P is the period of the undamped cross-track oscillation and zeta its damping. As in
ArduPilot, a track farther than L1 sin(45 deg) is captured at 45 deg to the local tangent (the
capture limit of ``update_waypoint``), and eta is limited to +-90 deg. Not modelled: ArduPilot's
cross-track integrator (the law here is memoryless), its loiter-specific PD form and its
indecision guard behind the aircraft.

Defaults from the identified bandwidths: omega_n = the lateral bandwidth the design gives the
paper's law, k_y V_r (eq. 25; with ``gains: auto`` half of B_psi / 5, eq. 27), so P = 2 pi /
(k_y V_r), and zeta = 1/sqrt(2) (Park's law). ArduPilot's default damping 0.75 gives K = 2.25
and, on a circle, a standing offset inside it: r^2 = R^2 - L1^2 (1 - 2/K).

Uses from ``NavEstimate``: position and GPS ground velocity (course and ground speed); the
wind estimate only in the along-track speed loop (``tracker.laws.guidance``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from tracker.angles import unwrap_near
from tracker.laws.base import Envelope, LawOutput
from tracker.laws.error import tracking_error
from tracker.laws.guidance import Motion, bank_for_accel, motion, signed_angle, speed_command
from tracker.laws.params import L1Params  # its keys: validated without this module
from tracker.laws.path import PathPoint, ReferencePath
from tracker.messages import NavEstimate, ReferencePose

CAPTURE_RAD = math.radians(45.0)  # ArduPilot's track capture angle
L1_MIN_M = 1.0


@dataclass(frozen=True, slots=True)
class L1:
    """The L1 law on ``path`` with resolved parameters (``make_l1``)."""

    path: ReferencePath
    envelope: Envelope
    period_s: float
    damping: float
    speed_loop: bool
    k_s_per_s: float
    window_s: float
    name: str = "l1"

    def __call__(
        self, ref: ReferencePose, nav: NavEstimate, psi_cmd_prev_rad: float | None
    ) -> LawOutput:
        """Position and ground velocity of ``nav`` (and its wind in the speed loop)."""
        m = motion(nav)
        foot = self.path.nearest(nav.x_m, nav.y_m, ref.t_s, self.window_s)
        l1_m = max(self.damping * self.period_s * m.ground_speed_mps / math.pi, L1_MIN_M)
        eta, bearing = l1_eta(self.path, nav.x_m, nav.y_m, m, foot, l1_m)
        k = 4.0 * self.damping * self.damping
        accel = k * m.ground_speed_mps**2 * math.sin(eta) / l1_m
        v_c, v_unsat = speed_command(
            ref, m, foot, self.path, self.k_s_per_s, self.envelope, self.speed_loop
        )
        prev = ref.psi_rad if psi_cmd_prev_rad is None else psi_cmd_prev_rad
        return LawOutput(
            tracking_error(ref, nav),
            v_c,
            v_unsat,
            unwrap_near(bearing, prev),  # logged as psi_c: the bearing to the L1 point
            0.0,
            bank_for_accel(accel),
        )

    def params(self) -> dict[str, float]:
        return {
            "period_s": self.period_s,
            "damping": self.damping,
            "speed_loop": float(self.speed_loop),
            "k_s_per_s": self.k_s_per_s,
            "window_s": self.window_s,
        }


def l1_eta(
    path: ReferencePath, x_m: float, y_m: float, m: Motion, foot: PathPoint, l1_m: float
) -> tuple[float, float]:
    """(eta, the bearing the law aims along) [rad]: to the L1 point ahead on the path, or at
    the 45 deg capture angle to the local tangent when the track is farther than
    L1 sin(45 deg) (or the path ends first). eta is limited to +-90 deg."""
    aim = None
    if abs(foot.cross_m) < l1_m * math.sin(CAPTURE_RAD):
        aim = path.point_ahead(x_m, y_m, foot, l1_m)
    if aim is not None:
        bearing = math.atan2(aim[1] - y_m, aim[0] - x_m)
    else:  # toward the path: left when the aircraft is right of it (cross > 0)
        bearing = foot.chi_rad - math.copysign(CAPTURE_RAD, foot.cross_m)
    eta = signed_angle(m.v_north_mps, m.v_east_mps, math.cos(bearing), math.sin(bearing))
    return max(-math.pi / 2, min(math.pi / 2, eta)), bearing


def make_l1(
    p: L1Params, path: ReferencePath, envelope: Envelope, lateral_bw_radps: float, kx: float
) -> L1:
    """Resolve the defaults: P = 2 pi / (k_y V_r), k_s = k_x (module docstring)."""
    period = p.period_s if p.period_s is not None else 2.0 * math.pi / lateral_bw_radps
    k_s = p.k_s_per_s if p.k_s_per_s is not None else kx
    return L1(path, envelope, period, p.damping, p.speed_loop, k_s, p.window_s)
