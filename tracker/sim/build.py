"""From a validated scenario to the loop's parts: aircraft, generator, sensor, law.

The aircraft comes from its kind in ``tracker.sim.kinds`` (the ``aircraft`` key), the
navigation from ``tracker.sim.estimators`` (``navigation.estimator``), the law from
``tracker.sim.registry`` (``tracker.law``), its gains from the design of eqs. (26)-(28).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from tracker.laws.base import Envelope, TrackingLaw
from tracker.laws.design import Design, design_gains
from tracker.laws.error import pose_from_error
from tracker.laws.feasibility import reference_demand
from tracker.laws.mission_feasibility import (
    arrival_speed_problem,
    mission_violations,
)
from tracker.messages import AircraftState, PoseMeasurement, TrackingError
from tracker.navigation.sensors import split_seed
from tracker.plugins import resolve
from tracker.reference.generator import ReferenceGenerator
from tracker.reference.mission import Mission, MissionGenerator
from tracker.sim.fault_apply import FaultedAircraft, with_events
from tracker.sim.kinds import aircraft_kind
from tracker.sim.loop import Aircraft, Guard, LoopConfig, Navigation, run_loop
from tracker.sim.nav_build import navigation_block
from tracker.sim.plants import Plant
from tracker.sim.registry import LawContext, law_entry
from tracker.sim.scenario import Scenario, ScenarioError

NOISE_SOURCES = ("gps", "heading", "jsbsim", "gps_velocity", "airspeed", "imu")  # append only


@dataclass
class Built:
    aircraft: Aircraft
    initial: AircraftState
    generator: ReferenceGenerator | MissionGenerator
    navigation: Navigation  # the sensors and the estimator the law sees the aircraft through
    loop: LoopConfig
    law: TrackingLaw
    envelope: Envelope  # the airspeed envelope the law clips V_c to
    design: Design
    bandwidths_hz: tuple[float, float]
    bandwidth_source: str
    trim: dict | None
    guard: Guard
    bank_limit_rad: float | None = None  # the autopilot's; None: the aircraft has no bank
    mission: Mission | None = None  # the reference's exact path, timing and marks
    faults: FaultedAircraft | None = None  # the scenario's events on the aircraft (their log)

    def fly(self, n_ticks: int, observers=()):
        """Run the tracking loop on these parts."""
        return run_loop(
            self.aircraft,
            self.initial,
            self.generator,
            self.navigation,
            self.law,
            self.loop,
            n_ticks,
            observers,
            self.guard,
        )


def build(scn: Scenario) -> Built:
    rngs = split_seed(scn.seed, NOISE_SOURCES)
    gen = _generator(scn)
    pose, v0_mps = _start(scn, gen)
    make_plant = resolve(aircraft_kind(scn.aircraft).build)
    plant = make_plant(scn, pose, v0_mps, rngs["jsbsim"])
    e = scn.tracker.envelope
    env = plant.envelope if e is None else Envelope(e.v_min_mps, e.v_max_mps)
    law_spec = scn.tracker.law
    entry = law_entry(law_spec.kind)
    notes = ()
    if scn.tracker.turn_rate_feedforward and not entry.turn_rate_feedforward:
        notes = (
            f"tracker.turn_rate_feedforward has no effect on the law {entry.name}: it commands "
            "bank, with its own curvature term or none (README, Law catalogue)",
        )
    design = _design(scn, plant, env, notes + _check_mission(scn, plant, env))
    ctx = LawContext(
        design,
        env,
        plant.bandwidths_hz,
        scn.tracker.turn_rate_feedforward,
        scn.mission(),  # the path ahead, in closed form
        plant.bank_limit_rad,
    )
    law = entry.build(law_spec.resolved_params(), ctx)
    aircraft, nav, faulted = with_events(
        scn, plant.aircraft, plant.initial, _navigation(scn, rngs, plant.aircraft)
    )
    return Built(
        aircraft,
        plant.initial,
        gen,
        nav,
        LoopConfig(scn.rates, scn.altitude_m),
        law,
        env,
        design,
        plant.bandwidths_hz,
        plant.bandwidth_source,
        plant.trim,
        plant.guard,
        plant.bank_limit_rad,
        scn.mission(),
        faulted,
    )


def _generator(scn: Scenario) -> ReferenceGenerator | MissionGenerator:
    """Eq. (29)'s RK4 (or Euler, Heun) generator for ``segments``; a path's poses in closed
    form (``tracker.reference.mission``)."""
    t = scn.trajectory
    if t.segments is None:
        return MissionGenerator(scn.mission(), t.fs_hz)
    psi0_rad = math.radians(t.start.psi_deg)
    return ReferenceGenerator(t.start.x_m, t.start.y_m, psi0_rad, scn.segments(), t.fs_hz, t.method)


def _start(scn: Scenario, gen) -> tuple[PoseMeasurement, float]:
    """The initial pose (the paper's tracking error to the reference start, eq. 8 inverted, or
    an absolute pose) and airspeed (the reference's V_r at t = 0 unless given)."""
    ref0 = gen.pose()
    init = scn.initial
    if init.tracking_error is not None:
        e = init.tracking_error
        pose = pose_from_error(ref0, TrackingError(e.x_e_m, e.y_e_m, e.psi_e_rad))
    else:
        p = init.pose
        pose = PoseMeasurement(p.x_m, p.y_m, math.radians(p.psi_deg))
    return pose, init.airspeed_mps or ref0.v_mps


def _design(scn: Scenario, plant: Plant, env: Envelope, notes: tuple[str, ...]) -> Design:
    """Gains (auto or given) and the feasibility of the reference, eqs. (26)-(28). A
    reference outside the envelope is a violation (reported, flown): V_c is clipped to it."""
    gains_spec = scn.tracker.gains
    bw = plant.bandwidths_hz
    demand = reference_demand(scn.segments())
    return design_gains(
        bw[0],
        bw[1],
        demand.v_r_max_mps,
        kx=None if gains_spec == "auto" else gains_spec.k_x,
        ky=None if gains_spec == "auto" else gains_spec.k_y,
        fc_hz=scn.tracker.fc_hz,
        fs_hz=scn.trajectory.fs_hz,
        fraction=scn.tracker.design_fraction,
        demand=demand,
        envelope_mps=(env.v_min_mps, env.v_max_mps),
        bank_limit_rad=plant.bank_limit_rad,
        wind_mps=math.hypot(*scn.wind.horizontal_at_mps(scn.altitude_m)),  # shear: at height
        ends=plant.bandwidth_ends,
        notes=notes,
        gust_sigma_mps=scn.turbulence.sigmas_mps(scn.altitude_m)[0],  # horizontal
    )


def _check_mission(scn: Scenario, plant: Plant, env: Envelope) -> tuple[str, ...]:
    """A path's arcs against the bank and the turn radius (returned, reported among the
    violations); an arrival time whose V_r the envelope cannot fly (refused: ScenarioError)."""
    wind = math.hypot(*scn.wind.horizontal_at_mps(scn.altitude_m))  # shear: at height
    m, speed = scn.mission(), scn.trajectory.speed
    if speed is not None and speed.arrive_at_s is not None:
        v_r = float(m.timing.v_at_s(0.0))
        why = arrival_speed_problem(v_r, speed.arrive_at_s, (env.v_min_mps, env.v_max_mps), wind)
        if why is not None:
            raise ScenarioError(why)
    gust = scn.turbulence.sigmas_mps(scn.altitude_m)[0]  # horizontal
    envelope = (env.v_min_mps, env.v_max_mps)
    return tuple(mission_violations(m, plant.bank_limit_rad, envelope, wind, gust))


def _navigation(scn: Scenario, rngs: dict, aircraft: Aircraft) -> Navigation:
    """The navigation block (``tracker.sim.nav_build``): sensors, estimator, wind estimate."""
    return navigation_block(scn, rngs, aircraft)
