"""The kinematic closed loop of eqs. (1)-(4): Propositions 1 and 2 and the separation rule."""

import math

import control
import numpy as np
import pytest

from aircraft.kinematic import KinematicAircraft, inner_loop_tf
from tests.helpers.kinematic import run_kinematic
from tracker.messages import AutopilotCommand
from tracker.rates import Rates


@pytest.mark.parametrize("order, zeta", [(1, 0.7), (2, 0.5), (2, 0.7), (2, 1.0)])
def test_inner_loop_has_the_requested_bandwidth(order, zeta):
    g = inner_loop_tf(0.3, order, zeta)
    half_power_db = -20 * math.log10(math.sqrt(2))  # -3.01 dB: |G| = 1/sqrt(2)
    assert control.bandwidth(g, dbdrop=half_power_db) == pytest.approx(0.3 * 2 * math.pi, rel=1e-6)
    assert control.dcgain(g) == pytest.approx(1.0)


def pos_err(c):
    return np.hypot(c["x_e_true_m"], c["y_e_true_m"])


def test_proposition_1_converges_from_a_large_unsaturated_error():
    c = run_kinematic(
        kx=0.2,
        ky=0.004,
        bv_hz=0.5,
        bpsi_hz=0.5,
        omega_r_radps=0.0,
        err0=(200.0, 150.0, 0.5),
        duration_s=300.0,
    )
    e = pos_err(c)
    assert e[0] == pytest.approx(250.0)
    assert e[-1] < 0.05
    assert abs(c["psi_e_true_rad"][-1]) < 1e-3
    assert c["v_cmd_mps"].min() > 1.0  # never clipped: the envelope is wide


@pytest.mark.parametrize("order", [1, 2])
@pytest.mark.parametrize("err0", [(20.0, 20.0, 0.1), (-30.0, 10.0, -0.1)])
def test_proposition_2_error_stays_under_the_exponential_bound(order, err0):
    kx, ky, v = 0.3, 0.01, 25.0
    k = min(kx, ky * v)  # eq. (21)
    # inner loops 10x faster than the outer loops
    c = run_kinematic(
        kx=kx,
        ky=ky,
        bv_hz=10 * kx / (2 * math.pi),
        bpsi_hz=10 * ky * v / (2 * math.pi),
        omega_r_radps=0.0,
        err0=err0,
        duration_s=40.0,
        order=order,
    )
    e = pos_err(c)
    bound = e[0] * np.exp(-k * c["t_s"])
    assert np.all(e <= 1.2 * bound)
    assert e[-1] < 0.01 * e[0]


def test_on_the_circle_a_lagging_heading_loop_leaves_the_predicted_cross_track_offset():
    # first-order heading loop: psi lags a ramp by omega_r / B_psi, so atan(k_y y_e) ~ that lag
    ky, bpsi_hz = 0.005, 0.2
    c = run_kinematic(kx=0.2, ky=ky, bv_hz=0.3, bpsi_hz=bpsi_hz, duration_s=300.0)
    predicted = math.tan(0.05 / (2 * math.pi * bpsi_hz)) / ky
    assert np.mean(c["y_e_true_m"][-500:]) == pytest.approx(predicted, rel=0.05)


def test_separation_rule_matters_gains_far_above_the_bounds_oscillate_or_diverge():
    # slow second-order heading loop: B_psi = 0.05 Hz -> k_y_max = 0.0025 1/m
    common = dict(kx=0.3, bv_hz=0.3, bpsi_hz=0.05, order=2, zeta=0.5, omega_r_radps=0.0)
    ok = run_kinematic(ky=0.002, duration_s=300.0, **common)
    bad = run_kinematic(ky=0.02, duration_s=300.0, **common)
    assert pos_err(ok)[-500:].max() < 0.01
    late_bad = pos_err(bad)[-500:]
    assert late_bad.max() > pos_err(bad)[0]  # grows beyond the initial error
    assert np.ptp(bad["y_e_true_m"][-500:]) > 50.0  # and keeps oscillating


def test_rates_that_do_not_divide_are_rejected():
    with pytest.raises(ValueError, match="fc_hz"):
        Rates(sim_hz=120.0, fc_hz=7.0, fs_hz=7.0)
    with pytest.raises(ValueError, match="fs_hz / fc_hz"):
        Rates(sim_hz=120.0, fc_hz=10.0, fs_hz=15.0)
    r = Rates(sim_hz=120.0, fc_hz=5.0, fs_hz=40.0)
    assert (r.ticks_per_control, r.gen_steps_per_control) == (24, 8)


@pytest.mark.parametrize("sim_hz", [50.0, 120.0])
def test_kinematic_inner_loops_follow_their_continuous_step_at_any_sim_rate(sim_hz):
    """The kinematic aircraft steps once per sim tick and is discretised at that tick (exact
    zero-order hold): a held heading step is the continuous step response at every rate."""
    g = inner_loop_tf(0.2, 2, 0.7)
    ac = KinematicAircraft(inner_loop_tf(0.3), g, 1.0 / sim_hz)
    ac.reset(0.0, 0.0, 0.0, 25.0, 300.0)
    for _ in range(round(1.5 * sim_hz)):
        s = ac.step(AutopilotCommand(25.0, 0.1, 300.0))
    t = np.linspace(0.0, 1.5, 1501)
    truth = 0.1 * control.step_response(g, t).outputs[-1]
    assert s.t_s == pytest.approx(1.5)
    assert s.psi_rad == pytest.approx(truth, rel=1e-6)


@pytest.mark.parametrize("order", [1, 2])
@pytest.mark.parametrize("err0", [(20.0, 20.0, 0.1), (-30.0, 10.0, -0.1)])
@pytest.mark.parametrize("wind_from_deg", [0.0, 90.0, 225.0])
def test_proposition_2_in_wind_the_ground_law_stays_under_the_exponential_bound(
    order, err0, wind_from_deg
):
    """GIVEN the kinematic aircraft in a 5 m/s steady wind, the true wind known and the ground
    velocity measured, WHEN low2010_wind flies a straight reference from the paper's initial
    error (in the ground frame), THEN ||(x_e, y_e)|| stays under ||chi_0|| exp(-k t) as in
    calm air: in course and ground speed the error dynamics are eqs. (9) exactly, and the wind
    triangle is a static map between the commands and the inner loops' (V, psi)."""
    kx, ky, v = 0.3, 0.01, 25.0
    k = min(kx, ky * v)
    frm = math.radians(wind_from_deg)
    wind = (-5.0 * math.cos(frm), -5.0 * math.sin(frm))  # FROM frm: toward frm + 180 deg
    common = dict(kx=kx, ky=ky, omega_r_radps=0.0, err0=err0, duration_s=40.0, order=order)
    fast = dict(bv_hz=10 * kx / (2 * math.pi), bpsi_hz=10 * ky * v / (2 * math.pi))
    c = run_kinematic(**common, **fast, wind_ne_mps=wind, ground_law=True)
    e = pos_err(c)
    assert e[0] == pytest.approx(math.hypot(err0[0], err0[1]), rel=1e-9)
    assert np.all(e <= 1.2 * e[0] * np.exp(-k * c["t_s"]))
    assert e[-1] < 0.01 * e[0]
    # the paper's law in the same wind keeps a standing error instead (README, Theory notes)
    paper = pos_err(run_kinematic(**common, **fast, wind_ne_mps=wind))
    assert paper[-1] > 100 * e[-1]


def test_in_a_wind_the_envelope_cannot_fly_the_ground_law_holds_the_path_and_halves_the_lead():
    """GIVEN the 500 m circle at V_r = 25 m/s in a 10 m/s wind (the schedule needs 15-35 m/s
    of air, the envelope gives 20-35), the true wind known, WHEN low2010_wind flies it, THEN
    the path is held (rms path error below 1.5 m: the heading loop's lag of the ramp, no
    feedforward here) while the along-track error swings within +-M, M = 48.6 m, half the
    97 m each lap forces (tests/unit/test_along_track.py), and never more."""
    from tracker.laws.along_track import along_track_plan
    from tracker.reference.generator import Segment
    from tracker.reference.mission import segments_mission
    from tracker.sim.path_error import path_errors

    wind = (6.0, 8.0)
    m = along_track_plan(25.0, 0.05, wind, (20.0, 35.0), 0.0).bound_m
    c = run_kinematic(
        kx=0.4,
        ky=0.017,
        bv_hz=0.636,
        bpsi_hz=0.68,
        duration_s=400.0,
        envelope=(20.0, 35.0),
        wind_ne_mps=wind,
        ground_law=True,
    )
    late = c["t_s"] >= 150.0  # two laps on: the start's own transient is over
    e = pos_err(c)[late]
    circle = segments_mission((0.0, 0.0, 0.0), [Segment(400.0, 25.0, 0.05)], 520.0)
    path = np.abs(path_errors(circle, c["t_s"], c["x_m"], c["y_m"]).cross_m)[late]
    assert 0.9 * m < e.max() < 1.1 * m
    assert np.sqrt(np.mean(path**2)) < 1.5 and path.max() < 4.0
    assert (c["v_cmd_mps"] != c["v_cmd_unsat_mps"]).mean() > 0.2  # it was held at the envelope
