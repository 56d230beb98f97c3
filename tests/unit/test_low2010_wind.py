"""The ground-referenced law (low2010_wind): the wind triangle, its calm-air reduction to the
paper's formulas, the path-first rule under the envelope, the heading-rate feedforward."""

import math

import numpy as np
import pytest

from tracker.laws.base import Envelope
from tracker.laws.error import tracking_error
from tracker.laws.guidance import heading_rate_radps
from tracker.laws.low2010 import Gains, Low2010, low2010_commands
from tracker.laws.low2010_wind import (
    Low2010Wind,
    along_path,
    course_rad,
    ground_speed_at_airspeed,
    wind_commands,
)
from tracker.messages import NavEstimate, PoseMeasurement, ReferencePose

GAINS = Gains(0.4, 0.017)
WIDE = Envelope(1.0, 1000.0)
PAPER = Envelope(20.0, 35.0)


def _cases(n: int, seed: int = 1):
    """Random references, poses near them and winds up to 8 m/s (one in ten calm): V_g,c
    stays above the wind, so some airspeed flies every course asked for."""
    rng = np.random.default_rng(seed)
    for _ in range(n):
        psi_r = float(rng.uniform(-10, 10))
        ref = ReferencePose(0.0, *rng.uniform(-500, 500, 2), psi_r, 25.0, rng.uniform(-0.1, 0.1))
        pose = PoseMeasurement(
            ref.x_m + rng.normal(0, 10), ref.y_m + rng.normal(0, 10), psi_r + rng.normal(0, 0.3)
        )
        yield ref, pose, tuple(rng.uniform(-5.6, 5.6, 2) * (rng.uniform() < 0.9)), rng


def test_the_wind_triangle_reproduces_the_ground_velocity_asked_for():
    """GIVEN any wind and an envelope that does not bind, WHEN the law commands airspeed and
    heading, THEN air velocity + wind is V_g,c (cos chi_c, sin chi_c) of eqs. (22)-(23) in
    the ground frame: ground speed k_x x_e + V_r cos chi_e along psi_r + atan(k_y y_e)."""
    for ref, pose, wind, _ in _cases(200):
        w = wind_commands(ref, pose, GAINS, WIDE, wind)
        err = tracking_error(ref, pose)
        v_g = GAINS.k_x * err.x_e_m + ref.v_mps * math.cos(err.psi_e_rad)
        chi = ref.psi_rad + math.atan(GAINS.k_y * err.y_e_m)
        assert w.v_g_cmd_mps == w.v_g_cmd_unsat_mps == pytest.approx(v_g, abs=1e-12)
        assert w.chi_cmd_rad == pytest.approx(chi, abs=1e-12)
        flown_n = w.airspeed_cmd_mps * math.cos(w.psi_cmd_rad) + wind[0]
        flown_e = w.airspeed_cmd_mps * math.sin(w.psi_cmd_rad) + wind[1]
        assert flown_n == pytest.approx(v_g * math.cos(chi), abs=1e-9)
        assert flown_e == pytest.approx(v_g * math.sin(chi), abs=1e-9)
        assert not w.saturated and w.course_held


def test_in_calm_air_inside_the_envelope_the_commands_are_the_papers_formulas_exactly():
    """GIVEN no wind and the course measured as the heading, WHEN both laws command from the
    same error inside the envelope, THEN V_c, psi_c (on its branch near the previous command)
    and the feedforward (omega_r) are low2010's, bit for bit."""
    for ref, pose, _, rng in _cases(300, seed=2):
        prev = float(ref.psi_rad + rng.uniform(-3, 3) + 2 * math.pi * rng.integers(-3, 4))
        w = wind_commands(ref, pose, GAINS, WIDE, (0.0, 0.0), prev)
        p = low2010_commands(tracking_error(ref, pose), ref, GAINS, WIDE, prev)
        assert not p.saturated
        assert (w.airspeed_cmd_mps, w.airspeed_cmd_unsat_mps, w.psi_cmd_rad) == (
            p.v_cmd_mps,
            p.v_cmd_unsat_mps,
            p.psi_cmd_rad,
        )
        assert w.heading_rate_ff_radps == ref.omega_radps


def test_in_calm_air_at_the_envelope_the_speed_is_clipped_as_the_papers():
    """At the envelope both laws clip the same eq. (22) to the same bound; only the course
    differs (the path-first rule: the next tests)."""
    n = 0
    for ref, pose, _, _ in _cases(300, seed=3):
        w = wind_commands(ref, pose, GAINS, PAPER, (0.0, 0.0))
        p = low2010_commands(tracking_error(ref, pose), ref, GAINS, PAPER)
        assert (w.airspeed_cmd_mps, w.airspeed_cmd_unsat_mps) == (p.v_cmd_mps, p.v_cmd_unsat_mps)
        assert w.saturated == p.saturated
        n += p.saturated
    assert n > 30  # the saturated branch was exercised


def test_without_velocity_or_wind_the_law_object_is_the_papers():
    """A navigation block that gives neither ground velocity nor wind (NaN) makes low2010_wind
    the paper's law: the heading stands in for the course, the air is calm."""
    ref = ReferencePose(3.0, 100.0, 40.0, 0.7, 25.0, 0.05)
    nav = NavEstimate(80.0, 55.0, 0.6)
    for ff in (False, True):
        a = Low2010Wind(GAINS, PAPER, ff)(ref, nav, 0.65)
        b = Low2010(GAINS, PAPER, ff)(ref, nav, 0.65)
        assert tuple(a) == tuple(b)


def test_the_course_comes_from_the_gps_velocity():
    nav = NavEstimate(0.0, 0.0, 0.3, v_north_mps=-20.0, v_east_mps=-5.0)
    assert course_rad(nav) == pytest.approx(math.atan2(-5.0, -20.0))
    slow = nav._replace(v_north_mps=0.5, v_east_mps=0.2)  # no direction in the velocity
    assert course_rad(slow) == 0.3


def test_ground_speed_at_airspeed_solves_the_triangle():
    for chi, w_n, w_e, a in [(0.3, 4.0, -7.0, 22.0), (2.0, -10.0, 0.0, 20.0), (-1.0, 0, 9, 35)]:
        c, s = math.cos(chi), math.sin(chi)
        v_g = ground_speed_at_airspeed(a, c * w_n + s * w_e, -s * w_n + c * w_e)
        assert math.hypot(v_g * c - w_n, v_g * s - w_e) == pytest.approx(a, rel=1e-12)
    assert math.isnan(ground_speed_at_airspeed(20.0, 0.0, 25.0))  # crosswind above airspeed


def test_downwind_the_envelope_holds_the_course_and_the_ground_speed_gives():
    """GIVEN a 10 m/s tailwind on a straight reference (the schedule needs 15 m/s of air),
    WHEN the law commands, THEN the airspeed is v_min, the course is eq. (23)'s (the path is
    held) and the ground speed is v_min + W, not V_r: the along-track error absorbs it."""
    ref = ReferencePose(0.0, 0.0, 0.0, 0.4, 25.0, 0.0)
    pose = PoseMeasurement(-3.0, 4.0, 0.4)
    wind = (10 * math.cos(0.4), 10 * math.sin(0.4))
    w = wind_commands(ref, pose, GAINS, PAPER, wind)
    err = tracking_error(ref, pose)
    assert w.saturated and w.airspeed_cmd_mps == 20.0
    need = math.hypot(
        w.v_g_cmd_unsat_mps * math.cos(w.chi_cmd_rad) - wind[0],
        w.v_g_cmd_unsat_mps * math.sin(w.chi_cmd_rad) - wind[1],
    )
    assert w.airspeed_cmd_unsat_mps == pytest.approx(need, abs=1e-9) and need < 20.0
    assert w.chi_cmd_rad == pytest.approx(0.4 + math.atan(GAINS.k_y * err.y_e_m), abs=1e-12)
    flown = (20 * math.cos(w.psi_cmd_rad) + wind[0], 20 * math.sin(w.psi_cmd_rad) + wind[1])
    assert math.atan2(flown[1], flown[0]) == pytest.approx(w.chi_cmd_rad, abs=1e-12)
    assert math.hypot(*flown) == pytest.approx(w.v_g_cmd_mps, abs=1e-9)
    assert w.v_g_cmd_mps == pytest.approx(30.0, abs=0.1)  # ~ v_min + W along the course


def test_on_a_turn_a_saturated_law_steers_to_the_path_not_to_the_point():
    """GIVEN the aircraft on the 500 m circle, on course, 100 m of arc behind its reference,
    and an envelope that cannot speed it up enough, WHEN commanded, THEN the course turns only
    as much as the reference moved to where the clipped speed fits asks for, far less than
    the point itself asks (which would cut the circle), so the aircraft stays on the path."""
    ref = ReferencePose(0.0, 0.0, 0.0, 0.0, 25.0, 0.05)
    at = along_path(ref, -100.0)
    pose = PoseMeasurement(at.x_m, at.y_m, at.psi_rad)
    w = wind_commands(ref, pose, GAINS, PAPER, (0.0, 0.0))
    point = wind_commands(ref, pose, GAINS, WIDE, (0.0, 0.0))
    assert w.saturated and w.airspeed_cmd_mps == 35.0
    x_fit = (35.0 - 25.0) / GAINS.k_x  # the along-track error the clipped speed answers
    virtual = along_path(ref, x_fit - 100.0)
    expected = virtual.psi_rad + math.atan(GAINS.k_y * tracking_error(virtual, pose).y_e_m)
    assert w.chi_cmd_rad == pytest.approx(expected, abs=0.01)
    assert point.chi_cmd_rad - pose.psi_rad > 3 * (w.chi_cmd_rad - pose.psi_rad) > 0


def test_along_path_follows_the_circle_and_the_line():
    ref = ReferencePose(0.0, 0.0, 0.0, 0.0, 25.0, 0.05)  # circle of 500 m, centre (0, 500)
    for arc in (-300.0, 40.0, 1000.0):
        p = along_path(ref, arc)
        assert math.hypot(p.x_m, p.y_m - 500.0) == pytest.approx(500.0, rel=1e-12)
        assert p.psi_rad == pytest.approx(arc / 500.0, rel=1e-12)
    line = along_path(ref._replace(omega_radps=0.0, psi_rad=0.5), 10.0)
    assert (line.x_m, line.y_m) == pytest.approx((10 * math.cos(0.5), 10 * math.sin(0.5)))


def test_the_heading_rate_of_a_ground_turn_in_wind():
    """GIVEN a ground track turning at omega at V_g = 25 m/s in a 10 m/s wind, THEN the heading
    turns at omega (v_a . v_g) / |v_a|^2 = omega V_g cos(c) / V_a (c the crab angle): the
    numerical derivative of the heading the wind triangle gives, all round the circle."""
    w, omega, v_g = (0.0, 10.0), 0.05, 25.0
    for chi in np.linspace(0.0, 2 * math.pi, 13):

        def psi(t, chi=chi):
            c = chi + omega * t
            return math.atan2(v_g * math.sin(c) - w[1], v_g * math.cos(c) - w[0])

        g = (v_g * math.cos(chi), v_g * math.sin(chi))
        a = (g[0] - w[0], g[1] - w[1])
        numeric = (psi(1e-4) - psi(-1e-4)) / 2e-4
        assert heading_rate_radps(omega, g, a) == pytest.approx(numeric, rel=1e-6)
        crab = psi(0.0) - chi
        v_a = math.hypot(*a)
        assert numeric == pytest.approx(omega * v_g * math.cos(crab) / v_a, rel=1e-6)


# --- when the wind beats the aircraft ----------------------------------------------------------

NARROW = Envelope(20.0, 35.0)


def _flown(w, wind):
    """The ground velocity the commands fly: air velocity (V_c, psi_c) + wind."""
    return (
        w.airspeed_cmd_mps * math.cos(w.psi_cmd_rad) + wind[0],
        w.airspeed_cmd_mps * math.sin(w.psi_cmd_rad) + wind[1],
    )


def test_a_tail_wind_stronger_than_v_min_is_flown_at_the_least_ground_speed_nose_into_it():
    """GIVEN a 30 m/s tail wind on a straight reference at 25 m/s (the slowest nose-forward
    flight, v_min + W = 50 m/s, is twice the schedule), WHEN the law commands, THEN it heads
    INTO the wind at v_min: 30 - 20 = 10 m/s over the ground along the course, the nearer of
    the two speeds the envelope gives there (10 and 50 m/s) to the 25 m/s asked, and says the
    ground speed was not held."""
    ref = ReferencePose(0.0, 0.0, 0.0, 0.0, 25.0, 0.0)
    pose = PoseMeasurement(0.0, 0.0, 0.0)
    wind = (30.0, 0.0)
    w = wind_commands(ref, pose, GAINS, NARROW, wind)
    assert w.course_held and not w.speed_held
    assert w.airspeed_cmd_mps == pytest.approx(20.0) and w.v_g_cmd_mps == pytest.approx(10.0)
    assert math.cos(w.psi_cmd_rad) == pytest.approx(-1.0)  # the nose points upwind
    assert _flown(w, wind) == pytest.approx((10.0, 0.0), abs=1e-9)


def test_at_15_mps_the_tail_wind_rule_does_not_act():
    """GIVEN a 15 m/s tail wind (below v_min: nose forward at v_min gives 35 m/s), WHEN the
    law commands on the same line, THEN the nose stays forward, as before the rule."""
    ref = ReferencePose(0.0, 0.0, 0.0, 0.0, 25.0, 0.0)
    w = wind_commands(ref, PoseMeasurement(0.0, 0.0, 0.0), GAINS, NARROW, (15.0, 0.0))
    assert w.speed_held and math.cos(w.psi_cmd_rad) == pytest.approx(1.0)
    assert w.v_g_cmd_mps == pytest.approx(35.0)


def test_a_course_no_airspeed_can_make_good_is_given_up_for_the_least_drift():
    """GIVEN a 40 m/s wind from the north and a reference course straight into it (no
    airspeed up to v_max = 35 m/s makes progress), WHEN commanded, THEN the course is not
    held and the law heads straight into the wind at v_max: the ground velocity is
    (|W| - v_max) downwind = 5 m/s south, the least drift there is."""
    ref = ReferencePose(0.0, 100.0, 0.0, 0.0, 25.0, 0.0)  # the reference north, course north
    wind = (-40.0, 0.0)
    w = wind_commands(ref, PoseMeasurement(0.0, 0.0, 0.0), GAINS, NARROW, wind)
    assert not w.course_held and not w.speed_held
    assert w.airspeed_cmd_mps == 35.0 and math.cos(w.psi_cmd_rad) == pytest.approx(1.0)
    assert _flown(w, wind) == pytest.approx((-5.0, 0.0), abs=1e-9)
    # a crosswind above v_max: the same, into the wind, not across the course
    w = wind_commands(ref, PoseMeasurement(0.0, 0.0, 0.0), GAINS, NARROW, (0.0, -40.0))
    assert not w.course_held and math.sin(w.psi_cmd_rad) == pytest.approx(1.0)


def test_when_the_wind_beats_v_max_every_held_course_is_flown_at_its_least_ground_speed():
    """GIVEN a 40 m/s wind (above v_max), WHEN the law commands any of 72 courses, THEN the
    ground speed flown along each course it can hold is the least the
    envelope allows there: downwind that is |W| - v_max = 5 m/s, nose into the wind."""
    wind = (0.0, 40.0)
    for k in range(72):
        psi_r = 2 * math.pi * k / 72
        ref = ReferencePose(0.0, 0.0, 0.0, psi_r, 25.0, 0.0)
        w = wind_commands(ref, PoseMeasurement(0.0, 0.0, psi_r), GAINS, NARROW, wind)
        c, s = math.cos(w.chi_cmd_rad), math.sin(w.chi_cmd_rad)
        w_par, w_perp = s * 40.0, c * 40.0
        if not w.course_held:
            assert _flown(w, wind) == pytest.approx((0.0, 5.0), abs=1e-9)
            continue
        s_max = math.sqrt(35.0**2 - w_perp**2)
        least = max(w_par - s_max, 0.0)
        assert w.v_g_cmd_mps == pytest.approx(least, abs=1e-9)
        v_g = _flown(w, wind)
        assert v_g[0] * c + v_g[1] * s == pytest.approx(least, abs=1e-6)  # along the course
    ref = ReferencePose(0.0, 0.0, 0.0, math.pi / 2, 25.0, 0.0)  # course downwind (east)
    w = wind_commands(ref, PoseMeasurement(0.0, 0.0, math.pi / 2), GAINS, NARROW, wind)
    assert _flown(w, wind) == pytest.approx((0.0, 5.0), abs=1e-9)
