"""The longitudinal modes are named by their eigenvectors, not by frequency order: the phugoid
trades speed and pitch attitude, the short period is angle of attack and pitch rate. Checked on
a constructed system (where frequency order would swap them), and on the Aerosonde and the
J3Cub (whose short period is overdamped at 30 m/s: two real roots beside the phugoid pair)
against the book's approximations: Lanchester's phugoid sqrt(2) g / V, and the short-period
approximation (the w, q block of A alone)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from aircraft.linear import LinearModel, classify_modes
from tracker.units import G_MPS2


def _by_name(modes) -> dict[str, list]:
    out: dict[str, list] = {}
    for m in modes:
        out.setdefault(m.name, []).append(m)
    return out


def _model(lon_pairs, v_mps: float = 25.0) -> LinearModel:
    """A real A whose longitudinal eigenpairs are ``lon_pairs`` [(lambda, (u, w, q, theta))]
    (each complex one with its conjugate) and a plain lateral block."""
    lam, vec = [], []
    for ev, v in lon_pairs:
        full = np.zeros(8, complex)
        full[:4] = v
        lam += [ev, np.conj(ev)]
        vec += [full, np.conj(full)]
    for ev, v in [(-0.6 + 2.0j, (1.0, 0.5j, 0.3, 0.2))]:  # a Dutch roll pair
        full = np.zeros(8, complex)
        full[4:] = v
        lam += [ev, np.conj(ev)]
        vec += [full, np.conj(full)]
    for ev, v in [(-8.0, (0.0, 1.0, 0.0, 0.1)), (-0.05, (0.1, 0.0, 0.1, 1.0))]:  # roll, spiral
        full = np.zeros(8, complex)
        full[4:] = v
        lam.append(ev)
        vec.append(full)
    t = np.array(vec).T
    a = t @ np.diag(lam) @ np.linalg.inv(t)
    assert np.abs(a.imag).max() < 1e-9
    return LinearModel(A=a.real, B=np.zeros((8, 4)), airspeed_mps=v_mps)


def test_a_fast_speed_and_pitch_pair_is_the_phugoid_whatever_its_frequency():
    """GIVEN a speed/pitch-attitude pair at 3 rad/s and an alpha/pitch-rate pair at 1 rad/s
    (frequency order says the first is the short period) WHEN the modes are classified THEN
    the eigenvectors decide: 3 rad/s is the phugoid, 1 rad/s the short period."""
    v = 25.0
    speed_pitch = (-0.1 + 3.0j, (v * 1.0, v * 0.01, 0.02 + 0.03j, 0.8j))
    alpha_rate = (-0.5 + 1.0j, (v * 0.01, v * 1.0, 0.9 + 0.2j, 0.3))
    names = _by_name(classify_modes(_model([speed_pitch, alpha_rate], v)))
    assert names["phugoid"][0].wn_radps == pytest.approx(abs(speed_pitch[0]))
    assert names["short period"][0].wn_radps == pytest.approx(abs(alpha_rate[0]))
    assert names["phugoid"][0].speed_pitch_share > 0.5 > names["short period"][0].speed_pitch_share


@pytest.fixture(scope="module", params=[("aerosonde", 25.0), ("J3Cub", 30.0)])
def linear(request):
    from aircraft.jsbsim_plant import JSBSimPlant
    from aircraft.linear import linearize
    from aircraft.trim import trim
    from tracker.cli.aircraft import trim_settings

    name, v = request.param
    plant = JSBSimPlant(name)
    settings = trim_settings(name, None, plant)
    return name, v, linearize(plant, trim(plant, v, 300.0, settings=settings), settings)


@pytest.mark.jsbsim
def test_the_phugoid_and_short_period_match_the_books_approximations(linear):
    """Lanchester: omega_ph ~ sqrt(2) g / V (within 35 %: it neglects drag and thrust); the
    short-period approximation, eig of the (w, q) block of A, within 5 % of the short-period
    roots (two complex or, overdamped, two real); the time scales apart."""
    name, v, model = linear
    names = _by_name(classify_modes(model))
    assert len(names["phugoid"]) == 1, names  # an oscillating phugoid on both
    ph = names["phugoid"][0]
    assert ph.wn_radps == pytest.approx(math.sqrt(2) * G_MPS2 / v, rel=0.35), name
    assert ph.stable and 0 < ph.zeta < 0.3
    sp = names.get("short period") or names["short period (real)"]
    roots = sorted((m.eigenvalue for m in sp), key=lambda e: e.real)
    if len(sp) == 1:  # a complex pair: its conjugate
        roots = [sp[0].eigenvalue, sp[0].eigenvalue.conjugate()]
    approx = np.linalg.eigvals(model.A[np.ix_([1, 2], [1, 2])])
    for r in roots:
        assert min(abs(r - a) for a in approx) < 0.05 * abs(r), (name, roots, approx)
    assert min(abs(r) for r in roots) > 5 * ph.wn_radps
    if name == "J3Cub":  # the case frequency order got wrong: no oscillating short period
        assert "short period" not in names and len(names["short period (real)"]) == 2
