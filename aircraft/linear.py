"""Linear model of the airframe at a trim point, and its classic modes.

``jsbsim.FGLinearization`` re-settles the propulsion with JSBSim's own steady-state search
(``FGStateSpace::run``, up to 1000 passes of ``GetSteadyState`` per perturbation), the same
routine that makes ``do_trim`` fail on small propellers; on this airframe it ran for more than
ten minutes without returning (measured). We therefore linearise with the same frozen-integrator
evaluation the trim uses: perturb one body state (or control) through the initial conditions,
let the propeller and actuators settle, and read the body accelerations (central differences).
The propeller speed is thus quasi-static (its time constant, ~0.02 s, is far faster than every
rigid-body mode) and the actuator lags are not states.

States  x = (u, w, q, theta | v, p, r, phi)  [m/s, m/s, rad/s, rad | m/s, rad/s, rad/s, rad]
Inputs  u = (throttle, elevator, aileron, rudder)  [normalised commands]
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np

from aircraft.jsbsim_plant import JSBSimPlant
from aircraft.settle import SettleSpec, settle
from aircraft.trim import TrimResult, preload_s
from aircraft.trim_spec import DEFAULT_SETTINGS, TrimSettings

STATES = ("u", "w", "q", "theta", "v", "p", "r", "phi")
INPUTS = ("throttle", "elevator", "aileron", "rudder")
STEPS = {
    "u": 0.05,
    "w": 0.05,
    "q": 0.002,
    "theta": 0.002,
    "v": 0.05,
    "p": 0.002,
    "r": 0.002,
    "phi": 0.002,
    "throttle": 0.005,
    "elevator": 0.005,
    "aileron": 0.005,
    "rudder": 0.005,
}
LINEAR_SETTLE_MIN_S = 1.5  # each perturbation settles at least this long, integrators frozen
LONGITUDINAL = (0, 1, 2, 3)
DEFAULT_SCALE_MPS = 25.0  # a model without its airspeed: velocities scaled as at 25 m/s
LATERAL = (4, 5, 6, 7)


@dataclass(frozen=True)
class LinearModel:
    A: np.ndarray
    B: np.ndarray
    states: tuple[str, ...] = STATES
    inputs: tuple[str, ...] = INPUTS
    airspeed_mps: float | None = None  # the trim's: scales u and w to u/V and alpha


@dataclass(frozen=True)
class Mode:
    name: str
    eigenvalue: complex
    wn_radps: float
    zeta: float
    time_constant_s: float | None  # real modes: -1/lambda
    # longitudinal modes: the share of speed and pitch attitude (u/V, theta) in the
    # eigenvector against angle of attack and pitch rate (w/V, q): phugoid > 0.5 > short period
    speed_pitch_share: float | None = None

    @property
    def stable(self) -> bool:
        return self.eigenvalue.real < 0


def _derivative(
    plant: JSBSimPlant, trim: TrimResult, x: np.ndarray, u: np.ndarray, how: _How
) -> np.ndarray:
    """dx/dt of the rigid body at state x, input u, with frozen integrators: the engines and
    actuators settled as the trim settles them (at least 1.5 s here)."""
    uu, w, q, theta, v, p, r, phi = x
    plant.freeze(False)
    plant.initialise_body(
        0.0, 0.0, trim.altitude_m, (uu, v, w), (phi, theta, trim.psi_rad), (p, q, r)
    )
    plant.freeze(True)
    if how.preload_ticks:  # surfaces with free play reached from below, as in the trim
        plant.command(u[0], -1.0, -1.0, -1.0)
        plant.run(how.preload_ticks)
    plant.command(*u)
    settle(plant, how.settle)
    udot, vdot, wdot, pdot, qdot, rdot = plant.body_accelerations()
    phidot = p + (q * math.sin(phi) + r * math.cos(phi)) * math.tan(theta)
    thetadot = q * math.cos(phi) - r * math.sin(phi)
    return np.array([udot, wdot, qdot, thetadot, vdot, pdot, rdot, phidot])


@dataclass(frozen=True)
class _How:
    settle: SettleSpec
    preload_ticks: int


def linearize(
    plant: JSBSimPlant, trim: TrimResult, settings: TrimSettings = DEFAULT_SETTINGS
) -> LinearModel:
    """A, B by central differences about a straight-and-level trim (``settings``: the
    airframe's trim data, for its engines' settle and its surfaces' preload)."""
    how = _How(
        replace(settings.settle, min_s=max(LINEAR_SETTLE_MIN_S, settings.settle.min_s)),
        round(preload_s(plant, settings) / plant.dt_s),
    )
    ca, sa = math.cos(trim.alpha_rad), math.sin(trim.alpha_rad)
    cb, sb = math.cos(trim.beta_rad), math.sin(trim.beta_rad)
    v_mps = trim.airspeed_mps
    x0 = np.array(
        [v_mps * ca * cb, v_mps * sa * cb, 0.0, trim.theta_rad, v_mps * sb, 0.0, 0.0, trim.phi_rad]
    )
    u0 = np.array([trim.throttle, trim.elevator, trim.aileron, trim.rudder])
    a = np.zeros((8, 8))
    b = np.zeros((8, 4))
    for j, name in enumerate(STATES):
        h = STEPS[name]
        dx = np.eye(8)[j] * h
        a[:, j] = (
            _derivative(plant, trim, x0 + dx, u0, how) - _derivative(plant, trim, x0 - dx, u0, how)
        ) / (2 * h)
    for j, name in enumerate(INPUTS):
        h = STEPS[name]
        du = np.eye(4)[j] * h
        b[:, j] = (
            _derivative(plant, trim, x0, u0 + du, how) - _derivative(plant, trim, x0, u0 - du, how)
        ) / (2 * h)
    plant.freeze(False)
    # leave the plant back at the trim point
    euler = (trim.phi_rad, trim.theta_rad, trim.psi_rad)
    plant.initialise_body(0.0, 0.0, trim.altitude_m, tuple(x0[[0, 4, 1]]), euler, (0, 0, 0))
    plant.command(*u0)
    return LinearModel(A=a, B=b, airspeed_mps=v_mps)


def classify_modes(model: LinearModel) -> list[Mode]:
    """Name the eigenvalues: short period, phugoid, roll subsidence, Dutch roll, spiral.

    Each eigenvalue is assigned to the longitudinal or lateral block by where its eigenvector
    lives (the blocks barely couple in straight flight). A longitudinal mode is named by what
    moves in it, not by its frequency: the phugoid trades speed and pitch attitude (u/V and
    theta) at a nearly constant angle of attack, the short period is angle of attack and pitch
    rate (w/V and q) at a nearly constant speed (Etkin; Beard & McLain 5.5). An overdamped
    short period (two real roots, as on a light aircraft at high speed) is still the short
    period, and the phugoid beside it still the phugoid, whichever is faster. Lateral: the
    complex pair is the Dutch roll, the fastest real root the roll subsidence, the rest spiral.
    """
    lam, vec = np.linalg.eig(model.A)
    v_mps = model.airspeed_mps or DEFAULT_SCALE_MPS
    scale = np.array([1 / v_mps, 1 / v_mps, 1, 1, 1 / v_mps, 1, 1, 1])  # u/V, alpha, q (1 s)
    lon, lat = [], []
    for i, ev in enumerate(lam):
        if ev.imag < -1e-9:
            continue  # keep one of each pair
        mag = np.abs(vec[:, i]) * scale
        if mag[list(LONGITUDINAL)].sum() > mag[list(LATERAL)].sum():
            u, alpha, q, theta = mag[list(LONGITUDINAL)]
            lon.append((ev, (u + theta) / (u + theta + alpha + q)))
        else:
            lat.append(ev)
    out = [_lon_mode(ev, share) for ev, share in lon]
    out.sort(key=lambda m: (m.name.startswith("phugoid"), -m.wn_radps))  # short period first
    lat_c = [e for e in lat if abs(e.imag) > 1e-9]
    lat_r = sorted((e for e in lat if abs(e.imag) <= 1e-9), key=lambda e: e.real)
    out += [_mode("Dutch roll", e) for e in lat_c]
    if lat_r:
        out.append(_mode("roll subsidence", lat_r[0]))
        out += [_mode("spiral", e) for e in lat_r[1:]]
    return out


def _lon_mode(ev: complex, share: float) -> Mode:
    """A longitudinal mode named by its speed/pitch-attitude share of the eigenvector."""
    name = "phugoid" if share > 0.5 else "short period"
    if abs(ev.imag) <= 1e-9:
        name += " (real)"  # an overdamped pair: two real roots
    return _mode(name, ev, share)


def _mode(name: str, ev: complex, share: float | None = None) -> Mode:
    wn = abs(ev)
    real = abs(ev.imag) < 1e-9
    return Mode(
        name,
        complex(ev),
        wn,
        -ev.real / wn if wn else 0.0,
        -1 / ev.real if real and ev.real else None,
        share,
    )
