"""What a fleet is judged by, from its recorded truth (pure functions, no JSBSim, no I/O).

- arrival time of a vehicle: when its true position first passes its path's end, i.e. the
  line through the end point across the end heading (between control samples by linear
  interpolation), counted only within ``window_m`` of the end point;
- ``arrival_spread_s``: the latest arrival minus the earliest (None if one never arrives);
- coordination error: max_ij |xi_i - xi_j| at each control sample with t >= t_settle_s, its
  rms and max (xi: the coordination state, the virtual time of each vehicle's progress;
  ``tracker.coordination.virtual_time``);
- minimum separation: the smallest 3D distance between two vehicles, between control samples
  by the closest approach of straight segments, with its time and the pair;
- verdict: ``lost`` if a vehicle ended its flight early or lost its track, ``coordinated``
  if every vehicle arrived within ``arrival_tolerance_s`` of the others, else
  ``not_coordinated``.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass

import numpy as np

COORDINATED, NOT_COORDINATED, LOST = "coordinated", "not_coordinated", "lost"


def arrival_time_s(
    t_s: np.ndarray, x_m: np.ndarray, y_m: np.ndarray, end: tuple, window_m: float
) -> float | None:
    """The first time the track crosses the end line forward within ``window_m`` of the end
    point ``end`` = (x, y, psi, ...); None if it never does."""
    xe, ye, psi = end[0], end[1], end[2]
    c, s = math.cos(psi), math.sin(psi)
    dx, dy = x_m - xe, y_m - ye
    ahead = c * dx + s * dy  # past the end line: >= 0
    across = -s * dx + c * dy
    cross = np.nonzero((ahead[:-1] < 0) & (ahead[1:] >= 0))[0]
    for i in cross:
        f = -ahead[i] / (ahead[i + 1] - ahead[i])
        if abs(across[i] + f * (across[i + 1] - across[i])) <= window_m:
            return float(t_s[i] + f * (t_s[i + 1] - t_s[i]))
    return None


def coordination_error(
    t_s: np.ndarray, xi_s: np.ndarray, alive: np.ndarray, t_settle_s: float
) -> tuple[float, float]:
    """(rms, max) over t >= t_settle_s of max_ij |xi_i - xi_j| among the vehicles flying
    (rows: samples, columns: vehicles)."""
    w = t_s >= t_settle_s
    if not w.any():
        return math.nan, math.nan
    x = np.where(alive[w], xi_s[w], np.nan)
    d = np.nanmax(x, axis=1) - np.nanmin(x, axis=1)
    return float(np.sqrt(np.mean(d * d))), float(d.max())


def min_separation(
    t_s: np.ndarray, pos: np.ndarray, ids: list[str]
) -> tuple[float, float, tuple[str, str]] | None:
    """(distance [m], time [s], pair) of the closest approach of any two vehicles; ``pos``
    is (samples, vehicles, 3) on the common sample times (NaN where a vehicle no longer
    flies). Between samples each vehicle moves in a straight line."""
    best = None
    n = pos.shape[1]
    for i in range(n):
        for j in range(i + 1, n):
            r = pos[:, i] - pos[:, j]
            ok = np.all(np.isfinite(r), axis=1)
            r0, r1, ta, tb = r[:-1], r[1:], t_s[:-1], t_s[1:]
            seg = ok[:-1] & ok[1:]
            if not seg.any():
                continue
            r0, r1, ta, tb = r0[seg], r1[seg], ta[seg], tb[seg]
            d = r1 - r0
            dd = np.einsum("ij,ij->i", d, d)
            f = np.where(dd > 0, -np.einsum("ij,ij->i", r0, d) / np.where(dd > 0, dd, 1), 0.0)
            f = np.clip(f, 0.0, 1.0)
            dist = np.linalg.norm(r0 + f[:, None] * d, axis=1)
            k = int(np.argmin(dist))
            if best is None or dist[k] < best[0]:
                best = (float(dist[k]), float(ta[k] + f[k] * (tb[k] - ta[k])), (ids[i], ids[j]))
    return best


@dataclass(frozen=True)
class FleetMetrics:
    arrival_s: dict  # id -> arrival time [s] or None
    arrival_spread_s: float | None
    coordination_rms_s: float
    coordination_max_s: float
    min_separation_m: float | None
    min_separation_t_s: float | None
    min_separation_pair: tuple[str, str] | None
    messages_sent: int
    messages_delivered: int
    messages_lost: int
    verdict: str
    reason: str
    messages_lost_link: int = 0  # of messages_lost: to link outages (tracker.sim.fleet_events)

    def as_dict(self) -> dict:
        d = asdict(self)
        d["min_separation_pair"] = list(self.min_separation_pair or ()) or None
        return d


def fleet_verdict(
    arrivals: dict, statuses: dict, tracking: dict, tolerance_s: float
) -> tuple[str, str, float | None]:
    """(verdict, reason, arrival spread)."""
    gone = [v for v, s in statuses.items() if s != "completed"]
    lost = [v for v, tr in tracking.items() if tr == "lost"]
    arrived = [t for t in arrivals.values() if t is not None]
    spread = max(arrived) - min(arrived) if arrived and len(arrived) == len(arrivals) else None
    if gone or lost:
        who = ", ".join(gone + [v for v in lost if v not in gone])
        return LOST, f"vehicle {who} ended its flight early or lost its track", spread
    if spread is None:
        late = ", ".join(v for v, t in arrivals.items() if t is None)
        return NOT_COORDINATED, f"vehicle {late} never reached its path's end", None
    if spread <= tolerance_s:
        return COORDINATED, f"arrival spread {spread:.2f} s <= {tolerance_s:g} s", spread
    return NOT_COORDINATED, f"arrival spread {spread:.2f} s > {tolerance_s:g} s", spread
