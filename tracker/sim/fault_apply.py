"""The loop's side of the timed events (``tracker.sim.faults``): an aircraft wrapper that
starts and ends them on the tick clock, and the navigation wrapper of a stuck airspeed.

``FaultedAircraft`` keeps the loop's ``Aircraft`` interface: before each step (of
``ticks_per_step`` ticks from tick k) it starts every event whose start tick falls in [k, k +
step) and ends every one whose end tick does, so an event acts from the first aircraft step
at or after its tick (the JSBSim autopilot's period, 1/20 s on the aerosonde; the kinematic
aircraft steps every tick). What an event does to the aircraft is its kind's fault target's
(``FaultTarget``: the JSBSim adapter's in ``aircraft/jsbsim_faults.py``, the kinematic
aircraft's here), declared by the aircraft kind (``tracker.sim.kinds``).

The sensors' events act in the sensors: a GPS dropout or jump in the receiver
(``tracker.navigation.gps.GpsFaults``), a stuck airspeed here (``StuckAirspeedNav``: every
estimator's airspeed sensor and, on JSBSim, the autopilot's airspeed loop see the value frozen
at the start). Each start and end is kept in ``transitions`` for the log's ``/events``.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol

from tracker.messages import AircraftState, AutopilotCommand, NavEstimate
from tracker.sim.faults import Scheduled


class FaultTarget(Protocol):
    """What an aircraft kind lets an event do to it (only the kinds it declares are called)."""

    def wind_ne_mps(self) -> tuple[float, float]: ...

    def set_wind(self, north_mps: float, east_mps: float) -> None: ...

    def start_gust(self, gust) -> None: ...

    def set_actuator(self, fault, on: bool) -> None: ...

    def set_engine(self, fault, on: bool) -> None: ...

    def set_sensed_airspeed(self, airspeed_mps: float | None) -> None: ...


class KinematicFaults:
    """The kinematic aircraft's target: a wind step (eqs. (1)-(2) with the new wind)."""

    def __init__(self, aircraft) -> None:
        self._ac = aircraft

    def wind_ne_mps(self) -> tuple[float, float]:
        return self._ac.wind_n_mps, self._ac.wind_e_mps

    def set_wind(self, north_mps: float, east_mps: float) -> None:
        self._ac.wind_n_mps, self._ac.wind_e_mps = north_mps, east_mps

    def set_sensed_airspeed(self, airspeed_mps: float | None) -> None:
        """Its airspeed loop is a transfer function of the command: it senses nothing."""


def kinematic_target(aircraft) -> KinematicFaults:
    return KinematicFaults(aircraft)


@dataclass(frozen=True)
class Transition:
    t_s: float
    starts: bool  # False: it ends
    index: int
    text: str


class FaultedAircraft:
    """The aircraft with the scenario's events applied on the tick clock (module docstring)."""

    def __init__(self, inner, plan: tuple[Scheduled, ...], target: FaultTarget, n_ticks: int):
        self.inner = inner
        self.dt_s = inner.dt_s
        self.ticks_per_step = inner.ticks_per_step
        self._target = target
        self._plan = tuple(s for s in plan if s.event.kind not in ("gps", "link"))
        self._all = plan
        self._n_ticks = n_ticks
        self._k = 0
        self._state: AircraftState | None = None
        self.transitions: list[Transition] = []
        self.stuck_airspeed_mps: float | None = None  # read by StuckAirspeedNav
        self._active = 0

    @property
    def last(self):
        return self.inner.last

    def inertial_body(self):
        return self.inner.inertial_body()

    def start(self, state0: AircraftState) -> None:
        self._state = state0
        self._apply(0)

    def step(self, cmd: AutopilotCommand) -> AircraftState:
        self._state = s = self.inner.step(cmd)
        self._k += self.ticks_per_step
        self._apply(self._k)
        return s

    def _apply(self, k: int) -> None:
        """Start and end the events whose ticks fall in [k, k + step) (the last state's too)."""
        hi = k + self.ticks_per_step
        for s in self._all:
            if k <= s.start_tick < hi:
                self._edge(s, True, k)
            if k <= s.end_tick < hi and s.end_tick <= self._n_ticks:
                self._edge(s, False, k)

    def _edge(self, s: Scheduled, on: bool, k: int) -> None:
        e, t = s.event, self._target
        kind = e.kind
        if kind == "actuator":
            t.set_actuator(e.actuator, on)
        elif kind == "engine":
            t.set_engine(e.engine, on)
        elif kind == "wind":
            if on:
                self._wind_before = self.inner_wind()
                t.set_wind(e.wind.north_mps, e.wind.east_mps)
            else:
                t.set_wind(*self._wind_before)
        elif kind == "gust" and on:
            t.start_gust(e.gust)
        elif kind == "airspeed":
            self.stuck_airspeed_mps = self._state.airspeed_mps if on else None
            t.set_sensed_airspeed(self.stuck_airspeed_mps)
        self.transitions.append(
            Transition(k * self.dt_s, on, s.index, f"{'starts' if on else 'ends'}: {e.describe()}")
        )

    def inner_wind(self) -> tuple[float, float]:
        """The steady wind before a wind step (restored when it ends)."""
        return self._target.wind_ne_mps()


class StuckAirspeedNav:
    """The navigation block with the airspeed the sensors see frozen while an airspeed event
    acts (the state's other fields, and the truth the log records, unchanged)."""

    def __init__(self, inner, aircraft: FaultedAircraft) -> None:
        self.inner = inner
        self.per_step = inner.per_step
        self._ac = aircraft
        if inner.per_step:
            on_step = inner.on_step

            def step(state: AircraftState) -> None:
                on_step(self._seen(state))

            self.on_step = step

    def on_step(self, state: AircraftState) -> None:
        pass

    def _seen(self, state: AircraftState) -> AircraftState:
        v = self._ac.stuck_airspeed_mps
        return state if v is None else state._replace(airspeed_mps=v)

    def measure(self, state: AircraftState) -> NavEstimate:
        return self.inner.measure(self._seen(state))


def with_events(scn, aircraft, initial: AircraftState, nav):
    """(aircraft, navigation, the events' ``FaultedAircraft``) with the scenario's events
    applied; the same two and None without any."""
    from tracker.plugins import resolve
    from tracker.sim.faults import schedule
    from tracker.sim.kinds import aircraft_kind

    plan = schedule(scn.events, scn.sim_hz, scn.n_ticks)
    if not plan:
        return aircraft, nav, None
    make = aircraft_kind(scn.aircraft).fault_target
    target = resolve(make)(aircraft) if make is not None else None  # gps only: none needed
    faulted = FaultedAircraft(aircraft, plan, target, scn.n_ticks)
    faulted.start(initial)
    if any(s.event.airspeed is not None for s in plan):
        nav = StuckAirspeedNav(nav, faulted)
    return faulted, nav, faulted
