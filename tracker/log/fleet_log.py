"""A fleet's log: one run.mcap, each vehicle's topics under its id, and ``/coordination``.

``FleetLogger`` owns the one writer process (``McapLogger`` with the fleet's ids, so the writer
registers ``tracker.log.sink.topics_for(ids)``); ``vehicle(id, ...)`` gives the observer of that
vehicle's loop, a ``McapLogger`` whose topic indices are the vehicle's own and whose messages
go into the fleet's one buffer: the same hot path as a single flight, message for message.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from tracker.log.reader import columns
from tracker.log.schema import COORDINATION_FIELDS
from tracker.log.sink import KIND_DOUBLES, VEHICLE_TOPICS, topic_classes
from tracker.log.writer import McapLogger, _doubles_frame
from tracker.units import NS_PER_S


class VehicleLog(McapLogger):
    """The observer of one vehicle: its ``/<id>/...`` topics, the fleet's writer."""

    def __init__(
        self,
        fleet: FleetLogger,
        vid: str,
        state_every: int,
        pose_every: int,
        ref_altitude_m: float,
    ):  # no writer process of its own: McapLogger.__init__ is not called
        parent = fleet.writer
        idx = parent.topic_index
        i = {t: idx[f"/{vid}{t}"] for t in VEHICLE_TOPICS}
        self._i_tracker, self._i_state = i["/tracker"], i["/aircraft/state"]
        self._i_pose, self._i_ref, self._i_tf = i["/aircraft/pose"], i["/reference/pose"], i["/tf"]
        self._i_nav, self._i_path = i["/navigation"], i["/reference/path"]
        for part in ("_nav", "_tracker", "_state", "_pose"):  # the parent's frame packers
            for name in (f"{part}_frame", f"{part}_size"):
                setattr(self, name, getattr(parent, name))
        self._ns_per_tick, self._sim_hz = parent._ns_per_tick, parent._sim_hz
        self._state_every, self._pose_every = state_every, pose_every
        self._ref_z_m = -ref_altitude_m
        self._parent, self.id = parent, vid

    @property
    def messages(self) -> int:  # the fleet's one count (a pose frame counts its /tf here)
        return self._parent.messages

    @messages.setter
    def messages(self, n: int) -> None:
        self._parent.messages = n

    def _put(self, framed: bytes) -> None:
        self._parent._put(framed)

    def event(self, t_s: float, level: str, message: str, name: str = "") -> None:
        """Named by the vehicle's id (``<id>/<name>`` for a named one: ``uav2/fault``)."""
        self._parent.event(t_s, level, message, name=f"{self.id}/{name}" if name else self.id)

    def metadata(self, name: str, data: dict[str, str]) -> None:
        self._parent.metadata(f"{self.id}/{name}", data)

    def close(self) -> None:  # the fleet closes its one writer
        pass


class FleetLogger:
    """The writer of a fleet's run.mcap."""

    def __init__(self, path: Path, sim_hz: float, ids: list[str]):
        self.ids = list(ids)
        self.writer = McapLogger(path, sim_hz, 1, 1, 0.0, vehicles=tuple(ids))
        self._i_coord = self.writer.topic_index["/coordination"]
        self._coord_frame, self._coord_size = _doubles_frame(len(COORDINATION_FIELDS))

    def vehicle(self, vid: str, state_every: int, pose_every: int, altitude_m: float):
        return VehicleLog(self, vid, state_every, pose_every, altitude_m)

    def coordination(self, c, alive) -> None:
        """One /coordination message per vehicle still flying (``fleet.CoordinationSample``)."""
        t_ns = round(c.t_s * NS_PER_S)
        put, fr, i_c = self.writer._put, self._coord_frame, self._i_coord
        for i in range(len(self.ids)):
            if alive[i]:
                put(
                    fr(
                        KIND_DOUBLES,
                        i_c,
                        t_ns,
                        self._coord_size,
                        c.t_s,
                        float(i),
                        float(c.gamma_s[i]),
                        float(c.rate[i]),
                        float(c.xi_s[i]),
                        float(c.lag_s[i]),
                        float(c.sent),
                        float(c.delivered),
                        float(c.lost),
                    )
                )


def vehicle_topic(log: Path, vid: str, topic: str, fields=None) -> dict[str, np.ndarray]:
    """The columns of one vehicle's topic in a fleet's run.mcap (``/<vid><topic>``, e.g.
    ``vehicle_topic(p, "uav1", "/aircraft/state")``), every field of its message unless
    ``fields`` names some: what a ``flight.vehicles["uav1"].topic(...)`` reads."""
    if topic not in VEHICLE_TOPICS:
        raise ValueError(f"{topic!r} is not a vehicle's topic (one of {VEHICLE_TOPICS})")
    name = f"/{vid}{topic}"
    cls = topic_classes((name,))[name]
    names = fields or [f.name for f in cls.DESCRIPTOR.fields]
    return columns(Path(log), name, names)
