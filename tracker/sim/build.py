"""From a validated scenario to the loop's parts: aircraft, generator, sensor, law.

The aircraft comes from ``tracker.sim.plants`` (the ``aircraft`` key), the law from
``tracker.sim.registry`` (``tracker.law``), its gains from the design of eqs. (26)-(28).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from tracker.laws.base import Envelope, TrackingLaw
from tracker.laws.design import Design, design_gains
from tracker.laws.error import pose_from_error
from tracker.laws.feasibility import reference_demand
from tracker.laws.path import sample_path
from tracker.messages import AircraftState, PoseMeasurement, TrackingError
from tracker.navigation.sensors import split_seed
from tracker.reference.generator import ReferenceGenerator
from tracker.sim.loop import Aircraft, Guard, LoopConfig, Navigation
from tracker.sim.nav_build import navigation_block
from tracker.sim.plants import Plant, plant_factory
from tracker.sim.registry import LawContext, law_entry
from tracker.sim.scenario import Scenario

NOISE_SOURCES = ("gps", "heading", "jsbsim", "gps_velocity", "airspeed", "imu")  # append only


@dataclass
class Built:
    aircraft: Aircraft
    initial: AircraftState
    generator: ReferenceGenerator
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

    def fly(self, n_ticks: int, observers=()):
        """Run the tracking loop on these parts."""
        from tracker.sim.loop import run_loop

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
    plant = plant_factory(scn)(scn, pose, v0_mps, rngs["jsbsim"])
    e = scn.tracker.envelope
    env = plant.envelope if e is None else Envelope(e.v_min_mps, e.v_max_mps)
    design = _design(scn, gen, plant, env)
    law_spec = scn.tracker.law
    ctx = LawContext(
        design,
        env,
        plant.bandwidths_hz,
        scn.tracker.turn_rate_feedforward,
        sample_path(_generator(scn), scn.duration_s),  # a fresh generator: the path ahead
        plant.bank_limit_rad,
    )
    entry = law_entry(law_spec.kind)
    law = entry.make(law_spec.resolved_params(), ctx)
    if scn.tracker.turn_rate_feedforward and not entry.turn_rate_feedforward:
        design.violations.append(
            f"tracker.turn_rate_feedforward has no effect on the law {entry.name}: it commands "
            "bank, with its own curvature term or none (README, Law catalogue)"
        )
    return Built(
        plant.aircraft,
        plant.initial,
        gen,
        _navigation(scn, rngs, plant.aircraft),
        LoopConfig(scn.rates, scn.altitude_m),
        law,
        env,
        design,
        plant.bandwidths_hz,
        plant.bandwidth_source,
        plant.trim,
        plant.guard,
        plant.bank_limit_rad,
    )


def _generator(scn: Scenario) -> ReferenceGenerator:
    t = scn.trajectory
    psi0_rad = math.radians(t.start.psi_deg)
    return ReferenceGenerator(t.start.x_m, t.start.y_m, psi0_rad, scn.segments(), t.fs_hz, t.method)


def _start(scn: Scenario, gen: ReferenceGenerator) -> tuple[PoseMeasurement, float]:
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


def _design(scn: Scenario, gen: ReferenceGenerator, plant: Plant, env: Envelope) -> Design:
    """Gains (auto or given) and the feasibility of the reference, eqs. (26)-(28). A
    reference outside the envelope is a violation (reported, flown): V_c is clipped to it."""
    gains_spec = scn.tracker.gains
    bw = plant.bandwidths_hz
    return design_gains(
        bw[0],
        bw[1],
        gen.u.v_r_range_mps[1],
        kx=None if gains_spec == "auto" else gains_spec.k_x,
        ky=None if gains_spec == "auto" else gains_spec.k_y,
        fc_hz=scn.tracker.fc_hz,
        fs_hz=scn.trajectory.fs_hz,
        fraction=scn.tracker.design_fraction,
        demand=reference_demand(gen.u.segments),
        envelope_mps=(env.v_min_mps, env.v_max_mps),
        bank_limit_rad=plant.bank_limit_rad,
        wind_mps=math.hypot(*scn.wind.horizontal_at_mps(scn.altitude_m)),  # shear: at height
        ends=plant.bandwidth_ends,
        gust_sigma_mps=scn.turbulence.sigmas_mps(scn.altitude_m)[0],  # horizontal
    )


def _navigation(scn: Scenario, rngs: dict, aircraft: Aircraft) -> Navigation:
    """The navigation block (``tracker.sim.nav_build``): sensors, estimator, wind estimate."""
    return navigation_block(scn, rngs, aircraft)
