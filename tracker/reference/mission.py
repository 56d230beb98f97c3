"""A mission: a path's geometry, its timing, and the marks it is judged at.

Built from a scenario's ``trajectory`` in one of three forms (``tracker.sim.sections``):
``path`` (lines and arcs from a start pose), ``waypoints`` (lines between points joined by
tangent fillets), or ``segments`` (eq. 29's V_r(t), omega_r(t) pieces, whose path is drawn
once: constant pieces are arcs, ramps are integrated finely). The reference pose at time t is
then closed form: s = s(t) from the timing, (x_r, y_r, psi_r) the path's pose at s, V_r from
the timing and omega_r = V_r kappa(s) (eqs. 5-7 hold exactly: x_r' = V_r cos psi_r, ...).

The object is small and frozen: ``pose_at_t``, ``s_at``, ``nearest``, ``point_ahead``,
``geometry.pose_at(s)``, ``length_m``, and the ``marks`` (legs entered, waypoints passed) with
their arc lengths.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from tracker.messages import ReferencePose
from tracker.reference.geometry import PathGeometry, PathPoint
from tracker.reference.timing import SegmentTiming, SpeedProfile

CLOSE_M = 1e-6  # a circuit closes when its end is this near its start (and on its course)
CLOSE_RAD = 1e-9
MAX_DRAWN = 2_000  # points of the drawn path (log, replay): ~60 kB written at t = 0
MARGIN_S = 120.0  # the path is drawn this far beyond the flight (look-ahead at the end)


@dataclass(frozen=True)
class Mark:
    """A place on the path the flight is timed at: a leg's start, a waypoint, the end."""

    label: str
    s_m: float
    kind: str  # "leg" | "waypoint" | "end"


@dataclass(frozen=True, eq=False)
class Mission:
    geometry: PathGeometry
    timing: SpeedProfile | SegmentTiming
    marks: tuple[Mark, ...]
    kind: str  # "path" | "waypoints" | "segments"
    end_s_m: float | None  # where the path ends (None: it does not, in this flight)
    waypoints: tuple[tuple[float, float], ...] = ()
    lap_m: float | None = None  # a circuit's length, where the path repeats one

    @property
    def length_m(self) -> float:
        return self.geometry.length_m

    @property
    def v_max_mps(self) -> float:
        return self.timing.v_range_mps[1]

    def s_at(self, t_s):
        """The scheduled point's arc length at t [m]."""
        return self.timing.s_at(t_s)

    def pose_at_t(self, t_s: float) -> ReferencePose:
        """The reference pose at t in closed form (module docstring)."""
        s = self.timing.s_at(t_s)
        v = float(self.timing.v_at(t_s))
        x, y, chi, kappa = self.geometry.pose_at(s)
        return ReferencePose(t_s, x, y, chi, v, v * kappa)

    def window_m(self, window_s: float) -> float:
        return window_s * self.v_max_mps

    def nearest(self, x_m: float, y_m: float, t_s: float, window_s: float) -> PathPoint:
        """The foot of (x, y) searched within +-window_s of flight at the fastest V_r around
        the point scheduled at t (``PathGeometry.nearest``)."""
        return self.geometry.nearest(x_m, y_m, self.timing.s_at(t_s), self.window_m(window_s))

    def point_ahead(self, x_m: float, y_m: float, foot: PathPoint, dist_m: float):
        return self.geometry.point_ahead(x_m, y_m, foot, dist_m)

    def drawn_to_m(self, duration_s: float) -> float:
        """How much of the path a flight of ``duration_s`` plans: all of a path that ends,
        one circuit of a repeated one, or as far as the schedule gets (``segments``)."""
        s = float(self.timing.s_at(duration_s)) if self.end_s_m is None else self.end_s_m
        for cap in (self.end_s_m, self.lap_m):
            if cap is not None:
                s = min(s, cap)
        return max(s, 1e-9)

    def polyline(self, s_end_m: float, step_m: float = 5.0, turn_rad: float = 0.02):
        """(x, y) points of the path from s = 0 to ``s_end_m`` for drawing: every ``step_m``
        and at most ``turn_rad`` of turn apart, at most MAX_DRAWN points: a longer path is
        drawn only that far (the laps of a long flight on one circle are one drawing)."""
        k = float(np.abs(self.geometry.kappa_1pm).max())
        step = min(step_m, turn_rad / k) if k > 0 else step_m
        s_end_m = min(s_end_m, (MAX_DRAWN - 1) * step) if k > 0 else s_end_m
        n = min(MAX_DRAWN - 1, max(1, math.ceil(s_end_m / step)))
        x, y, _ = self.geometry.poses_at(np.linspace(0.0, s_end_m, n + 1))
        return x, y

    def mark_points(self) -> list[tuple[str, float, float]]:
        """(label, x, y) of the waypoints (or, without, of the marks of the first circuit)."""
        if self.waypoints:
            return [(f"WP{i + 1}", float(p[0]), float(p[1])) for i, p in enumerate(self.waypoints)]
        cap = self.lap_m if self.lap_m is not None else math.inf
        out = []
        for m in self.marks:
            if m.s_m < cap - 1e-9 or m.kind == "end":
                x, y, _, _ = self.geometry.pose_at(m.s_m)
                out.append((m.label.split(" (")[0], x, y))  # "piece 2", "end of the path"
        return out


def _closed(g: PathGeometry, x0: float, y0: float, chi0: float) -> bool:
    x, y, chi, _ = g.pose_at(g.length_m)
    turn = math.remainder(chi - chi0, 2 * math.pi)
    return math.hypot(x - x0, y - y0) <= CLOSE_M * max(1.0, g.length_m) and abs(turn) < CLOSE_RAD


def laps_needed(lap_m: float, profile_v_max_mps: float, until_s: float) -> int:
    """Laps enough to last ``until_s`` at the fastest speed."""
    return max(1, math.ceil(profile_v_max_mps * until_s / lap_m) + 1)


def build_mission(
    start: tuple[float, float, float],
    pieces: Sequence[tuple[float, float, str]],
    repeat: int | bool,
    speed: SpeedProfile | float,
    until_s: float,
    kind: str = "path",
    marks_of_lap: Sequence[Mark] | None = None,
    waypoints: tuple[tuple[float, float], ...] = (),
) -> Mission:
    """A ``path`` or ``waypoints`` mission from (length, curvature, label) pieces.

    ``speed``: a profile, or an arrival time (float, seconds) for the whole path and its
    repeats. ``repeat``: laps of a closed circuit (True: enough to last ``until_s``). Raises
    ValueError naming the key when the circuit does not close or an arrival time cannot be
    kept."""
    x0, y0, chi0 = start
    lap = PathGeometry.from_pieces(x0, y0, chi0, [(p[0], p[1]) for p in pieces])
    if (repeat is True or repeat > 1) and not _closed(lap, x0, y0, chi0):
        x, y, chi, _ = lap.pose_at(lap.length_m)
        raise ValueError(
            f"trajectory.repeat: the path does not close: it ends at ({x:.6g}, {y:.6g}) m on "
            f"course {math.degrees(chi) % 360:.6g} deg, and starts at ({x0:g}, {y0:g}) m on "
            f"{math.degrees(chi0) % 360:g} deg"
        )
    if isinstance(speed, float | int):
        if repeat is True:
            raise ValueError(
                "trajectory.speed.arrive_at_s: needs a path that ends (repeat is true)"
            )
        speed = SpeedProfile([(0.0, int(repeat) * lap.length_m / float(speed))])
    laps = (
        laps_needed(lap.length_m, speed.v_range_mps[1], until_s) if repeat is True else int(repeat)
    )
    geo = PathGeometry.from_pieces(x0, y0, chi0, [(p[0], p[1]) for p in pieces] * laps)
    lap_marks = marks_of_lap if marks_of_lap is not None else _piece_marks(pieces)
    marks = []
    for n in range(laps):
        tag = f", lap {n + 1}" if laps > 1 else ""
        marks += [Mark(m.label + tag, m.s_m + n * lap.length_m, m.kind) for m in lap_marks]
    end = None if repeat is True else geo.length_m
    if end is not None and kind != "waypoints":  # there the last waypoint is the end
        marks.append(Mark("end of the path", end, "end"))
    return Mission(geo, speed, tuple(marks), kind, end, waypoints, lap.length_m)


def _piece_marks(pieces: Sequence[tuple[float, float, str]]) -> list[Mark]:
    out, s = [], 0.0
    for i, (length, _, label) in enumerate(pieces):
        out.append(Mark(f"piece {i + 1} ({label})", s, "leg"))
        s += length
    return out


def segments_mission(
    start: tuple[float, float, float], segments, until_s: float, step_s: float = 0.5
) -> Mission:
    """The exact geometry of a ``segments`` reference (``tracker.reference.timing``) over the
    flight and ``until_s`` beyond the last segment's end; a mark where each segment starts."""
    from tracker.reference.timing import segment_pieces

    timing = SegmentTiming(segments)
    total_s = float(timing.t0_s[-1])
    pieces = segment_pieces(segments, max(until_s - total_s, 0.0), step_s)
    geo = PathGeometry.from_pieces(*start, pieces)
    marks = tuple(
        Mark(f"segment {i + 1}", float(timing.s0_m[i]), "leg") for i in range(len(segments))
    )
    return Mission(geo, timing, marks, "segments", None)


class MissionGenerator:
    """Streams a mission's reference poses at f_s on the tick clock t_k = k / f_s, the
    interface of ``tracker.reference.generator.ReferenceGenerator`` (eq. 29's role), each pose
    in closed form instead of integrated."""

    def __init__(self, mission: Mission, fs_hz: float):
        if not fs_hz > 0:
            raise ValueError(f"fs_hz must be positive, got {fs_hz}")
        self.mission = mission
        self.fs_hz = fs_hz
        self.dt_s = 1.0 / fs_hz
        self.k = 0

    def pose(self) -> ReferencePose:
        return self.mission.pose_at_t(self.k * self.dt_s)

    def advance(self, n: int = 1) -> ReferencePose:
        self.k += n
        return self.pose()
