"""Nonlinear path following guidance, NPFG (``tracker.law: npfg``).

T. Stastny and R. Siegwart, "On Flying Backwards: Preventing Run-away of Small, Low-speed,
Fixed-wing UAVs in Strong Winds", IROS 2019, and T. Stastny, PhD thesis, ETH Zurich 2020
(Paper III), as PX4's ``npfg`` library flies it. With period P, damping zeta, ground speed V_g,
air velocity v_a = v_g - W^, airspeed V_a = |v_a|, the foot's tangent t^, right normal n^,
signed track error e (positive right) and curvature kappa:

    p = 4 pi zeta / P,   T = P zeta,   e_b = V_g T                    (track-error bound)
    theta_l = (pi/2) (clip(|e| / e_b, 0, 1) - 1)^2                    (look-ahead angle)
    b^ = cos(theta_l) (-sign(e) n^) + sin(theta_l) t^                 (bearing)
    feas(b^) = sin^2((pi/2) clip((V_a - |W x b^|) / 1.5 m/s, 0, 1))   (bearing feasibility;
               |W| instead of |W x b^| when the wind has a component against b^)
    v_a,ref = (sqrt(V_nom^2 - (W x b^)^2)) b^ + (W x b^) n^_b         (wind triangle along b^)
    a_fb = p V_a sin(angle from v_a to v_a,ref)   (p V_a sign(...) beyond 90 deg)
    a_ff = V_a (1 + W.t^ / sqrt(V_a^2 - (W x t^)^2)) max(v_g.t^, 0) kappa / (1 - kappa e)
    a = a_fb + feas(b^) feas(t^) sin^2(theta_l) a_ff,     bank = atan(a / g)

Linearised on a line, the bearing turns toward the track at ~ pi e / e_b and the air velocity
follows it at the rate p, so e'' + p e' + (p pi / T) e = 0: omega_n = 2 pi / P, damping zeta
(the period and damping of PX4's ``NPFG_PERIOD``, ``NPFG_DAMPING``). PX4's lower bound on the
period for stability against the roll response is applied in its conservative constant form:
1.5 (its ``PERIOD_SAFETY_FACTOR``) times pi tau_roll / zeta (straight paths, calm air) or, for
zeta >= 0.5, the larger 4 pi tau_roll zeta (curved paths in wind), which PX4 blends between by
the on-track feasibility. Its upper bound for track keeping on tight turns in strong wind,
4 pi zeta / (kappa V_a wind_factor), is not modelled (846 s on the 5 m/s circle, never binding
here), nor its minimum ground speed and excess-wind airspeed increments: the airspeed comes from
the along-track speed loop (``tracker.laws.guidance``), and V_nom is that loop's V_c.

Defaults from the identified bandwidths: P = 2 pi / (k_y V_r), the paper's lateral bandwidth
(eq. 25) as the design gives it; zeta = 0.7071 (PX4's default); tau_roll = 1 / B_psi, an upper
bound on the roll response (the heading loop B_psi contains it).

Uses from ``NavEstimate``: position, GPS ground velocity and the wind estimate (NaN: calm).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from tracker.angles import unwrap_near
from tracker.laws.base import Envelope, LawOutput
from tracker.laws.error import tracking_error
from tracker.laws.guidance import Motion, bank_for_accel, motion, speed_command
from tracker.laws.params import NpfgParams  # its keys: validated without this module
from tracker.laws.path import PathPoint, ReferencePath
from tracker.messages import NavEstimate, ReferencePose

AIRSPEED_BUFFER_MPS = 1.5  # PX4's feasibility transition width
PERIOD_SAFETY_FACTOR = 1.5  # PX4's factor on the period's lower bound
MIN_RADIUS_M = 0.5  # PX4's smallest effective radius of the path frame
EPS = 1e-6


@dataclass(frozen=True, slots=True)
class Npfg:
    """NPFG on ``path`` with resolved parameters (``make_npfg``)."""

    path: ReferencePath
    envelope: Envelope
    period_s: float  # after the lower bound
    damping: float
    roll_time_constant_s: float
    speed_loop: bool
    k_s_per_s: float
    window_s: float
    name: str = "npfg"

    def __call__(
        self, ref: ReferencePose, nav: NavEstimate, psi_cmd_prev_rad: float | None
    ) -> LawOutput:
        """Position, ground velocity and wind estimate of ``nav``."""
        m = motion(nav)
        foot = self.path.nearest(nav.x_m, nav.y_m, ref.t_s, self.window_s)
        v_c, v_unsat = speed_command(
            ref, m, foot, self.path, self.k_s_per_s, self.envelope, self.speed_loop
        )
        accel, air_ref = npfg_accel(m, foot, self.period_s, self.damping, v_c)
        prev = ref.psi_rad if psi_cmd_prev_rad is None else psi_cmd_prev_rad
        heading_ref = math.atan2(air_ref[1], air_ref[0])  # logged as psi_c
        return LawOutput(
            tracking_error(ref, nav),
            v_c,
            v_unsat,
            unwrap_near(heading_ref, prev),
            0.0,
            bank_for_accel(accel),
        )

    def params(self) -> dict[str, float]:
        return {
            "period_s": self.period_s,
            "damping": self.damping,
            "roll_time_constant_s": self.roll_time_constant_s,
            "speed_loop": float(self.speed_loop),
            "k_s_per_s": self.k_s_per_s,
            "window_s": self.window_s,
        }


def feasibility(w_cross: float, w_dot: float, airspeed_mps: float, wind_mps: float) -> float:
    """Bearing feasibility in [0, 1]: 1 when the air speed exceeds the crosswind by the buffer
    (the whole wind when it blows against the bearing), 0 when it cannot hold the bearing."""
    w = wind_mps if w_dot < 0.0 else abs(w_cross)
    s = math.sin(0.5 * math.pi * min(max((airspeed_mps - w) / AIRSPEED_BUFFER_MPS, 0.0), 1.0))
    return s * s


def bearing(foot: PathPoint, e_b_m: float) -> tuple[float, float, float]:
    """(b_north, b_east, theta_l): the bearing vector and the look-ahead angle."""
    theta = 0.5 * math.pi * (min(abs(foot.cross_m) / e_b_m, 1.0) - 1.0) ** 2
    tn, te = math.cos(foot.chi_rad), math.sin(foot.chi_rad)
    sgn = -1.0 if foot.cross_m < 0.0 else 1.0
    # -sign(e) n^ with n^ = (-t_e, t_n), the right normal: back toward the track
    un, ue = sgn * te, -sgn * tn
    c, s = math.cos(theta), math.sin(theta)
    return c * un + s * tn, c * ue + s * te, theta


def air_velocity_ref(m: Motion, bn: float, be: float, v_nom: float) -> tuple[float, float]:
    """The air velocity of airspeed V_nom whose sum with the wind points along b^ (PX4's
    wind triangle), or, when no airspeed can, the mitigation that heads into the wind."""
    wn, we = m.wind_north_mps, m.wind_east_mps
    w_cross = bn * we - be * wn  # W x b^: the wind's component to the right of b^
    w_dot = wn * bn + we * be
    w = math.hypot(wn, we)
    if abs(w_cross) < v_nom and (w_dot > 0.0 or w < v_nom):
        along = math.sqrt(max(v_nom * v_nom - w_cross * w_cross, 0.0))
        return along * bn + w_cross * be, along * be - w_cross * bn
    k = math.sqrt(max(w * w - v_nom * v_nom, 0.0))
    an, ae = k * bn - wn, k * be - we
    norm = math.hypot(an, ae) or 1.0
    return v_nom * an / norm, v_nom * ae / norm


def npfg_accel(
    m: Motion, foot: PathPoint, period_s: float, damping: float, v_nom: float
) -> tuple[float, tuple[float, float]]:
    """(lateral acceleration [m/s^2], the reference air velocity): the module docstring."""
    p_gain, t_const = 4.0 * math.pi * damping / period_s, period_s * damping
    vg = m.ground_speed_mps
    e_b = vg * t_const if vg > 1.0 else 0.5 * t_const * (vg * vg + 1.0)
    bn, be, theta = bearing(foot, e_b)
    an, ae = m.v_north_mps - m.wind_north_mps, m.v_east_mps - m.wind_east_mps
    va, wn, we = m.airspeed_mps, m.wind_north_mps, m.wind_east_mps
    w = math.hypot(wn, we)
    tn, te = math.cos(foot.chi_rad), math.sin(foot.chi_rad)
    feas_b = feasibility(bn * we - be * wn, wn * bn + we * be, va, w)
    feas_t = feasibility(tn * we - te * wn, wn * tn + we * te, va, w)
    rn, re = air_velocity_ref(m, bn, be, v_nom)
    cross, dot = an * re - ae * rn, an * rn + ae * re
    v_ref = math.hypot(rn, re) or 1.0
    a_fb = p_gain * math.copysign(va, cross) if dot < 0.0 else p_gain * cross / v_ref
    kappa = foot.curvature_1pm
    kappa_pf = kappa / max(1.0 - kappa * foot.cross_m, abs(kappa) * MIN_RADIUS_M)
    w_cross_t = tn * we - te * wn
    ratio = 1.0 + (wn * tn + we * te) / max(math.sqrt(max(va * va - w_cross_t**2, 0.0)), EPS)
    a_ff = va * ratio * max(m.v_north_mps * tn + m.v_east_mps * te, 0.0) * kappa_pf
    return a_fb + feas_b * feas_t * math.sin(theta) ** 2 * a_ff, (rn, re)


def period_lower_bound_s(roll_time_constant_s: float, damping: float) -> float:
    """PX4's stability bound on the period, the larger of its straight-path and curved-path-
    in-wind forms (the latter for damping >= 0.5), times its safety factor."""
    tau = roll_time_constant_s
    bound = math.pi * tau / damping
    if damping >= 0.5:
        bound = max(bound, 4.0 * math.pi * tau * damping)
    return PERIOD_SAFETY_FACTOR * bound


def make_npfg(
    p: NpfgParams,
    path: ReferencePath,
    envelope: Envelope,
    lateral_bw_radps: float,
    kx: float,
    heading_bw_radps: float,
) -> Npfg:
    """Resolve the defaults (module docstring) and apply the period's lower bound."""
    period = p.period_s if p.period_s is not None else 2.0 * math.pi / lateral_bw_radps
    tau = p.roll_time_constant_s
    tau = 1.0 / heading_bw_radps if tau is None else tau
    period = max(period, period_lower_bound_s(tau, p.damping))
    k_s = p.k_s_per_s if p.k_s_per_s is not None else kx
    return Npfg(path, envelope, period, p.damping, tau, p.speed_loop, k_s, p.window_s)
