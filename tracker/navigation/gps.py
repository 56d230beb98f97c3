"""GPS: error models, a fix rate on the tick clock and a latency.

Error models of the position fix, each axis its own process:
    white          nu[k] = sigma eta[k]                                   (the paper's noise)
    gauss_markov   nu[k+1] = a nu[k] + sigma sqrt(1 - a^2) eta[k],  a = exp(-T/tau)
                   (+ sigma_white eta'[k], an optional white part on top)
with eta standard normal and T the fix period. The Gauss-Markov process is specified by its
stationary standard deviation sigma and correlation time tau, not by its per-fix increment:
the discretisation is exact, so its statistics (variance sigma^2, autocorrelation
exp(-|t1 - t2| / tau)) are the same at every fix rate. Its first value is drawn from the
stationary distribution. Beard and McLain (Small Unmanned Aircraft, 2012, sec. 7.5) give a
small UAV's GPS as tau = 1100 s with a per-fix increment sigma_eta = 0.21 m at 1 Hz, i.e. a
stationary sigma of 0.21 / sqrt(1 - exp(-2/1100)) = 4.93 m (``GAUSS_MARKOV_SIGMA_M``).

The ground velocity of the same fix has white noise (Doppler velocity does not wander). A fix
taken at t describes the aircraft at t - latency: the receiver keeps the states of the last
``latency_steps`` aircraft steps (before t = 0, the initial state).
"""

from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass

import numpy as np

from tracker.messages import AircraftState
from tracker.navigation.sensors import Deviates

GAUSS_MARKOV_TAU_S = 1100.0  # Beard and McLain (2012), sec. 7.5
GAUSS_MARKOV_SIGMA_M = 0.21 / math.sqrt(1.0 - math.exp(-2.0 / GAUSS_MARKOV_TAU_S))  # 4.93 m
BLOCK = 256  # deviates drawn per block (the block size never changes a realisation)

Fix = tuple[float, float, float, float]  # x_m, y_m, v_north_mps, v_east_mps


def gauss_markov_coefficients(period_s: float, tau_s: float, sigma_m: float) -> tuple[float, float]:
    """(a, sigma_eta) of the exact discretisation at ``period_s`` of a first-order Gauss-Markov
    process with stationary standard deviation ``sigma_m`` and correlation time ``tau_s``."""
    a = math.exp(-period_s / tau_s)
    return a, sigma_m * math.sqrt(1.0 - a * a)


def gauss_markov_step(nu, a: float, sigma_eta: float, eta):
    """nu[k+1] = a nu[k] + sigma_eta eta[k] (floats or arrays)."""
    return a * nu + sigma_eta * eta


@dataclass(frozen=True)
class GpsErrors:
    """What a fix gets wrong (SI): per-axis sigma (white: of each fix; gauss_markov: the
    stationary one), the correlation time, constant biases, the velocity noise and, for
    gauss_markov, a white part on top (a receiver's fix-to-fix noise)."""

    model: str = "white"  # white | gauss_markov
    sigma_x_m: float = 0.0
    sigma_y_m: float = 0.0
    tau_s: float = GAUSS_MARKOV_TAU_S
    bias_x_m: float = 0.0
    bias_y_m: float = 0.0
    sigma_v_mps: float = 0.0
    sigma_white_m: float = 0.0  # gauss_markov: white noise added to each fix, each axis


class GpsNoise:
    """The error of successive fixes ``period_s`` apart; draws from its own generators (the
    position's and the velocity's), in the order white noise always used: x then y."""

    def __init__(
        self,
        errors: GpsErrors,
        period_s: float,
        pos_rng: np.random.Generator,
        vel_rng: np.random.Generator,
    ):
        if errors.model not in ("white", "gauss_markov"):
            raise ValueError(f"unknown GPS error model {errors.model!r}")
        self.errors = errors
        self._pos = Deviates(pos_rng, BLOCK)
        self._vel = Deviates(vel_rng, BLOCK)
        self._gm = errors.model == "gauss_markov"
        a, _ = gauss_markov_coefficients(period_s, errors.tau_s, 1.0)
        self._a, self._eta_per_sigma = a, math.sqrt(1.0 - a * a)
        self._nu: tuple[float, float] | None = None  # the Gauss-Markov state

    def position_error(self) -> tuple[float, float]:
        """(nu_x, nu_y) of the next fix, biases excluded."""
        e = self.errors
        ex, ey = self._pos.next(), self._pos.next()
        if not self._gm:
            return e.sigma_x_m * ex, e.sigma_y_m * ey
        if self._nu is None:  # the stationary distribution
            self._nu = (e.sigma_x_m * ex, e.sigma_y_m * ey)
        else:
            k = self._eta_per_sigma
            nx, ny = self._nu
            self._nu = (
                gauss_markov_step(nx, self._a, e.sigma_x_m * k, ex),
                gauss_markov_step(ny, self._a, e.sigma_y_m * k, ey),
            )
        if not e.sigma_white_m:
            return self._nu
        w = e.sigma_white_m
        return self._nu[0] + w * self._pos.next(), self._nu[1] + w * self._pos.next()

    def fix(self, truth: AircraftState) -> Fix:
        """A fix of the aircraft in state ``truth``."""
        e = self.errors
        nx, ny = self.position_error()
        return (
            truth.x_m + e.bias_x_m + nx,
            truth.y_m + e.bias_y_m + ny,
            truth.v_north_mps + e.sigma_v_mps * self._vel.next(),
            truth.v_east_mps + e.sigma_v_mps * self._vel.next(),
        )


@dataclass(frozen=True)
class GpsFaults:
    """A scenario's GPS events on the tick clock: each (start_tick, end_tick, jump) acts on
    the fixes taken at ticks start_tick <= k < end_tick: a dropout (``jump`` None) drops
    them (the noise is drawn all the same: the realisation outside the events is the one
    without them), a jump (north, east) m is added to them."""

    windows: tuple[tuple[int, int, tuple[float, float] | None], ...]
    ticks_per_step: int

    def apply(self, step: int, fix: Fix) -> Fix | None:
        """The fix taken at aircraft step ``step`` as the events leave it (None: dropped)."""
        k = step * self.ticks_per_step
        for start, end, jump in self.windows:
            if start <= k < end:
                if jump is None:
                    return None
                fix = (fix[0] + jump[0], fix[1] + jump[1], fix[2], fix[3])
        return fix


class GpsReceiver:
    """Fixes on the aircraft-step clock: the first at t = 0, then one every ``steps_per_fix``
    aircraft steps, each describing the aircraft ``latency_steps`` steps earlier."""

    def __init__(
        self,
        noise: GpsNoise,
        steps_per_fix: int,
        latency_steps: int = 0,
        faults: GpsFaults | None = None,
    ):
        if steps_per_fix < 1 or latency_steps < 0:
            raise ValueError(f"bad GPS timing: {steps_per_fix} steps per fix, {latency_steps}")
        self.noise = noise
        self.steps_per_fix = steps_per_fix
        self.latency_steps = latency_steps
        self._history: deque[AircraftState] | None = (
            deque(maxlen=latency_steps) if latency_steps else None
        )
        self._steps = 0
        self.faults = faults  # dropouts and jumps (None: none)

    def start(self, state0: AircraftState) -> Fix:
        """The fix at t = 0 (the history before it is the initial state)."""
        if self._history is not None:
            self._history.extend([state0] * self.latency_steps)
        return self.noise.fix(state0)

    def step(self, state: AircraftState) -> Fix | None:
        """After an aircraft step: the fix taken at this step, or None."""
        h = self._history
        described = state
        if h is not None:  # the state latency_steps ago, then this one into the history
            described = h[0]
            h.append(state)
        self._steps += 1
        if self._steps % self.steps_per_fix:
            return None
        fix = self.noise.fix(described)
        return fix if self.faults is None else self.faults.apply(self._steps, fix)

    def steps(self, states: list[AircraftState]) -> list[tuple[int, Fix]]:
        """``step`` of each state in turn, in one call: (index in ``states``, fix) of the
        fixes taken (the same fixes)."""
        h, k, n = self._history, self._steps, self.steps_per_fix
        described = states if h is None else [*h, *states]  # [j]: latency_steps before j
        if h is not None:
            h.extend(states)
        self._steps = k + len(states)
        first = n - 1 - k % n  # the index of the first step whose count is a multiple of n
        fix = self.noise.fix
        fixes = [(j, fix(described[j])) for j in range(first, len(states), n)]
        if self.faults is None:
            return fixes
        kept = ((j, self.faults.apply(k + j + 1, f)) for j, f in fixes)
        return [(j, f) for j, f in kept if f is not None]
