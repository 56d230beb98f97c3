"""Protobuf schemas of our own log messages, built at run time from the message types.

``uavtrack.TrackerSample`` (topic ``/tracker``) has exactly the fields of
``tracker.messages.TrackerSample``; ``uavtrack.AircraftState`` (``/aircraft/state``) those of
``AircraftState`` plus the autopilot's setpoints. All fields are doubles in SI units.
"""

from __future__ import annotations

from tracker.messages import AircraftState, NavigationSample, TrackerSample

PACKAGE = "uavtrack"
SETPOINT_FIELDS = (
    "airspeed_cmd_mps",
    "heading_cmd_rad",
    "altitude_cmd_m",
    "bank_cmd_rad",
    "pitch_cmd_rad",
)
TRACKER_FIELDS = TrackerSample._fields
STATE_FIELDS = AircraftState._fields + SETPOINT_FIELDS
NAVIGATION_FIELDS = NavigationSample._fields
# /coordination of a fleet: one message per vehicle per control sample; the counts are the
# network's totals so far (tracker.coordination.network)
COORDINATION_FIELDS = (
    "t_s",
    "vehicle_index",
    "gamma_s",
    "gamma_rate",
    "xi_s",
    "lag_s",
    "sent",
    "delivered",
    "lost",
)
MESSAGES = {
    "TrackerSample": TRACKER_FIELDS,
    "AircraftState": STATE_FIELDS,
    "NavigationSample": NAVIGATION_FIELDS,
    "CoordinationSample": COORDINATION_FIELDS,
}


def _build() -> dict[str, type]:
    from google.protobuf import descriptor_pb2, descriptor_pool, message_factory

    fdp = descriptor_pb2.FileDescriptorProto(
        name="uavtrack.proto", package=PACKAGE, syntax="proto3"
    )
    for name, names in MESSAGES.items():
        msg = fdp.message_type.add(name=name)
        for i, field in enumerate(names, start=1):
            msg.field.add(
                name=field,
                number=i,
                type=descriptor_pb2.FieldDescriptorProto.TYPE_DOUBLE,
                label=descriptor_pb2.FieldDescriptorProto.LABEL_OPTIONAL,
            )
    pool = descriptor_pool.DescriptorPool()
    pool.Add(fdp)
    return {
        n: message_factory.GetMessageClass(pool.FindMessageTypeByName(f"{PACKAGE}.{n}"))
        for n in MESSAGES
    }


_CLASSES: dict[str, type] = {}
_MSG_NAMES = {
    "TrackerSampleMsg",
    "AircraftStateMsg",
    "NavigationSampleMsg",
    "CoordinationSampleMsg",
}


def __getattr__(name: str) -> type:
    """``TrackerSampleMsg``, ``AircraftStateMsg``, ``NavigationSampleMsg``,
    ``CoordinationSampleMsg``: the message classes,
    built on first use (the flight's process needs only the field names above, not protobuf,
    which costs its start-up tens of ms to import)."""
    if name not in _MSG_NAMES:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    if not _CLASSES:
        _CLASSES.update(_build())
    return _CLASSES[name.removesuffix("Msg")]
