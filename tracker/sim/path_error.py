"""Path errors: how far the aircraft is from the reference PATH, and how late on it.

The trajectory error (eq. 8) measures the distance to the reference POINT of the same
instant; a path-following law follows the path instead and lags or leads the schedule. Against
the mission's exact geometry (``tracker.reference.mission``: lines and arcs in closed form,
a ``segments`` reference's own path drawn once), for each control sample:

- cross-track: the signed distance to the foot of the perpendicular, positive right of the
  path, searched within +-WINDOW_S of flight around the point scheduled at that instant (so
  laps that overlap and paths that cross are not confused);
- along-track: the arc length from the aircraft's foot to the scheduled point, s(t) -
  s(foot), positive with the reference ahead (the aircraft late): no saturation on a circle;
- the time each mark (a leg's start, a waypoint, the path's end) is passed: the first instant
  the foot's arc length reaches the mark's (interpolated between samples: the aircraft
  crosses the path's normal there), against the time the schedule reaches it.

One vectorised pass over the samples per piece in the window (``PathGeometry.nearest_many``):
O(N), no k-d tree.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

from tracker.reference.mission import Mission

WINDOW_S = 60.0  # as the path-following laws' default search window


class PathErrors(NamedTuple):
    cross_m: np.ndarray  # signed, positive right of the path
    along_m: np.ndarray  # s(t) - s(foot): positive with the reference ahead
    s_foot_m: np.ndarray
    s_ref_m: np.ndarray


@dataclass(frozen=True)
class MarkPass:
    """When the aircraft passed a mark of the mission, against the schedule."""

    label: str
    kind: str  # "leg" | "waypoint" | "end"
    s_m: float
    t_scheduled_s: float
    t_passed_s: float | None  # None: not reached in the flight
    error_s: float | None  # t_passed - t_scheduled: positive late


def path_errors(
    mission: Mission, t_s: np.ndarray, x_m: np.ndarray, y_m: np.ndarray, window_s: float = WINDOW_S
) -> PathErrors:
    """Cross-track and along-track errors of the positions (x, y) at the times t (module
    docstring)."""
    t = np.asarray(t_s, float)
    s_ref = np.asarray(mission.s_at(t), float).reshape(t.shape)
    feet = mission.geometry.nearest_many(x_m, y_m, s_ref, mission.window_m(window_s))
    return PathErrors(feet.cross_m, s_ref - feet.s_m, feet.s_m, s_ref)


def mark_passes(mission: Mission, t_s: np.ndarray, s_foot_m: np.ndarray) -> list[MarkPass]:
    """The time each mark was passed (module docstring): the first sample whose foot reached
    the mark's arc length, interpolated linearly with the previous one."""
    t, s = np.asarray(t_s, float), np.asarray(s_foot_m, float)
    if t.size == 0:
        return []
    reached = np.maximum.accumulate(s)  # the farthest the foot has come by each sample
    s_marks = np.array([m.s_m for m in mission.marks], float)
    t_marks = np.atleast_1d(mission.timing.t_at(s_marks)).tolist()
    idx = np.searchsorted(reached, s_marks, side="left").tolist()
    out = []
    for m, t_sched, i in zip(mission.marks, t_marks, idx, strict=True):
        if i >= t.size:
            out.append(MarkPass(m.label, m.kind, m.s_m, t_sched, None, None))
            continue
        if i == 0:
            t_pass = float(t[0])
        else:
            s0, s1 = reached[i - 1], reached[i]
            f = (m.s_m - s0) / (s1 - s0) if s1 > s0 else 1.0
            t_pass = float(t[i - 1] + f * (t[i] - t[i - 1]))
        out.append(MarkPass(m.label, m.kind, m.s_m, t_sched, t_pass, t_pass - t_sched))
    return out


def arrival_error_s(mission: Mission, passes: list[MarkPass]) -> float:
    """The arrival-time error at the path's end [s]: NaN where the path has no end in the
    flight (a ``segments`` reference, ``repeat: true``) or the aircraft did not reach it."""
    end = mission.end_s_m
    at_end = [p for p in passes if end is not None and abs(p.s_m - end) <= 1e-9 * max(1.0, end)]
    if not at_end or at_end[-1].error_s is None:
        return math.nan
    return at_end[-1].error_s
