"""Can the aircraft fly a mission's path? Checked before the flight, reported, never corrected.

For each arc of a ``path`` or ``waypoints`` mission (its pieces of one curvature, once per
circuit: the laps repeat them):
- the bank of the turn at the largest ground speed it can be flown at, V_g = V_r + |W| +
  2 sigma_gust (V_r the largest the schedule gives on the arc; a tail wind adds |W|; a gust of
  twice the turbulence's sigma on top): atan(V_g^2 / (g R)) against ``bank_fraction_max`` (70 %)
  of the autopilot's bank limit, so that the tracking law keeps a margin for its corrections;
- its radius against the airframe's minimum turn radius, v_min^2 / (g tan(bank limit)): the
  tightest turn at the slowest airspeed of the envelope and the whole bank limit.
``arrival_speed_problem``: an ``arrive_at_s`` whose constant V_r, or V_r +- |W|, lies outside
the airspeed envelope cannot be kept, and is refused (one line naming the key).
"""

from __future__ import annotations

import math

from tracker.laws.feasibility import BANK_FRACTION_MAX
from tracker.reference.mission import Mission
from tracker.units import G_MPS2


def mission_arcs(m: Mission) -> list[tuple[float, float, float, float]]:
    """(s_start, s_end, curvature, largest V_r) of each arc of the first circuit: runs of
    pieces of one nonzero curvature."""
    g = m.geometry
    lap_end = m.lap_m if m.lap_m is not None else g.length_m
    arcs: list[list[float]] = []
    for i in range(1, g.n_pieces - 1):  # the straight extensions are not flown as turns
        s0, length, k = float(g.s0_m[i]), float(g.len_m[i]), float(g.kappa_1pm[i])
        if s0 >= lap_end - 1e-9:
            break
        if k == 0.0:
            continue
        if arcs and arcs[-1][2] == k and abs(arcs[-1][1] - s0) < 1e-6:
            arcs[-1][1] = s0 + length
        else:
            arcs.append([s0, s0 + length, k])
    out = []
    for s0, s1, k in arcs:
        knots = [s for s in getattr(m.timing, "s_m", []) if s0 < s < s1]
        v = max(float(m.timing.v_at_s(s)) for s in [s0, s1, *knots])
        out.append((s0, s1, k, v))
    return out


def mission_violations(
    m: Mission,
    bank_limit_rad: float | None,
    envelope_mps: tuple[float, float] | None,
    wind_mps: float,
    gust_mps: float,
    bank_fraction_max: float = BANK_FRACTION_MAX,
) -> list[str]:
    """One line per problem of the mission's arcs (module docstring); none for ``segments``,
    whose turns ``tracker.laws.feasibility`` checks, or without a bank limit (kinematic)."""
    if m.kind == "segments" or bank_limit_rad is None:
        return []
    out = []
    lim_deg = math.degrees(bank_limit_rad)
    r_min = None
    if envelope_mps is not None:
        r_min = envelope_mps[0] ** 2 / (G_MPS2 * math.tan(bank_limit_rad))
    for s0, _, k, v_r in mission_arcs(m):
        radius = 1.0 / abs(k)
        where = f"the arc at s = {s0:.6g} m (radius {radius:g} m)"
        vg = v_r + wind_mps + 2.0 * gust_mps
        bank = math.atan(vg * vg * abs(k) / G_MPS2)
        if bank > bank_fraction_max * bank_limit_rad:
            out.append(
                f"{where} needs bank {math.degrees(bank):.1f} deg at its largest ground speed "
                f"V_r + |W| + 2 sigma_gust = {v_r:.3g} + {wind_mps:.3g} + {2 * gust_mps:.3g} = "
                f"{vg:.3g} m/s, above {bank_fraction_max:.0%} of the autopilot's {lim_deg:g} "
                f"deg bank limit ({bank_fraction_max * lim_deg:.1f} deg)"
            )
        if r_min is not None and radius < r_min:
            out.append(
                f"{where} is tighter than the airframe's minimum turn radius {r_min:.3g} m "
                f"(v_min^2 / (g tan(bank limit)) at {envelope_mps[0]:g} m/s, {lim_deg:g} deg)"
            )
    return out


def arrival_speed_problem(
    v_r_mps: float, arrive_at_s: float, envelope_mps: tuple[float, float], wind_mps: float
) -> str | None:
    """Why the constant V_r of ``arrive_at_s`` cannot be flown, or None."""
    lo, hi = envelope_mps
    env = f"the airspeed envelope [{lo:g}, {hi:g}] m/s"
    if not lo <= v_r_mps <= hi:
        return (
            f"trajectory.speed.arrive_at_s: {arrive_at_s:g} s needs V_r = {v_r_mps:.4g} m/s, "
            f"outside {env}"
        )
    if wind_mps > 0 and not (lo <= v_r_mps - wind_mps and v_r_mps + wind_mps <= hi):
        return (
            f"trajectory.speed.arrive_at_s: {arrive_at_s:g} s needs V_r = {v_r_mps:.4g} m/s, "
            f"and with the {wind_mps:.3g} m/s wind V_r +- |W| = {v_r_mps - wind_mps:.4g}.."
            f"{v_r_mps + wind_mps:.4g} m/s leaves {env}"
        )
    return None
