"""The MCAP writer process: reads framed records on stdin, writes one MCAP file.

The flight runs in one process and JSBSim's ``run()`` holds the GIL, so everything a log
message costs beyond copying its numbers (protobuf encoding, quaternions, the MCAP library's
record framing, indexes, statistics and zstd chunks) is done here, fed through a pipe by
``tracker.log.writer.McapLogger``; with a second core free it costs the flight nothing. The file
is finalised (summary, index, footer) when stdin ends, however the flight ended: normally, by
Ctrl-C (this process runs in its own session and waits for its input to end), by a crash, or
by the flight process being killed.

Frame: ``<B kind><H topic index><Q t_ns><I length>`` then ``length`` payload bytes; the topic
index is the position in ``TOPICS``. Kinds (payload doubles are little-endian float64):
  PROTOBUF   an encoded protobuf message, written as it is
  DOUBLES    the fields of an all-double message (uavtrack.*) in field order
  POSE       x, y, z, phi, theta, psi in frame "ned": a foxglove.PoseInFrame
  TRANSFORM  the same six: a foxglove.FrameTransform "ned" -> "aircraft"
  METADATA   a JSON object {"name": str, "data": {str: str}} (topic and time unused)
  POSE_TF    the same six: the PoseInFrame on the frame's topic (an ``.../aircraft/pose``),
             then the FrameTransform on that vehicle's tf topic at the same time (one frame and
             one quaternion for the two messages)
  EVENT      a JSON object {"level": one of LEVELS, "message": str, "name": str}: a foxglove.Log
             stamped with the frame's time
  PATH       a JSON object {"meta": the reference_path record, "z_m": z}: the planned path as
             a foxglove.SceneUpdate (``tracker.log.path_record``)
Usage: ``python -m tracker.log.sink OUT.mcap [ID,...]`` (a fleet's vehicle ids): writes READY
on stdout once set up, exits 0 once the file is finalised, or EXIT_UNWRITTEN (the reason on
stdout, no traceback) if the file system refused it. The topic index of a frame is the position
in ``topics_for(ids)`` (``TOPICS`` for one vehicle).
"""

from __future__ import annotations

import contextlib
import json
import os
import signal
import struct
import sys
from collections.abc import Callable
from typing import BinaryIO

from tracker.angles import quat_from_euler
from tracker.log.message_adder import message_adder
from tracker.log.path_record import scene_of_frame
from tracker.log.wire import PoseEncoder, TransformEncoder, doubles_encoder
from tracker.peak_rss import report_at_exit
from tracker.subproc import exit_now

FRAME = struct.Struct("<BHQI")
KIND_PROTOBUF, KIND_DOUBLES, KIND_POSE, KIND_TRANSFORM, KIND_METADATA, KIND_POSE_TF = range(6)
KIND_EVENT, KIND_PATH = 6, 7
POSE_DOUBLES = 6  # x, y, z, phi, theta, psi: the payload of POSE and TRANSFORM frames
_POSE = struct.Struct(f"<{POSE_DOUBLES}d")
READY = b"R"
# the exit status when the file could not be written (OSError: no space, the folder gone); the
# reason (its strerror) follows READY on stdout, and nothing goes to stderr
EXIT_UNWRITTEN = 3
CHUNK_BYTES = 256 * 1024  # a hard kill of this process loses at most the open chunk
# the topics' names in index order (``topic_classes`` gives their message classes): the frame
# protocol needs only the names and their order, so the flight's process, which writes frames,
# never imports protobuf
TOPICS: tuple[str, ...] = (
    "/tracker",  # uavtrack.TrackerSample
    "/aircraft/state",  # uavtrack.AircraftState
    "/aircraft/pose",  # foxglove.PoseInFrame
    "/reference/pose",  # foxglove.PoseInFrame
    "/tf",  # foxglove.FrameTransform
    "/events",  # foxglove.Log
    "/navigation",  # uavtrack.NavigationSample; appended: the topic index of every other stays
    "/reference/path",  # foxglove.SceneUpdate, once at t = 0: the planned path (path_record)
)
LEVELS = ("debug", "info", "warning", "error")  # an EVENT's level, as foxglove.Log has them


def _classes() -> dict[str, type]:
    """{a topic's own name (a fleet vehicle's without its ``/<id>`` prefix): its class}."""
    from foxglove_schemas_protobuf.FrameTransform_pb2 import FrameTransform
    from foxglove_schemas_protobuf.Log_pb2 import Log
    from foxglove_schemas_protobuf.PoseInFrame_pb2 import PoseInFrame
    from foxglove_schemas_protobuf.SceneUpdate_pb2 import SceneUpdate

    from tracker.log import schema

    return {
        "/tracker": schema.TrackerSampleMsg,
        "/aircraft/state": schema.AircraftStateMsg,
        "/aircraft/pose": PoseInFrame,
        "/reference/pose": PoseInFrame,
        "/tf": FrameTransform,
        "/events": Log,
        "/navigation": schema.NavigationSampleMsg,
        "/reference/path": SceneUpdate,
        "/coordination": schema.CoordinationSampleMsg,
    }


def topic_classes(topics: tuple[str, ...] = TOPICS) -> dict[str, type]:
    """{topic: the protobuf message class of its messages}, in the order of ``topics`` (a
    fleet's ``/uav1/tracker`` is a ``/tracker``)."""
    classes = _classes()
    return {t: classes.get(t) or classes["/" + t.split("/", 2)[2]] for t in topics}


TOPIC_INDEX = {topic: i for i, topic in enumerate(TOPICS)}
VEHICLE_TOPICS = ("/tracker", "/aircraft/state", "/aircraft/pose", "/reference/pose", "/tf")
VEHICLE_TOPICS += ("/navigation", "/reference/path")


def topics_for(vehicles: tuple[str, ...] = ()) -> tuple[str, ...]:
    """The log's topics: today's for one vehicle; for a fleet, the shared ``/tf`` (world ->
    ned), ``/events`` and ``/coordination``, then each vehicle's under its id (``/uav1/tracker``,
    ...; its ``/uav1/tf`` moves frame ``uav1``)."""
    if not vehicles:
        return TOPICS
    return ("/tf", "/events", "/coordination") + tuple(
        f"/{v}{t}" for v in vehicles for t in VEHICLE_TOPICS
    )


def child_frame(topic: str) -> str:
    """The frame a topic's transforms move: ``aircraft`` on /tf, the vehicle's id on its own."""
    return "aircraft" if topic == "/tf" else topic.split("/")[1]


def tf_of_pose(topics: tuple[str, ...]) -> dict[int, int]:
    """The tf topic index of each ``.../aircraft/pose`` topic index (a POSE_TF frame's two
    channels): ``/aircraft/pose`` -> ``/tf``, ``/uav1/aircraft/pose`` -> ``/uav1/tf``."""
    index = {t: i for i, t in enumerate(topics)}
    suffix = "/aircraft/pose"
    return {
        i: index[t.removesuffix(suffix) + "/tf"] for t, i in index.items() if t.endswith(suffix)
    }


def frame(kind: int, topic_index: int, t_ns: int, payload: bytes) -> bytes:
    return FRAME.pack(kind, topic_index, t_ns, len(payload)) + payload


class _Encoders:
    """Payload -> protobuf bytes, per frame kind (and topic, for DOUBLES)."""

    def __init__(self, topics: tuple[str, ...] = TOPICS) -> None:
        from foxglove_schemas_protobuf.FrameTransform_pb2 import FrameTransform
        from foxglove_schemas_protobuf.Log_pb2 import Log

        self._doubles = {}
        self._tf = {}
        for index, (topic, cls) in enumerate(topic_classes(topics).items()):
            fields = cls.DESCRIPTOR.fields
            if all(f.type == f.TYPE_DOUBLE for f in fields):
                n = len(fields)
                self._doubles[index] = (struct.Struct(f"<{n}d").unpack, doubles_encoder(n))
            if cls is FrameTransform:
                self._tf[index] = TransformEncoder("ned", child_frame(topic)).encode
        self._pose = PoseEncoder("ned").encode
        self._log = Log
        self._levels = {name: getattr(Log, name.upper()) for name in LEVELS}

    def encode(self, kind: int, index: int, t_ns: int, payload: bytes) -> bytes:
        if kind == KIND_DOUBLES:
            unpack, enc = self._doubles[index]
            return enc(unpack(payload))
        if kind == KIND_PROTOBUF:
            return payload
        if kind == KIND_PATH:
            return scene_of_frame(payload)
        if kind == KIND_EVENT:
            event = json.loads(payload)
            level, message, name = self._levels[event["level"]], event["message"], event["name"]
            log = self._log(level=level, message=message, name=name)
            log.timestamp.FromNanoseconds(t_ns)
            return log.SerializeToString()
        x, y, z, phi, theta, psi = _POSE.unpack(payload)
        q = quat_from_euler(phi, theta, psi)
        if kind == KIND_POSE:
            return self._pose(t_ns, (x, y, z), q)
        if kind == KIND_TRANSFORM:
            return self._tf[index](t_ns, (x, y, z), q)
        raise ValueError(f"unknown frame kind {kind}")

    def pose_and_transform(self, t_ns: int, payload: bytes, tf: int) -> tuple[bytes, bytes]:
        """A POSE_TF frame's two messages: the PoseInFrame and the FrameTransform of the tf
        topic index ``tf``."""
        x, y, z, phi, theta, psi = _POSE.unpack(payload)
        q = quat_from_euler(phi, theta, psi)
        return self._pose(t_ns, (x, y, z), q), self._tf[tf](t_ns, (x, y, z), q)


def _opened(out: str | BinaryIO):
    """A file opened for writing (closed after), or the caller's stream (left open)."""
    return open(out, "wb") if isinstance(out, str) else contextlib.nullcontext(out)  # noqa: SIM115


def sink(
    stream: BinaryIO,
    out_path: str | BinaryIO,
    ready: Callable[[], None] | None = None,
    vehicles: tuple[str, ...] = (),
) -> int:
    """Copy framed records from ``stream`` into ``out_path`` (a file name, or a binary stream
    such as ``io.BytesIO``: a log held in memory) until EOF; messages written. ``ready`` is
    called once the file is open and its channels registered; ``vehicles``: the ids of a
    fleet's vehicles (``topics_for``)."""
    from mcap.well_known import MessageEncoding
    from mcap.writer import CompressionType, Writer
    from mcap_protobuf.schema import register_schema

    n = 0
    topics = topics_for(vehicles)
    encoders, tf_of = _Encoders(topics), tf_of_pose(topics)
    with _opened(out_path) as f:
        w = Writer(f, chunk_size=CHUNK_BYTES, compression=CompressionType.ZSTD)
        w.start(library="uavtrack-sim")
        schemas: dict[str, int] = {}
        channels = []
        for topic, cls in topic_classes(topics).items():
            name = cls.DESCRIPTOR.full_name
            if name not in schemas:
                schemas[name] = register_schema(w, cls)
            channels.append(
                w.register_channel(topic, MessageEncoding.Protobuf, schema_id=schemas[name])
            )
        if ready is not None:
            ready()
        add, encode, read = message_adder(w), encoders.encode, stream.read
        unpack, size = FRAME.unpack, FRAME.size
        try:
            while len(head := read(size)) == size:
                kind, index, t_ns, length = unpack(head)
                payload = read(length)
                if len(payload) < length:  # the flight died mid-frame: keep what is whole
                    break
                if kind == KIND_METADATA:
                    meta = json.loads(payload)
                    w.add_metadata(meta["name"], meta["data"])
                elif kind == KIND_POSE_TF:
                    tf_index = tf_of[index]
                    pose, tf = encoders.pose_and_transform(t_ns, payload, tf_index)
                    add(channels[index], t_ns, pose)
                    add(channels[tf_index], t_ns, tf)
                    n += 2
                else:
                    add(channels[index], t_ns, encode(kind, index, t_ns, payload))
                    n += 1
        finally:
            w.finish()
    return n


def main(argv: list[str] | None = None) -> int:
    args = sys.argv[1:] if argv is None else argv
    if len(args) not in (1, 2):
        print("usage: python -m tracker.log.sink OUT.mcap [VEHICLE,...]", file=sys.stderr)
        return 2
    vehicles = tuple(args[1].split(",")) if len(args) == 2 else ()
    report_at_exit("mcap_sink")  # for `uavtrack-sim bench` (only with its variable set)
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # when started by hand: stdin ends us
    try:
        sink(sys.stdin.buffer, args[0], ready=_say_ready, vehicles=vehicles)
    except OSError as exc:  # a full disk, a folder gone: the flight says so, in its one line
        _say(f"{exc.strerror or exc}".encode())
        return EXIT_UNWRITTEN
    return 0


def _say_ready() -> None:
    """One byte on stdout: the writer is set up (``McapLogger.wait_ready`` reads it)."""
    _say(READY)


def _say(data: bytes) -> None:
    """``data`` on stdout, to the flight. If the flight is already gone, nobody reads it:
    stdout goes to /dev/null (so neither this write nor the flush at exit prints a BrokenPipe
    traceback) and the file is still finalised."""
    try:
        sys.stdout.buffer.write(data)
        sys.stdout.buffer.flush()
    except BrokenPipeError:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        os.close(devnull)


if __name__ == "__main__":
    exit_now(main())  # its file is closed: the one waiting for it need not wait more
