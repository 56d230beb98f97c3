"""The linear boundary of the sampled tracking loop against closed forms (no flight)."""

import math

import pytest

from tracker.laws.stability import (
    InnerLoop,
    TrackingLoop,
    fc_boundary_hz,
    first_order_kx_boundary,
    kx_boundary,
    ky_boundary,
)

B_V, B_PSI, V_R = 1.885, 1.2566, 25.0  # the paper's 0.3 Hz and 0.2 Hz in rad/s


def loop(omega_r=0.0, v=None, psi=None):
    v = v or InnerLoop.first_order(B_V)
    psi = psi or InnerLoop.first_order(B_PSI)
    return TrackingLoop.of(v, psi, V_R, omega_r)


@pytest.mark.parametrize("fc_hz", [0.5, 1.0, 2.0, 5.0, 20.0])
def test_the_sampled_kx_boundary_with_first_order_loops_is_jurys_closed_form(fc_hz):
    got = kx_boundary(loop(), 1e-4, fc_hz, 1e-3, 1e4)
    assert got == pytest.approx(first_order_kx_boundary(B_V, fc_hz), rel=1e-3)


@pytest.mark.parametrize("fc_hz", [0.5, 5.0])
def test_the_lateral_axis_is_the_same_closed_form_with_ky_vr(fc_hz):
    got = ky_boundary(loop(), 1e-3, fc_hz, 1e-6, 100.0)
    assert got * V_R == pytest.approx(first_order_kx_boundary(B_PSI, fc_hz), rel=1e-3)


def test_first_order_loops_without_sampling_are_stable_for_every_gain():
    lp = loop(omega_r=0.05)
    for kx, ky in [(0.01, 1e-4), (1.0, 0.01), (100.0, 10.0)]:
        assert lp.stable(kx, ky, None)


def test_a_second_order_airspeed_loop_without_sampling_follows_routh():
    """(s^2 + 2 zeta w s + w^2) s + w^2 k_x: stable iff k_x < 2 zeta w."""
    w, zeta = 2.0, 0.4
    v = InnerLoop((w * w,), (1.0, 2 * zeta * w, w * w))
    got = kx_boundary(loop(v=v), 1e-4, None, 1e-3, 1e3)
    assert got == pytest.approx(2 * zeta * w, rel=1e-3)


def test_a_delay_brings_the_boundary_in():
    free = kx_boundary(loop(), 1e-4, 5.0, 1e-3, 1e4)
    late = kx_boundary(loop(v=InnerLoop.first_order(B_V, 0.3)), 1e-4, 5.0, 1e-3, 1e4)
    assert late < 0.5 * free


def test_the_control_rate_boundary_is_where_the_sampled_loop_loses_stability():
    kx = 0.5 * first_order_kx_boundary(B_V, 1.0)  # stable at 1 Hz with margin
    fc = fc_boundary_hz(loop(), kx, 1e-4, 0.01, 100.0)
    assert fc < 1.0
    assert first_order_kx_boundary(B_V, fc) == pytest.approx(kx, rel=1e-3)
    assert math.isfinite(fc)
