"""A small kinematic fleet for the fleet tests: three vehicles on parallel lines, the middle
one 300 m behind its reference, coordinated over a lossy, delayed network."""

from __future__ import annotations

import copy

from tracker.flight.run import run_scenario
from tracker.sim.scenario import Scenario, _set_dotted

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
        _set_dotted(raw, k, v)
    return Scenario.model_validate(raw)


def fly(changes=None, out=None):
    return run_scenario(fleet(changes), out, progress=False, keep_samples=True)


def spread(res) -> float:
    return res.summary.fleet.arrival_spread_s
