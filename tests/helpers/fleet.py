"""A small kinematic fleet for the fleet tests: three vehicles on parallel lines, the middle
one 300 m behind its reference, coordinated over a lossy, delayed network; and three
aerosondes on circles, uncoordinated (``CIRCLES``), with uav2's aileron stuck at t = 5 s
(``STUCK``: it rolls past the guard's bank some 19 s later)."""

from __future__ import annotations

import copy

from tracker.flight.run import run_scenario
from tracker.sim.overrides import set_dotted
from tracker.sim.scenario import Scenario

V_R = 30.0  # near the kinematic aircraft's 35 m/s ceiling: 300 m cannot be made up in 40 s
LINE = {"segments": [{"duration_s": 40, "v_r_mps": V_R}]}
FLEET = {
    "aircraft": "kinematic",
    "duration_s": 60,
    "seed": 7,
    "t_settle_s": 20,
    "navigation": {"gps": {"sigma_x_m": 1.0, "sigma_y_m": 1.0}},
    "tracker": {"gains": {"k_x": 0.3, "k_y": 0.005}},
    "vehicles": [
        {
            "id": "uav1",
            "initial": {"tracking_error": {"x_e_m": 0.0}},
            "trajectory": {"start": {"psi_deg": 0.0}, **LINE},
        },
        {
            "id": "uav2",
            "altitude_m": 330,
            "initial": {"tracking_error": {"x_e_m": 300.0}},  # 300 m behind its reference
            "trajectory": {"start": {"y_m": 300.0, "psi_deg": 0.0}, **LINE},
        },
        {
            "id": "uav3",
            "altitude_m": 360,
            "initial": {"tracking_error": {"x_e_m": 0.0}},
            "trajectory": {"start": {"y_m": 600.0, "psi_deg": 0.0}, **LINE},
        },
    ],
    "coordination": {"kind": "virtual_time", "rate_hz": 2, "delay_s": 0.2, "loss": 0.2},
}


def fleet(changes: dict | None = None) -> Scenario:
    raw = copy.deepcopy(FLEET)
    for k, v in (changes or {}).items():
        set_dotted(raw, k, v)
    return Scenario.model_validate(raw)


def fly(changes=None, out=None):
    return run_scenario(fleet(changes), out, progress=False, keep_samples=True)


def spread(res) -> float:
    return res.summary.fleet.arrival_spread_s


CIRCLE = {"segments": [{"duration_s": 25, "v_r_mps": 25.0, "omega_r_radps": 0.05}]}
CIRCLES = {
    "aircraft": "aerosonde",
    "duration_s": 25,
    "seed": 3,
    "t_settle_s": 5,
    "tracker": {"gains": "auto", "fc_hz": 5, "turn_rate_feedforward": True},
    "initial": {"tracking_error": {"x_e_m": 0.0}},
    "trajectory": {"start": {"psi_deg": 0.0}, **CIRCLE},
    "vehicles": [
        {"id": "uav1"},
        {"id": "uav2", "trajectory": {"start": {"x_m": 2000.0, "psi_deg": 0.0}, **CIRCLE}},
        {"id": "uav3", "trajectory": {"start": {"x_m": 4000.0, "psi_deg": 0.0}, **CIRCLE}},
    ],
}
STUCK = {"at_s": 5.0, "actuator": {"surface": "aileron", "mode": "stuck"}}


def circles(stuck: bool = False) -> dict:
    """``CIRCLES`` as a raw mapping, with ``STUCK`` on uav2 when asked."""
    raw = copy.deepcopy(CIRCLES)
    if stuck:
        raw["vehicles"][1]["events"] = [dict(STUCK)]
    return raw
