"""Closed-loop identification experiments on JSBSim around trim: small steps and logarithmic
chirps in Vc, psic and the altitude command; the frequency response, a fitted low-order model
and the -3 dB bandwidth of each loop; step metrics too.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np

from autopilot.identify.sysid import (
    FRF,
    FittedTF,
    StepMetrics,
    bandwidth_hz,
    estimate_frf,
    fit_model,
    frf_bandwidth_hz,
    log_chirp,
    reference_gain,
    step_metrics,
)
from autopilot.kinds import make_aircraft
from autopilot.profile import AutopilotProfile, FittedModel, Identified
from tracker.messages import AutopilotCommand

SIM_HZ = 120.0  # JSBSim's tick in the experiments, as the scenarios' default sim_hz


@dataclass(frozen=True)
class LoopSpec:
    name: str  # "airspeed", "heading", "altitude"
    amplitude: float  # chirp amplitude (SI)
    step: float  # step size (SI)
    f0_hz: float
    f1_hz: float
    chirp_s: float
    step_s: float
    unit: str


LOOPS = (
    LoopSpec("airspeed", 1.0, 1.0, 0.02, 3.0, 120.0, 20.0, "m/s"),
    LoopSpec("heading", math.radians(5.0), math.radians(5.0), 0.01, 2.0, 160.0, 20.0, "rad"),
    LoopSpec("altitude", 2.0, 5.0, 0.01, 1.5, 160.0, 30.0, "m"),
)


@dataclass(frozen=True)
class LoopResult:
    spec: LoopSpec
    frf: FRF
    model: FittedTF
    bandwidth_hz: float  # -3 dB of the measured response (relative to the model's DC gain)
    fit_bandwidth_hz: float  # -3 dB of the fitted model
    step: StepMetrics
    step_t_s: np.ndarray
    step_y: np.ndarray


def _fly(
    aircraft: str, profile: AutopilotProfile, v_mps: float, h_m: float, loop: str, sig: np.ndarray
) -> np.ndarray:
    """Fly the trimmed aircraft with one command channel driven by ``sig`` (a deviation)."""
    # JSBSim at its sim tick; one ac.step per autopilot period (1 / profile.rate_hz)
    ac = make_aircraft(aircraft, profile, 1.0 / SIM_HZ)
    s = ac.trim_and_start(0.0, 0.0, h_m, v_mps, 0.0)
    out = np.empty(sig.size)
    psi_prev = s.psi_rad
    psi_cont = s.psi_rad
    for k, d in enumerate(sig):
        # out[k] is the state at t_k = k / rate_hz, when the autopilot samples it and receives
        # sig[k] (held until t_k+1): input and output on the same sample instants
        psi_cont += (s.psi_rad - psi_prev + math.pi) % (2 * math.pi) - math.pi
        psi_prev = s.psi_rad
        out[k] = {"airspeed": s.airspeed_mps, "heading": psi_cont, "altitude": s.altitude_m}[loop]
        cmd = AutopilotCommand(
            airspeed_mps=v_mps + (d if loop == "airspeed" else 0.0),
            heading_rad=d if loop == "heading" else 0.0,
            altitude_m=h_m + (d if loop == "altitude" else 0.0),
        )
        s = ac.step(cmd)
    return out


def identify_loop(
    aircraft: str,
    profile: AutopilotProfile,
    v_mps: float,
    h_m: float,
    spec: LoopSpec,
    scale: float = 1.0,
) -> LoopResult:
    """One loop's chirp and step (``scale`` < 1: both shorter, the chirp starting higher)."""
    if scale != 1.0:
        spec = replace(
            spec, chirp_s=spec.chirp_s * scale, step_s=spec.step_s * scale, f0_hz=spec.f0_hz / scale
        )
    fs = profile.rate_hz  # signals are sampled where the autopilot samples
    t = np.arange(0.0, spec.chirp_s, 1.0 / fs)
    u = log_chirp(t, spec.f0_hz, spec.f1_hz, spec.amplitude)
    y = _fly(aircraft, profile, v_mps, h_m, spec.name, u)
    frf = estimate_frf(u, y, fs)
    model = fit_model(frf, f_min_hz=spec.f0_hz, f_max_hz=spec.f1_hz)
    ref = reference_gain(frf, model.gain, spec.f0_hz, spec.f1_hz)
    b_hz = frf_bandwidth_hz(frf, ref, f_min_hz=spec.f0_hz, f_max_hz=spec.f1_hz)
    ts = np.arange(0.0, spec.step_s, 1.0 / fs)
    ys = _fly(aircraft, profile, v_mps, h_m, spec.name, np.full(ts.size, spec.step))
    y0 = {"airspeed": v_mps, "heading": 0.0, "altitude": h_m}[spec.name]
    return LoopResult(
        spec,
        frf,
        model,
        b_hz,
        bandwidth_hz(model),
        step_metrics(ts, ys, y0, spec.step),
        ts,
        ys,
    )


def identify_all(
    aircraft: str,
    profile: AutopilotProfile,
    v_mps: float = 25.0,
    h_m: float = 300.0,
    scale: float = 1.0,
) -> dict[str, LoopResult]:
    return {spec.name: identify_loop(aircraft, profile, v_mps, h_m, spec, scale) for spec in LOOPS}


def to_identified(results: dict[str, LoopResult], v_mps: float, h_m: float) -> Identified:
    def fitted(r: LoopResult) -> FittedModel:
        num, den = r.model.num_den()
        return FittedModel(num=tuple(num), den=tuple(den), delay_s=r.model.delay_s)

    def bw(name: str) -> float | None:
        """The measured -3 dB, else the fitted model's (a response that stays above -3 dB
        within the chirp's band), else None."""
        r = results[name]
        fit = r.fit_bandwidth_hz if r.spec.f0_hz <= r.fit_bandwidth_hz <= r.spec.f1_hz else 0.0
        return _finite(r.bandwidth_hz) or _finite(fit)

    b_v, b_psi = bw("airspeed"), bw("heading")
    if b_v is None or b_psi is None:
        raise ValueError(
            f"the {'airspeed' if b_v is None else 'heading'} loop's bandwidth could not be "
            f"identified at {v_mps:g} m/s (no -3 dB crossing, measured or fitted)"
        )
    return Identified(
        airspeed_mps=v_mps,
        altitude_m=h_m,
        airspeed_bw_hz=round(b_v, 4),
        heading_bw_hz=round(b_psi, 4),
        altitude_bw_hz=None if bw("altitude") is None else round(bw("altitude"), 4),
        airspeed_model=fitted(results["airspeed"]),
        heading_model=fitted(results["heading"]),
        altitude_model=fitted(results["altitude"]),
    )


def _finite(x: float) -> float | None:
    return x if math.isfinite(x) and x > 0 else None
