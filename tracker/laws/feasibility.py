"""Can the aircraft fly the reference? Checked before the flight, reported, never corrected.

Worst cases over the reference's segments (``reference_demand``):
- the steady turn needs bank atan(V_r omega_r / g); above ``bank_fraction_max`` (70 %) of the
  autopilot's bank limit the heading loop has little margin left for the tracking law;
- V_r must lie inside the airspeed envelope (the law clips V_c to it, eq. 22);
- with a steady horizontal wind W the air-relative speed needed to fly V_r over the ground
  spans V_r - |W| (downwind) to V_r + |W| (upwind): it must lie inside the envelope too. Where
  it does not, the line says what it costs on the reference's turn: the along-track excursion
  each lap forces (``tracker.laws.along_track``), or, on a straight line, an error that grows.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import asdict, dataclass

from tracker.laws.along_track import along_track_plan
from tracker.reference.generator import Segment
from tracker.units import G_MPS2

BANK_FRACTION_MAX = 0.7


@dataclass(frozen=True)
class ReferenceDemand:
    """What the reference asks of the aircraft: worst cases over its segments, with the
    reference time at which each occurs."""

    v_r_min_mps: float
    v_r_min_t_s: float
    v_r_max_mps: float
    v_r_max_t_s: float
    omega_r_max_radps: float  # max |omega_r|
    turn_v_r_mps: float  # V_r and omega_r where V_r |omega_r| (the turn's bank) is largest
    turn_omega_r_radps: float
    turn_t_s: float

    @property
    def turn_bank_rad(self) -> float:
        """Bank of the steady coordinated turn at the worst point, atan(V_r omega_r / g)."""
        return math.atan(self.turn_v_r_mps * abs(self.turn_omega_r_radps) / G_MPS2)

    def as_dict(self) -> dict:
        return {**asdict(self), "turn_bank_rad": self.turn_bank_rad}

    @classmethod
    def constant(cls, v_r_mps: float, omega_r_radps: float) -> ReferenceDemand:
        """A reference at one V_r and turn rate (the ``design`` command's)."""
        w = abs(omega_r_radps)
        return cls(v_r_mps, 0.0, v_r_mps, 0.0, w, v_r_mps, w, 0.0)


def reference_demand(segments: Sequence[Segment]) -> ReferenceDemand:
    """Worst cases of V_r, |omega_r| and V_r |omega_r| over the segments.

    Within a segment V_r and omega_r ramp linearly in the fraction f of its duration, so
    V_r and omega_r are extreme at its ends, and the product V_r(f) omega_r(f), a quadratic in
    f, is extreme in magnitude at its ends or at its vertex. The turn's worst point is where
    the product is largest, not max V_r times max |omega_r| (these may be in different
    segments). After the last segment its end values are held: the ends cover that too."""
    if not segments:
        raise ValueError("a reference needs at least one segment")
    pts: list[tuple[float, float, float]] = []  # (t_s, V_r, omega_r)
    t0 = 0.0
    for seg in segments:
        dv, dw = seg.changes()
        fs = [0.0, 1.0]
        if dv and dw:
            f_vertex = -(dv * seg.omega_r_radps + dw * seg.v_r_mps) / (2.0 * dv * dw)
            if 0.0 < f_vertex < 1.0:
                fs.append(f_vertex)
        for f in fs:
            v, w = seg.at(f * seg.duration_s)
            pts.append((t0 + f * seg.duration_s, v, w))
        t0 += seg.duration_s
    v_min = min(pts, key=lambda p: p[1])
    v_max = max(pts, key=lambda p: p[1])
    w_max = max(abs(p[2]) for p in pts)
    turn = max(pts, key=lambda p: p[1] * abs(p[2]))
    return ReferenceDemand(
        v_r_min_mps=v_min[1],
        v_r_min_t_s=v_min[0],
        v_r_max_mps=v_max[1],
        v_r_max_t_s=v_max[0],
        omega_r_max_radps=w_max,
        turn_v_r_mps=turn[1],
        turn_omega_r_radps=turn[2],
        turn_t_s=turn[0],
    )


def feasibility_violations(
    d: ReferenceDemand,
    envelope_mps: tuple[float, float] | None,
    bank_limit_rad: float | None,
    wind_mps: float,
    bank_fraction_max: float,
) -> list[str]:
    """The reference's problems for this aircraft, one line each (module docstring). The bank
    is checked only with a ``bank_limit_rad``, the airspeeds only with an ``envelope_mps``."""
    out = []
    bank = d.turn_bank_rad
    if bank_limit_rad is not None and bank > bank_fraction_max * bank_limit_rad:
        lim_deg = math.degrees(bank_limit_rad)
        worse = (
            ": beyond the limit itself, the turn cannot be flown"
            if bank >= bank_limit_rad
            else ": little bank is left for the tracking law's corrections"
        )
        out.append(
            f"the reference turn needs bank atan(V_r omega_r / g) = {math.degrees(bank):.1f} deg "
            f"(V_r = {d.turn_v_r_mps:g} m/s, omega_r = {d.turn_omega_r_radps:g} rad/s at t = "
            f"{d.turn_t_s:g} s), above {bank_fraction_max:.0%} of the autopilot's "
            f"{lim_deg:g} deg bank limit ({bank_fraction_max * lim_deg:.1f} deg){worse}"
        )
    if envelope_mps is None:
        return out
    lo, hi = envelope_mps
    env = f"the airspeed envelope [{lo:g}, {hi:g}] m/s"
    clipped = "V_c is clipped there (eq. 22) and the reference cannot be followed"
    if d.v_r_min_mps < lo:
        out.append(
            f"the reference airspeed V_r = {d.v_r_min_mps:g} m/s (t = {d.v_r_min_t_s:g} s) is "
            f"below {env}: {clipped}"
        )
    if d.v_r_max_mps > hi:
        out.append(
            f"the reference airspeed V_r = {d.v_r_max_mps:g} m/s (t = {d.v_r_max_t_s:g} s) is "
            f"above {env}: {clipped}"
        )
    cost = _along_track_cost(d, envelope_mps, wind_mps)
    if wind_mps > 0 and d.v_r_min_mps >= lo and d.v_r_min_mps - wind_mps < lo:
        out.append(
            f"with a steady wind of {wind_mps:.3g} m/s the air-relative speed needed downwind, "
            f"V_r - |W| = {d.v_r_min_mps:g} - {wind_mps:.3g} = {d.v_r_min_mps - wind_mps:.3g} "
            f"m/s, is below {env}{cost}"
        )
    if wind_mps > 0 and d.v_r_max_mps <= hi and d.v_r_max_mps + wind_mps > hi:
        out.append(
            f"with a steady wind of {wind_mps:.3g} m/s the air-relative speed needed upwind, "
            f"V_r + |W| = {d.v_r_max_mps:g} + {wind_mps:.3g} = {d.v_r_max_mps + wind_mps:.3g} "
            f"m/s, is above {env}{cost}"
        )
    return out + _wind_beats(d, hi, wind_mps)


def _wind_beats(d: ReferenceDemand, v_max_mps: float, wind_mps: float) -> list[str]:
    """The wind faster than the aircraft (|W| > v_max) or than the reference (|W| > V_r)."""
    out = []
    if wind_mps > v_max_mps:
        out.append(
            f"the wind |W| = {wind_mps:.3g} m/s is above the envelope's v_max = {v_max_mps:g} "
            f"m/s: no course upwind can be made good, the aircraft drifts downwind at "
            f"{wind_mps - v_max_mps:.3g} m/s at least (low2010_wind flies that least drift)"
        )
    if wind_mps > d.v_r_min_mps:
        out.append(
            f"the wind |W| = {wind_mps:.3g} m/s is above the reference's V_r = "
            f"{d.v_r_min_mps:g} m/s (t = {d.v_r_min_t_s:g} s): downwind the air alone outruns "
            "the schedule, which the aircraft can keep only by heading into the wind"
        )
    return out


def _along_track_cost(d: ReferenceDemand, envelope_mps: tuple[float, float], wind_mps: float):
    """What the wind costs the schedule on the reference's worst turn (a suffix for the line)."""
    w = d.turn_omega_r_radps
    if w == 0.0:
        return ": on a straight line the along-track error then grows without bound"
    plan = along_track_plan(d.turn_v_r_mps, w, (wind_mps, 0.0), envelope_mps, 0.0, margin=1.0)
    if plan.bound_m == 0.0:
        return ""
    if math.isinf(plan.bound_m):
        return ": on the turn no schedule can be kept, the along-track error grows every lap"
    return (
        f": on the turn (V_r = {d.turn_v_r_mps:g} m/s, omega_r = {w:g} rad/s) each lap forces an "
        f"along-track excursion of {2 * plan.bound_m:.3g} m, +-{plan.bound_m:.3g} m at best"
    )


def feasibility_margins(
    d: ReferenceDemand,
    envelope_mps: tuple[float, float] | None,
    bank_limit_rad: float | None,
    wind_mps: float,
    gust_sigma_mps: float,
    bank_fraction_max: float,
) -> list[str]:
    """The ``marginal`` lines: demands within their limit by less than 2 sigma of the gusts.

    Sigma is the turbulence's horizontal intensity (a Gaussian gust passes 2 sigma 2.3 % of
    the time on one side). Checked:

    - the envelope against V_r -+ (|W| + 2 sigma): the air-relative speeds of the schedule
      downwind and upwind, with the gusts on top;
    - the bank against atan(V_g,max omega_r / g) with V_g,max = V_r + |W| + 2 sigma: the
      largest ground speed on the turn (a law that flies V_r through the air makes V_r + |W|
      over the ground downwind), plus the gusts.

    A demand already beyond its limit is a violation (``feasibility_violations``), not
    marginal. Without gusts (sigma = 0) nothing is marginal."""
    if not (math.isfinite(gust_sigma_mps) and gust_sigma_mps >= 0):
        raise ValueError(f"gust_sigma_mps must be a finite speed >= 0, got {gust_sigma_mps}")
    if gust_sigma_mps == 0.0:
        return []
    two_sigma = 2.0 * gust_sigma_mps
    out = []
    gust = f"2 sigma = {two_sigma:.3g} m/s of gusts"
    if envelope_mps is not None:
        lo, hi = envelope_mps
        env = f"the airspeed envelope [{lo:g}, {hi:g}] m/s"
        need_lo, need_hi = d.v_r_min_mps - wind_mps, d.v_r_max_mps + wind_mps
        if need_lo >= lo and need_lo - two_sigma < lo:
            out.append(
                f"marginal: V_r - |W| = {need_lo:.3g} m/s is only {need_lo - lo:.3g} m/s above "
                f"{env}, less than {gust}: V_c saturates at v_min in the gusts"
            )
        if need_hi <= hi and need_hi + two_sigma > hi:
            out.append(
                f"marginal: V_r + |W| = {need_hi:.3g} m/s is only {hi - need_hi:.3g} m/s below "
                f"{env}, less than {gust}: V_c saturates at v_max in the gusts"
            )
    if bank_limit_rad is not None and d.turn_omega_r_radps != 0.0:
        allowed = bank_fraction_max * bank_limit_rad
        v_g_max = d.turn_v_r_mps + wind_mps
        bank = math.atan(v_g_max * abs(d.turn_omega_r_radps) / G_MPS2)
        bank_gust = math.atan((v_g_max + two_sigma) * abs(d.turn_omega_r_radps) / G_MPS2)
        if bank <= allowed < bank_gust:
            out.append(
                f"marginal: the turn at the largest ground speed V_r + |W| = {v_g_max:.3g} m/s "
                f"banks {math.degrees(bank):.1f} deg, and {math.degrees(bank_gust):.1f} deg "
                f"with {gust}: above {bank_fraction_max:.0%} of the autopilot's "
                f"{math.degrees(bank_limit_rad):g} deg bank limit"
            )
    return out
