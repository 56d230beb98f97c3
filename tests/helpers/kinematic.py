"""Build a kinematic closed loop directly (no scenario file) for physics tests."""

from __future__ import annotations

import numpy as np

from aircraft.kinematic import KinematicAircraft, inner_loop_tf
from tests.helpers.pose_sensor import NoiseSpec, PoseSensor
from tracker.laws.base import Envelope
from tracker.laws.error import pose_from_error
from tracker.laws.low2010 import Gains, Low2010
from tracker.laws.low2010_wind import Low2010Wind
from tracker.messages import TrackingError
from tracker.navigation.sensors import split_seed
from tracker.navigation.wind import KnownWind
from tracker.rates import Rates
from tracker.reference.generator import ReferenceGenerator, Segment
from tracker.sim.loop import LoopConfig, run_loop
from tracker.sim.metrics import Recorder


def run_kinematic(
    *,
    kx: float,
    ky: float,
    bv_hz: float,
    bpsi_hz: float,
    err0=(20.0, 20.0, 0.1),
    v_r_mps: float = 25.0,
    omega_r_radps: float = 0.05,
    duration_s: float = 100.0,
    order: int = 1,
    zeta: float = 0.7,
    envelope=(1.0, 1000.0),
    noise: NoiseSpec | None = None,
    rates: Rates | None = None,
    seed: int = 0,
    wind_ne_mps: tuple[float, float] = (0.0, 0.0),
    ground_law: bool = False,
) -> dict[str, np.ndarray]:
    """The loop of eqs. (1)-(4) in a steady wind; ``ground_law`` flies ``low2010_wind`` with the
    true wind known and the ground velocity measured (no noise unless ``noise`` says so),
    otherwise the paper's law."""
    rates = rates or Rates(sim_hz=100.0, fc_hz=10.0, fs_hz=10.0)
    segs = [Segment(duration_s=duration_s, v_r_mps=v_r_mps, omega_r_radps=omega_r_radps)]
    gen = ReferenceGenerator(0.0, 0.0, 0.0, segs, rates.fs_hz, "rk4")
    ref0 = gen.pose()
    pose0 = pose_from_error(ref0, TrackingError(*err0))
    ac = KinematicAircraft(
        inner_loop_tf(bv_hz, order, zeta),
        inner_loop_tf(bpsi_hz, order, zeta),
        rates.dt_s,
        wind_ne_mps,
    )
    psi0_rad, v0_mps = pose0.psi_rad, v_r_mps
    if ground_law:  # err0 is in the ground frame: fly V_r along the course psi_r - psi_e0
        v_a = (
            v_r_mps * np.cos(psi0_rad) - wind_ne_mps[0],
            v_r_mps * np.sin(psi0_rad) - wind_ne_mps[1],
        )
        psi0_rad, v0_mps = float(np.arctan2(v_a[1], v_a[0])), float(np.hypot(*v_a))
    s0 = ac.reset(pose0.x_m, pose0.y_m, psi0_rad, v0_mps, 300.0)
    cfg = LoopConfig(rates=rates, altitude_cmd_m=300.0)
    sensor, law = _sensor_and_law(kx, ky, envelope, noise, seed, wind_ne_mps, ground_law)
    rec = Recorder()
    run_loop(ac, s0, gen, sensor, law, cfg, round(duration_s * rates.sim_hz), [rec])
    return rec.arrays()


def _sensor_and_law(kx, ky, envelope, noise, seed, wind_ne_mps, ground_law):
    """The paper's sensor and law, or the ground law with the ground velocity measured and
    the true wind known."""
    if not ground_law:
        rngs = split_seed(seed, ("gps", "heading"))
        sensor = PoseSensor(noise or NoiseSpec(), rngs["gps"], rngs["heading"])
        return sensor, Low2010(Gains(kx, ky), Envelope(*envelope))
    rngs = split_seed(seed, ("gps", "heading", "gps_velocity", "airspeed"))
    inner = PoseSensor(
        noise or NoiseSpec(),
        rngs["gps"],
        rngs["heading"],
        1,
        rngs["gps_velocity"],
        rngs["airspeed"],
    )
    return KnownWind(inner, wind_ne_mps), Low2010Wind(Gains(kx, ky), Envelope(*envelope))
