"""What the path-following laws share: what they read of the navigation estimate, the
along-track speed loop, the wind triangle and the bank of a lateral acceleration.

The laws follow the reference PATH; a time-stamped reference also fixes WHEN to be where, so
they add an along-track speed loop, the longitudinal half of eq. (22) written on the path:

    V_g,c = V_r cos(chi_p - chi) + k_s s_e,     s_e = s(t) - s(foot)

(s_e the arc length from the aircraft's foot on the path to the reference point, chi_p the
path's course at the foot, chi the measured course), and fly the ground speed V_g,c through
the wind triangle: the airspeed that gives it along the current course, |V_g,c c^ - W^|,
clipped to the envelope. Off, the airspeed command is V_r: pure path following, the way an
autopilot flies a mission at its nominal airspeed. The wind estimate W^ is the navigation
block's (NaN: taken as calm air).
"""

from __future__ import annotations

import math
from typing import NamedTuple

from tracker.angles import wrap_pi
from tracker.laws.base import Envelope
from tracker.laws.path import PathPoint, ReferencePath
from tracker.messages import NavEstimate, ReferencePose
from tracker.units import G_MPS2

MIN_GROUND_SPEED_MPS = 1.0  # below it the course is undefined: the heading stands in


class Motion(NamedTuple):
    """The aircraft's horizontal motion as the navigation block gives it."""

    v_north_mps: float  # ground velocity (GPS)
    v_east_mps: float
    ground_speed_mps: float
    chi_rad: float  # course atan2(v_e, v_n), or the heading below MIN_GROUND_SPEED_MPS
    wind_north_mps: float  # the wind estimate, 0 where none is given
    wind_east_mps: float
    airspeed_mps: float  # |ground velocity - wind|, the air speed the wind triangle implies


def motion(nav: NavEstimate) -> Motion:
    """GPS ground velocity and the wind estimate of ``nav`` (NaN wind: calm air; no GPS
    velocity: the airspeed along the heading)."""
    vn, ve = nav.v_north_mps, nav.v_east_mps
    wn = nav.wind_north_mps if math.isfinite(nav.wind_north_mps) else 0.0
    we = nav.wind_east_mps if math.isfinite(nav.wind_east_mps) else 0.0
    if not (math.isfinite(vn) and math.isfinite(ve)):
        va = nav.airspeed_mps if math.isfinite(nav.airspeed_mps) else 0.0
        vn, ve = va * math.cos(nav.psi_rad) + wn, va * math.sin(nav.psi_rad) + we
    vg = math.hypot(vn, ve)
    chi = math.atan2(ve, vn) if vg >= MIN_GROUND_SPEED_MPS else nav.psi_rad
    return Motion(vn, ve, vg, chi, wn, we, math.hypot(vn - wn, ve - we))


def airspeed_for(ground_speed_mps: float, chi_rad: float, wn_mps: float, we_mps: float) -> float:
    """The wind triangle: the airspeed that flies ground speed V_g along course chi in the
    wind (W_n, W_e): |V_g (cos chi, sin chi) - W|. A negative V_g is taken as 0."""
    vg = max(ground_speed_mps, 0.0)
    return math.hypot(vg * math.cos(chi_rad) - wn_mps, vg * math.sin(chi_rad) - we_mps)


def heading_for_course(chi_rad: float, airspeed_mps: float, wn_mps: float, we_mps: float) -> float:
    """The heading whose air velocity plus the wind points along course chi: the crosswind
    W_right = W x c^ (the wind's component to the right of the course) is cancelled by
    V_a sin(psi - chi) = -W_right, so psi = chi - asin(W_right / V_a) (clipped at 90 deg)."""
    if not airspeed_mps > 0:
        return chi_rad
    w_right = math.cos(chi_rad) * we_mps - math.sin(chi_rad) * wn_mps
    return chi_rad - math.asin(max(-1.0, min(1.0, w_right / airspeed_mps)))


def bank_for_accel(lateral_accel_mps2: float) -> float:
    """The coordinated-turn bank of a lateral acceleration: atan(a / g)."""
    return math.atan(lateral_accel_mps2 / G_MPS2)


def speed_command(
    ref: ReferencePose,
    m: Motion,
    foot: PathPoint,
    path: ReferencePath,
    k_s_per_s: float,
    envelope: Envelope,
    on: bool,
) -> tuple[float, float]:
    """(V_c after the envelope, before it): the along-track loop of the module docstring,
    or V_r when ``on`` is False."""
    if not on:
        return envelope.clip(ref.v_mps), ref.v_mps
    s_e = float(path.s_at(ref.t_s)) - foot.s_m
    vg = ref.v_mps * math.cos(wrap_pi(foot.chi_rad - m.chi_rad)) + k_s_per_s * s_e
    v = airspeed_for(vg, m.chi_rad, m.wind_north_mps, m.wind_east_mps)
    return envelope.clip(v), v


def signed_angle(ax: float, ay: float, bx: float, by: float) -> float:
    """The angle from vector a to vector b, positive clockwise (to the right in NED)."""
    return math.atan2(ax * by - ay * bx, ax * bx + ay * by)


def heading_rate_radps(
    course_rate_radps: float, v_g_ne: tuple[float, float], v_a_ne: tuple[float, float]
) -> float:
    """The heading rate psi' = chi' (v_a . v_g) / |v_a|^2 of the air velocity when the ground
    velocity turns at chi' at constant speed in a constant wind (v_a' = v_g')."""
    aa = v_a_ne[0] * v_a_ne[0] + v_a_ne[1] * v_a_ne[1]
    if aa == 0.0:
        return 0.0
    return course_rate_radps * ((v_a_ne[0] * v_g_ne[0] + v_a_ne[1] * v_g_ne[1]) / aa)
