"""Every ``navigation`` key acts, on the kinematic aircraft (closed forms, exact truths).

Key -> the test that changes it and sees its effect:

  navigation.gps.rate_hz            test_the_gps_rate_sets_the_fix_spacing_on_the_step_clock
  navigation.gps.latency_s          test_latency_delays_the_fix_by_exactly_latency_s
  navigation.gps.model, tau_s,      test_a_gauss_markov_gps_wanders_and_a_white_one_does_not
    sigma_x_m, sigma_y_m, sigma_white_m
  navigation.gps.bias_*, sigma_v_mps; heading.*; airspeed.sigma_mps
                                    test_physics/test_navigation_wind and test_inputs_act
  navigation.estimator              test_none_holds_the_command_between_fixes_and_hold_does_not,
                                    test_ekf_on_the_kinematic_aircraft_beats_the_raw_fix
  navigation.imu.*                  test_a_noisier_gyro_is_a_worse_heading_estimate
  navigation.ekf.wind_walk_mps_per_sqrt_s, wind_prior_mps
                                    test_the_ekfs_wind_keys_set_its_wind_uncertainty
A key that cannot act is refused: test_keys_that_cannot_act_are_refused_at_load.
"""

import math

import numpy as np
import pytest

from tests.helpers.scenarios import KINEMATIC, scenario
from tracker.flight.run import run_scenario
from tracker.log.reader import columns
from tracker.log.schema import NAVIGATION_FIELDS
from tracker.sim.scenario import ScenarioError, load_scenario

LINE = {**KINEMATIC, "trajectory": {"segments": [{"duration_s": 60, "v_r_mps": 25.0}]}}
PAPER = {"navigation.gps.sigma_x_m": 3.0, "navigation.gps.sigma_y_m": 3.0}
HEADING = {"navigation.heading.sigma_rad": 0.1}


def flown(changes: dict, base=LINE) -> dict[str, np.ndarray]:
    res = run_scenario(
        scenario(base, changes), None, progress=False, figure=False, keep_samples=True
    )
    assert res.status == "completed", res.summary.reason
    return res.samples


def logged(tmp_path, changes: dict, base=KINEMATIC) -> dict[str, np.ndarray]:
    out = tmp_path / "run"
    res = run_scenario(scenario(base, changes), out, progress=False, figure=False)
    assert res.status == "completed", res.summary.reason
    return columns(out / "run.mcap", "/navigation", NAVIGATION_FIELDS)


def test_latency_delays_the_fix_by_exactly_latency_s():
    c = flown({**PAPER, "navigation.estimator": "hold", "navigation.gps.latency_s": 0.4})
    c0 = flown({**PAPER, "navigation.estimator": "hold"})
    lag = 2  # 0.4 s at f_c = 5 Hz
    fix_err = c["x_meas_m"][lag:] - c["x_m"][:-lag]  # the fix against the truth 0.4 s before
    # the same noise draws: the delayed fix is exactly the undelayed one's error off the truth
    # the aircraft had 0.4 s earlier (its path differs a little: the law saw other positions)
    assert np.std(fix_err) == pytest.approx(3.0, rel=0.1)
    assert c["x_meas_m"][0] == c0["x_meas_m"][0]  # before t = 0: the initial state
    exact = flown({"navigation.estimator": "hold", "navigation.gps.latency_s": 0.4})
    assert np.array_equal(exact["x_meas_m"][lag:], exact["x_m"][:-lag])
    assert np.array_equal(exact["y_meas_m"][lag:], exact["y_m"][:-lag])


def test_the_gps_rate_sets_the_fix_spacing_on_the_step_clock():
    """2 Hz against f_c = 5 Hz: fixes at 0, 0.5, 1.0 s, ...; the law sees each at the first
    control sample at or after it (0, 0.6, 1.0, 1.6 s, ...): steps of 3 and 2 samples."""
    c = flown({**PAPER, "navigation.estimator": "hold", "navigation.gps.rate_hz": 2.0})
    starts = np.flatnonzero(np.diff(c["x_meas_m"]) != 0) + 1
    assert set(np.diff(starts)) == {2, 3}
    assert c["t_s"][starts[:4]] == pytest.approx([0.6, 1.0, 1.6, 2.0])


def test_a_gauss_markov_gps_wanders_and_a_white_one_does_not():
    gm = {"navigation.gps.model": "gauss_markov", "navigation.gps.tau_s": 30.0}
    lag1 = {}
    for name, changes in (("white", PAPER), ("gm", {**PAPER, **gm})):
        c = flown({**changes, "navigation.estimator": "hold", "duration_s": 60})
        e = c["x_meas_m"] - c["x_m"]
        lag1[name] = np.corrcoef(e[:-1], e[1:])[0, 1]
    assert abs(lag1["white"]) < 0.15  # 300 samples
    assert lag1["gm"] == pytest.approx(math.exp(-0.2 / 30.0), abs=0.05)
    white_on_top = {**gm, "navigation.gps.sigma_white_m": 3.0}  # 3 m wander + 3 m white
    c = flown({**PAPER, **white_on_top, "navigation.estimator": "hold", "duration_s": 60})
    step = np.diff(c["x_meas_m"] - c["x_m"])
    # fix to fix the wander moves 3 m sqrt(2 (1 - exp(-0.2/30))) = 0.35 m, the white part
    # 3 m sqrt(2) = 4.24 m
    assert np.std(step) == pytest.approx(math.hypot(3.0 * math.sqrt(2), 0.35), rel=0.1)


def test_none_holds_the_command_between_fixes_and_hold_does_not():
    slow = {**PAPER, **HEADING, "navigation.gps.rate_hz": 1.0, "duration_s": 20}
    raw = flown({**slow, "navigation.estimator": "none"})
    held = flown({**slow, "navigation.estimator": "hold"})

    def per_fix(c, key):  # the 5 control samples of each 1 s fix period
        n = 5 * (c["t_s"].size // 5)
        return c[key][:n].reshape(-1, 5)

    for key in ("psi_cmd_rad", "v_cmd_mps", "x_e_m"):  # one law output per fix, held
        blocks = per_fix(raw, key)
        assert np.all(blocks == blocks[:, :1])
    blocks = per_fix(held, "psi_cmd_rad")
    assert np.mean(blocks[:, 1:] != blocks[:, :1]) > 0.9  # the law runs on at every sample


def test_ekf_on_the_kinematic_aircraft_beats_the_raw_fix(tmp_path):
    c = logged(tmp_path, {**PAPER, **HEADING, "navigation.estimator": "ekf", "duration_s": 60})
    late = c["t_s"] >= 20
    e = np.hypot(c["x_m"] - c["x_true_m"], c["y_m"] - c["y_true_m"])[late]
    assert np.sqrt(np.mean(e**2)) < 3.0 * math.sqrt(2) / 2  # half the raw fix's error
    std = np.hypot(c["std_x_m"], c["std_y_m"])[late]
    assert 0.5 < np.mean(e**2) / np.mean(std**2) < 2.0  # its covariance says so
    assert np.all(np.isfinite(c["std_psi_rad"])) and np.all(np.isfinite(c["yaw_rate_bias_radps"]))


def test_a_noisier_gyro_is_a_worse_heading_estimate(tmp_path):
    """Between 1 Hz fixes the heading is the gyro's: 100 x its noise density widens the
    heading's uncertainty and error; the turn-on bias key is the bias's prior."""
    out = {}
    for scale in (1.0, 100.0):
        c = logged(
            tmp_path / str(scale),
            {
                **PAPER,
                **HEADING,
                "navigation.estimator": "ekf",
                "navigation.gps.rate_hz": 1.0,
                "navigation.imu.gyro_noise_radps_per_sqrt_hz": 3.4e-4 * scale,
                "navigation.imu.gyro_turn_on_bias_radps": 0.01 * scale,
                "duration_s": 60,
            },
        )
        late = c["t_s"] >= 20
        err = np.angle(np.exp(1j * (c["psi_rad"] - c["psi_true_rad"])))[late]
        out[scale] = (np.mean(c["std_psi_rad"][late]), np.sqrt(np.mean(err**2)))
        assert c["std_yaw_rate_bias_radps"][0] == pytest.approx(0.01 * scale, rel=1e-3)
    assert out[100.0][0] > 2.0 * out[1.0][0] and out[100.0][1] > 2.0 * out[1.0][1]


def test_the_ekfs_wind_keys_set_its_wind_uncertainty(tmp_path):
    std = {}
    for walk, prior in ((0.05, 10.0), (0.5, 30.0)):
        c = logged(
            tmp_path / str(walk),
            {
                **PAPER,
                **HEADING,
                "navigation.estimator": "ekf",
                "navigation.ekf.wind_walk_mps_per_sqrt_s": walk,
                "navigation.ekf.wind_prior_mps": prior,
                "duration_s": 30,
            },
        )
        std[walk] = (c["std_wind_north_mps"][-1], c["std_wind_north_mps"][0])
    assert std[0.5][0] > 2.0 * std[0.05][0]  # a faster wind walk: a wider steady state


@pytest.mark.parametrize(
    ("changes", "message"),
    [
        ({"navigation.gps.tau_s": 60.0}, "gauss_markov"),
        ({"navigation.gps.sigma_white_m": 0.5}, "gauss_markov"),
        ({"navigation.imu.gyro_noise_radps_per_sqrt_hz": 0.01}, "estimator ekf"),
        ({"navigation.ekf.wind_prior_mps": 5.0}, "estimator ekf"),
        ({"navigation.estimator": "ekf", "tracker.wind_estimate.tau_s": 5.0}, "wind itself"),
        ({"navigation.gps.latency_s": 0.001}, "whole number of sim ticks"),
        ({"navigation.gps.rate_hz": 7.0}, "not an integer"),
        ({"navigation.gps.sigma_x_m": -1.0}, "navigation.gps.sigma_x_m"),
        ({"noise.sigma_x_m": 3.0}, "noise"),  # no old spelling: an unknown key
        ({"navigation.estimator": "ekff"}, "did you mean 'ekf'"),
    ],
)
def test_keys_that_cannot_act_are_refused_at_load(tmp_path, changes, message):
    import yaml

    raw = yaml.safe_load(yaml.safe_dump(scenario(LINE).model_dump(mode="json")))
    raw.pop("navigation")
    path = tmp_path / "s.yaml"
    path.write_text(yaml.safe_dump(raw))
    from tracker.sim.scenario import parse_overrides

    with pytest.raises(ScenarioError, match=message):
        load_scenario(path, parse_overrides([f"{k}={v}" for k, v in changes.items()]))
