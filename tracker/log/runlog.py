"""A run's log read back into columns: ``/tracker``, ``/aircraft/state``, the events and the
scenario. Read with ``tracker.log.scan``, record by record, so a damaged log (cut short by a
killed run, a bit flipped in a chunk) yields every message that can still be read and says
what was skipped (``RunLog.skipped``); one with nothing readable, or whose topics carry
another schema, is a UserError (one line)."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from foxglove_schemas_protobuf.Log_pb2 import Log
from google.protobuf import descriptor_pb2

from tracker.errors import UserError
from tracker.log.scan import LogScan, LogScanError
from tracker.log.schema import STATE_FIELDS, TRACKER_FIELDS, AircraftStateMsg, TrackerSampleMsg

MCAP_MAGIC = b"\x89MCAP0\r\n"
TOPIC_CLASSES = {"/tracker": TrackerSampleMsg, "/aircraft/state": AircraftStateMsg, "/events": Log}


@dataclass
class RunLog:
    label: str
    tracker: dict[str, np.ndarray]
    state: dict[str, np.ndarray]
    events: list[tuple[float, str, str]] = field(default_factory=list)  # (t_s, level, text)
    scenario_yaml: str = ""
    truncated: bool = False  # the file ends before its data section does (a killed run)
    skipped: list[str] = field(default_factory=list)  # what could not be read, one phrase each

    @property
    def counts(self) -> dict[str, int]:
        return {
            "/tracker": len(self.tracker["t_s"]),
            "/aircraft/state": len(self.state["t_s"]),
            "/events": len(self.events),
        }


LEVELS = {1: "DEBUG", 2: "INFO", 3: "WARN", 4: "ERROR", 5: "CRITICAL"}


def fleet_ids(path: Path) -> list[str]:
    """The vehicle ids of a fleet's log (its ``/<id>/tracker`` channels, in their order), []
    for one vehicle's. From the summary section; a log cut before it is scanned whole."""
    try:
        scan = LogScan(Path(path))
        if not scan.channels:
            for _ in scan.messages():
                pass
    except (LogScanError, OSError):
        return []
    topics = [c.topic for c in sorted(scan.channels.values(), key=lambda c: c.id)]
    return [t[1 : -len("/tracker")] for t in topics if t.endswith("/tracker") and t != "/tracker"]


def read_logs(path: Path, label: str | None = None) -> list[RunLog]:
    """One ``RunLog`` per vehicle of the log at ``path``: a fleet's vehicles labelled
    ``<label>/<id>`` (each from its ``/<id>/...`` topics), else the one of ``read_log``."""
    ids = fleet_ids(path)
    if not ids:
        return [read_log(path, label)]
    base = label or Path(path).parent.name or Path(path).stem
    return [read_log(path, f"{base}/{v}", vehicle=v) for v in ids]


def read_log(path: Path, label: str | None = None, vehicle: str | None = None) -> RunLog:
    """Read a uavtrack MCAP (of a fleet: ``vehicle``'s topics); UserError (one line) if it is
    not MCAP, not a uavtrack log, has no readable /tracker message, or one of our topics
    carries another schema."""
    path = Path(path)
    prefix = f"/{vehicle}" if vehicle else ""
    classes = {prefix + t if t != "/events" else t: c for t, c in TOPIC_CLASSES.items()}
    try:
        scan = LogScan(path)
    except LogScanError as exc:
        raise UserError(str(exc)) from None
    except OSError as exc:
        raise UserError(f"{path}: cannot read ({exc.strerror})") from None
    rows: dict[str, list] = {"/tracker": [], "/aircraft/state": []}
    events: list[tuple[float, str, str]] = []
    checked: dict[int, type] = {}
    undecodable = 0
    for channel, log_time, payload in scan.messages():
        cls = classes.get(channel.topic)
        if cls is None:
            continue
        if channel.id not in checked:
            checked[channel.id] = _check_schema(path, scan, channel, cls)
        try:
            msg = cls.FromString(payload)
        except Exception:  # noqa: BLE001  (protobuf DecodeError: a damaged payload)
            undecodable += 1
            continue
        if cls is Log:
            if vehicle and msg.name not in (vehicle, "uavtrack"):
                continue  # another vehicle's
            events.append((log_time / 1e9, LEVELS.get(msg.level, "INFO"), msg.message))
        else:
            names = TRACKER_FIELDS if cls is TrackerSampleMsg else STATE_FIELDS
            rows[channel.topic.removeprefix(prefix)].append([getattr(msg, k) for k in names])
    skipped = list(scan.problems)
    if undecodable:
        skipped.append(f"{undecodable} messages that did not decode")
    if scan.orphans:
        skipped.append(f"{scan.orphans} messages of a channel whose record was lost")
    if not rows["/tracker"]:
        if skipped:
            raise UserError(
                f"{path}: nothing to replay, no whole /tracker message ({'; '.join(skipped)})"
            )
        raise UserError(f"{path}: not a uavtrack log (no /tracker messages)")
    return RunLog(
        label=label or path.parent.name or path.stem,
        tracker=_cols(rows["/tracker"], TRACKER_FIELDS),
        state=_cols(rows["/aircraft/state"], STATE_FIELDS),
        events=events,
        scenario_yaml=scan.metadata.get(f"{vehicle}/scenario" if vehicle else "scenario", {}).get(
            "yaml", ""
        ),
        truncated=scan.cut,
        skipped=skipped,
    )


def _check_schema(path: Path, scan: LogScan, channel, cls) -> type:
    """The channel's schema must be ours (protobuf, same name, our fields with the same
    numbers and types); UserError naming the topic otherwise."""
    want = cls.DESCRIPTOR
    schema = scan.schemas.get(channel.schema_id)
    if schema is None or channel.message_encoding != "protobuf" or schema.name != want.full_name:
        got = schema.name if schema else "none"
        raise UserError(
            f"{path}: {channel.topic} has schema {got!r} ({channel.message_encoding}), not "
            f"{want.full_name!r}: not a uavtrack log"
        )
    fields = _schema_fields(schema)
    for f in want.fields:
        if fields.get(f.name) != (f.number, f.type):
            raise UserError(
                f"{path}: {channel.topic} schema {schema.name!r} differs from ours "
                f"(field {f.name!r}): not a uavtrack log"
            )
    return cls


def _schema_fields(schema) -> dict[str, tuple[int, int]]:
    """Field name -> (number, type) of the schema's message, from its FileDescriptorSet."""
    try:
        fds = descriptor_pb2.FileDescriptorSet.FromString(schema.data)
    except Exception:  # noqa: BLE001
        return {}
    for fd in fds.file:
        for m in fd.message_type:
            if f"{fd.package}.{m.name}".lstrip(".") == schema.name:
                return {f.name: (f.number, f.type) for f in m.field}
    return {}


def _cols(rows: list[list[float]], names) -> dict[str, np.ndarray]:
    a = np.array(rows, dtype=float).reshape(len(rows), len(names))
    return {n: a[:, i] for i, n in enumerate(names)}
