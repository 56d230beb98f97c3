"""The JSBSim aircraft kind of the registry (``tracker.sim.kinds``): an airframe flown by an
autopilot kind (``autopilot.kinds``: the Python loops of its profile, or the airframe's own
JSBSim autopilot), trimmed at the pose in the wind. Its profile is loaded once, when the
scenario is validated (``tracker.sim.jsbsim_checks``, without JSBSim), and the build reads it
from the scenario.

The bandwidths the tracking gains are designed from (``gains: auto``) are the LOWEST the
profile's identified points give over the airspeeds the reference actually uses, V_r from its
lowest to its highest (within the airspeed envelope); between two identified points the
bandwidths are interpolated linearly. One pair of gains for the whole flight, not a schedule:
the paper's law and its Proposition 2 have constant gains, and the lowest bandwidths keep
eqs. (26)-(27) true at every V_r flown (the design reports the margin at each end).

A steady wind W also spreads the airspeed through the air over V_r +- |W|; the range is NOT
widened by it: the law's standing error in a wind grows as 1/k_y (README, Theory notes), so
the lower k_y of the wider range costs more than the bound it keeps (measured on the
aerosonde's circle_wind, 5 m/s: rms 13.0 m with V_r's range, 23.2 m widened to 20-30 m/s).
"""

from __future__ import annotations

import contextlib
import math
from typing import TYPE_CHECKING

import numpy as np

from aircraft.geo import Origin
from aircraft.jsbsim_load import JSBSimError, held_notices, thrust_loss_forces
from aircraft.trim import TrimError
from autopilot.kinds import make_aircraft
from tracker.laws.base import Envelope
from tracker.laws.feasibility import reference_demand
from tracker.messages import PoseMeasurement
from tracker.sim.errors import ScenarioError
from tracker.sim.guards import FlightGuard, GuardLimits
from tracker.sim.jsbsim_checks import (  # noqa: F401  (their names here before they moved)
    check_airframe_name,
    load_scenario_profile,
)
from tracker.sim.plants import Plant

if TYPE_CHECKING:  # the scenario is validated above this module; only its type is named here
    from tracker.sim.scenario import Scenario


def used_airspeeds(scn: Scenario, env: Envelope) -> tuple[float, float]:
    """(lowest, highest) V_r of the reference, within ``env``."""
    d = reference_demand(scn.segments())
    lo = min(max(d.v_r_min_mps, env.v_min_mps), env.v_max_mps)
    hi = max(min(d.v_r_max_mps, env.v_max_mps), lo)
    return lo, hi


def design_bandwidths(prof, scn: Scenario, env: Envelope):
    """((B_v, B_psi) the gains are designed from, where they come from, the range's ends)."""
    pts = prof.identified_points
    lo, hi = used_airspeeds(scn, env)
    bw = prof.lowest_bandwidths(lo, hi)
    ends = tuple((v, *prof.bandwidths_at(v)) for v in dict.fromkeys((lo, hi)))
    if len(pts) == 1:
        source = f"identified at {pts[0].airspeed_mps:g} m/s, {pts[0].altitude_m:g} m"
    else:
        source = (
            f"the lowest identified over {lo:.4g}-{hi:.4g} m/s (points at "
            f"{', '.join(f'{p.airspeed_mps:.4g}' for p in pts)} m/s, {pts[0].altitude_m:g} m)"
        )
    return bw, source, ends


def guard_of(prof, period_s: float, terrain_m: float) -> FlightGuard:
    g = prof.guard
    limits = GuardLimits(
        g.min_height_agl_m,
        math.radians(g.max_bank_deg),
        math.radians(g.max_pitch_deg),
        g.stall_alpha_rad,
        g.stall_hold_s,
    )
    return FlightGuard(limits, period_s, terrain_m)


def trimmed_start(scn: Scenario, ac, pose: PoseMeasurement, v0_mps: float, seed: int):
    """Trim ``ac`` at the pose in the scenario's wind, then turbulence on: the state."""
    # The steady wind acts from t = 0: the plant keeps it through the trim's run_ic calls
    # (which zero JSBSim's wind) and places the trimmed, air-relative state in it with
    # ground velocity = air + wind (no start-up transient; aircraft/trim.py says why).
    w = scn.wind
    w_n, w_e = w.horizontal_at_mps(scn.altitude_m - _terrain_m(ac.plant))  # shear: at the start
    ac.plant.set_wind_ned(w_n, w_e, w.down_mps)
    try:
        s0 = ac.trim_and_start(pose.x_m, pose.y_m, scn.altitude_m, v0_mps, pose.psi_rad)
    except (TrimError, ValueError) as exc:  # ValueError: the solver met a non-finite residual
        where = (
            "initial.airspeed_mps"
            if scn.initial.airspeed_mps
            else "trajectory.segments.0.v_r_mps (initial.airspeed_mps unset)"
        )
        why = str(exc).splitlines()[0]
        if not isinstance(exc, TrimError):
            why = f"cannot trim at {v0_mps:g} m/s, altitude_m {scn.altitude_m:g} ({why})"
        raise ScenarioError(f"initial: {why}; the initial airspeed is {where}") from None
    turb = scn.turbulence
    if turb.index:  # after the trim: its random draws would perturb the trim
        ac.plant.set_turbulence(turb.index, turb.w20_mps, seed)
    ac.plant.schedule_atmosphere(*atmosphere_schedule(scn))
    ac.plant.check_wind()  # JSBSimError (loud) if JSBSim does not hold the wind now
    return s0


def _terrain_m(plant) -> float:
    """The ground's elevation under the aircraft (0 where JSBSim has none yet)."""
    t = plant.terrain_m()
    return t if math.isfinite(t) else 0.0


def atmosphere_schedule(scn: Scenario):
    """The scenario's discrete gust and wind shear as the adapter schedules them."""
    from aircraft.jsbsim_atmosphere import Gust, Shear
    from tracker.sim.atmosphere import shear_factor

    g = scn.turbulence.gust
    gust = None
    if g is not None:
        tick = math.ceil(g.start_s * scn.sim_hz - 1e-9)  # the first tick at or after start_s
        gust = Gust(tick, g.rise_s, g.hold_s, g.decay_s, (g.north_mps, g.east_mps, g.down_mps))
    w = scn.wind
    shear = None
    if w.shear is not None:
        ref_m, z0_m = w.shear_args
        shear = Shear((w.north_mps, w.east_mps), lambda h: shear_factor(h, ref_m, z0_m))
    return gust, shear


def build_jsbsim(
    scn: Scenario, pose: PoseMeasurement, v0_mps: float, rng: np.random.Generator
) -> Plant:
    """A JSBSim airframe flown by its autopilot kind (``autopilot.kinds``: ``python``, its
    profile's loops; ``jsbsim``, the airframe's own), trimmed at the pose in the wind. The
    adapter's notices (an ignored ``<output>``) are said only if it builds (``held_notices``)."""
    with held_notices():
        return _build_jsbsim(scn, pose, v0_mps, rng)


def _build_jsbsim(
    scn: Scenario, pose: PoseMeasurement, v0_mps: float, rng: np.random.Generator
) -> Plant:
    prof = scn.autopilot_profile  # loaded once, at validation
    if not prof.identified_points:
        raise ScenarioError(
            "profile: no identified bandwidths (run uavtrack-sim identify --write-profile)"
        )
    seed = int(rng.integers(2**31 - 1))
    origin = Origin(scn.origin.lat_deg, scn.origin.lon_deg)
    loss = any(e.engine is not None and e.engine.thrust_fraction is not None for e in scn.events)
    try:
        with thrust_loss_forces() if loss else contextlib.nullcontext():
            ac = make_aircraft(scn.aircraft, prof, scn.rates.dt_s, origin, seed)
    except JSBSimError as exc:  # an airframe JSBSim cannot load or drive
        raise ScenarioError(f"aircraft: {str(exc).splitlines()[0]}") from None
    s0 = trimmed_start(scn, ac, pose, v0_mps, seed)
    if scn.rates.ticks_per_control % ac.ticks_per_step:
        raise ScenarioError(
            f"tracker.fc_hz: {scn.tracker.fc_hz:g} Hz is not a whole number of autopilot "
            f"periods ({prof.rate_hz:g} Hz)"
        )
    env = Envelope(prof.envelope.v_min_mps, prof.envelope.v_max_mps)
    e = scn.tracker.envelope
    used = env if e is None else Envelope(e.v_min_mps, e.v_max_mps)
    bw, source, ends = design_bandwidths(prof, scn, used)
    return Plant(
        ac,
        s0,
        bw,
        source,
        env,
        guard_of(prof, ac.period_s, ac.plant.terrain_m()),
        ac.trim.as_dict(),
        prof.bank_limit_rad,
        ends,
    )
