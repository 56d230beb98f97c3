"""The path errors against closed forms: a circle, a line, overlapping laps, the time marks are
passed, and a dense brute force on random paths of lines and arcs."""

import math

import numpy as np
import pytest

from tracker.reference.generator import Segment
from tracker.reference.geometry import TIE_BREAK, PathGeometry
from tracker.reference.mission import build_mission, segments_mission
from tracker.reference.timing import SpeedProfile
from tracker.sim.path_error import arrival_error_s, mark_passes, path_errors

pytestmark = pytest.mark.unit
R, V = 500.0, 25.0


def circle(duration_s=1500.0):
    return segments_mission((0.0, 0.0, 0.0), [Segment(duration_s, V, V / R)], duration_s + 120)


def test_points_off_the_papers_circle_are_their_radial_distance_from_it_inside_positive():
    m = circle()
    rng = np.random.default_rng(1)
    t = np.sort(rng.uniform(0, 1500, 400))
    gamma = -math.pi / 2 + V / R * t  # the scheduled point's angle about the centre (0, R)
    r = R + rng.uniform(-60, 60, t.size)
    e = path_errors(m, t, r * np.cos(gamma), R + r * np.sin(gamma))
    assert e.cross_m == pytest.approx(R - r, abs=1e-6)  # inside a right turn is its right
    assert e.along_m == pytest.approx(0.0, abs=1e-6)


def test_the_along_track_error_is_the_arc_length_lag_with_no_saturation_on_a_circle():
    """An aircraft on the circle falling behind the schedule over many laps, to 2400 m of arc
    (beyond the search window: followed from foot to foot), where a projection on psi_r reads
    R sin(lag / R)."""
    m = circle()
    t = np.linspace(100.0, 1400.0, 2000)
    lag = np.linspace(0.0, 2400.0, t.size)
    gamma = -math.pi / 2 + (V * t - lag) / R
    e = path_errors(m, t, R * np.cos(gamma), R + R * np.sin(gamma))
    assert e.along_m == pytest.approx(lag, abs=1e-6)
    assert np.abs(e.cross_m).max() < 1e-6


def test_the_distance_to_a_line_is_the_perpendicular_one_and_the_ends_go_on_straight():
    m = build_mission((0.0, 0.0, 0.0), [(1000.0, 0.0, "line")], 1, SpeedProfile([(0, V)]), 100)
    t = np.array([20.0, 0.0, 40.0])
    e = path_errors(m, t, np.array([500.0, -30.0, 1040.0]), np.array([7.0, -40.0, -30.0]))
    assert e.cross_m == pytest.approx([7.0, -40.0, -30.0], abs=1e-9)
    assert e.s_foot_m == pytest.approx([500.0, -30.0, 1040.0], abs=1e-9)


def test_marks_are_passed_when_the_foot_reaches_them_and_the_arrival_is_the_ends():
    """A 2 km line flown at 20 m/s against V_r = 25 m/s: the 1 km mark is passed 10 s late,
    the end 20 s late."""
    pieces = [(1000.0, 0.0, "first"), (1000.0, 0.0, "second")]
    m = build_mission((0.0, 0.0, 0.5), pieces, 1, SpeedProfile([(0, V)]), 120)
    t = np.arange(0.0, 110.0, 0.2)
    s = 20.0 * t
    x, y = s * math.cos(0.5) - 3 * math.sin(0.5), s * math.sin(0.5) + 3 * math.cos(0.5)
    e = path_errors(m, t, x, y)
    passes = mark_passes(m, t, e.s_foot_m)
    assert [p.label for p in passes] == [
        "piece 1 (first)",
        "piece 2 (second)",
        "end of the path",
    ]
    assert [p.error_s for p in passes] == pytest.approx([0.0, 10.0, 20.0], abs=1e-9)
    assert arrival_error_s(m, passes) == pytest.approx(20.0)
    short = mark_passes(m, t[:300], e.s_foot_m[:300])  # 60 s: 1.2 km flown, the end not due
    assert [p.label for p in short] == ["piece 1 (first)", "piece 2 (second)"]
    assert math.isnan(arrival_error_s(m, short))
    late = mark_passes(m, t[:460], e.s_foot_m[:460])  # 92 s: the end was due at 80 s
    assert late[-1].label == "end of the path" and late[-1].t_passed_s is None
    assert math.isnan(arrival_error_s(m, late))


def test_overlapping_laps_are_told_apart_by_the_schedule():
    """A racetrack flown three times: a point on it belongs to the lap being flown."""
    pieces = [(800.0, 0.0, "l"), (300 * math.pi, 1 / 300, "a")] * 2
    m = build_mission((0.0, 0.0, 0.0), pieces, 3, SpeedProfile([(0, V)]), 600)
    lap = m.length_m / 3
    for n in range(3):
        t = np.array([(n * lap + 400.0) / V])
        e = path_errors(m, t, np.array([400.0]), np.array([-5.0]))
        assert e.s_foot_m == pytest.approx([n * lap + 400.0])


def _brute(g: PathGeometry, px, py, hint):
    """The distance to the densely sampled point of least distance + TIE_BREAK |s - hint|."""
    s = np.arange(0.0, g.length_m, 0.02)
    x, y, _ = g.poses_at(s)
    out = []
    for a, b, h in zip(px, py, hint, strict=True):
        d = np.hypot(x - a, y - b)
        out.append(d[np.argmin(d + TIE_BREAK * np.abs(s - h))])
    return np.array(out)


def test_it_matches_a_dense_brute_force_on_a_random_path_of_lines_and_arcs():
    """The whole path searched: the least distance, ties (branches that meet) going to the
    point nearer the hint by TIE_BREAK per metre."""
    rng = np.random.default_rng(7)
    pieces = [
        (float(rng.uniform(20, 200)), float(rng.choice([0.0, 1.0]) * rng.uniform(-0.02, 0.02)))
        for _ in range(12)
    ]
    g = PathGeometry.from_pieces(10.0, -20.0, 0.3, pieces)
    s = rng.uniform(0, g.length_m, 100)
    x, y, chi = g.poses_at(s)
    off = rng.uniform(-15, 15, s.size)  # within the smallest radius: the foot is unique
    px, py = x - off * np.sin(chi), y + off * np.cos(chi)
    feet = g.nearest_many(px, py, s, window_m=1e5)
    assert np.abs(feet.cross_m) == pytest.approx(_brute(g, px, py, s), abs=1e-3)
