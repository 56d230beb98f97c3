"""GIVEN a flight in a steady wind WHEN the navigation block measures ground velocity and
airspeed THEN the wind estimate settles on the wind, each noise key sets its channel's
spread, and ``truth`` hands the law the scenario's wind; all of it is in ``/navigation``."""

import math

import numpy as np
import pytest

from tests.helpers.scenarios import KINEMATIC, STRAIGHT, scenario
from tracker.flight.run import run_scenario
from tracker.log.reader import columns
from tracker.log.schema import NAVIGATION_FIELDS

WIND = {"wind.north_mps": 3.0, "wind.east_mps": -4.0}
PAPER_NOISE = {
    "navigation.gps.sigma_x_m": 3.0,
    "navigation.gps.sigma_y_m": 3.0,
    "navigation.heading.sigma_rad": 0.1,
}


def navigation(tmp_path, base, changes) -> dict[str, np.ndarray]:
    out = tmp_path / "run"
    res = run_scenario(scenario(base, changes), out, progress=False, figure=False)
    assert res.status == "completed", res.summary.reason
    return columns(out / "run.mcap", "/navigation", NAVIGATION_FIELDS)


def test_the_estimate_settles_on_the_wind_within_its_noise(tmp_path):
    tau_s = 10.0
    c = navigation(
        tmp_path,
        KINEMATIC,
        {**WIND, **PAPER_NOISE, "duration_s": 120, "tracker.wind_estimate.tau_s": tau_s},
    )
    assert c["wind_north_true_mps"] == pytest.approx(3.0, abs=1e-9)  # kinematic: exactly
    late = c["t_s"] >= 3 * tau_s
    # one measurement's spread: GPS velocity 0.1, airspeed 0.5 and V sigma_psi = 2.5 m/s; the
    # low-pass keeps sqrt(a / (2 - a)) of it (0.25 m/s at a = 1 - exp(-0.2 / 10))
    a = 1 - math.exp(-0.2 / tau_s)
    sigma = math.sqrt(0.1**2 + 0.5**2 + (25 * 0.1) ** 2) * math.sqrt(a / (2 - a))
    for axis, w in (("north", 3.0), ("east", -4.0)):
        err = c[f"wind_{axis}_mps"][late] - w
        assert abs(err.mean()) < 2 * sigma and err.std() < 1.5 * sigma


def test_the_time_constant_key_sets_how_fast_the_estimate_follows(tmp_path):
    """A start from the first noisy measurement: the estimate's spread over the first seconds
    shrinks with a longer tau (the filter averages more samples)."""
    spread = {}
    for tau_s in (2.0, 20.0):
        c = navigation(
            tmp_path / str(tau_s),
            KINEMATIC,
            {**WIND, **PAPER_NOISE, "duration_s": 60, "tracker.wind_estimate.tau_s": tau_s},
        )
        spread[tau_s] = np.std(c["wind_east_mps"][c["t_s"] >= 40])
    assert spread[20.0] < 0.5 * spread[2.0]  # sqrt(a): 0.31x predicted


def test_each_noise_key_sets_the_spread_of_its_channel(tmp_path):
    c = navigation(
        tmp_path,
        KINEMATIC,
        {
            "navigation.gps.sigma_v_mps": 0.3,
            "navigation.airspeed.sigma_mps": 1.2,
            "duration_s": 200,
        },
    )
    n = c["t_s"].size  # 1000 samples: the sample std is within ~5 % of sigma
    assert np.std(c["v_north_mps"] - c["v_north_true_mps"]) == pytest.approx(0.3, rel=0.1)
    assert np.std(c["v_east_mps"] - c["v_east_true_mps"]) == pytest.approx(0.3, rel=0.1)
    assert np.std(c["airspeed_mps"] - c["airspeed_true_mps"]) == pytest.approx(1.2, rel=0.1)
    assert n > 900


def test_truth_hands_the_law_the_scenarios_wind_on_jsbsim(tmp_path):
    c = navigation(tmp_path, STRAIGHT, {**WIND, "duration_s": 20, "tracker.wind_estimate": "truth"})
    assert np.all(c["wind_north_mps"] == 3.0) and np.all(c["wind_east_mps"] == -4.0)
    # and the truth of the log is the air mass's motion from the 6DOF state: the wind
    assert c["wind_north_true_mps"] == pytest.approx(3.0, abs=0.05)
    assert c["wind_east_true_mps"] == pytest.approx(-4.0, abs=0.05)
