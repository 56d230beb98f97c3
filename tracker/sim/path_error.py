"""Path errors: how far the aircraft is from the reference PATH, and how late on it.

The trajectory error (eq. 8) measures the distance to the reference POINT of the same
instant; a path-following law follows the path instead and lags or leads the schedule. Against
the mission's exact geometry (``tracker.reference.mission``: lines and arcs in closed form,
a ``segments`` reference's own path drawn once), for each control sample:

- cross-track: the signed distance to the foot of the perpendicular, positive right of the
  path, searched within +-WINDOW_S of flight around the point scheduled at that instant (so
  laps that overlap and paths that cross are not confused); an aircraft that has fallen
  farther behind (or run ahead) than half of it is followed by its lag the sample before;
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
JUMP = 0.1  # of the window: the lag jumping more than this in a sample is a lost lap
MAX_PASSES = 50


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
    x, y = np.asarray(x_m, float), np.asarray(y_m, float)
    s_ref = np.asarray(mission.s_at(t), float).reshape(t.shape)
    w = mission.window_m(window_s)
    feet = mission.geometry.nearest_many(x, y, s_ref, w)
    s_foot, cross = feet.s_m.copy(), feet.cross_m.copy()
    # The lag s_ref - s_foot moves by metres a sample: where it jumps, the aircraft has fallen
    # (or run) so far from the schedule that the window's other end (a lap ahead, another
    # branch) became nearer in s. From there on the search follows the lag the sample before
    # had; a jump that the new search finds again is the path's own (a corner cut) and stays.
    start = 1
    for _ in range(MAX_PASSES):
        lag = s_ref - s_foot
        jumps = np.flatnonzero(np.abs(np.diff(lag[start - 1 :])) > JUMP * w)
        if not jumps.size:
            break
        j = start + int(jumps[0])
        redo = mission.geometry.nearest_many(x[j:], y[j:], s_ref[j:] - lag[j - 1], w)
        if abs((s_ref[j] - redo.s_m[0]) - lag[j - 1]) <= JUMP * w:
            s_foot[j:], cross[j:] = redo.s_m, redo.cross_m
        start = j + 1
    return PathErrors(cross, s_ref - s_foot, s_foot, s_ref)


def mark_passes(mission: Mission, t_s: np.ndarray, s_foot_m: np.ndarray) -> list[MarkPass]:
    """The time each mark was passed (module docstring): the first sample whose foot reached
    the mark's arc length, interpolated linearly with the previous one. A mark neither passed
    nor due within the flight (the laps of ``repeat: true`` drawn beyond it) is left out."""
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
            if t_sched <= t[-1]:  # due, and not reached: late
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
