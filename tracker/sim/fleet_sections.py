"""The fleet keys of a scenario: ``vehicles:`` (a list) and ``coordination:``.

Each vehicle has an ``id`` and may give its own ``aircraft``, ``profile``, ``altitude_m``,
``initial``, ``trajectory``, ``tracker`` and ``navigation``; anything it does not give comes
from the scenario's top level (a section it gives is merged key by key into the top level's:
``tracker: {gains: ...}`` keeps the top level's law). A vehicle's ``events`` are added to the
top level's, not put in their place (``tracker.sim.fleet_events``). ``tracker.sim.fleet_scenario``
turns a fleet scenario into one single-vehicle scenario per vehicle.
"""

from __future__ import annotations

from typing import Literal

from pydantic import BaseModel, Field, field_validator, model_serializer

from tracker.config import Frozen
from tracker.sim.faults import MAX_EVENTS, EventSpec
from tracker.sim.mission_spec import TrajectorySpec
from tracker.sim.nav_sections import NavigationSpec
from tracker.sim.sections import ALTITUDE_MAX_M, MAX_RATE_HZ, InitialSpec, TrackerSpec

MAX_VEHICLES = 64  # one JSBSim each, in one process: 64 x 600 s is ~1 min of CPU time
MAX_DELAY_S = 60.0  # a minute-old coordination message is a broken link


class VehicleSpec(Frozen):
    id: str = Field(min_length=1, max_length=32, pattern=r"^[A-Za-z][A-Za-z0-9_-]*$")
    aircraft: str | None = None
    profile: str | None = None
    altitude_m: float | None = Field(None, gt=0, le=ALTITUDE_MAX_M)
    initial: InitialSpec | None = None
    trajectory: TrajectorySpec | None = None
    tracker: TrackerSpec | None = None
    navigation: NavigationSpec | None = None
    # this vehicle's own timed events, flown after the top level's (tracker.sim.fleet_events)
    events: tuple[EventSpec, ...] | None = Field(None, max_length=MAX_EVENTS)

    def overrides(self) -> dict:
        """The keys this vehicle gives, as the raw mapping it was written with (a section's
        keys it did not give are not there: they come from the top level)."""
        out = {}
        for k in sorted(self.model_fields_set - {"id"}, key=list(type(self).model_fields).index):
            out[k] = _as_written(getattr(self, k))
        return out

    @model_serializer(mode="plain")
    def _as_given(self) -> dict:
        """Dumped as written, so that a resolved scenario loads back into the same fleet."""
        return {"id": self.id, **self.overrides()}


def _as_written(v):
    """A section (or a list of them, ``events``) as the raw mapping it was written with."""
    if isinstance(v, BaseModel):
        return v.model_dump(mode="json", exclude_unset=True)
    if isinstance(v, tuple) and all(isinstance(x, BaseModel) for x in v):
        return [_as_written(x) for x in v]
    return v


class CoordinationSpec(Frozen):
    """``coordination``: ``none`` flies every vehicle on t; ``virtual_time`` runs each
    vehicle's reference on its own virtual time (``tracker.coordination.virtual_time``),
    exchanged over a network with a send rate, a delay and a loss probability."""

    kind: Literal["none", "virtual_time"] = "none"
    graph: Literal["complete", "ring", "line"] | tuple[tuple[str, str], ...] = "complete"
    rate_hz: float = Field(2.0, gt=0, le=MAX_RATE_HZ)  # messages per second on every link
    delay_s: float = Field(0.2, ge=0, le=MAX_DELAY_S)
    loss: float = Field(0.0, ge=0, le=1)  # probability that one message is lost
    gain_per_s: float = Field(0.5, gt=0, le=100)  # k of the consensus
    progress_gain_per_s: float = Field(1.0, ge=0, le=100)  # k_p: the vehicle's own lag
    max_rate: float = Field(0.3, gt=0, lt=1)  # |gamma' - 1| at most
    lag_tau_s: float = Field(2.0, ge=0, le=600)  # the lag's low-pass (0: none): GPS noise
    arrival_tolerance_s: float = Field(1.0, gt=0, le=3600)  # the verdict's arrival spread

    @field_validator("graph", mode="before")
    @classmethod
    def _edges(cls, v):
        if isinstance(v, list):
            return tuple(tuple(e) if isinstance(e, list) else e for e in v)
        return v


def check_fleet(vehicles: tuple[VehicleSpec, ...], coord: CoordinationSpec, sim_hz: float):
    """What spans the fleet's keys: unique ids, a graph over them, the network's rate and
    delay on the tick clock. ValueError naming the key."""
    from tracker.coordination.graph import adjacency
    from tracker.rates import integer_ratio

    ids = [v.id for v in vehicles]
    dup = sorted({i for i in ids if ids.count(i) > 1})
    if dup:
        raise ValueError(f"vehicles: the id {dup[0]!r} is given twice (ids are unique)")
    try:
        adjacency(ids, coord.graph)
    except ValueError as exc:
        raise ValueError(f"coordination.graph: {exc}") from None
    integer_ratio(sim_hz, coord.rate_hz, "sim_hz / coordination.rate_hz")
    ticks = coord.delay_s * sim_hz
    if abs(ticks - round(ticks)) > 1e-6:
        raise ValueError(
            f"coordination.delay_s: {coord.delay_s:g} s is not a whole number of sim ticks "
            f"(1/{sim_hz:g} s)"
        )


def fill_top_level(raw):
    """A fleet scenario need not give ``initial`` or ``trajectory`` at the top level: the
    first vehicle's are used there (the top level is then that vehicle's view)."""
    if isinstance(raw, dict) and isinstance(raw.get("vehicles"), list) and raw["vehicles"]:
        first = raw["vehicles"][0]
        if isinstance(first, dict):
            missing = [k for k in ("initial", "trajectory") if k not in raw and k in first]
            if missing:
                raw = dict(raw)
                for k in missing:
                    raw[k] = first[k]
    return raw
