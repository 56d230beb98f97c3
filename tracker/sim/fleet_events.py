"""A fleet's timed events: which vehicle each one acts on, and the network's link outages.

- The top level's ``events`` act on every vehicle, as every top-level key does: a wind step
  or a gust moves the one wind field all vehicles fly in, an actuator or a GPS fault there is
  every vehicle's. ``link`` events are the exception: they act on the network, not on an
  aircraft, and reach no vehicle's own scenario.
- A vehicle's own ``events`` (``vehicles[].events``) act on that vehicle alone and are added
  after the top level's (they do not replace them): an actuator, engine, GPS or airspeed
  fault. Wind and gust events are the shared wind field's and ``link`` events the network's:
  both are given at the top level only.
- ``link: {down: [ids]}``: while it lasts, each vehicle named has its radio out: every
  message it sends and every message sent to it is lost. The gate is the message's send tick
  (``link_lost(plan, k)`` of ``tracker.sim.faults``): a message already in the air when the
  outage starts still arrives. Its neighbours keep the last value they received from it (so
  their consensus term with it is frozen at its value then), it keeps theirs, and the random
  losses outside the outage are those without it (the network draws for every link anyway).
  Lost messages count in ``messages_lost`` and, apart, in ``messages_lost_link``.

In a vehicle's log an event is named by its key: ``events.2`` (the top level's) or
``vehicles.1.events.0`` (that vehicle's own).
"""

from __future__ import annotations

import numpy as np

from tracker.sim.faults import check_events, link_lost, schedule
from tracker.sim.kinds import aircraft_kind

SHARED = ("wind", "gust")  # the fleet's one wind field: top-level events only


def vehicle_events(top: list[dict], own: list[dict]) -> list[dict]:
    """The raw events of a vehicle's own scenario: the top level's but its links, then its own."""
    return [e for e in top if e.get("link") is None] + list(own)


def event_labels(scn, i: int) -> list[str]:
    """For each event of vehicle i's scenario (``vehicle_events``), its key in the fleet's."""
    top = [f"events.{k}" for k, e in enumerate(scn.events) if e.link is None]
    own = scn.vehicles[i].events or ()
    return top + [f"vehicles.{i}.events.{j}" for j in range(len(own))]


def check_fleet_events(scn) -> None:
    """ValueError naming the key: a link naming no vehicle of the fleet or in a fleet that
    sends nothing, a top-level event a vehicle's aircraft cannot have, a vehicle's own event
    of the fleet's kinds (wind, gust, link) or one its aircraft cannot have."""
    from autopilot.kinds import AUTOPILOTS

    ids = [v.id for v in scn.vehicles]
    for k, e in enumerate(scn.events):
        if e.link is None:
            continue
        if scn.coordination.kind == "none":
            raise ValueError(
                f"events.{k}.link: has no effect with coordination.kind none (the vehicles "
                "exchange no messages)"
            )
        for vid in e.link.down:
            if vid not in ids:
                raise ValueError(
                    f"events.{k}.link.down: no vehicle {vid!r} in the fleet ({', '.join(ids)})"
                )
    own_autopilot = AUTOPILOTS.get(scn.autopilot).own_autopilot
    for n, v in enumerate(scn.vehicles):
        aircraft = v.aircraft or scn.aircraft
        kind = aircraft_kind(aircraft)
        own = kind.load_profile is not None and own_autopilot
        try:
            check_events(scn.events, scn.duration_s, kind.faults | {"link"}, aircraft, own)
        except ValueError as exc:
            raise ValueError(f"{exc} (vehicle {v.id})") from None
        for j, e in enumerate(v.events or ()):
            if e.kind in SHARED or e.kind == "link":
                whose = "the network's" if e.kind == "link" else "the fleet's one wind field's"
                raise ValueError(
                    f"vehicles.{n}.events.{j}.{e.kind}: a {e.kind} event is {whose}: give it "
                    "in the top level's events"
                )
        try:
            check_events(v.events or (), scn.duration_s, kind.faults, aircraft, own)
        except ValueError as exc:
            raise ValueError(f"vehicles.{n}.{exc}") from None


class LinkGate:
    """``gate(k)``: which vehicles have their radio out at tick k, as a mask over ``ids``
    (None: none), from the link events of ``plan``; a pure function of the plan and the tick."""

    def __init__(self, plan, ids: list[str]):
        self.plan = tuple(s for s in plan if s.event.link is not None)
        self._index = {v: i for i, v in enumerate(ids)}
        self._n = len(ids)

    def __call__(self, k: int) -> np.ndarray | None:
        lost = link_lost(self.plan, k)
        if not lost:
            return None
        mask = np.zeros(self._n, dtype=bool)
        mask[[self._index[v] for v in lost]] = True
        return mask


def link_gate(scn, ids: list[str]) -> LinkGate | None:
    """The fleet's link gate (None: the scenario has no link event that happens)."""
    gate = LinkGate(schedule(scn.events, scn.sim_hz, scn.n_ticks), ids)
    return gate if gate.plan else None


def lost_during(plan_entry, n_c: int, lost_link: np.ndarray) -> int:
    """Messages lost to link outages at the send ticks of one link event, from the network's
    running count ``lost_link`` after each control sample (sample c: the sends of ticks
    c n_c to (c + 1) n_c - 1)."""
    first = plan_entry.start_tick // n_c
    last = min((plan_entry.end_tick - 1) // n_c, lost_link.size - 1)
    if last < first:
        return 0
    before = int(lost_link[first - 1]) if first > 0 else 0
    return int(lost_link[last]) - before
