"""The planned path in the log: ``/reference/path`` and the metadata record ``reference_path``.

Written once, at t = 0 (a latched topic: one message, valid for the whole flight):
- ``/reference/path``: a ``foxglove.SceneUpdate`` with one entity in frame "ned" (x north,
  y east, z down, at the reference altitude): the path as a LINE_STRIP and a text label at
  each waypoint (or, for a path of pieces, where each piece starts), so Foxglove's 3D panel
  draws the plan under the flown track;
- metadata ``reference_path``: the same as JSON strings (``x_m``, ``y_m``: the drawn points;
  ``labels``: [[text, x, y], ...]; ``kind``: path | waypoints | segments), which ``replay``
  reads back (``read_reference_path``).
"""

from __future__ import annotations

import json

PATH_COLOR = (0.55, 0.55, 0.55, 1.0)
LABEL_COLOR = (1.0, 1.0, 1.0, 1.0)


def scene_update(x_m, y_m, z_m: float, labels: list[tuple[str, float, float]]) -> bytes:
    """The serialised SceneUpdate of the planned path (module docstring): built in the writer
    process (``tracker.log.sink``, from a PATH frame), so the flight never imports protobuf."""
    from foxglove_schemas_protobuf.LinePrimitive_pb2 import LinePrimitive
    from foxglove_schemas_protobuf.SceneUpdate_pb2 import SceneUpdate

    msg = SceneUpdate()
    e = msg.entities.add(frame_id="ned", id="reference_path")
    line = e.lines.add(type=LinePrimitive.LINE_STRIP, thickness=2.0, scale_invariant=True)
    line.pose.orientation.w = 1.0
    for x, y in zip(x_m, y_m, strict=True):
        line.points.add(x=float(x), y=float(y), z=z_m)
    line.color.r, line.color.g, line.color.b, line.color.a = PATH_COLOR
    for text, x, y in labels:
        t = e.texts.add(text=text, billboard=True, font_size=14.0, scale_invariant=True)
        t.pose.position.x, t.pose.position.y, t.pose.position.z = x, y, z_m
        t.pose.orientation.w = 1.0
        t.color.r, t.color.g, t.color.b, t.color.a = LABEL_COLOR
    return msg.SerializeToString()


def path_metadata(kind: str, x_m, y_m, labels: list[tuple[str, float, float]]) -> dict[str, str]:
    return {
        "kind": kind,
        "x_m": json.dumps([round(float(v), 3) for v in x_m]),
        "y_m": json.dumps([round(float(v), 3) for v in y_m]),
        "labels": json.dumps([[t, round(x, 3), round(y, 3)] for t, x, y in labels]),
    }


def scene_of_frame(payload: bytes) -> bytes:
    """A PATH frame's payload (``{"meta": path_metadata(...), "z_m": z}`` as JSON) as the
    SceneUpdate ``scene_update`` makes of it."""
    d = json.loads(payload)
    x, y, labels = read_reference_path(d["meta"])
    return scene_update(x, y, float(d["z_m"]), labels)


def read_reference_path(meta: dict[str, str] | None):
    """(x [m], y [m], labels) from the metadata record, or None (a log without one)."""
    if not meta or "x_m" not in meta:
        return None
    try:
        x, y = json.loads(meta["x_m"]), json.loads(meta["y_m"])
        labels = [(str(t), float(a), float(b)) for t, a, b in json.loads(meta.get("labels", "[]"))]
    except (ValueError, TypeError):
        return None
    return x, y, labels
