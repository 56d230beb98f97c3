"""From a scenario's ``navigation`` section to the loop's navigation block: the factories of
the estimators of ``tracker.sim.estimators``.

``none`` and ``hold`` run the GPS on the aircraft-step clock, at any fix rate, latency and
error model (``FixNav``); ``ekf`` is ``EkfNav`` with the IMU sampled at every aircraft step.
The wind a ground-referenced law reads is the low-pass of ``tracker.wind_estimate`` for an
estimator without a wind estimate of its own, the filter's own for ``ekf``, or, with
``wind_estimate: truth``, the scenario's steady wind.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

from tracker.navigation.gps import GpsErrors, GpsFaults, GpsNoise, GpsReceiver
from tracker.navigation.raw import FixNav
from tracker.navigation.sensors import WhiteSensor
from tracker.navigation.wind import KnownWind, WindEstimator
from tracker.plugins import resolve
from tracker.rates import integer_ratio
from tracker.sim.errors import ScenarioError
from tracker.sim.estimators import estimator_entry
from tracker.sim.loop import Aircraft, Navigation

if TYPE_CHECKING:  # the scenario is validated above this module; only its type is named here
    from tracker.navigation.ekf_design import EkfDesign
    from tracker.sim.scenario import Scenario


def navigation_block(scn: Scenario, rngs: dict, aircraft: Aircraft) -> Navigation:
    """The navigation block of ``scn`` for ``aircraft``, its noise from ``rngs``."""
    entry = estimator_entry(scn.navigation.estimator)
    block = resolve(entry.make)(scn, rngs, aircraft)
    w = scn.tracker.wind_estimate
    if w == "truth":
        return KnownWind(block, (scn.wind.north_mps, scn.wind.east_mps))
    if entry.estimates_wind:
        return block
    return WindEstimator(block, w.tau_s, 1.0 / scn.tracker.fc_hz)


def raw_fixes(scn: Scenario, rngs: dict, aircraft: Aircraft) -> Navigation:
    """``none``: the law runs on each new fix, with the heading and airspeed sampled then."""
    receiver, heading, airspeed = _sensors(scn, rngs, aircraft)
    return FixNav(receiver, heading, airspeed, new_only=True)


def held_fixes(scn: Scenario, rngs: dict, aircraft: Aircraft) -> Navigation:
    """``hold``: the last fix at every control sample, heading and airspeed sampled afresh."""
    receiver, heading, airspeed = _sensors(scn, rngs, aircraft)
    return FixNav(receiver, heading, airspeed, new_only=False)


def ekf_navigation(scn: Scenario, rngs: dict, aircraft: Aircraft) -> Navigation:
    """``ekf``: the filter of ``tracker.navigation.ekf_nav`` on the aircraft's IMU (its
    modules imported here: a flight without the filter does not pay for them)."""
    from tracker.navigation.ekf_nav import ekf_block
    from tracker.navigation.imu import Imu

    receiver, heading, airspeed = _sensors(scn, rngs, aircraft)
    period_s = aircraft.ticks_per_step / scn.sim_hz
    imu = Imu(scn.navigation.imu.noise(), period_s, rngs["imu"])
    design = _design(scn)
    return ekf_block(design, period_s, receiver, imu, aircraft.inertial_body, heading, airspeed)


def _timing(scn: Scenario, aircraft: Aircraft) -> tuple[int, int]:
    """(ticks per fix, latency in ticks): both whole aircraft steps."""
    g, sim_hz = scn.navigation.gps, scn.sim_hz
    n_c = scn.rates.ticks_per_control
    per_fix = n_c if g.rate_hz is None else integer_ratio(sim_hz, g.rate_hz, "GPS rate")
    latency = round(g.latency_s * sim_hz)
    step = aircraft.ticks_per_step
    if per_fix % step or latency % step:
        raise ScenarioError(
            f"navigation.gps: fixes and their latency must fall on the aircraft's steps "
            f"({sim_hz / step:g} Hz); rate {sim_hz / per_fix:g} Hz, latency {g.latency_s:g} s"
        )
    return per_fix, latency


def _sensors(
    scn: Scenario, rngs: dict, aircraft: Aircraft
) -> tuple[GpsReceiver, WhiteSensor, WhiteSensor]:
    """The GPS receiver on the aircraft-step clock, the heading and the airspeed sensors."""
    nav = scn.navigation
    g, h, a = nav.gps, nav.heading, nav.airspeed
    per_fix, latency = _timing(scn, aircraft)
    step = aircraft.ticks_per_step
    errors = GpsErrors(
        g.model,
        g.sigma_x_m,
        g.sigma_y_m,
        g.tau_s,
        g.bias_x_m,
        g.bias_y_m,
        g.sigma_v_mps,
        g.sigma_white_m,
    )
    noise = GpsNoise(errors, per_fix / scn.sim_hz, rngs["gps"], rngs["gps_velocity"])
    receiver = GpsReceiver(noise, per_fix // step, latency // step, gps_faults(scn, step))
    heading = WhiteSensor(h.sigma_rad, h.bias_rad, rngs["heading"])
    airspeed = WhiteSensor(a.sigma_mps, 0.0, rngs["airspeed"])
    return receiver, heading, airspeed


def gps_faults(scn: Scenario, ticks_per_step: int) -> GpsFaults | None:
    """The scenario's GPS events (dropouts and jumps) on the tick clock, None without any."""
    from tracker.sim.faults import schedule

    windows = tuple(
        (s.start_tick, s.end_tick, s.event.gps.jump_m)
        for s in schedule(scn.events, scn.sim_hz, scn.n_ticks)
        if s.event.gps is not None
    )
    return GpsFaults(windows, ticks_per_step) if windows else None


def _design(scn: Scenario) -> EkfDesign:
    """The filter designed from the sensors' own noise (and its two assumptions)."""
    from tracker.navigation import ekf
    from tracker.navigation.ekf_design import EkfDesign, manoeuvre_noise

    nav = scn.navigation
    g, i = nav.gps, nav.imu
    gm = g.model == "gauss_markov"
    noise = ekf.Noise(
        rate_density=i.gyro_noise_radps_per_sqrt_hz,
        bias_walk=i.gyro_bias_walk_radps_per_sqrt_s,
        wind_walk=nav.ekf.wind_walk_mps_per_sqrt_s,
        airspeed_sigma=nav.airspeed.sigma_mps,
        gm_tau_s=g.tau_s if gm else math.inf,
        gm_sigma_n_m=g.sigma_x_m if gm else 0.0,
        gm_sigma_e_m=g.sigma_y_m if gm else 0.0,
        **manoeuvre_noise(i.gyro_turn_on_bias_radps),
    )
    white = (g.sigma_white_m**2,) * 2 if gm else (g.sigma_x_m**2, g.sigma_y_m**2)
    return EkfDesign(
        noise,
        white,
        g.sigma_v_mps**2,
        nav.heading.sigma_rad**2,
        i.gyro_turn_on_bias_radps,
        nav.ekf.wind_prior_mps,
    )
