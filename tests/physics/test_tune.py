"""`uavtrack-sim tune` on a bundled piston airframe (the J3Cub) and on a rudderless one (our
elevon Aerosonde): envelope, gains meeting their targets on the linear model and on JSBSim,
and the tuned profile flying the law (coarse grids and shortened identification: the
shipped profiles are tuned in full by tools/tune_profile.py)."""

import math

import pytest

from autopilot.profile import load_profile
from autopilot.tune.design import GM_DB, PM_DEG
from autopilot.tune.pipeline import TuneSettings, tune, write_tuned
from tests.helpers.scenarios import scenario
from tracker.cli.main import main
from tracker.flight.run import run_scenario

pytestmark = [pytest.mark.jsbsim, pytest.mark.slow]
COARSE = TuneSettings(fine=False, chirp_scale=0.5)


@pytest.fixture(scope="module")
def cub():
    return tune("J3Cub", COARSE)


@pytest.fixture(scope="module")
def wing():
    return tune("aerosonde_elevon", COARSE)


def circle(name: str, profile_path, v_mps: float, seconds: float = 200.0) -> dict:
    """The scaled circle: V_r mid-envelope, omega_r for 15 deg of bank, the paper's noise."""
    return {
        "aircraft": name,
        "profile": str(profile_path),
        "duration_s": seconds,
        "seed": 2,
        "t_settle_s": seconds / 2,
        "initial": {"tracking_error": {"x_e_m": 20.0, "y_e_m": 20.0, "psi_e_rad": 0.1}},
        "trajectory": {
            "segments": [
                {
                    "duration_s": seconds,
                    "v_r_mps": v_mps,
                    "omega_r_radps": 9.80665 * math.tan(math.radians(15.0)) / v_mps,
                }
            ]
        },
        "tracker": {"gains": "auto", "turn_rate_feedforward": True},
        "navigation": {"gps": {"sigma_x_m": 3.0, "sigma_y_m": 3.0}, "heading": {"sigma_rad": 0.1}},
    }


def test_given_a_piston_airframe_when_tuned_then_its_envelope_brackets_its_stall(cub):
    p, env = cub.profile, cub.envelope
    assert p.envelope.v_min_mps >= 1.3 * env.stall_mps - 1e-6
    assert p.envelope.v_max_mps > p.envelope.v_min_mps
    assert len(p.tuned.speeds_mps) >= 3 and len(p.identified_points) == len(p.tuned.speeds_mps)
    assert p.yaw is not None and p.actuators.throttle_tau_s > 0.3  # the piston engine's lag


def test_given_a_tuned_airframe_then_every_loop_keeps_its_margins_at_every_airspeed(cub, wing):
    """The hard targets on the sampled linear model, all loops closed."""
    for tuned in (cub, wing):
        for name, loop in tuned.profile.tuned.loops.items():
            assert loop.limited_by, name
            for pt in loop.points:
                assert pt.phase_margin_deg >= PM_DEG - 1e-6, (name, pt)
                assert pt.gain_margin_db >= GM_DB - 1e-6, (name, pt)


def test_given_a_tuned_airframe_then_jsbsim_identifies_what_the_linear_model_predicts(cub):
    """The heading loop (the law's inner loop): its JSBSim bandwidth within a factor 1.6 of
    the linear model's at every airspeed, and its step overshoot within 10 points of it."""
    loop = cub.profile.tuned.loops["heading"]
    for pt, b, over in zip(
        loop.points, loop.identified_bw_hz, loop.identified_overshoot_pct, strict=True
    ):
        assert 1 / 1.6 <= b / pt.bandwidth_hz <= 1.6, (pt, b)
        assert over <= pt.overshoot_pct + 10.0, (pt, over)


def test_given_an_airframe_without_a_rudder_then_the_yaw_loop_is_off_and_it_still_trims(wing):
    p = wing.profile
    assert p.yaw is None and "yaw" not in p.tuned.loops
    assert not p.trim_settings().rudder


@pytest.mark.parametrize("which", ["cub", "wing"])
def test_given_a_tuned_profile_then_the_law_converges_on_the_scaled_circle(
    which, cub, wing, tmp_path
):
    tuned, name = {"cub": (cub, "J3Cub"), "wing": (wing, "aerosonde_elevon")}[which]
    path = tmp_path / "autopilot.yaml"
    write_tuned(tuned, name, path)
    p = load_profile(path)
    v = 0.5 * (p.envelope.v_min_mps + p.envelope.v_max_mps)
    res = run_scenario(scenario(circle(name, path, round(v, 1))), tmp_path / "run", progress=False)
    assert res.summary.status == "completed"
    assert res.summary.tracking == "converged", res.summary.tracking_reason
    if which == "cub":  # the rudderless wing's slow heading loop leaves a larger offset
        assert res.summary.metrics.rms_pos_err_m <= 5.0


def test_tune_refuses_an_airframe_it_cannot_trim_with_one_line(tmp_path, capsys):
    out = tmp_path / "p.yaml"
    assert main(["tune", "--aircraft", "SGS", "--out", str(out), "--quiet"]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "cannot tune SGS" in err and "engine" in err
    assert not out.exists()
