"""The virtual-time consensus alone, on a fleet of vehicles that track perfectly (lag 0),
against its closed forms: exp(-k lambda_2 t) without delay, the Olfati-Saber and Murray
delay bound k lambda_max tau < pi/2, losses, and the rate limits."""

from __future__ import annotations

import math

import numpy as np
import pytest

from tracker.coordination.graph import adjacency, connected, laplacian, spectrum
from tracker.coordination.network import Network
from tracker.coordination.virtual_time import VirtualTime, disagreement_s

SIM_HZ = 120.0


def fly(
    gamma0,
    graph="complete",
    k=0.5,
    t_s=10.0,
    period=1,
    delay=0,
    loss=0.0,
    n_c=1,
    lag=None,
    max_rate=100.0,
    k_p=0.0,
    seed=0,
    v_r=25.0,
    envelope=(0.0, math.inf),
):
    """(times, gammas) of a consensus-only fleet stepped on the tick clock."""
    gamma0 = np.asarray(gamma0, float)
    ids = [f"uav{i}" for i in range(gamma0.size)]
    a = adjacency(ids, graph)
    net = Network(a, period, delay, loss, np.random.default_rng(seed))
    vt = VirtualTime(a, net, k, k_p, max_rate, 1 / SIM_HZ, n_c, gamma0)
    lag = np.zeros(gamma0.size) if lag is None else np.asarray(lag, float)
    ts, gs, rates = [], [], []
    for k0 in range(0, round(t_s * SIM_HZ), n_c):
        ts.append(k0 / SIM_HZ)
        gs.append(vt.gamma_s.copy())
        rates.append(vt.update(k0, lag, np.full(gamma0.size, v_r), envelope).copy())
    return np.array(ts), np.array(gs), np.array(rates), net


def test_given_named_graphs_when_built_then_their_laplacian_spectra_are_the_closed_forms():
    ids = [str(i) for i in range(5)]
    l2, lmax = spectrum(adjacency(ids, "complete"))
    assert (l2, lmax) == pytest.approx((5.0, 5.0))
    l2, lmax = spectrum(adjacency(ids, "ring"))
    assert l2 == pytest.approx(2 - 2 * math.cos(2 * math.pi / 5))
    l2, _ = spectrum(adjacency(ids, "line"))
    assert l2 == pytest.approx(2 - 2 * math.cos(math.pi / 5))
    a = adjacency(ids, [["0", "1"], ["3", "4"]])
    assert not connected(a) and laplacian(a).sum() == 0
    with pytest.raises(ValueError, match="no vehicle 'x'"):
        adjacency(ids, [["0", "x"]])


def test_given_no_delay_and_no_loss_when_agreeing_then_disagreement_decays_as_exp_k_lambda2_t():
    ids = [str(i) for i in range(5)]
    a = adjacency(ids, "ring")
    lam2 = spectrum(a)[0]
    w, v = np.linalg.eigh(laplacian(a))
    fiedler = v[
        :, 1
    ]  # the slowest mode alone (gamma' stays > 0): its decay is exactly the closed form
    k = 0.4
    t, g, rate, _ = fly(fiedler, graph="ring", k=k, t_s=8.0)
    d = g - g.mean(axis=1, keepdims=True)
    ratio = np.linalg.norm(d, axis=1) / np.linalg.norm(d[0])
    h = 1 / SIM_HZ  # the Euler step: (1 - h k lambda_2)^n, within O(h) of the exponential
    np.testing.assert_allclose(ratio, (1 - h * k * lam2) ** np.arange(t.size), rtol=1e-9)
    # log(1 - x) = -x - x^2/2 - ...: after n steps the relative gap is n (h k lambda_2)^2 / 2
    gap = 0.5 * (h * k * lam2) ** 2 * t.size
    np.testing.assert_allclose(ratio, np.exp(-k * lam2 * t), rtol=1.1 * gap)
    # the mean advances at the nominal rate: the consensus only redistributes time
    np.testing.assert_allclose(g.mean(axis=1), g[0].mean() + t, atol=1e-9)
    # any start decays at least as fast as the slowest mode
    t, g, _, _ = fly([0.0, 0.6, -0.4, 0.2, 1.0], graph="ring", k=k, t_s=8.0)
    d = g - g.mean(axis=1, keepdims=True)
    bound = np.linalg.norm(d[0]) * np.exp(-k * lam2 * t) * 1.01
    assert np.all(np.linalg.norm(d, axis=1) <= bound)


@pytest.mark.parametrize(("k_lambda_tau", "converges"), [(1.2, True), (2.0, False)])
def test_given_a_delay_when_k_lambda_max_tau_crosses_pi_over_2_then_agreement_turns_to_oscillation(
    k_lambda_tau, converges
):
    tau_s = 0.5
    lam_max = 4.0  # complete graph of 4
    k = k_lambda_tau / (lam_max * tau_s)
    linear = (-math.inf, math.inf)  # no rate limit: the linear delayed consensus itself
    t, g, _, net = fly(
        [0.0, 1.0, 0.0, 1.0], k=k, delay=round(tau_s * SIM_HZ), t_s=30.0, envelope=linear
    )
    spread = np.array([disagreement_s(row) for row in g])
    early, late = spread[t < 5].max(), spread[t > 25].max()
    if converges:
        assert late < 0.05 * early
    else:
        assert late > 2.0 * early  # the oscillation grows
        sign_changes = np.count_nonzero(np.diff(np.sign(g[:, 0] - g[:, 1])))
        assert sign_changes > 10
    assert net.counts.lost == 0 and net.counts.delivered > 0


def test_given_losses_when_messages_drop_then_agreement_is_slower_and_counted():
    g0 = [0.0, 4.0, 0.0, 4.0]
    _, g_clean, _, _ = fly(g0, graph="ring", k=0.3, period=12, t_s=10.0)
    _, g_lossy, _, net = fly(g0, graph="ring", k=0.3, period=12, loss=0.6, t_s=10.0)
    _, g_dead, _, dead = fly(g0, graph="ring", k=0.3, period=12, loss=1.0, t_s=10.0)
    d = [disagreement_s(g[-1]) for g in (g_clean, g_lossy, g_dead)]
    assert d[0] < d[1] < d[2]
    assert d[1] < 0.5 * 4.0  # still agreeing: the delivered links stay connected on average
    assert d[2] == pytest.approx(4.0)  # nothing delivered: no coordination at all
    c = net.counts
    assert c.sent == 10 * 10 * 8  # 10 sends a second, 8 directed links of the ring
    assert c.lost + c.delivered == c.sent
    assert c.lost / c.sent == pytest.approx(0.6, abs=0.06)
    assert dead.counts.delivered == 0


def test_given_a_large_disagreement_when_limited_then_v_r_gamma_rate_stays_in_the_envelope():
    _, _, rate, _ = fly([0.0, 30.0], k=5.0, max_rate=0.3, t_s=2.0)
    assert rate.max() == pytest.approx(1.3) and rate.min() == pytest.approx(0.7)
    _, _, rate, _ = fly([0.0, 30.0], k=5.0, max_rate=0.3, t_s=2.0, envelope=(22.0, 30.0))
    assert 25 * rate.max() == pytest.approx(30.0) and 25 * rate.min() == pytest.approx(22.0)


def test_given_one_vehicle_behind_its_schedule_when_progress_enters_then_the_others_wait():
    lag = [10.0, 0.0, 0.0]  # vehicle 0 is 10 s behind its reference
    _, g, rate, _ = fly([0.0, 0.0, 0.0], k=0.5, k_p=0.2, lag=lag, max_rate=0.3, t_s=20.0)
    xi = g - np.array(lag)
    assert rate[5, 1] < 1.0 and rate[5, 2] < 1.0  # the others slow down
    assert disagreement_s(xi[-1]) < 0.2 * disagreement_s(xi[0])  # progress agrees
    _, g0, _, _ = fly([0.0, 0.0, 0.0], k=0.5, k_p=0.0, lag=lag, max_rate=0.3, t_s=20.0)
    assert g0[-1, 0] > g[-1, 0]  # without the progress term its own reference does not wait


def test_given_a_sampled_circle_when_read_between_samples_then_it_is_the_closed_form_circle():
    from tracker.reference.generator import ReferenceGenerator, Segment, analytic_circle
    from tracker.reference.sampled import SampledReference

    seg = [Segment(100.0, 25.0, 0.05)]
    ref = SampledReference(ReferenceGenerator(0.0, 0.0, 0.3, seg, 5.0, "rk4"), 120.0)
    t = np.linspace(0.0, 99.9, 777)  # mostly between samples
    got = np.array([ref.pose_at(float(x)) for x in t])
    x, y = analytic_circle(t, 0.0, 0.0, 0.3, 25.0, 0.05)
    assert np.max(np.hypot(got[:, 0] - x, got[:, 1] - y)) < 1e-3  # RK4 + Hermite, 5 m apart
    np.testing.assert_allclose(got[:, 2], 0.3 + 0.05 * t, atol=1e-9)
    assert ref.length_m == pytest.approx(2500.0) and ref.end_s == 100.0
    gen = ReferenceGenerator(0.0, 0.0, 0.3, seg, 5.0, "rk4")
    p = gen.advance(37)  # at a sample time: the generator's own pose, exactly
    assert ref.pose_at(37 / 5.0)[:3] == (p.x_m, p.y_m, p.psi_rad)


def test_given_a_noisy_lag_when_low_passed_then_the_rate_noise_shrinks_as_the_filter_predicts():
    """A first-order low-pass y += a (x - y) of white noise leaves sqrt(a / (2 - a)) of its
    standard deviation; with one vehicle (no neighbours) u = -k_p lag_f exactly."""
    rng = np.random.default_rng(1)
    n_c, sigma, k_p = 24, 0.12, 1.0  # the 5 Hz control period; GPS noise of 3 m at 25 m/s
    spreads = {}
    for tau in (0.0, 2.0):
        a = np.zeros((1, 1))
        net = Network(a, 60, 24, 0.0, np.random.default_rng(0))
        vt = VirtualTime(a, net, 0.5, k_p, 0.9, 1 / SIM_HZ, n_c, lag_tau_s=tau)
        rates = [
            vt.update(k * n_c, rng.normal(0.0, sigma, 1), np.full(1, 25.0))[0] for k in range(20000)
        ]
        spreads[tau] = np.std(rates[100:])
    alpha = 1 - math.exp(-n_c / SIM_HZ / 2.0)
    assert spreads[0.0] == pytest.approx(k_p * sigma, rel=0.03)
    assert spreads[2.0] / spreads[0.0] == pytest.approx(math.sqrt(alpha / (2 - alpha)), rel=0.1)
