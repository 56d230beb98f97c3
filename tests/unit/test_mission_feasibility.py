"""A mission's arcs before the flight: the bank at the largest ground speed against 70 % of the
limit (the wind and the gusts move it), the minimum turn radius, and an arrival time the
envelope cannot fly."""

import math

import pytest

from tracker.laws.mission_feasibility import (
    arrival_speed_problem,
    mission_arcs,
    mission_violations,
)
from tracker.reference.mission import build_mission
from tracker.reference.timing import SpeedProfile
from tracker.units import G_MPS2

pytestmark = pytest.mark.unit
LIMIT = math.radians(35.0)


def racetrack(radius_m: float, v_mps: float = 25.0, laps=3):
    pieces = [(800.0, 0.0, "l"), (radius_m * math.pi, 1 / radius_m, "a")] * 2
    return build_mission((0, 0, 0), pieces, laps, SpeedProfile([(0.0, v_mps)]), 600)


def radius_at_bank(v_mps: float, fraction: float = 0.7) -> float:
    """The radius whose turn at v needs exactly that fraction of the bank limit."""
    return v_mps**2 / (G_MPS2 * math.tan(fraction * LIMIT))


def test_each_arc_of_the_first_circuit_is_checked_once_with_its_largest_v_r():
    m = build_mission(
        (0, 0, 0),
        [(800.0, 0.0, "l"), (300 * math.pi, 1 / 300, "a")] * 2,
        2,
        SpeedProfile([(0.0, 20.0), (3000.0, 30.0)]),
        600,
    )
    arcs = mission_arcs(m)
    assert len(arcs) == 2  # the second lap repeats them
    s0, s1, k, v = arcs[0]
    assert (s0, s1, k) == pytest.approx((800.0, 800.0 + 300 * math.pi, 1 / 300))
    assert v == pytest.approx(20.0 + 10.0 * s1 / 3000.0)  # at its end: V_r rises


def test_the_bank_check_trips_where_v_r_plus_wind_plus_two_sigma_needs_70_percent():
    """An arc just wider than the 70 % radius at V_r passes in calm air; the same arc fails
    once a wind or a gust margin raises the ground speed, and one just tighter always fails."""
    r = radius_at_bank(25.0)
    assert mission_violations(racetrack(1.01 * r), LIMIT, None, 0.0, 0.0) == []
    assert len(mission_violations(racetrack(0.99 * r), LIMIT, None, 0.0, 0.0)) == 2
    windy = mission_violations(racetrack(1.01 * r), LIMIT, None, 2.0, 0.0)
    assert len(windy) == 2 and "25 + 2 + 0 = 27 m/s" in windy[0]
    gusty = mission_violations(racetrack(1.01 * r), LIMIT, None, 0.0, 0.77)
    assert len(gusty) == 2 and "2 sigma_gust = 25 + 0 + 1.54" in gusty[0]
    # wide enough for the wind's ground speed again: passes
    assert mission_violations(racetrack(radius_at_bank(27.0) * 1.01), LIMIT, None, 2.0, 0.0) == []


def test_an_arc_tighter_than_the_minimum_turn_radius_is_named():
    r_min = 20.0**2 / (G_MPS2 * math.tan(LIMIT))  # 58 m at 20 m/s, 35 deg
    out = mission_violations(racetrack(0.9 * r_min, v_mps=5.0), LIMIT, (20.0, 35.0), 0.0, 0.0)
    assert len(out) == 2 and all("minimum turn radius 58.3 m" in line for line in out)
    assert mission_violations(racetrack(1.1 * r_min, v_mps=5.0), LIMIT, (20.0, 35.0), 0, 0) == []


def test_no_arc_check_without_a_bank_limit_or_for_segments():
    assert mission_violations(racetrack(50.0), None, (20.0, 35.0), 5.0, 1.0) == []


def test_an_arrival_time_whose_v_r_or_v_r_plus_minus_wind_leaves_the_envelope_is_refused():
    env = (20.0, 35.0)
    assert arrival_speed_problem(25.0, 100.0, env, 5.0) is None
    low = arrival_speed_problem(18.0, 200.0, env, 0.0)
    assert low.startswith("trajectory.speed.arrive_at_s: 200 s needs V_r = 18 m/s, outside")
    windy = arrival_speed_problem(24.0, 150.0, env, 5.0)
    assert "V_r +- |W| = 19..29 m/s" in windy
