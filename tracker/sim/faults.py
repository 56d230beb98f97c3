"""Timed fault events of a scenario (its ``events:`` list): the spec and the tick schedule.

Each event starts at ``at_s`` and, where it ends, lasts ``duration_s``; both are placed on
the integer tick clock: the start tick is round(at_s * sim_hz), the end tick round((at_s +
duration_s) * sim_hz). An event without ``duration_s`` lasts to the end of the flight. One
kind per event:

- ``actuator``: a control surface (or the throttle) between the autopilot's command and the
  flight model: ``stuck`` (at ``value_deg``, or at the position it held at the start),
  ``offset`` (``value_deg`` added), ``loss_of_effectiveness`` (``value``: the fraction of the
  command kept), ``float`` (the surface follows no command and trails at 0). The throttle's
  values are normalised (``value``), not degrees.
- ``engine``: ``thrust_fraction`` (the propeller's thrust coefficient scaled), ``off``.
- ``gps``: ``dropout`` (no fix), ``jump_m`` (a step in the fixes, north and east).
- ``airspeed``: ``stuck`` (the sensed airspeed frozen at its value at the start).
- ``gust``: a 1 - cos discrete gust (MIL-F-8785C, ``tracker.sim.atmosphere``).
- ``wind``: a step change of the steady wind to (``north_mps``, ``east_mps``).
- ``link``: a fleet's vehicles whose messages are lost (``link_lost`` says which, per tick).

Pure: nothing here touches a plant. The loop's side is ``tracker.sim.fault_apply``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Literal

from pydantic import Field, model_validator

from tracker.config import Frozen

SURFACES = ("aileron", "elevator", "rudder", "throttle")
MAX_TIME_S = 36_000.0  # MAX_DURATION_S of tracker.sim.sections: no event outlasts a flight
MAX_EVENTS = 1000  # events of one scenario: each is checked per aircraft step while active
KINDS = ("actuator", "engine", "gps", "airspeed", "gust", "wind", "link")
# what each kind needs of the aircraft kind (``tracker.sim.kinds``: the ``faults`` it offers)
NEEDS = {
    "actuator": "control surfaces between an autopilot and a flight model (JSBSim)",
    "engine": "an engine model (JSBSim)",
    "gps": "a GPS receiver",
    "airspeed": "an airspeed sensor",
    "gust": "a discrete-gust model (JSBSim's 1 - cos gust)",
    "wind": "a steady wind",
    "link": "a fleet's network (vehicles exchanging messages)",
}


class ActuatorFault(Frozen):
    """A control surface's fault (or the throttle's) in the JSBSim adapter."""

    surface: Literal["aileron", "elevator", "rudder", "throttle"] = Field(
        description="the control the fault acts on: aileron, elevator, rudder or throttle"
    )
    mode: Literal["stuck", "offset", "loss_of_effectiveness", "float"] = Field(
        description="stuck: held at a position; offset: a bias added to the command; "
        "loss_of_effectiveness: a fraction of the command kept; float: no command, trails at 0"
    )
    value_deg: float | None = Field(
        None,
        ge=-90.0,
        le=90.0,
        description="stuck: the surface's position, deg (absent: the one it held at at_s); "
        "offset: deg added to the command (surfaces only)",
    )
    value: float | None = Field(
        None,
        ge=-1.0,
        le=1.0,
        description="loss_of_effectiveness: the fraction of the command kept (0-1); for the "
        "throttle, stuck's position or offset's bias, normalised",
    )

    @model_validator(mode="after")
    def _values(self) -> ActuatorFault:
        throttle = self.surface == "throttle"
        if self.mode == "loss_of_effectiveness":
            if self.value is None or not 0.0 <= self.value <= 1.0 or self.value_deg is not None:
                raise ValueError("loss_of_effectiveness takes value: the fraction kept, 0 to 1")
        elif self.mode == "float":
            if self.value is not None or self.value_deg is not None:
                raise ValueError("float takes no value (the surface trails at 0)")
        elif throttle and self.value_deg is not None:
            raise ValueError("the throttle has no degrees: give value (normalised)")
        elif not throttle and self.value is not None:
            raise ValueError(f"{self.mode} of a surface is in degrees: give value_deg")
        elif self.mode == "offset" and self.value is None and self.value_deg is None:
            raise ValueError("offset needs value_deg (surfaces) or value (throttle)")
        return self


class EngineFault(Frozen):
    thrust_fraction: float | None = Field(
        None, ge=0.0, le=1.0, description="the fraction of the propeller's thrust kept (0-1)"
    )
    off: bool = Field(False, description="true: the engine stops (the aircraft glides)")

    @model_validator(mode="before")
    @classmethod
    def _yaml_off(cls, data):
        """YAML 1.1 (PyYAML) reads the key ``off`` as the boolean false: it is ``off`` here."""
        if isinstance(data, dict) and False in data and "off" not in data:
            data = {("off" if k is False else k): v for k, v in data.items()}
        return data

    @model_validator(mode="after")
    def _one(self) -> EngineFault:
        if (self.thrust_fraction is None) == (not self.off):
            raise ValueError("an engine event is thrust_fraction or off: true, one of them")
        return self


class GpsFault(Frozen):
    dropout: bool = Field(False, description="true: no fix while the event lasts")
    jump_m: tuple[float, float] | None = Field(
        None, description="a step added to every fix, [north, east] m (multipath)"
    )

    @model_validator(mode="after")
    def _one(self) -> GpsFault:
        if self.dropout == (self.jump_m is not None):
            raise ValueError("a gps event is dropout: true or jump_m: [north, east], one of them")
        if self.jump_m is not None and not all(math.isfinite(v) for v in self.jump_m):
            raise ValueError("jump_m: finite metres")
        return self


class AirspeedFault(Frozen):
    stuck: Literal[True] = Field(
        description="true: the sensed airspeed frozen at its value at at_s (pitot icing)"
    )


class GustFault(Frozen):
    """MIL-F-8785C's 1 - cos gust, started at the event's at_s."""

    rise_s: float = Field(2.0, gt=0, le=600, description="the gust's rise time, s")
    hold_s: float = Field(2.0, ge=0, le=3600, description="the time held at its peak, s")
    decay_s: float = Field(2.0, gt=0, le=600, description="the gust's decay time, s")
    north_mps: float = Field(0.0, ge=-100, le=100, description="peak velocity north, m/s")
    east_mps: float = Field(0.0, ge=-100, le=100, description="peak velocity east, m/s")
    down_mps: float = Field(0.0, ge=-100, le=100, description="peak velocity down, m/s")

    @model_validator(mode="after")
    def _some(self) -> GustFault:
        if not (self.north_mps or self.east_mps or self.down_mps):
            raise ValueError("a gust needs a velocity (north_mps, east_mps or down_mps)")
        return self


class WindFault(Frozen):
    north_mps: float = Field(0.0, ge=-100, le=100, description="the new wind toward north, m/s")
    east_mps: float = Field(0.0, ge=-100, le=100, description="the new wind toward east, m/s")


class LinkFault(Frozen):
    down: tuple[str, ...] = Field(
        min_length=1, description="the vehicles whose messages are lost while it lasts"
    )


class EventSpec(Frozen):
    """One timed event: when it starts, how long it lasts, and exactly one kind."""

    at_s: float = Field(ge=0, le=MAX_TIME_S, description="when the event starts, s of sim time")
    duration_s: float | None = Field(
        None,
        gt=0,
        le=MAX_TIME_S,
        description="how long it lasts, s (absent: to the end of the flight)",
    )
    happens: bool = Field(
        True, description="false: the event is skipped (a Monte-Carlo bernoulli draw)"
    )
    actuator: ActuatorFault | None = Field(None, description="a control surface's fault")
    engine: EngineFault | None = Field(None, description="a loss of thrust or an engine off")
    gps: GpsFault | None = Field(None, description="a GPS dropout or jump")
    airspeed: AirspeedFault | None = Field(None, description="a stuck airspeed sensor")
    gust: GustFault | None = Field(None, description="a discrete 1 - cos gust")
    wind: WindFault | None = Field(None, description="a step change of the steady wind")
    link: LinkFault | None = Field(None, description="a fleet's lost messages")

    @model_validator(mode="after")
    def _one_kind(self) -> EventSpec:
        given = [k for k in KINDS if getattr(self, k) is not None]  # the kinds' fields
        if len(given) != 1:
            raise ValueError(
                f"an event has exactly one kind of {', '.join(KINDS)} (given: "
                f"{', '.join(given) or 'none'})"
            )
        if self.gust is not None and self.duration_s is not None:
            raise ValueError("a gust's length is its rise_s + hold_s + decay_s: no duration_s")
        if self.gps is not None and self.gps.dropout and self.duration_s is None:
            raise ValueError("a gps dropout needs duration_s")
        if self.link is not None and self.duration_s is None:
            raise ValueError("a link event needs duration_s")
        return self

    @property
    def kind(self) -> str:
        return next(k for k in KINDS if getattr(self, k) is not None)

    @property
    def body(self) -> Frozen:
        return getattr(self, self.kind)

    def describe(self) -> str:
        """One line: the kind and its settings (the /events text)."""
        fields = self.body.model_dump(exclude_defaults=True, mode="json")
        args = ", ".join(f"{k} {v}" for k, v in fields.items())
        return f"{self.kind} ({args})" if args else self.kind


@dataclass(frozen=True)
class Scheduled:
    """An event on the tick clock: it acts on ticks start_tick <= k < end_tick."""

    index: int  # its place in the scenario's list
    event: EventSpec
    start_tick: int
    end_tick: int  # n_ticks + 1 for an event that lasts to the end of the flight


def schedule(events, sim_hz: float, n_ticks: int) -> tuple[Scheduled, ...]:
    """The events that happen, on the tick clock, in their order in the scenario."""
    out = []
    for i, e in enumerate(events):
        if not e.happens:
            continue
        start = round(e.at_s * sim_hz)
        if e.duration_s is not None:
            end = round((e.at_s + e.duration_s) * sim_hz)
        elif e.gust is not None:
            g = e.gust
            end = start + round((g.rise_s + g.hold_s + g.decay_s) * sim_hz)
        else:
            end = n_ticks + 1
        out.append(Scheduled(i, e, start, max(end, start + 1)))
    return tuple(out)


def check_events(
    events, duration_s: float, offered: frozenset[str], aircraft: str, own_autopilot=False
) -> None:
    """ValueError naming ``events.i`` for an event at or after the end of the flight, of a
    kind the aircraft's kind does not offer (``offered``), or a surface's fault where the
    airframe's own JSBSim autopilot (``own_autopilot``) drives the surfaces past the adapter."""
    for i, e in enumerate(events):
        if own_autopilot and e.actuator is not None and e.actuator.surface != "throttle":
            raise ValueError(
                f"events.{i}.actuator: the airframe's own JSBSim autopilot drives its "
                "surfaces past the adapter's command: a surface's fault needs autopilot: python"
            )
    for i, e in enumerate(events):
        if e.at_s >= duration_s:
            raise ValueError(
                f"events.{i}.at_s: {e.at_s:g} s is at or after the end of the flight "
                f"(duration_s {duration_s:g} s)"
            )
        if e.kind not in offered:
            raise ValueError(
                f"events.{i}.{e.kind}: cannot act on aircraft {aircraft!r} (it needs "
                f"{NEEDS[e.kind]})"
            )


def link_lost(plan: tuple[Scheduled, ...], k: int) -> frozenset[str]:
    """The vehicles whose messages are lost at tick ``k`` (the fleet network's hook)."""
    lost: set[str] = set()
    for s in plan:
        if s.event.link is not None and s.start_tick <= k < s.end_tick:
            lost.update(s.event.link.down)
    return frozenset(lost)
