"""Scenarios built in memory from a small base, and flights that record what the tests need."""

from __future__ import annotations

import copy
import math

import numpy as np

from tracker.flight.run import run_scenario
from tracker.messages import AircraftState, AutopilotCommand
from tracker.sim.build import Built
from tracker.sim.overrides import set_dotted
from tracker.sim.scenario import Scenario

# a straight, trimmed flight north-east at 25 m/s from the reference start, no noise
STRAIGHT = {
    "aircraft": "aerosonde",
    "duration_s": 30,
    "seed": 3,
    "t_settle_s": 10,
    "initial": {"tracking_error": {"x_e_m": 0.0, "y_e_m": 0.0, "psi_e_rad": 0.0}},
    "trajectory": {"start": {"psi_deg": 30.0}, "segments": [{"duration_s": 30, "v_r_mps": 25.0}]},
}
# the paper's circle on the kinematic aircraft (first-order inner loops, paper bandwidths)
KINEMATIC = {
    "aircraft": "kinematic",
    "duration_s": 30,
    "seed": 4,
    "t_settle_s": 10,
    "initial": {"tracking_error": {"x_e_m": 20.0, "y_e_m": 20.0, "psi_e_rad": 0.1}},
    "trajectory": {"segments": [{"duration_s": 30, "v_r_mps": 25.0, "omega_r_radps": 0.05}]},
    "tracker": {"gains": {"k_x": 0.54, "k_y": 0.005}},
}
WIND_KEYS = ("wind.north_mps", "wind.east_mps", "wind.down_mps")


def scenario(base: dict, changes: dict | None = None) -> Scenario:
    """``base`` with dotted-key ``changes`` applied, validated. A shortened flight moves its
    metrics window (t_settle_s, which must stay below duration_s) to its second half."""
    raw = copy.deepcopy(base)
    changes = changes or {}
    for key, value in changes.items():
        set_dotted(raw, key, value)
    if "duration_s" in changes and "t_settle_s" not in changes:
        raw["t_settle_s"] = min(raw["t_settle_s"], 0.5 * raw["duration_s"])
    return Scenario.model_validate(raw)


def wind(wind_ned_mps) -> dict:
    """Dotted-key changes for a steady wind (north, east, down), m/s."""
    return dict(zip(WIND_KEYS, wind_ned_mps, strict=True))


def hold(b: Built, seconds: float, cmd: AutopilotCommand | None = None) -> tuple[np.ndarray, list]:
    """Fly the built aircraft with one held autopilot command (default: the initial airspeed,
    heading and altitude), without the tracking law. Returns the states (one row per aircraft
    step, the AircraftState fields as columns) and the autopilot outputs (None: kinematic)."""
    ac, s0 = b.aircraft, b.initial
    cmd = cmd or AutopilotCommand(s0.airspeed_mps, s0.psi_rad, s0.altitude_m)
    block = getattr(ac, "ticks_per_step", 1)
    n = round(seconds / (ac.dt_s * block))
    states: list[AircraftState] = [s0]
    outs = [None]
    for _ in range(n):
        states.append(ac.step(cmd))
        outs.append(getattr(ac, "last", None))
    return np.array(states), outs


COL = {name: i for i, name in enumerate(AircraftState._fields)}


def samples(scn: Scenario) -> dict[str, np.ndarray]:
    """The control-rate columns of a flight of ``scn`` (no log written)."""
    res = run_scenario(scn, None, progress=False, figure=False, keep_samples=True)
    assert res.status == "completed", res.summary.reason
    return res.samples


def air_velocity_ned(c: dict[str, np.ndarray]) -> np.ndarray:
    """The air-relative velocity in NED from airspeed, alpha, beta and the attitude: the body
    air velocity V (cos a cos b, sin b, sin a cos b) rotated from body to NED (3-2-1 Euler)."""
    v, a, b = c["airspeed_mps"], c["alpha_rad"], c["beta_rad"]
    body = np.stack([v * np.cos(a) * np.cos(b), v * np.sin(b), v * np.sin(a) * np.cos(b)], 1)
    out = np.empty_like(body)
    euler = zip(c["phi_rad"], c["theta_rad"], c["psi_rad"], strict=True)
    for i, (phi, theta, psi) in enumerate(euler):
        cf, sf, ct, st = math.cos(phi), math.sin(phi), math.cos(theta), math.sin(theta)
        cp, sp = math.cos(psi), math.sin(psi)
        r_nb = np.array(  # body -> NED
            [
                [ct * cp, sf * st * cp - cf * sp, cf * st * cp + sf * sp],
                [ct * sp, sf * st * sp + cf * cp, cf * st * sp - sf * cp],
                [-st, sf * ct, cf * ct],
            ]
        )
        out[i] = r_nb @ body[i]
    return out


def wind_offset_bound_m(wind_mps: float, v_r_mps: float, k_x: float, k_y: float) -> float:
    """Largest quasi-steady error the paper's law holds in a steady wind W (test_wind derives
    it on a straight line): the crab angle asin(W / V_r) needs atan(k_y y_e) of it, and a head
    or tail wind k_x x_e = W. Zero in calm air."""
    return math.tan(math.asin(min(wind_mps / v_r_mps, 0.99))) / k_y + wind_mps / k_x
