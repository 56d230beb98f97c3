"""Waypoints to a path: lines between the points, joined by tangent arcs (fillets) of radius R.

At an interior waypoint the course turns by Delta (positive right); the fillet of radius R
tangent to both legs starts and ends R tan(|Delta| / 2) from the waypoint, and its midpoint,
the point of the path nearest the waypoint, is where the waypoint counts as passed. Each leg
must hold the tangent lengths of the fillets at both its ends: one that does not fit (or a
reversal, Delta = 180 deg, which no fillet can round) is refused naming the waypoint.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

from tracker.reference.mission import Mark

FIT_M = 1e-9  # a fillet fits when its tangents use the leg to within this


def waypoint_pieces(points: Sequence[Sequence[float]], radius_m: float):
    """(start pose (x, y, course), (length, curvature, label) pieces, waypoint marks) of the
    filleted path through ``points`` (``[x_m, y_m]`` each); ValueError naming the waypoint."""
    pts = [(float(p[0]), float(p[1])) for p in points]
    legs = []
    for i in range(len(pts) - 1):
        dx, dy = pts[i + 1][0] - pts[i][0], pts[i + 1][1] - pts[i][1]
        if math.hypot(dx, dy) == 0.0:
            raise ValueError(
                f"trajectory.waypoints.points: waypoints {i + 1} and {i + 2} are the same point"
            )
        legs.append((math.hypot(dx, dy), math.atan2(dy, dx)))
    turns = [math.remainder(legs[i][1] - legs[i - 1][1], 2 * math.pi) for i in range(1, len(legs))]
    tangent = [0.0] + [radius_m * math.tan(0.5 * abs(t)) for t in turns] + [0.0]
    for k, t in enumerate(turns, start=2):  # waypoint numbers from 1
        if abs(abs(t) - math.pi) < 1e-9:
            raise ValueError(
                f"trajectory.waypoints: the path reverses at waypoint {k} {list(pts[k - 1])}: no "
                "fillet can round a 180 deg turn"
            )
    for i, (length, _) in enumerate(legs):
        need = tangent[i] + tangent[i + 1]
        if need > length + FIT_M:
            k = i + 2 if tangent[i + 1] >= tangent[i] else i + 1
            raise ValueError(
                f"trajectory.waypoints.fillet_radius_m: the {radius_m:g} m fillet at waypoint "
                f"{k} {list(pts[k - 1])} does not fit: the leg from waypoint {i + 1} to "
                f"{i + 2} is {length:.6g} m and its fillets need {need:.6g} m of it"
            )
    pieces, marks, s = [], [Mark("waypoint 1", 0.0, "waypoint")], 0.0
    for i, (length, _) in enumerate(legs):
        straight = length - tangent[i] - tangent[i + 1]
        if straight > FIT_M:
            pieces.append((straight, 0.0, f"leg {i + 1}"))
            s += straight
        if i < len(turns) and turns[i] != 0.0:
            arc = radius_m * abs(turns[i])
            pieces.append((arc, math.copysign(1.0 / radius_m, turns[i]), f"fillet {i + 2}"))
            marks.append(Mark(f"waypoint {i + 2}", s + 0.5 * arc, "waypoint"))
            s += arc
        elif i < len(turns):
            marks.append(Mark(f"waypoint {i + 2}", s, "waypoint"))
    marks.append(Mark(f"waypoint {len(pts)}", s, "waypoint"))
    return (pts[0][0], pts[0][1], legs[0][1]), pieces, marks
