"""The ``montecarlo:`` section of a scenario: distributions and what each disperses.

Validated with the scenario (frozen, unknown keys are errors, every number finite: a
``mean: .nan`` is refused at load, not met by every run); the batch draws from it
(``tracker.batch.montecarlo``). ``uavtrack-sim run`` ignores it.
"""

from __future__ import annotations

from typing import Annotated, Literal

import numpy as np
from pydantic import Field, model_validator

from tracker.config import Frozen
from tracker.sim.registry import law_entry

MAX_RUNS = 100_000  # runs of one batch: its plan holds every run's parameters in memory


class Fixed(Frozen):
    dist: Literal["fixed"]
    value: float

    def draw(self, rng: np.random.Generator) -> float:
        return self.value


class Normal(Frozen):
    dist: Literal["normal"]
    mean: float = 0.0
    std: float = Field(ge=0, le=1e6)

    def draw(self, rng: np.random.Generator) -> float:
        return float(self.mean + self.std * rng.standard_normal())


class Uniform(Frozen):
    dist: Literal["uniform"]
    low: float
    high: float

    @model_validator(mode="after")
    def _order(self) -> Uniform:
        if self.high < self.low:
            raise ValueError("uniform needs low <= high")
        return self

    def draw(self, rng: np.random.Generator) -> float:
        return float(rng.uniform(self.low, self.high))


class Choice(Frozen):
    dist: Literal["choice"]
    values: tuple[float, ...] = Field(min_length=1)

    def draw(self, rng: np.random.Generator) -> float:
        return float(self.values[int(rng.integers(len(self.values)))])


class Grid(Frozen):
    """A sweep: run i flies one cell of the product of every grid of the section (the grids
    in the order of ``tracker.batch.montecarlo.GRID_ORDER``, the first varying slowest), cell
    i mod (number of cells). Nothing is drawn."""

    dist: Literal["grid"]
    values: tuple[float, ...] = Field(min_length=1)

    def draw(self, rng: np.random.Generator) -> float:
        raise TypeError("a grid is not drawn: its value follows from the run index")


Dist = Annotated[Fixed | Normal | Uniform | Choice | Grid, Field(discriminator="dist")]


class LawDisp(Frozen):
    """The tracking law by registry name, drawn (``choice``) or swept (``grid``)."""

    dist: Literal["choice", "grid"]
    values: tuple[str, ...] = Field(min_length=1)

    @model_validator(mode="after")
    def _known(self) -> LawDisp:
        for name in self.values:
            law_entry(name)  # ValueError naming the known laws
        return self


class InitialErrorDisp(Frozen):
    x_e_m: Dist | None = None
    y_e_m: Dist | None = None
    psi_e_rad: Dist | None = None


class WindDisp(Frozen):
    """Steady wind of a dispersed speed, FROM a dispersed direction (deg clockwise from north)."""

    speed_mps: Dist
    from_deg: Dist = Fixed(dist="fixed", value=270.0)


class GainSweep(Frozen):
    """A grid of tracker gains; run i flies combination i mod (len(k_x) * len(k_y))."""

    k_x: tuple[Annotated[float, Field(gt=0, le=100)], ...] = Field(min_length=1)  # GainsSpec's
    k_y: tuple[Annotated[float, Field(gt=0, le=10)], ...] = Field(min_length=1)


class MonteCarloSpec(Frozen):
    runs: int = Field(100, ge=1, le=MAX_RUNS)
    initial_error: InitialErrorDisp = InitialErrorDisp()
    wind: WindDisp | None = None
    turbulence_severity: Dist | None = None
    mass_scale: Dist | None = None  # JSBSim airframes
    inertia_scale: Dist | None = None  # JSBSim airframes
    pid_gain_scale: Dist | None = None  # JSBSim autopilot: every kp, ki, kd
    inner_bw_scale: Dist | None = None  # kinematic aircraft: both inner-loop bandwidths
    gains: GainSweep | None = None
    law: LawDisp | None = None
