"""A fleet's flight from Python: ``tracker.fly`` of a scenario with ``vehicles`` returns a
``FleetFlight``: the fleet's summary (summary.json, as a mapping), each vehicle's flight
(``flight.vehicles["uav1"].topic("/aircraft/state")``: the vehicle's own topics, named as a
single flight's) and the ``/coordination`` topic. A fleet's log is always a file (one
writer process for the fleet): without ``out`` it is flown into a temporary folder, read into
memory, and the folder removed."""

from __future__ import annotations

import json
import tempfile
from pathlib import Path
from typing import Any

import numpy as np

from tracker.api.flight import Flight
from tracker.errors import FlightError, UserError
from tracker.log.reader import columns
from tracker.log.runlog import RunLog, read_log
from tracker.log.sink import topic_classes

LOG_FILE, SUMMARY_FILE = "run.mcap", "summary.json"


class VehicleFlight(Flight):
    """One vehicle of a fleet: its topics (``topic``, ``to_pandas``) and its record of the
    fleet's summary.json (``record``: status, tracking, metrics, arrival, law, gains)."""

    def __init__(self, record: dict, log: RunLog | None, out: Path | None):
        super().__init__(None, log, out)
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

    def __init__(self, summary: dict, vehicles: dict[str, VehicleFlight], coordination, out):
        self.summary = summary  # summary.json's mapping
        self.vehicles = vehicles
        self.out = out  # the run's folder (None: flown in a temporary one, now removed)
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

    def topic(self, name: str) -> dict[str, np.ndarray]:
        """``/coordination`` (t_s first); a vehicle's topics are its ``vehicles[id].topic``."""
        if name != "/coordination":
            raise KeyError(f"no fleet topic {name!r}: the fleet has /coordination; a vehicle's "
                           f"topics are flight.vehicles[ID].topic(...)")  # fmt: skip
        return dict(self._coordination)


def read_fleet(out: Path, summary: dict | None = None, keep_out: bool = True) -> FleetFlight:
    """The FleetFlight of a fleet's folder (run.mcap and summary.json)."""
    out = Path(out)
    if summary is None:
        try:
            summary = json.loads((out / SUMMARY_FILE).read_text())
        except (OSError, ValueError) as exc:
            raise UserError(f"{out / SUMMARY_FILE}: cannot read ({exc})") from None
    log = out / LOG_FILE
    vehicles = {}
    for rec in summary["vehicles"]:
        vid = rec["id"]
        vehicles[vid] = VehicleFlight(rec, read_log(log, f"{out.name}/{vid}", vehicle=vid), out)
    fields = [f.name for f in topic_classes(("/coordination",))["/coordination"].DESCRIPTOR.fields]
    coord = columns(log, "/coordination", fields)
    return FleetFlight(summary, vehicles, coord, out if keep_out else None)


def fly_fleet(scenario, out: Path | None, progress: bool, force: bool) -> FleetFlight:
    """Fly a fleet scenario (validated) and read it back; FlightError when it did not end as
    asked (its ``flight`` holds what was recorded)."""
    from tracker.flight.run import run_scenario

    with tempfile.TemporaryDirectory(prefix="uavtrack-fleet-") as tmp:
        where = out if out is not None else Path(tmp) / "fleet"
        res = run_scenario(scenario, where, progress=progress, figure=False, force=force)
        summary = json.loads(json.dumps(res.summary.to_dict(), default=float))  # as the file's
        flight = read_fleet(where, summary, keep_out=out is not None)
    if res.status != "completed" or res.unwritten:
        lost = f"; not written: {', '.join(res.unwritten)}" if res.unwritten else ""
        status = res.status if res.status != "completed" else "error"
        why = res.summary.reason or f"the flight {res.status}"
        raise FlightError(f"{why}{lost}", flight, status, res.exit_code or None)
    return flight
