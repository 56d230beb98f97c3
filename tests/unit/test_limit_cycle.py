"""The design map's classifier on synthetic error signals: a decaying response, a limit
cycle, a divergence, noise alone (no flight)."""

import numpy as np

from tracker.sim.limit_cycle import classify, oscillation

T = np.arange(0.0, 300.0, 0.2)  # 5 Hz, as f_c
R_C, R_L, T_SETTLE = 10.0, 100.0, 100.0


def noise(seed, sigma=1.0):
    return np.random.default_rng(seed).normal(0.0, sigma, T.size)


def test_given_a_decaying_response_with_noise_then_it_is_converged():
    xe = 30.0 * np.exp(-T / 20.0) * np.sin(0.5 * T) + noise(1)
    b = classify(T, xe, noise(2), T_SETTLE, R_C, R_L)
    assert b.cls == "converged"
    assert b.x_e.growth < 1.5 and b.x_e.peak_fraction < 0.5


def test_given_a_sustained_limit_cycle_then_it_is_oscillating_at_its_frequency_and_size():
    xe = 20.0 * np.sin(2 * np.pi * 0.1 * T) + noise(3)
    b = classify(T, xe, noise(4), T_SETTLE, R_C, R_L)
    assert b.cls == "oscillating"
    assert abs(b.x_e.freq_hz - 0.1) < 0.01
    assert abs(b.x_e.amplitude_m - 20.0) < 1.0  # a sinusoid of amplitude A: variance A^2 / 2
    assert 0.9 < b.x_e.growth < 1.1


def test_given_a_small_limit_cycle_inside_the_radius_then_it_is_still_oscillating():
    ye = 3.0 * np.sin(2 * np.pi * 0.2 * T)  # within 10 m all along: the verdict says converged
    b = classify(T, np.zeros_like(T), ye, T_SETTLE, R_C, R_L)
    assert b.inside_fraction == 1.0 and b.cls == "oscillating"


def test_given_a_divergence_then_it_is_lost():
    xe = np.exp((T - 100.0) / 30.0) * np.sin(0.8 * T)
    assert classify(T, xe, noise(5), T_SETTLE, R_C, R_L).cls == "lost"


def test_given_a_flight_that_did_not_complete_then_it_is_lost_whatever_its_errors():
    assert classify(T, noise(6), noise(7), T_SETTLE, R_C, R_L, completed=False).cls == "lost"


def test_given_gps_like_noise_alone_then_it_is_no_cycle():
    b = classify(T, noise(8, 3.0), noise(9, 3.0), T_SETTLE, R_C, R_L)
    assert b.cls == "converged"
    assert b.x_e.peak_fraction < 0.2 and b.y_e.peak_fraction < 0.2


def test_given_an_offset_outside_the_radius_then_it_is_not_converged():
    ye = 15.0 + noise(10)
    assert classify(T, noise(11), ye, T_SETTLE, R_C, R_L).cls == "not_converged"


def test_the_trend_and_mean_are_not_a_cycle():
    o = oscillation(T, 5.0 + 0.1 * T)
    assert o.amplitude_m < 1e-6
