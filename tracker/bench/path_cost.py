"""The path metrics' cost in the benchmark: ``tracker.sim.path_error`` (cross-track, along-track
and the marks' times) on 1500 s of control samples at 5 Hz, on the paper's circle as
``segments`` (laps that overlap) and on the racetrack as a repeated ``path``, the positions
scattered about the reference (seeded). Printed per 1000 s of flight, the best of the repeats."""

from __future__ import annotations

import math
import time

import numpy as np

from tracker.reference.generator import Segment
from tracker.reference.mission import build_mission, segments_mission
from tracker.reference.timing import SpeedProfile

FLIGHT_S, FC_HZ = 1500.0, 5.0


def _missions():
    circle = segments_mission((0.0, 0.0, 0.0), [Segment(FLIGHT_S, 25.0, 0.05)], FLIGHT_S + 120)
    track = [(1080.0, 0.0, "line"), (270 * math.pi, 1 / 270, "arc")] * 2
    race = build_mission((0.0, 0.0, 0.0), track, True, SpeedProfile([(0.0, 27.0)]), FLIGHT_S)
    return {"circle": circle, "racetrack": race}


def path_metrics_s_per_1000s(repeats: int = 5) -> dict[str, float]:
    """Wall seconds of the path metrics per 1000 s of flight, per mission."""
    from tracker.sim.path_error import mark_passes, path_errors

    rng = np.random.default_rng(0)
    t = np.arange(0.0, FLIGHT_S, 1.0 / FC_HZ)
    out = {}
    for name, m in _missions().items():
        ref = [m.pose_at_t(float(ti)) for ti in t]
        x = np.array([r.x_m for r in ref]) + rng.normal(0.0, 10.0, t.size)
        y = np.array([r.y_m for r in ref]) + rng.normal(0.0, 10.0, t.size)
        best = math.inf
        for _ in range(repeats):
            t0 = time.perf_counter()
            e = path_errors(m, t, x, y)
            mark_passes(m, t, e.s_foot_m)
            best = min(best, time.perf_counter() - t0)
        out[name] = best * 1000.0 / FLIGHT_S
    return out


def result() -> dict[str, dict[str, float]]:
    return {"path_metrics_s_per_1000s": path_metrics_s_per_1000s()}


def rows(res: dict) -> list[tuple[str, str]]:
    """The report's line."""
    cost = res.get("path_metrics_s_per_1000s", {})
    each = ", ".join(f"{name} {s:.4f} s" for name, s in cost.items())
    return [("path metrics per 1000 s of flight", each)] if each else []
