"""A fleet's flight from Python: ``tracker.fly`` of a scenario with ``vehicles`` returns a
``FleetFlight``: the fleet's summary (summary.json, as a mapping), each vehicle's flight
(``flight.vehicles["uav1"].topic("/aircraft/state")``: the vehicle's own topics, named as a
single flight's) and the ``/coordination`` topic. A fleet's log is always a file (one
writer process for the fleet): with ``out`` its topics are read from it at the first look at
them; without, it is flown into a temporary folder, read into memory, and the folder removed."""

from __future__ import annotations

import json
import tempfile
from functools import partial
from pathlib import Path
from typing import Any

import numpy as np

from tracker.api.flight import Flight, read_later
from tracker.errors import FlightError, UserError
from tracker.log.reader import columns
from tracker.log.runlog import read_log
from tracker.log.sink import topic_classes

LOG_FILE, SUMMARY_FILE = "run.mcap", "summary.json"


class VehicleFlight(Flight):
    """One vehicle of a fleet: its topics (``topic``, ``to_pandas``) and its record of the
    fleet's summary.json (``record``: status, tracking, metrics, arrival, law, gains)."""

    def __init__(self, record: dict, log, out: Path | None):
        super().__init__(None, log, out)  # log: a RunLog, or a function giving it when asked
        self.record = record

    def __repr__(self) -> str:
        return f"VehicleFlight({self.record['id']!r}, tracking={self.tracking!r})"

    @property
    def status(self) -> str:
        return self.record["status"]

    @property
    def tracking(self) -> str | None:
        return self.record["tracking"]

    @property
    def metrics(self) -> dict[str, Any]:
        return dict(self.record["metrics"] or {})


class FleetFlight:
    """A fleet's flight (module docstring)."""

    def __init__(
        self,
        summary: dict,
        vehicles: dict[str, VehicleFlight],
        coordination,
        out,
        unwritten: tuple[str, ...] = (),
        fault: str | None = None,
    ):
        self.summary = summary  # summary.json's mapping
        self.vehicles = vehicles
        self.out = out  # the run's folder (None: flown in a temporary one, now removed)
        self.unwritten = unwritten  # what the flight could not write, one phrase each
        self.fault = fault  # "log writer" | "output folder": the machinery failed, not the flight
        self._coordination = coordination

    def __repr__(self) -> str:
        return f"FleetFlight({self.summary['scenario']!r}, verdict={self.verdict!r})"

    @property
    def status(self) -> str:
        return self.summary["status"]

    @property
    def verdict(self) -> str | None:
        """Coordinated | not_coordinated | lost (None: no control sample)."""
        return self.summary["verdict"]

    @property
    def metrics(self) -> dict[str, Any]:
        """The fleet's metrics (summary.json's ``fleet``: arrival spread, coordination error,
        separation, messages)."""
        return dict(self.summary["fleet"] or {})

    def text(self) -> str:
        """The table ``uavtrack-sim`` prints after a fleet flight: a row per vehicle, then the
        fleet's arrival spread, coordination error, separation, messages and verdict."""
        from tracker.flight.fleet_summary import fleet_text

        return fleet_text(self.summary)

    def topic(self, name: str) -> dict[str, np.ndarray]:
        """``/coordination`` (t_s first); a vehicle's topics are its ``vehicles[id].topic``."""
        if name != "/coordination":
            raise KeyError(f"no fleet topic {name!r}: the fleet has /coordination; a vehicle's "
                           f"topics are flight.vehicles[ID].topic(...)")  # fmt: skip
        if callable(self._coordination):  # read at the first look
            self._coordination = self._coordination()
        return dict(self._coordination)


def read_fleet(out: Path, summary: dict | None = None, keep_out: bool = True) -> FleetFlight:
    """The FleetFlight of a fleet's folder (run.mcap and summary.json). With ``keep_out`` (the
    folder stays) each vehicle's topics and /coordination are read from run.mcap at the first
    look at them (a flight from the command line reads none); else at once."""
    out = Path(out)
    if summary is None:
        try:
            summary = json.loads((out / SUMMARY_FILE).read_text())
        except (OSError, ValueError) as exc:
            raise UserError(f"{out / SUMMARY_FILE}: cannot read ({exc})") from None
    log = out / LOG_FILE
    fields = [f.name for f in topic_classes(("/coordination",))["/coordination"].DESCRIPTOR.fields]

    def coordination():
        return columns(log, "/coordination", fields)

    vehicles = {}
    for rec in summary["vehicles"]:
        vid = rec["id"]
        load = read_later(log, partial(read_log, log, f"{out.name}/{vid}", vehicle=vid))
        vehicles[vid] = (
            VehicleFlight(rec, load, out) if keep_out else VehicleFlight(rec, load(), None)
        )
    coord = read_later(log, coordination) if keep_out else coordination()
    return FleetFlight(summary, vehicles, coord, out if keep_out else None)


def fly_fleet(
    scenario, out: Path | None, progress: bool, force: bool, on_warning=None
) -> FleetFlight:
    """Fly a fleet scenario (validated) and read it back; FlightError when it did not end as
    asked (its ``flight`` holds what was recorded). ``on_warning``: as ``tracker.fly``'s."""
    from tracker.flight.run import run_scenario

    with tempfile.TemporaryDirectory(prefix="uavtrack-fleet-") as tmp:
        where = out if out is not None else Path(tmp) / "fleet"
        res = run_scenario(scenario, where, progress=progress, figure=False, force=force,
                           on_warning=on_warning)  # fmt: skip
        summary = json.loads(json.dumps(res.summary.to_dict(), default=float))  # as the file's
        try:
            flight = read_fleet(where, summary, keep_out=out is not None)
        except UserError:  # nothing readable (the writer died at once): the summary still is
            none = {r["id"]: VehicleFlight(r, None, out) for r in summary["vehicles"]}
            flight = FleetFlight(summary, none, {}, out)
        flight.unwritten, flight.fault = tuple(res.unwritten), res.fault
    if res.status != "completed" or res.unwritten:
        lost = f"; not written: {', '.join(res.unwritten)}" if res.unwritten else ""
        status = res.status if res.status != "completed" else "error"
        why = res.summary.reason or f"the flight {res.status}"
        raise FlightError(f"{why}{lost}", flight, status, res.exit_code or None)
    return flight
