"""The scenario's ``trajectory`` section: ``segments`` (eq. 29's V_r(t), omega_r(t) pieces),
or a ``path`` of lines and arcs, or ``waypoints`` joined by fillets, with a ``speed`` and a
``repeat`` (``tracker.reference.mission``). Exactly one of the three forms.
"""

from __future__ import annotations

import functools
import math
from typing import Annotated, Literal

from pydantic import Field, StrictBool, StrictInt, model_validator

from tracker.config import AIRSPEED_MAX_MPS, Frozen
from tracker.reference.generator import Segment
from tracker.reference.mission import MARGIN_S, Mission, build_mission, segments_mission
from tracker.reference.timing import SpeedProfile
from tracker.reference.waypoints import waypoint_pieces
from tracker.sim.sections import MAX_DURATION_S, MAX_POSITION_M, MAX_TURN_RATE_RADPS, PoseSpec

MAX_REPEAT = 1000  # laps: a 10 h flight of 36 s laps
MIN_RADIUS_M = 1.0  # below it no aircraft here turns


class SegmentSpec(Frozen):
    duration_s: float = Field(gt=0, le=MAX_DURATION_S)
    v_r_mps: float = Field(gt=0, le=AIRSPEED_MAX_MPS)
    omega_r_radps: float = Field(0.0, ge=-MAX_TURN_RATE_RADPS, le=MAX_TURN_RATE_RADPS)
    v_r_end_mps: float | None = Field(None, gt=0, le=AIRSPEED_MAX_MPS)
    omega_r_end_radps: float | None = Field(None, ge=-MAX_TURN_RATE_RADPS, le=MAX_TURN_RATE_RADPS)

    def segment(self) -> Segment:
        return Segment(**self.model_dump())


class LineSpec(Frozen):
    length_m: float = Field(gt=0, le=MAX_POSITION_M)


class ArcSpec(Frozen):
    """An arc turning ``angle_deg`` (positive right, clockwise seen from above) on a circle of
    ``radius_m``."""

    radius_m: float = Field(ge=MIN_RADIUS_M, le=MAX_POSITION_M)
    angle_deg: float = Field(ge=-360, le=360)

    @model_validator(mode="after")
    def _turns(self) -> ArcSpec:
        if self.angle_deg == 0.0:
            raise ValueError("angle_deg: an arc turns (give a line for a straight piece)")
        return self


class PieceSpec(Frozen):
    """``{line: {length_m}}`` or ``{arc: {radius_m, angle_deg}}``."""

    line: LineSpec | None = None
    arc: ArcSpec | None = None

    @model_validator(mode="after")
    def _one(self) -> PieceSpec:
        if (self.line is None) == (self.arc is None):
            raise ValueError("a path piece is exactly one of line or arc")
        return self

    def piece(self) -> tuple[float, float, str]:
        """(length [m], curvature [1/m], label)."""
        if self.line is not None:
            return self.line.length_m, 0.0, f"line {self.line.length_m:g} m"
        a = self.arc
        kappa = math.copysign(1.0 / a.radius_m, a.angle_deg)
        label = f"arc {a.radius_m:g} m, {a.angle_deg:g} deg"
        return a.radius_m * math.radians(abs(a.angle_deg)), kappa, label


class SpeedKnotSpec(Frozen):
    s_m: float = Field(ge=0, le=100 * MAX_POSITION_M)
    v_r_mps: float = Field(gt=0, le=AIRSPEED_MAX_MPS)


class SpeedSpec(Frozen):
    """Exactly one: a constant ``v_r_mps``, the constant V_r that ends the path at
    ``arrive_at_s``, or a ``profile`` of V_r linear in arc length (held beyond its ends)."""

    v_r_mps: float | None = Field(None, gt=0, le=AIRSPEED_MAX_MPS)
    arrive_at_s: float | None = Field(None, gt=0, le=MAX_DURATION_S)
    profile: tuple[SpeedKnotSpec, ...] | None = Field(None, min_length=1)

    @model_validator(mode="after")
    def _one(self) -> SpeedSpec:
        given = [k for k in ("v_r_mps", "arrive_at_s", "profile") if getattr(self, k) is not None]
        if len(given) != 1:
            raise ValueError("give exactly one of v_r_mps, arrive_at_s or profile")
        if self.profile is not None:
            s = [k.s_m for k in self.profile]
            if s[0] != 0.0 or any(b <= a for a, b in zip(s, s[1:], strict=False)):
                raise ValueError("profile: the knots' s_m start at 0 and rise")
        return self

    def timing(self) -> SpeedProfile | float:
        if self.arrive_at_s is not None:
            return float(self.arrive_at_s)
        if self.v_r_mps is not None:
            return SpeedProfile([(0.0, self.v_r_mps)])
        return SpeedProfile([(k.s_m, k.v_r_mps) for k in self.profile])


class WaypointsSpec(Frozen):
    points: tuple[tuple[float, float], ...] = Field(min_length=2, max_length=10_000)
    fillet_radius_m: float = Field(ge=MIN_RADIUS_M, le=MAX_POSITION_M)

    @model_validator(mode="after")
    def _inside(self) -> WaypointsSpec:
        for i, p in enumerate(self.points):
            if max(abs(p[0]), abs(p[1])) > MAX_POSITION_M:
                raise ValueError(f"points[{i}]: beyond {MAX_POSITION_M:g} m of the origin")
        return self


class TrajectorySpec(Frozen):
    method: Literal["euler", "heun", "rk4"] = "rk4"  # the generator's, for segments
    fs_hz: float = Field(5.0, gt=0, le=1000.0)
    start: PoseSpec = PoseSpec()
    segments: tuple[SegmentSpec, ...] | None = Field(None, min_length=1)
    path: tuple[PieceSpec, ...] | None = Field(None, min_length=1, max_length=10_000)
    waypoints: WaypointsSpec | None = None
    # laps, or true: until duration_s (strict: YAML's 1 and true are not the same)
    repeat: StrictBool | Annotated[StrictInt, Field(ge=1, le=MAX_REPEAT)] = 1

    speed: SpeedSpec | None = None

    @model_validator(mode="after")
    def _one_form(self) -> TrajectorySpec:
        forms = [k for k in ("segments", "path", "waypoints") if getattr(self, k) is not None]
        if len(forms) != 1:
            raise ValueError("give exactly one of segments, path or waypoints")
        if self.segments is not None:
            for key, off in (
                ("speed", self.speed is None),
                ("repeat", self.repeat is not True and self.repeat == 1),
            ):
                if not off:
                    raise ValueError(f"{key}: applies to a path or waypoints, not to segments")
        elif self.speed is None:
            raise ValueError(f"speed: a {forms[0]} needs one ({{v_r_mps: 25}}, ...)")
        elif self.method != "rk4":
            raise ValueError(
                f"method: applies to segments (a {forms[0]}'s reference is in closed form)"
            )
        if self.repeat is False:
            raise ValueError("repeat: a number of laps, or true (until duration_s)")
        if self.waypoints is not None and self.start != PoseSpec():
            raise ValueError("start: a waypoints path starts at its first point")
        return self

    def segment_list(self, duration_s: float | None = None) -> list[Segment]:
        """The segments; for a path or waypoints, the (V_r, omega_r) pieces that fly it over
        ``duration_s`` (split where the curvature or the speed profile's slope changes: each
        one's V_r and omega_r extremes are at its ends, as ``reference_demand`` reads them)."""
        if self.segments is not None:
            return [s.segment() for s in self.segments]
        return _equivalent_segments(self.mission(duration_s), duration_s)

    def mission(self, duration_s: float) -> Mission:
        """The mission this section describes, flown for ``duration_s`` (cached)."""
        return _mission(self, duration_s)


@functools.lru_cache(maxsize=32)
def _mission(t: TrajectorySpec, duration_s: float) -> Mission:
    until = duration_s + MARGIN_S
    if t.segments is not None:
        start = (t.start.x_m, t.start.y_m, math.radians(t.start.psi_deg))
        return segments_mission(start, t.segment_list(), until)
    if t.path is not None:
        start = (t.start.x_m, t.start.y_m, math.radians(t.start.psi_deg))
        pieces, marks, kind, wps = [p.piece() for p in t.path], None, "path", ()
    else:
        w = t.waypoints
        start, pieces, marks = waypoint_pieces(w.points, w.fillet_radius_m)
        kind, wps = "waypoints", tuple(w.points)
    return build_mission(start, pieces, t.repeat, t.speed.timing(), until, kind, marks, wps)


def _equivalent_segments(m: Mission, duration_s: float) -> list[Segment]:
    g, timing = m.geometry, m.timing
    s_end = (
        float(timing.s_at(duration_s))
        if m.end_s_m is None
        else min(m.end_s_m, float(timing.s_at(duration_s)))
    )
    cuts = sorted(
        {0.0, s_end}
        | {float(s) for s in g.s0_m[1:-1] if 0.0 < s < s_end}
        | {float(s) for s in timing.s_m if 0.0 < s < s_end}
    )
    out = []
    for a, b in zip(cuts, cuts[1:], strict=False):
        kappa = float(g.kappa_1pm[g.piece_at(0.5 * (a + b))])
        t_a, t_b = float(timing.t_at(a)), float(timing.t_at(b))
        if t_b - t_a <= 0.0:
            continue
        v_a, v_b = float(timing.v_at_s(a)), float(timing.v_at_s(b))
        out.append(Segment(t_b - t_a, v_a, v_a * kappa, v_b, v_b * kappa))
    return out or [Segment(duration_s, float(timing.v_at_s(0.0)), 0.0)]
