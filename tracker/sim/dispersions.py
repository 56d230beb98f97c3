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


class Bernoulli(Frozen):
    """1 with probability p, else 0 (an event that happens or not: its ``happens``)."""

    dist: Literal["bernoulli"]
    p: float = Field(ge=0, le=1, description="the probability of 1")

    def draw(self, rng: np.random.Generator) -> float:
        return 1.0 if rng.random() < self.p else 0.0


class Grid(Frozen):
    """A sweep: run i flies one cell of the product of every grid of the section (the grids
    in the order of ``tracker.batch.montecarlo.GRID_ORDER``, the first varying slowest), cell
    i mod (number of cells). Nothing is drawn."""

    dist: Literal["grid"]
    values: tuple[float, ...] = Field(min_length=1)

    def draw(self, rng: np.random.Generator) -> float:
        raise TypeError("a grid is not drawn: its value follows from the run index")


Dist = Annotated[Fixed | Normal | Uniform | Choice | Bernoulli | Grid, Field(discriminator="dist")]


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


class EventValueDisp(Frozen):
    """One number of an event drawn: its dotted key inside the event, and its distribution."""

    key: str = Field(
        min_length=1,
        max_length=100,
        description="the number's key inside the event (actuator.value_deg, gps.jump_m.0, ...)",
    )
    draw: Dist = Field(description="its distribution")

    @model_validator(mode="after")
    def _key(self) -> EventValueDisp:
        parts = self.key.split(".")
        if not all(p.isidentifier() or p.isdigit() for p in parts):
            raise ValueError(f"key: {self.key!r} is not a dotted key inside the event")
        if parts[0] in ("at_s", "happens"):
            raise ValueError(f"key: {self.key} is drawn by its own key, not under values")
        if isinstance(self.draw, Grid):
            raise ValueError("draw: an event's number is drawn, not swept (no grid)")
        return self


class EventDisp(Frozen):
    """The draws of one of the scenario's timed events (``events.<event>``): its start, whether
    it happens (a ``bernoulli``), and any of its numbers by their key inside the event."""

    event: int = Field(ge=0, description="the event's index in the scenario's events list")
    at_s: Dist | None = Field(None, description="the event's start, s")
    happens: Dist | None = Field(None, description="1: it happens, 0: not (a bernoulli)")
    values: tuple[EventValueDisp, ...] = Field(
        (), max_length=20, description="numbers of the event drawn, each by its key"
    )

    @model_validator(mode="after")
    def _no_grid(self) -> EventDisp:
        if isinstance(self.at_s, Grid) or isinstance(self.happens, Grid):
            raise ValueError("an event's at_s and happens are drawn, not swept (no grid)")
        return self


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
    events: tuple[EventDisp, ...] = Field((), max_length=100)  # the timed events' draws
