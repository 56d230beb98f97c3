"""Navigation end to end: ``none`` and ``white`` leave today's logs as they were,
bit for bit; the EKF meets its accuracy floors on JSBSim;
with a Gauss-Markov GPS the true error is the GPS's own wander, and the filter says so; and
through the capture from the paper's initial error its heading is as uncertain as it says."""

import hashlib
import math

import numpy as np
import pytest
from scipy.stats import chi2

from tests.helpers.paths import ROOT
from tracker.angles import wrap_pi
from tracker.flight.run import run_scenario
from tracker.log.reader import columns, raw_payloads
from tracker.log.schema import NAVIGATION_FIELDS
from tracker.sim.scenario import load_scenario

# sha256 of the /tracker payloads flown at main 6d39bd9, before the estimators were added
# (the same machine's JSBSim wheel: a different JSBSim build may round differently)
MAIN_TRACKER_SHA256 = {
    "circle_kinematic": "31c375daab82797f4a946bce7092f8a132eebcf2aa62373fbff4e16828dd8c15",
    "straight_line": "499db2579919a12d20d85142c7af68bb21ad9785f577544ddca175b0b8f4ef05",
    # low2010_auto, kinematic, 100 s, navigation.gps.rate_hz 1: the's hold (now estimator hold)
    "hold_1hz": "3f8b59f385136ea0f08ba99393de17fb3fafa820a98a2820b9c198a9cdf6e5ca",
}
HOLD_1HZ = [
    ("navigation.gps.rate_hz", 1.0),
    ("aircraft", "kinematic"),
    ("duration_s", 100),
    ("t_settle_s", 50),
    ("navigation.estimator", "hold"),
]


def tracker_sha256(tmp_path, scn) -> str:
    res = run_scenario(scn, tmp_path / "o", progress=False, figure=False)
    assert res.status == "completed"
    return hashlib.sha256(
        b"".join(raw_payloads(tmp_path / "o" / "run.mcap")["/tracker"])
    ).hexdigest()


@pytest.mark.parametrize("name", ["circle_kinematic", "straight_line", "hold_1hz"])
def test_none_and_white_reproduce_the_logs_of_main_bit_for_bit(tmp_path, name):
    if name == "hold_1hz":
        scn = load_scenario(ROOT / "scenarios" / "low2010_auto.yaml", HOLD_1HZ)
    else:
        scn = load_scenario(ROOT / "scenarios" / f"{name}.yaml")
        assert scn.navigation.estimator == "none" and scn.navigation.gps.model == "white"
    assert tracker_sha256(tmp_path, scn) == MAIN_TRACKER_SHA256[name]


AUTO = ROOT / "scenarios" / "low2010_auto.yaml"
WHITE_1HZ_EKF = [("navigation.gps.rate_hz", 1.0), ("navigation.estimator", "ekf")]


@pytest.mark.jsbsim
def test_given_1_hz_white_gps_the_ekf_tracks_within_its_floors(tmp_path):
    """low2010_auto (sigma 3 m, 0.1 rad) with the fix once a second: rms position error <=
    2.0 m after t_settle (the hold: 15.8 m), the heading estimate's rms error <= 0.03 rad."""
    res = run_scenario(load_scenario(AUTO, WHITE_1HZ_EKF), None, progress=False, figure=False)
    m = res.summary.metrics
    assert res.status == "completed" and res.summary.tracking == "converged"
    assert m.rms_pos_err_m <= 2.0
    assert m.rms_nav_psi_err_rad <= 0.03
    assert m.rms_nav_pos_err_m < 3.0  # a raw 3 m fix is 4.2 m rms


@pytest.mark.jsbsim
def test_with_a_gauss_markov_gps_the_true_error_is_the_gps_wander(tmp_path):
    """gps_1hz_ekf: the law tracks the estimate (its own error small), the estimate's error is
    the GPS's slow wander (not observable from the GPS alone), and the filter's standard
    deviation stays near the wander's 4.93 m: it knows."""
    out = tmp_path / "run"
    res = run_scenario(
        load_scenario(ROOT / "scenarios" / "gps_1hz_ekf.yaml"), out, progress=False, figure=False
    )
    m = res.summary.metrics
    c = columns(out / "run.mcap", "/navigation", NAVIGATION_FIELDS)
    late = c["t_s"] >= 100
    std = np.hypot(c["std_x_m"], c["std_y_m"])[late]
    assert np.mean(std) == pytest.approx(4.93 * math.sqrt(2), rel=0.05)
    # true error = estimation error + the law's error on the estimate, the first dominating
    assert m.rms_pos_err_m == pytest.approx(m.rms_nav_pos_err_m, abs=1.0)
    assert m.rms_nav_psi_err_rad <= 0.03


@pytest.mark.jsbsim
def test_through_the_capture_the_ekfs_heading_is_as_uncertain_as_it_says(tmp_path):
    """GIVEN gps_1hz_ekf's capture from the paper's initial error (20 m, 20 m, 0.1 rad: the
    law rolls the aircraft to its bank limit and surges it from 25 to 32 m/s), five seeds
    WHEN the heading's error in /navigation is divided by the filter's own standard deviation
    there at every control sample from t = 0 to 30 s THEN the run-averaged z^2 lies within
    the chi-square 95 % bounds of five runs, chi2(5) / 5 in [0.17, 2.57], at 90 % of the
    samples and on average, and no |z| exceeds 4. (Before the vertical rate was taken on a
    roll-and-pitch estimate and the filter got the manoeuvre's noise: z up to 34, the mean
    of z^2 180, 2 % of the samples inside)."""
    runs = 5
    z = []
    for seed in range(1, runs + 1):
        scn = load_scenario(
            ROOT / "scenarios" / "gps_1hz_ekf.yaml",
            [("duration_s", 30), ("t_settle_s", 10), ("seed", seed)],
        )
        out = tmp_path / f"s{seed}"
        assert run_scenario(scn, out, progress=False, figure=False).status == "completed"
        c = columns(out / "run.mcap", "/navigation", NAVIGATION_FIELDS)
        err = np.array([wrap_pi(e) for e in c["psi_rad"] - c["psi_true_rad"]])
        z.append(err / c["std_psi_rad"])
    z = np.array(z)
    assert z.shape[1] == 151  # every control sample from t = 0 at 5 Hz
    z2 = np.mean(z**2, axis=0)
    lo, hi = chi2.ppf(0.025, runs) / runs, chi2.ppf(0.975, runs) / runs
    assert np.mean((z2 >= lo) & (z2 <= hi)) >= 0.9
    assert lo <= np.mean(z2) <= hi
    assert np.max(np.abs(z)) < 4.0
