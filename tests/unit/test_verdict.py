"""The tracking verdict and the saturation episodes as pure functions of a time series, and
the reference's feasibility checks of the design (no JSBSim).

Over 300 lines: each verdict class and its boundary cases side by side.
"""

import math

import numpy as np
import pytest

from tracker.laws.design import design_gains
from tracker.laws.feasibility import G_MPS2, ReferenceDemand, reference_demand
from tracker.reference.generator import Segment
from tracker.reference.mission import segments_mission
from tracker.sim.metrics import Recorder, analyse
from tracker.sim.verdict import (
    CONVERGED,
    INSIDE_FRACTION_MIN,
    LATE,
    LOST,
    NOT_CONVERGED,
    held_episodes,
    span_means,
    tracking_verdict,
    window_fraction,
)

FC_HZ = 5.0
R_C, R_L = 10.0, 100.0


def times(duration_s=200.0, fc_hz=FC_HZ):
    return np.arange(round(duration_s * fc_hz) + 1) / fc_hz


def judge(t, e, t_settle_s=50.0):
    return tracking_verdict(t, e, t_settle_s, R_C, R_L)


def noisy(e, sigma_m=0.5, seed=0):
    return np.abs(e + np.random.default_rng(seed).normal(0.0, sigma_m, e.shape))


# --- the verdict -----------------------------------------------------------------------------


def test_given_an_error_decaying_into_the_radius_when_judged_then_converged_from_the_crossing():
    t = times()
    e = 28.3 * np.exp(-t / 10.0) + 1.0  # below 10 m from t = 10 ln(28.3/9) = 11.5 s
    tr = judge(t, e)
    assert tr.verdict == CONVERGED and tr.lost_at_s is None
    t_cross = 10.0 * math.log(28.3 / 9.0)
    assert tr.time_to_converge_s == pytest.approx(t_cross, abs=1.0 / FC_HZ)


def test_given_a_steady_offset_outside_the_radius_when_judged_then_not_converged():
    """The paper-gain offset of low2010_fig5: ~11.5 m, bounded, never inside 10 m."""
    t = times(500.0)
    e = noisy(11.5 + 8.0 * np.exp(-t / 5.0))
    tr = judge(t, e, t_settle_s=100.0)
    assert tr.verdict == NOT_CONVERGED and tr.time_to_converge_s is None
    assert "10 m" in tr.reason


def test_given_an_error_that_enters_the_radius_late_in_the_window_then_late_not_converged():
    """GIVEN an error that stays inside R_c from t = 140 s or 180 s of the window t >= 50 s
    (outside it for 60 % or 87 % of the window), WHEN judged, THEN ``late`` with its entry
    time and share outside: not ``converged``, which is said only of a run inside R_c for
    (nearly) all of the window (the k_x at 6x its bound case: converged "from t = 220.8 s"
    of a 100-300 s window before)."""
    t = times(200.0)
    for t_in, share in ((180.0, "87%"), (140.0, "60%")):
        e = np.where(t < t_in, 15.0, 5.0)
        tr = judge(t, e)
        assert tr.verdict == LATE and tr.time_to_converge_s == pytest.approx(t_in)
        assert f"from t = {t_in:.2f} s" in tr.reason and f"outside it for {share}" in tr.reason


def test_converged_means_inside_the_radius_for_nearly_all_of_the_window():
    """GIVEN entries into R_c just before and just after 5 % of the window t >= 50 s has
    passed (the 95 % rule), WHEN judged, THEN converged, then late."""
    t = times(250.0)  # window 50-250 s: 5 % is 10 s
    assert judge(t, np.where(t < 59.0, 15.0, 5.0)).verdict == CONVERGED
    assert judge(t, np.where(t < 61.0, 15.0, 5.0)).verdict == LATE
    assert INSIDE_FRACTION_MIN == 0.95


def test_the_path_verdict_judges_the_path_error_with_the_same_rules():
    """GIVEN a path error inside R_c while the along-track error grows (a path-following law
    that lets the schedule go), WHEN analysed, THEN the trajectory verdict is lost and the
    path verdict converged, each recomputed from the columns by another route."""
    t = times(300.0)
    psi = 0.05 * t  # the reference on a 500 m circle, the aircraft on it but behind by 0.3 m/s
    lag = 0.3 * t / 500.0
    cols = {k: np.zeros(t.size) for k in Recorder(1).arrays()}
    cols["t_s"] = t
    cols["x_r_m"], cols["y_r_m"], cols["psi_r_rad"] = (
        500 * np.sin(psi),
        500 - 500 * np.cos(psi),
        psi,
    )
    cols["x_m"], cols["y_m"] = (
        500 * np.sin(psi - lag),
        500 - 500 * np.cos(psi - lag) + 2.0 * np.sin(t),
    )
    d = np.hypot(cols["x_r_m"] - cols["x_m"], cols["y_r_m"] - cols["y_m"])
    cols["x_e_true_m"], cols["y_e_true_m"] = d, np.zeros(t.size)
    circle = segments_mission((0.0, 0.0, 0.0), [Segment(300.0, 25.0, 0.05)], 310.0)
    a = analyse(cols, 50.0, converge_radius_m=R_C, lost_radius_m=R_L, mission=circle)
    assert a.tracking.verdict == LOST and a.tracking.lost_by == "growth" and d[-1] > 5 * R_C
    assert a.path.verdict == CONVERGED and a.metrics.path_tracking == CONVERGED
    assert "path error" in a.path.reason


def test_given_an_error_that_leaves_the_lost_radius_after_being_inside_then_lost_at_that_sample():
    t = times(100.0)
    e = 28.0 + 2.0 * t  # leaves 100 m at t = 36 s
    tr = judge(t, e, t_settle_s=10.0)
    assert tr.verdict == LOST and tr.lost_by == "radius"
    first_out = t[np.argmax(e > R_L)]
    assert tr.lost_at_s == first_out and e[t == first_out][0] > R_L
    assert e[t == first_out - 1.0 / FC_HZ][0] <= R_L


def test_given_a_lost_track_that_recovers_then_it_is_still_lost():
    t = times(300.0)
    e = np.where((t > 60.0) & (t < 80.0), 150.0, 2.0)
    tr = judge(t, e)
    assert tr.verdict == LOST and tr.lost_at_s == pytest.approx(60.2)
    assert tr.time_to_converge_s == pytest.approx(80.0)  # the recovery is still told


def test_given_a_start_outside_the_lost_radius_that_converges_then_converged_not_lost():
    """Proposition 1 from a 250 m error: never inside 100 m before, so never 'left' it."""
    t = times(300.0)
    e = 250.0 * np.exp(-t / 15.0)
    assert judge(t, e).verdict == CONVERGED


def test_given_linear_growth_that_never_was_inside_the_lost_radius_then_lost_by_growth():
    t = times(60.0)
    e = 150.0 + 5.0 * t  # a reference 150 m behind and an aircraft 5 m/s faster
    tr = judge(t, e, t_settle_s=10.0)
    assert tr.verdict == LOST and tr.lost_by == "growth"
    m1, m2, m3 = tr.span_means_m
    assert m1 < m2 < m3
    # lost from the first sample of the window above m1 + R_c
    w = t >= 10.0
    assert tr.lost_at_s == t[w][np.argmax(e[w] > m1 + R_C)]
    assert "grows without bound" in tr.reason


def test_given_an_oscillation_of_growing_amplitude_then_lost_by_growth():
    t = times(200.0)
    e = 20.0 + np.abs(5.0 * np.exp(t / 60.0) * np.sin(0.5 * t))  # stays < 100 m until ~t = 170
    e = np.minimum(e, 99.0)
    tr = judge(t, e)
    assert tr.verdict == LOST and tr.lost_by == "growth"


def test_given_an_error_settling_onto_a_larger_constant_offset_then_bounded_not_lost():
    """An exponential rise onto 50 m observed over 3 time constants: the last third rose by
    less than half the second's, so the growth is dying out: not_converged, not lost."""
    tau_s = 20.0
    t = times(60.0 + 3 * tau_s)
    e = 50.0 * (1.0 - np.exp(-np.maximum(t - 60.0, 0.0) / tau_s)) + 2.0
    tr = judge(t, e, t_settle_s=60.0)
    assert tr.verdict == NOT_CONVERGED
    m1, m2, m3 = tr.span_means_m
    assert m3 - m1 > R_C and m3 - m2 < 0.5 * (m2 - m1)


def test_given_growth_smaller_than_the_convergence_radius_then_not_lost():
    t = times(200.0)
    e = noisy(12.0 + 8.0 * t / 200.0)
    assert judge(t, e).verdict == NOT_CONVERGED


def test_given_a_window_too_short_for_three_spans_then_no_growth_judgement():
    t = times(10.0)
    assert span_means(t[t >= 9.0], t[t >= 9.0]) is not None  # 6 samples: 2 a span
    assert span_means(t[t >= 9.5], t[t >= 9.5]) is None  # 3 samples
    e = 150.0 + 5.0 * t
    assert judge(t, e, t_settle_s=9.5).verdict == NOT_CONVERGED


def test_nan_errors_are_never_converged():
    t = times(100.0)
    e = np.full_like(t, math.nan)
    assert judge(t, e).verdict == NOT_CONVERGED


# --- saturation episodes -------------------------------------------------------------------


def test_a_flag_held_for_exactly_two_seconds_is_not_an_episode_but_one_sample_more_is():
    t = np.arange(0, 201) / 20.0  # 20 Hz, 10 s
    flag = (t >= 3.0) & (t < 5.0)  # held over [3, 5): exactly 2 s
    assert held_episodes(t, flag) == []
    flag = (t >= 3.0) & (t < 5.05)
    (ep,) = held_episodes(t, flag)
    assert (ep.start_s, ep.end_s, ep.ongoing) == (3.0, 5.05, False)


def test_episodes_are_each_stretch_held_long_enough_and_one_still_held_at_the_end_is_ongoing():
    t = np.arange(0, 201) / 20.0
    flag = ((t >= 1.0) & (t < 1.5)) | ((t >= 2.0) & (t < 6.0)) | (t >= 7.0)
    eps = held_episodes(t, flag)
    assert [(e.start_s, e.end_s, e.ongoing) for e in eps] == [(2.0, 6.0, False), (7.0, 10.0, True)]
    assert window_fraction(t, flag, 0.0) == pytest.approx(flag.mean())
    assert window_fraction(t, flag, 7.0) == 1.0
    assert math.isnan(window_fraction(t, flag, 11.0))


def _cols(t, e, v_cmd=25.0, v_unsat=25.0):
    rec = Recorder(len(t))
    n = len(t)
    cols = {name: np.zeros(n) for name in ("t_s",) + tuple(rec.arrays())}
    cols["t_s"] = np.asarray(t, float)
    cols["x_e_true_m"] = np.asarray(e, float)
    cols["v_cmd_mps"] = np.broadcast_to(v_cmd, (n,)).astype(float)
    cols["v_cmd_unsat_mps"] = np.broadcast_to(v_unsat, (n,)).astype(float)
    return cols


def test_analyse_counts_bank_saturation_beside_vc_and_lists_both_episodes():
    t = times(60.0)
    unsat = np.where((t >= 20.0) & (t < 30.0), 40.0, 25.0)
    cols = _cols(t, np.full_like(t, 2.0), v_cmd=np.minimum(unsat, 35.0), v_unsat=unsat)
    tb = np.arange(0, 1201) / 20.0
    lim = math.radians(35.0)
    bank = {"t_s": tb, "bank_cmd_rad": np.where(tb < 12.0, -lim, 0.1)}
    a = analyse(cols, 10.0, bank=bank, bank_limit_rad=lim)
    m = a.metrics
    assert m.vc_saturated_frac == pytest.approx(10.0 / 50.0, abs=0.01)
    assert m.bank_saturated_frac == pytest.approx(2.0 / 50.0, abs=0.01)  # t >= 10 only
    assert [(s.what, s.start_s, s.end_s) for s in a.saturations] == [
        ("bank", 0.0, 12.0),
        ("V_c", 20.0, 30.0),
    ]
    assert m.tracking == CONVERGED and a.tracking.verdict == CONVERGED


def test_analyse_without_a_bank_command_gives_nan_and_no_bank_episode():
    t = times(60.0)
    a = analyse(_cols(t, np.full_like(t, 2.0)), 10.0)
    assert math.isnan(a.metrics.bank_saturated_frac) and a.saturations == []


def test_the_radii_are_parameters_of_the_metrics():
    t = times(200.0)
    e = np.full_like(t, 8.4)  # the kinematic circle's offset
    cols = _cols(t, e)
    assert analyse(cols, 50.0).metrics.tracking == CONVERGED
    m = analyse(cols, 50.0, converge_radius_m=5.0, lost_radius_m=8.0).metrics
    assert m.tracking == NOT_CONVERGED and m.time_to_converge_s is None


# --- feasibility of the reference (design) ---------------------------------------------------


def test_the_turns_worst_point_is_the_largest_product_not_max_v_times_max_omega():
    d = reference_demand([Segment(30.0, 35.0, 0.0), Segment(30.0, 20.0, 0.3)])
    assert (d.v_r_max_mps, d.omega_r_max_radps) == (35.0, 0.3)
    assert (d.turn_v_r_mps, d.turn_omega_r_radps, d.turn_t_s) == (20.0, 0.3, 30.0)
    assert d.turn_bank_rad == pytest.approx(math.atan(20.0 * 0.3 / G_MPS2))


def test_the_turns_worst_point_is_not_always_where_omega_r_is_largest():
    """35 m/s at 0.2 rad/s needs more bank (7.0 m/s^2) than 20 m/s at 0.3 rad/s (6.0):
    the bank is judged where the product is largest."""
    d = reference_demand([Segment(30.0, 35.0, 0.2), Segment(30.0, 20.0, 0.3)])
    assert d.omega_r_max_radps == 0.3
    assert (d.turn_v_r_mps, d.turn_omega_r_radps, d.turn_t_s) == (35.0, 0.2, 0.0)
    assert d.turn_bank_rad == pytest.approx(math.atan(7.0 / G_MPS2))


def test_on_a_ramp_the_turns_worst_point_can_be_inside_the_segment():
    """V_r 20 -> 40 while omega_r 0.2 -> 0.1: (20 + 20 f)(0.2 - 0.1 f) peaks at f = 0.5
    with 30 * 0.15 = 4.5 m/s^2, above both ends (4.0)."""
    d = reference_demand([Segment(10.0, 20.0, 0.2, v_r_end_mps=40.0, omega_r_end_radps=0.1)])
    assert d.turn_t_s == pytest.approx(5.0)
    assert d.turn_v_r_mps * d.turn_omega_r_radps == pytest.approx(4.5)
    assert (d.v_r_min_mps, d.v_r_max_mps) == (20.0, 40.0)


def test_a_left_turn_counts_by_its_magnitude():
    d = reference_demand([Segment(10.0, 25.0, 0.05), Segment(10.0, 25.0, -0.2)])
    assert d.omega_r_max_radps == 0.2 and d.turn_omega_r_radps == -0.2


LIM = math.radians(35.0)


def _design(segments, **kw):
    return design_gains(0.6, 0.338, 25.0, demand=reference_demand(segments), **kw)


def test_a_turn_above_70_percent_of_the_bank_limit_is_reported_below_it_is_not():
    w70 = G_MPS2 * math.tan(0.7 * LIM) / 25.0  # omega_r that needs exactly 70 % of 35 deg
    ok = _design([Segment(60.0, 25.0, 0.99 * w70)], bank_limit_rad=LIM)
    bad = _design([Segment(60.0, 25.0, 1.01 * w70)], bank_limit_rad=LIM)
    assert ok.violations == ()
    assert len(bad.violations) == 1 and "bank" in bad.violations[0]
    assert "70%" in bad.violations[0] and "35 deg" in bad.violations[0]
    assert bad.kx == ok.kx and bad.ky == ok.ky  # reported, never corrected
    w22 = _design([Segment(60.0, 25.0, 0.22)], bank_limit_rad=LIM)
    assert math.degrees(w22.turn_bank_rad) == pytest.approx(29.3, abs=0.05)
    assert len(w22.violations) == 1
    beyond = _design([Segment(60.0, 25.0, 0.4)], bank_limit_rad=LIM)
    assert "cannot be flown" in beyond.violations[0]


def test_without_a_bank_limit_the_turn_is_not_checked():
    d = _design([Segment(60.0, 25.0, 0.3)])
    assert d.violations == () and d.turn_bank_rad > LIM


@pytest.mark.parametrize(
    "segments, needle",
    [
        ([Segment(60.0, 18.0, 0.0)], "V_r = 18 m/s (t = 0 s) is below"),
        ([Segment(60.0, 25.0, 0.0, v_r_end_mps=38.0)], "V_r = 38 m/s (t = 60 s) is above"),
    ],
)
def test_a_reference_airspeed_outside_the_envelope_is_reported(segments, needle):
    d = _design(segments, envelope_mps=(20.0, 35.0))
    assert len(d.violations) == 1 and needle in d.violations[0], d.violations


def test_with_wind_the_air_relative_speed_v_r_plus_minus_w_must_fit_the_envelope():
    segs = [Segment(60.0, 25.0, 0.05)]
    assert _design(segs, envelope_mps=(20.0, 35.0), wind_mps=5.0).violations == ()
    d = _design(segs, envelope_mps=(20.0, 35.0), wind_mps=6.0)
    assert len(d.violations) == 1 and "V_r - |W| = 25 - 6 = 19" in d.violations[0]
    assert d.airspeed_needed_mps == (19.0, 31.0)
    d = _design(segs, envelope_mps=(20.0, 30.0), wind_mps=6.0)
    assert len(d.violations) == 2 and "V_r + |W| = 25 + 6 = 31" in d.violations[1]


def test_the_constant_demand_of_the_design_command_is_one_point():
    d = ReferenceDemand.constant(25.0, -0.1)
    assert d.turn_bank_rad == pytest.approx(math.atan(2.5 / G_MPS2))
    cli = design_gains(0.6, 0.338, 25.0, omega_r_max_radps=0.3, bank_limit_rad=LIM)
    assert any("bank" in v for v in cli.violations)


@pytest.mark.parametrize(
    "kw",
    [
        dict(envelope_mps=(35.0, 20.0)),
        dict(bank_limit_rad=0.0),
        dict(wind_mps=-1.0),
        dict(wind_mps=math.inf),
    ],
)
def test_bad_feasibility_inputs_are_refused(kw):
    with pytest.raises(ValueError):
        _design([Segment(60.0, 25.0, 0.05)], **kw)


def test_the_time_without_course_or_ground_speed_held_is_summed_from_its_stretches():
    """``held_lines``: each stretch of more than 2 s without the course (or the ground
    speed) held, and the total, recomputed here from the flags by counting samples."""
    from tracker.flight.events import HeldRecorder, held_lines
    from tracker.messages import TrackerSample

    t = times(60.0)
    course = ~(((t >= 10.0) & (t < 13.0)) | ((t >= 30.0) & (t < 31.0)) | (t >= 50.0))
    flags = iter(zip(course, np.ones(t.size, bool), strict=True))
    rec = HeldRecorder(lambda ref, nav: next(flags))
    for ti in t:
        rec.on_control(TrackerSample(ti, *([0.0] * (len(TrackerSample._fields) - 1))), None)
    lines = held_lines(rec)
    starts = [ts for ts, line in lines if "from t =" in line]
    assert starts == [10.0, 50.0]  # the 1 s stretch at 30 s is too short to report
    total = np.sum(~course[:-1]) / FC_HZ  # each sample holds until the next
    assert lines[-1][1].endswith(f"{total:.1f} s of the 60.0 s") and total == pytest.approx(14.0)
    assert "still at the end of the run" in lines[1][1]
    assert not any("ground speed" in line for _, line in lines)
