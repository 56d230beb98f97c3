"""Let the engines settle with JSBSim's state integrators frozen, until they are steady.

The trim and the linearisation evaluate the body accelerations of a candidate point with the
rigid body frozen (``JSBSimPlant.freeze``): only the engines, propellers and actuators move.
How long that takes depends on the engine: a small electric propeller settles in ~0.1 s
(time constant ~0.02 s), a piston engine and its propeller in ~10 s (~1.5 s, measured on the
c172x and J3Cub), so a fixed settle is either too short for one or wasted on the other.

``settle`` runs a minimum time (the actuators' share: airframe data), then watches every
engine's thrust over chunks of ``chunk_s``: it is steady when the last change, and the change
still to come extrapolated geometrically from the last two (r / (1 - r) times the last change,
r their ratio), are both below ``tol_mps2`` times the mass (the body acceleration it makes,
m/s^2). A steady thrust is a steady rpm (and, for a constant-speed propeller, a steady pitch:
its governor only moves while the rpm is off its setting). When the minimum is not enough
it first lets JSBSim march the engines to their own steady state (``FGPropulsion::
GetSteadyState``, a head start that lands close for piston engines and off for small
propellers), then settles on. An airframe whose engines settle within the minimum is stepped
exactly as with a fixed settle of that length.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:  # SettleSpec is part of a profile, validated without JSBSim
    from aircraft.jsbsim_plant import JSBSimPlant

NOISE_FRACTION = 1e-3  # a change below this share of the tolerance is round-off, not a trend


@dataclass(frozen=True)
class SettleSpec:
    """How long the engines may take: at least ``min_s``, at most ``max_s``, judged every
    ``chunk_s`` against ``tol_mps2`` (thrust change / mass)."""

    min_s: float = 0.6
    max_s: float = 20.0
    chunk_s: float = 0.1
    tol_mps2: float = 1e-9

    def ticks(self, dt_s: float) -> tuple[int, int, int]:
        """(minimum, chunk, maximum) in sim ticks; the minimum holds at least three chunks."""
        chunk = max(1, round(self.chunk_s / dt_s))
        lo = max(3 * chunk, round(self.min_s / dt_s))
        return lo, chunk, max(lo, round(self.max_s / dt_s))


@dataclass(frozen=True)
class Settled:
    ticks: int  # sim ticks run
    steady: bool  # the thrust met the tolerance within max_s
    change_mps2: float  # the last change of the thrust over one chunk, / mass


def _thrust_n(plant: JSBSimPlant) -> np.ndarray:
    return np.array(plant.engines.values("thrust"), dtype=float)


def settle(plant: JSBSimPlant, spec: SettleSpec, ticks: int | None = None) -> Settled:
    """Run the (frozen) plant until every engine's thrust is steady; ``ticks``: repeat the
    steps of an adaptive settle that took that many ticks (the trim's final placement, whose
    Earth-rotation shift must be known beforehand)."""
    lo, chunk, hi = spec.ticks(plant.dt_s)
    if ticks is not None:  # the same steps as the adaptive settle that took ``ticks``
        plant.run(min(ticks, lo))
        if ticks > lo:
            plant.engines.to_steady_state(plant.fdm)
            plant.run(ticks - lo)
        return Settled(ticks, True, math.nan)
    mass_kg = plant.get("mass")
    tol_n = spec.tol_mps2 * mass_kg
    plant.run(lo - 2 * chunk)
    samples = [_thrust_n(plant)]
    for _ in range(2):
        plant.run(chunk)
        samples.append(_thrust_n(plant))
    n = lo
    if _steady(samples, tol_n):
        return Settled(n, True, _change(samples) / mass_kg)
    plant.engines.to_steady_state(plant.fdm)
    samples = [_thrust_n(plant)]
    while n < hi:
        plant.run(chunk)
        n += chunk
        samples = (samples + [_thrust_n(plant)])[-3:]
        if len(samples) == 3 and _steady(samples, tol_n):
            return Settled(n, True, _change(samples) / mass_kg)
    return Settled(n, False, _change(samples) / mass_kg)


def _change(samples: list[np.ndarray]) -> float:
    return float(np.max(np.abs(samples[-1] - samples[-2]), initial=0.0))


def _steady(samples: list[np.ndarray], tol: float) -> bool:
    """The last change and the geometric extrapolation of what is still to come below tol."""
    last = _change(samples)
    before = float(np.max(np.abs(samples[-2] - samples[-3]), initial=0.0))
    if last > tol:
        return False
    if last <= NOISE_FRACTION * tol:  # at the level of round-off: nothing left to settle
        return True
    if before == 0.0:  # it moved after standing still: watch on
        return False
    r = last / before
    return r < 1.0 and last * r / (1.0 - r) <= tol
