"""PID building block: a pure step function with its state returned, never hidden.

u = ff + kp e + I + D,  e = setpoint - measurement,
D on the measurement (no derivative kick), filtered first-order with time constant tau_d_s,
or taken from a measured rate when one is given (roll and pitch rate dampers).
Output limits and a rate limit; anti-windup by conditional integration (clamping): the
integrator only moves when the output is not limited, or when the error drives it back inside.
Bumpless start: the trim value is the feedforward, the integrator starts at zero, so the first
output equals the trim when the loop starts at its setpoint.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import NamedTuple

INF = math.inf
_new = tuple.__new__  # builds a PIDState without its Python-level __new__ (hot path)


@dataclass(frozen=True, slots=True)
class PIDGains:
    kp: float
    ki: float = 0.0
    kd: float = 0.0
    tau_d_s: float = 0.05
    out_min: float = -INF
    out_max: float = INF
    rate_max_per_s: float = INF

    def __post_init__(self) -> None:
        if self.out_min >= self.out_max:
            raise ValueError(f"PID needs out_min < out_max, got {self.out_min}, {self.out_max}")
        if self.tau_d_s <= 0 or self.rate_max_per_s <= 0:
            raise ValueError("PID tau_d_s and rate_max_per_s must be positive")


class PIDState(NamedTuple):
    """Immutable; a NamedTuple because one is made per loop per step (hot path)."""

    integral: float
    d_filtered: float
    prev_measurement: float
    prev_output: float


def pid_start(measurement: float, output: float) -> PIDState:
    """State for a bumpless start at ``output`` (normally the trim value)."""
    return PIDState(0.0, 0.0, measurement, output)


PIDStep = Callable[..., tuple[float, PIDState]]


def pid_constants(g: PIDGains, period_s: float) -> tuple[float, ...]:
    """What one step of the loop ``g`` at ``period_s`` works with: (kp, ki, kd, the derivative
    filter's gain, the largest output change per step, rate limited (1.0 or 0.0), out_min,
    out_max, period_s); the compiled inner loops (``autopilot/_apc.c``) take the same."""
    if not period_s > 0:
        raise ValueError(f"PID period must be positive, got {period_s}")
    d_gain = period_s / (g.tau_d_s + period_s)  # first-order filter of the derivative
    du = g.rate_max_per_s * period_s  # inf: no rate limit
    rate_limited = 1.0 if g.rate_max_per_s != INF else 0.0
    return (g.kp, g.ki, g.kd, d_gain, du, rate_limited, g.out_min, g.out_max, period_s)


def pid_stepper(g: PIDGains, period_s: float) -> PIDStep:
    """The step function of one loop, with its gains and period bound (hot path: constants as
    closure cells, no attribute lookups): ``step(s, setpoint, measurement, feedforward=0.0,
    error=None, measurement_rate=None) -> (u, new state)``. ``error`` overrides
    setpoint - measurement (e.g. a wrapped heading error). ``period_s`` is the time between two
    calls of ``step``: the integrator, the rate limit and the derivative filter advance by it."""
    kp, ki, kd, d_gain, du, rate_limited, out_min, out_max, period_s = pid_constants(g, period_s)

    def step(
        s: PIDState,
        setpoint: float,
        measurement: float,
        feedforward: float = 0.0,
        error: float | None = None,
        measurement_rate: float | None = None,
    ) -> tuple[float, PIDState]:
        e = setpoint - measurement if error is None else error
        if measurement_rate is not None:
            d = -kd * measurement_rate
        elif kd:
            raw = -kd * (measurement - s[2]) / period_s  # s[2]: prev_measurement
            d = s[1] + d_gain * (raw - s[1])  # s[1]: d_filtered
        else:
            d = 0.0
        integral = s[0]
        unsat = feedforward + kp * e + integral + d
        u = unsat
        if rate_limited:
            lo, hi = s[3] - du, s[3] + du  # s[3]: prev_output
            u = lo if u < lo else hi if u > hi else u
        u = out_min if u < out_min else out_max if u > out_max else u
        # clamping anti-windup: integrate unless limited AND the error pushes further out
        # (ki e is the integrator's motion: a negative gain, a reversed surface, reverses it)
        if ki and (u == unsat or (u > unsat) == (ki * e > 0)):
            integral += ki * e * period_s
        return u, _new(PIDState, (integral, d, measurement, u))

    return step


def pid_step(
    g: PIDGains,
    s: PIDState,
    setpoint: float,
    measurement: float,
    period_s: float,
    feedforward: float = 0.0,
    error: float | None = None,
    measurement_rate: float | None = None,
) -> tuple[float, PIDState]:
    """One step of the loop ``g`` at period ``period_s`` (``pid_stepper`` for repeated steps)."""
    return pid_stepper(g, period_s)(s, setpoint, measurement, feedforward, error, measurement_rate)
