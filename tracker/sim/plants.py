"""What an aircraft kind's factory returns (``Plant``), and the kinematic kind's factory.

A factory (``tracker.sim.kinds``) takes the validated scenario, the initial pose, the initial
airspeed and the generator of the aircraft's own noise, and returns a ``Plant``: the aircraft
at its start, the inner-loop bandwidths the gains are designed from, the default airspeed
envelope, the guard that stops a diverging flight and, for JSBSim, the trim.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from tracker.laws.base import Envelope
from tracker.messages import AircraftState, PoseMeasurement
from tracker.sim.guards import nan_guard
from tracker.sim.loop import Aircraft, Guard

if TYPE_CHECKING:  # the scenario is validated above this module; only its type is named here
    from tracker.sim.scenario import Scenario

PAPER_ENVELOPE = Envelope(20.0, 35.0)  # the kinematic aircraft's default: the paper's UAV


@dataclass(frozen=True)
class Plant:
    aircraft: Aircraft
    initial: AircraftState
    bandwidths_hz: tuple[float, float]  # (B_v, B_psi) the gains are designed from
    bandwidth_source: str
    envelope: Envelope  # the default airspeed envelope (a scenario's tracker.envelope wins)
    guard: Guard
    trim: dict | None = None
    bank_limit_rad: float | None = None  # the autopilot's; None: the aircraft has no bank
    # (V, B_v, B_psi) at the ends of the airspeeds the reference uses, for the design's report
    bandwidth_ends: tuple[tuple[float, float, float], ...] = ()


PlantFactory = Callable[["Scenario", PoseMeasurement, float, np.random.Generator], Plant]


def build_kinematic(
    scn: Scenario, pose: PoseMeasurement, v0_mps: float, rng: np.random.Generator
) -> Plant:
    """Eqs. (1)-(4) with the scenario's inner loops, started settled at the pose."""
    from aircraft.kinematic import KinematicAircraft, inner_loop_tf  # this kind's own plant

    k = scn.kinematic
    ac = KinematicAircraft(
        inner_loop_tf(k.airspeed_bw_hz, k.order, k.zeta, k.delay_s),
        inner_loop_tf(k.heading_bw_hz, k.order, k.zeta, k.delay_s),
        scn.rates.dt_s,
        (scn.wind.north_mps, scn.wind.east_mps),
    )
    s0 = ac.reset(pose.x_m, pose.y_m, pose.psi_rad, v0_mps, scn.altitude_m)
    bw = (k.airspeed_bw_hz, k.heading_bw_hz)
    return Plant(ac, s0, bw, "kinematic inner loops", PAPER_ENVELOPE, nan_guard)
