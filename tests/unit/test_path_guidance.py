"""The reference path's geometry (foot, side, curvature, arc length, the point at a distance
ahead, the search window), the wind triangle and the along-track speed loop the
path-following laws share, and the control-activity metrics (rms bank rate, throttle
standard deviation)."""

import math

import numpy as np
import pytest

from tests.helpers.unicycle import circle_path, line_path, ref_at
from tracker.laws.base import Envelope
from tracker.laws.guidance import (
    airspeed_for,
    heading_for_course,
    motion,
    speed_command,
)
from tracker.messages import NavEstimate
from tracker.sim.metrics import control_activity

pytestmark = pytest.mark.unit
V = 25.0


def test_on_a_circle_the_foot_lies_on_the_radius_with_the_turns_curvature_and_side():
    path = circle_path(V, 0.05)  # radius 500 m about (0, 500), turning right
    R = 500.0
    for t, dr in ((40.0, -30.0), (90.0, 12.0), (150.0, 0.5)):
        gamma = -math.pi / 2 + 0.05 * t
        x, y = (R + dr) * math.cos(gamma), R + (R + dr) * math.sin(gamma)
        foot = path.nearest(x, y, t + 3.0, 60.0)
        assert math.hypot(foot.x_m, foot.y_m - R) == pytest.approx(R, abs=0.01)
        assert foot.cross_m == pytest.approx(-dr, abs=0.01)  # inside a right turn = right
        assert foot.curvature_1pm == pytest.approx(1 / R)
        assert math.remainder(foot.chi_rad - (gamma + math.pi / 2), 2 * math.pi) == (
            pytest.approx(0.0, abs=1e-4)
        )
        # the arc length, R times the angle; on the polyline a point |dr| off sees its foot up
        # to |dr| sin(half a segment's angle) from the vertex on its radius
        assert foot.s_m == pytest.approx(V * t, abs=1e-3 + abs(dr) * 0.5 * 0.05 / 50)


def test_the_search_window_picks_the_lap_the_reference_is_on():
    path = circle_path(V, 0.05, duration_s=400.0)  # laps every 125.66 s over the same circle
    lap_s = 2 * math.pi / 0.05
    x, y = 490.0 * math.cos(0.3), 500.0 + 490.0 * math.sin(0.3)
    for t_ref in (20.0, 20.0 + lap_s, 20.0 + 2 * lap_s):
        foot = path.nearest(x, y, t_ref, 60.0)
        assert abs(foot.s_m / V - t_ref) < 60.0


def test_the_point_ahead_on_a_line_is_where_the_circle_of_that_radius_meets_it():
    path = line_path(V)
    foot = path.nearest(300.0, 30.0, 12.0, 60.0)
    assert (foot.x_m, foot.y_m, foot.cross_m) == pytest.approx((300.0, 0.0, 30.0))
    px, py = path.point_ahead(300.0, 30.0, foot, 50.0)
    assert (px, py) == pytest.approx((300.0 + 40.0, 0.0), abs=1e-9)
    far = path.point_ahead(300.0, 30.0, foot, 1e5)  # beyond its end the path goes straight on
    assert far == pytest.approx((300.0 + math.sqrt(1e10 - 900.0), 0.0), abs=1e-6)


def test_wind_triangle_airspeed_and_crab_heading():
    assert airspeed_for(25.0, 0.0, -5.0, 0.0) == pytest.approx(30.0)  # 5 m/s head wind
    assert airspeed_for(25.0, 0.0, 0.0, 5.0) == pytest.approx(math.hypot(25.0, 5.0))
    assert airspeed_for(-3.0, 0.0, 2.0, 0.0) == pytest.approx(2.0)  # no backward ground speed
    for chi in (0.0, 1.0, -2.0):
        wn, we, va = 3.0, -6.0, 24.0
        psi = heading_for_course(chi, va, wn, we)
        gn, ge = va * math.cos(psi) + wn, va * math.sin(psi) + we
        assert math.atan2(ge, gn) == pytest.approx(chi)


def test_no_gps_velocity_falls_back_to_the_airspeed_along_the_heading():
    m = motion(NavEstimate(0.0, 0.0, 0.5, math.nan, math.nan, 20.0, math.nan, math.nan))
    assert (m.ground_speed_mps, m.chi_rad, m.wind_north_mps) == pytest.approx((20.0, 0.5, 0.0))


def test_the_speed_loop_holds_v_r_on_schedule_and_adds_k_s_s_e_behind_it():
    path = line_path(V)
    env = Envelope(20.0, 35.0)
    ref = ref_at(path, 10.0)  # at x = 250 m
    for behind_m in (0.0, 8.0):
        x = 250.0 - behind_m
        nav = NavEstimate(x, 0.0, 0.0, V, 0.0, V, 0.0, -4.0)  # a 4 m/s crosswind
        m = motion(nav)
        foot = path.nearest(x, 0.0, ref.t_s, 60.0)
        v_c, v_unsat = speed_command(ref, m, foot, path, 0.4, env, True)
        assert v_unsat == pytest.approx(math.hypot(V + 0.4 * behind_m, 4.0))
        off, _ = speed_command(ref, m, foot, path, 0.4, env, False)
        assert off == V
    far, unsat = speed_command(ref, m, path.nearest(0.0, 0.0, 10.0, 60.0), path, 0.4, env, True)
    assert far == 35.0 and unsat > 35.0  # clipped to the envelope


def test_control_activity_is_the_rms_bank_rate_and_the_throttle_deviation():
    t = np.arange(0.0, 200.0, 0.05)
    a, w = 0.2, 2 * math.pi / 10  # 15 whole periods over t >= 50 s
    bank = {
        "t_s": t,
        "bank_cmd_rad": np.zeros_like(t),
        "phi_rad": a * np.sin(w * t),
        "throttle_norm": 0.5 + 0.1 * np.sign(np.sin(3 * t)),
    }
    rate, thr = control_activity(bank, t_settle_s=50.0)
    assert rate == pytest.approx(a * w / math.sqrt(2), rel=1e-3)
    assert thr == pytest.approx(0.1, rel=1e-2)
    assert all(math.isnan(x) for x in control_activity(None, 0.0))
