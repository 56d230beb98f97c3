"""The plug-in law as a pure function, against its closed forms (no flight, no JSBSim)."""

import math

import pytest
from uavtrack_pursuit import PurePursuit

from tracker.laws.base import Envelope
from tracker.messages import NavEstimate, ReferencePose

NAN = math.nan
LAW = PurePursuit(lookahead_m=80.0, k_x_per_s=0.2, envelope=Envelope(18.0, 30.0))


def ref(psi_rad=0.3, v_mps=24.0):
    return ReferencePose(0.0, 100.0, -50.0, psi_rad, v_mps, 0.0)


def nav(x_m, y_m, psi_rad):
    return NavEstimate(x_m, y_m, psi_rad, NAN, NAN, NAN)


def test_on_the_reference_the_carrot_is_dead_ahead():
    r = ref()
    out = LAW(r, nav(r.x_m, r.y_m, r.psi_rad), None)
    assert out.psi_cmd_rad == pytest.approx(r.psi_rad)
    assert out.v_cmd_mps == pytest.approx(r.v_mps)


@pytest.mark.parametrize("y_e_m", [-30.0, -5.0, 12.0, 60.0])
def test_a_cross_track_error_turns_the_heading_by_atan_of_it_over_the_lookahead(y_e_m):
    r = ref()
    # the aircraft on the reference's heading, y_e to the reference's left of it (eq. 8: the
    # reference lies y_e to the aircraft's right, so the aircraft sits -y_e along the normal)
    x = r.x_m + y_e_m * math.sin(r.psi_rad)
    y = r.y_m - y_e_m * math.cos(r.psi_rad)
    out = LAW(r, nav(x, y, r.psi_rad), r.psi_rad)
    assert out.error.y_e_m == pytest.approx(y_e_m)
    assert out.psi_cmd_rad == pytest.approx(r.psi_rad + math.atan2(y_e_m, 80.0))


def test_an_along_track_error_is_corrected_with_k_x_inside_the_envelope():
    r = ref(psi_rad=0.0)
    behind = LAW(r, nav(r.x_m - 10.0, r.y_m, 0.0), 0.0)  # 10 m behind: x_e = +10 m
    assert behind.v_cmd_mps == pytest.approx(24.0 + 0.2 * 10.0)
    far = LAW(r, nav(r.x_m - 100.0, r.y_m, 0.0), 0.0)  # V_r + 20 m/s: clipped to 30
    assert (far.v_cmd_unsat_mps, far.v_cmd_mps) == pytest.approx((44.0, 30.0))


def test_the_heading_command_stays_continuous_over_laps():
    r = ref(psi_rad=0.0)
    out = LAW(r, nav(r.x_m, r.y_m, 0.0), 4 * math.pi)  # two laps flown already
    assert out.psi_cmd_rad == pytest.approx(4 * math.pi)
