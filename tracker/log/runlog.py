"""A run's log read back: every topic of run.mcap as columns, the events and the scenario.

The one reader of our logs: ``uavtrack-sim replay``, ``tracker.read_log`` and ``tracker.fly``
(whose log, held in memory, is read from its bytes) all call ``read_log``, so they see the
same arrays. Every topic's messages become one numpy array per field, ``t_s`` (the log time,
sim seconds) first: our own messages (``/tracker``, ``/aircraft/state``, ``/navigation``,
all doubles) keep their field names; a Foxglove message's nested fields are flattened with
dots (``pose.position.x``) and a ``google.protobuf.Timestamp`` becomes ``<name>_ns`` (int64).
Strings come as numpy ``str`` arrays, enums and integers as int64.

Read with ``tracker.log.scan``, record by record, so a damaged log (cut short by a killed run,
a bit flipped in a chunk) yields every message that can still be read and says what was
skipped (``RunLog.skipped``); one with nothing readable, or whose topics carry another schema,
is a UserError (one line)."""

from __future__ import annotations

import operator
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from foxglove_schemas_protobuf.Log_pb2 import Log
from google.protobuf import descriptor_pb2
from google.protobuf.descriptor import Descriptor, FieldDescriptor

from tracker.errors import UserError
from tracker.log.path_record import read_reference_path
from tracker.log.scan import LogScan, LogScanError
from tracker.log.sink import topic_classes

MCAP_MAGIC = b"\x89MCAP0\r\n"
LEVELS = {1: "DEBUG", 2: "INFO", 3: "WARN", 4: "ERROR", 5: "CRITICAL"}
_TIMESTAMP = "google.protobuf.Timestamp"
_DTYPES = {
    FieldDescriptor.CPPTYPE_DOUBLE: np.float64,
    FieldDescriptor.CPPTYPE_FLOAT: np.float64,
    FieldDescriptor.CPPTYPE_INT32: np.int64,
    FieldDescriptor.CPPTYPE_INT64: np.int64,
    FieldDescriptor.CPPTYPE_UINT32: np.int64,
    FieldDescriptor.CPPTYPE_UINT64: np.uint64,
    FieldDescriptor.CPPTYPE_ENUM: np.int64,
    FieldDescriptor.CPPTYPE_BOOL: np.bool_,
    FieldDescriptor.CPPTYPE_STRING: np.str_,
}


@dataclass
class RunLog:
    label: str
    topics: dict[str, dict[str, np.ndarray]]  # every topic of the file, in channel order
    events: list[tuple[float, str, str]] = field(default_factory=list)  # (t_s, level, text)
    scenario_yaml: str = ""
    # the planned path (x [m], y [m], [(label, x, y)]) of /reference/path, None without one
    reference_path: tuple | None = None
    truncated: bool = False  # the file ends before its data section does (a killed run)
    skipped: list[str] = field(default_factory=list)  # what could not be read, one phrase each

    @property
    def tracker(self) -> dict[str, np.ndarray]:
        return self.topics["/tracker"]

    @property
    def state(self) -> dict[str, np.ndarray]:
        return self.topics["/aircraft/state"]

    @property
    def counts(self) -> dict[str, int]:
        """Messages per topic."""
        return {t: len(cols["t_s"]) for t, cols in self.topics.items()}


@dataclass(frozen=True)
class _Leaf:
    """One column: its name, the dotted field paths it is read from, and how."""

    name: str
    paths: tuple[str, ...]
    dtype: type
    combine: Callable | None = None  # arrays of ``paths`` -> the column (else: the one path)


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


def _ns(seconds: np.ndarray, nanos: np.ndarray) -> np.ndarray:
    return seconds.astype(np.int64) * 1_000_000_000 + nanos.astype(np.int64)


def _leaves(desc: Descriptor, prefix: str = "") -> list[_Leaf]:
    """The columns of every scalar field of ``desc``: nested messages flattened
    (``pose.position.x``), a Timestamp as ``<name>_ns``, a repeated field as tuples."""
    out = []
    for f in desc.fields:
        name = prefix + f.name
        if f.is_repeated:
            out.append(_Leaf(name, (name,), object, lambda v: _objects([tuple(x) for x in v])))
        elif f.message_type is not None and f.message_type.full_name == _TIMESTAMP:
            out.append(_Leaf(f"{name}_ns", (f"{name}.seconds", f"{name}.nanos"), np.int64, _ns))
        elif f.message_type is not None:
            out.extend(_leaves(f.message_type, name + "."))
        else:
            out.append(_Leaf(name, (name,), _DTYPES.get(f.cpp_type, object)))
    return out


def _objects(values: list) -> np.ndarray:
    a = np.empty(len(values), dtype=object)
    a[:] = values
    return a


class _Topic:
    """The messages of one topic, as rows (one ``attrgetter`` call each), and their columns."""

    def __init__(self, cls: type):
        self.cls = cls
        self.leaves = _leaves(cls.DESCRIPTOR)
        self.paths = [p for leaf in self.leaves for p in leaf.paths]
        self._get = operator.attrgetter(*self.paths)
        self.own_t = self.leaves[0].name == "t_s"  # ours: t_s is the message's first field
        self.times: list[int] = []
        self.rows: list[tuple] = []

    def add(self, log_time: int, msg) -> None:
        self.times.append(log_time)
        row = self._get(msg)
        self.rows.append(row if len(self.paths) > 1 else (row,))

    def columns(self) -> dict[str, np.ndarray]:
        """``t_s`` first (the message's own, or the log time in s), then every field, the
        rows in log-time order (a stable sort: the file holds the findings of the analysis
        after later messages)."""
        order = np.argsort(np.array(self.times, dtype=np.int64), kind="stable")
        cols: dict[str, np.ndarray] = {}
        if not self.own_t:
            cols["t_s"] = np.array(self.times, dtype=np.int64)[order] / 1e9
        raw = list(zip(*self.rows, strict=True)) if self.rows else [()] * len(self.paths)
        i = 0
        for leaf in self.leaves:
            parts = raw[i : i + len(leaf.paths)]
            i += len(leaf.paths)
            if leaf.combine is _ns:
                col = _ns(*(np.array(p, dtype=np.int64) for p in parts))
            elif leaf.combine is not None:
                col = leaf.combine(parts[0])
            elif leaf.dtype is object:
                col = _objects(list(parts[0]))
            else:
                col = np.array(parts[0], dtype=leaf.dtype)
            cols[leaf.name] = col[order]
        return cols


def _own_topic(topic: str, vehicle: str | None) -> str | None:
    """The name a channel's topic has in a vehicle's ``RunLog``: a fleet's ``/<id>/...`` topics
    without the prefix, the shared ``/events``; the others' (None) left out."""
    if vehicle is None:
        return topic
    prefix = f"/{vehicle}/"
    if topic.startswith(prefix):
        return topic[len(prefix) - 1 :]
    return topic if topic == "/events" else None


def _own_event(name: str, vehicle: str) -> bool:
    """Whether a fleet's /events message is ``vehicle``'s: named by its id (``uav2``,
    ``uav2/fault``) or the fleet's (``uavtrack``, ``fault``: a link outage)."""
    return name in (vehicle, "uavtrack", "fault") or name.startswith(f"{vehicle}/")


def read_log(source: Path | bytes, label: str | None = None, vehicle: str | None = None) -> RunLog:
    """Read a uavtrack MCAP (a path, or the bytes of one held in memory; of a fleet:
    ``vehicle``'s topics, named as a single flight's); UserError (one line) if it is not MCAP,
    not a uavtrack log, has no readable /tracker message, or one of our topics carries another
    schema."""
    in_memory = isinstance(source, bytes | bytearray | memoryview)
    path = Path("<memory>") if in_memory else Path(source)
    try:
        scan = LogScan(source if in_memory else path)
    except LogScanError as exc:
        raise UserError(str(exc)) from None
    except OSError as exc:
        raise UserError(f"{path}: cannot read ({exc.strerror})") from None
    classes = topic_classes()
    topics: dict[str, _Topic] = {}
    events: list[tuple[float, str, str]] = []
    undecodable = 0
    checked: set[int] = set()
    for channel, log_time, payload in scan.messages():
        name = _own_topic(channel.topic, vehicle)
        cls = classes.get(name) if name is not None else None
        if cls is None:
            continue
        if channel.id not in checked:
            _check_schema(path, scan, channel, cls)
            checked.add(channel.id)
        try:
            msg = cls.FromString(payload)
        except Exception:  # noqa: BLE001  (protobuf DecodeError: a damaged payload)
            undecodable += 1
            continue
        if cls is Log and vehicle and not _own_event(msg.name, vehicle):
            continue  # another vehicle's
        topic = topics.get(name)
        if topic is None:
            topic = topics[name] = _Topic(cls)
        topic.add(log_time, msg)
        if cls is Log:
            events.append((log_time / 1e9, LEVELS.get(msg.level, "INFO"), msg.message))
    skipped = _skipped(path, scan, undecodable, topics)
    for name in ("/aircraft/state",):  # the replay's two sources exist, if empty
        topics.setdefault(name, _Topic(classes[name]))
    order = {_own_topic(c.topic, vehicle): c.id for c in scan.channels.values()}
    names = sorted(topics, key=lambda t: (order.get(t, len(order)), t))
    own = f"{vehicle}/" if vehicle else ""  # a fleet's vehicle: its own metadata records
    return RunLog(
        label=label or ("memory" if in_memory else path.parent.name or path.stem),
        topics={t: topics[t].columns() for t in names},
        events=events,
        scenario_yaml=scan.metadata.get(f"{own}scenario", {}).get("yaml", ""),
        reference_path=read_reference_path(scan.metadata.get(f"{own}reference_path")),
        truncated=scan.cut,
        skipped=skipped,
    )


def _skipped(path: Path, scan: LogScan, undecodable: int, topics: dict) -> list[str]:
    """What the read left out, one phrase each; UserError when no /tracker message is left."""
    skipped = list(scan.problems)
    if undecodable:
        skipped.append(f"{undecodable} messages that did not decode")
    if scan.orphans:
        skipped.append(f"{scan.orphans} messages of a channel whose record was lost")
    if "/tracker" not in topics or not topics["/tracker"].rows:
        if skipped:
            raise UserError(
                f"{path}: nothing to replay, no whole /tracker message ({'; '.join(skipped)})"
            )
        raise UserError(f"{path}: not a uavtrack log (no /tracker messages)")
    return skipped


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
