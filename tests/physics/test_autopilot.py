"""Autopilots on JSBSim: identified bandwidths (and that the shipped profile is not stale),
the linearised cross-check, step overshoot, altitude hold in a banked turn, feedforward."""

import math

import numpy as np
import pytest
import yaml
from pydantic import ValidationError

from autopilot.identify.report import run_identification
from autopilot.jsbsim_aircraft import JSBSimAircraft
from autopilot.profile import AutopilotProfile, load_profile, profile_path
from tracker.angles import wrap_pi
from tracker.messages import AutopilotCommand
from tracker.units import G_MPS2

pytestmark = pytest.mark.jsbsim
G = G_MPS2


@pytest.fixture(scope="module")
def profile():
    return load_profile(profile_path("aerosonde"))


@pytest.fixture(scope="module")
def identified():
    return run_identification("aerosonde", 25.0, 300.0)[1]


def test_shipped_profile_holds_current_identified_bandwidths(profile, identified):
    """The profile's `identified` section is what the gains in it give today (the designed
    tracking gains come from it): stale by more than 5 % fails."""
    at = {p.airspeed_mps: p for p in profile.identified_points}
    regenerate = "run: python tools/identify_profile.py --speeds 20 25 30 35"
    assert sorted(at) == [20.0, 25.0, 30.0, 35.0], regenerate
    shipped = at[25.0]
    assert shipped.altitude_m == 300.0
    for name in ("airspeed", "heading", "altitude"):
        assert identified[f"{name}_bw_hz"] == pytest.approx(
            getattr(shipped, f"{name}_bw_hz"), rel=0.05
        ), f"{name} bandwidth is stale: run python tools/identify_profile.py"


def test_bandwidths_beat_the_papers_autopilots_with_at_most_10_percent_overshoot(identified):
    assert identified["airspeed_bw_hz"] >= 0.3  # the paper's B_v
    assert identified["heading_bw_hz"] >= 0.2  # the paper's B_psi
    for name in ("airspeed", "heading", "altitude"):
        assert identified[f"{name}_step"]["overshoot_pct"] <= 10.0, name


def test_linearised_closed_loop_agrees_with_identification_within_15_percent(identified):
    """The same gains on the linear model, sampled and held at the autopilot's rate."""
    assert identified["linearized_stable"]
    for name in ("airspeed", "heading", "altitude"):
        assert abs(identified[f"linearized_vs_identified_{name}"]) <= 0.15, name


def fly(profile, cmd, seconds, v=25.0, h=300.0):
    ac = JSBSimAircraft("aerosonde", profile, 1 / 120)
    ac.trim_and_start(0.0, 0.0, h, v, 0.0)
    states = [ac.step(cmd) for _ in range(round(seconds * profile.rate_hz))]
    return ac, states


def test_altitude_holds_within_3_m_through_a_30_deg_bank_heading_change(profile):
    p30 = profile.model_copy(
        update={"heading": profile.heading.model_copy(update={"bank_limit_deg": 30.0})}
    )
    _, states = fly(p30, AutopilotCommand(25.0, math.radians(150.0), 300.0), 30.0)
    bank = np.degrees([abs(s.phi_rad) for s in states])
    assert bank.max() > 28.0  # the turn really flew at the bank limit
    assert max(abs(s.altitude_m - 300.0) for s in states) < 3.0
    assert abs(states[-1].psi_rad - math.radians(150.0)) < math.radians(1.0)


def test_turn_rate_feedforward_sets_the_coordinated_bank(profile):
    w = 0.05
    # command a heading ramp, with the feedforward: the bank settles at atan(V w / g)
    ac = JSBSimAircraft("aerosonde", profile, 1 / 120)
    ac.trim_and_start(0.0, 0.0, 300.0, 25.0, 0.0)
    hz = profile.rate_hz
    for k in range(round(60 * hz)):
        s = ac.step(AutopilotCommand(25.0, w * k / hz, 300.0, turn_rate_ff_radps=w))
    lag = wrap_pi(w * 60.0 - s.psi_rad)
    assert math.degrees(s.phi_rad) == pytest.approx(math.degrees(math.atan(25 * w / G)), abs=0.5)
    assert abs(lag) < 0.01  # no ramp lag: the feedforward removes it


def test_profile_with_unknown_key_or_bad_limits_is_rejected(profile):
    raw = yaml.safe_load(profile_path("aerosonde").read_text())
    raw["heading"]["gain_typo"] = 1.0
    with pytest.raises(ValidationError, match="gain_typo"):
        AutopilotProfile.model_validate(raw)
    raw["heading"].pop("gain_typo")
    raw["envelope"] = {"v_min_mps": 35.0, "v_max_mps": 20.0}
    with pytest.raises(ValidationError, match="v_min_mps"):
        AutopilotProfile.model_validate(raw)


def test_identify_writes_the_profile_only_where_told_and_says_so(tmp_path, capsys):
    from tracker.cli.main import main

    out = tmp_path / "tuned.yaml"
    assert main(["identify", "--write-profile", str(out)]) == 0
    text = capsys.readouterr().out
    assert f"to {out}" in text
    written = load_profile(out)
    shipped = load_profile(profile_path("aerosonde"))
    assert written.model_dump(exclude={"identified"}) == shipped.model_dump(exclude={"identified"})
    # the 25 m/s point identified again, the other airspeeds' kept
    new, old = ({p.airspeed_mps: p for p in prof.identified_points} for prof in (written, shipped))
    assert sorted(new) == sorted(old)
    assert new[25.0].heading_bw_hz == pytest.approx(old[25.0].heading_bw_hz, rel=0.05)
    assert new[35.0] == old[35.0]


def test_identify_refuses_to_write_into_the_package(capsys):
    from tracker.cli.main import main

    target = profile_path("aerosonde")
    before = target.read_bytes()
    assert main(["identify", "--write-profile", str(target)]) == 2
    err = capsys.readouterr().err
    assert "tools/identify_profile.py" in err and len(err.strip().splitlines()) == 1
    assert target.read_bytes() == before


def test_the_shipped_gains_keep_their_damping_with_one_more_autopilot_period_of_delay(profile):
    """Robustness on the linear model, sampled at 20 Hz: with the commands 50 ms late every loop
    is still stable and its step overshoots at most 5 % (earlier gains lost the yaw
    damper: unstable)."""
    import control

    from aircraft.jsbsim_plant import JSBSimPlant
    from aircraft.linear import linearize
    from aircraft.trim import trim
    from autopilot.identify.linear_check import closed_loop

    plant = JSBSimPlant("aerosonde")
    tr = trim(plant, 25.0, 300.0)
    sys_d = closed_loop(linearize(plant, tr), tr, profile, True, extra_delay_periods=1)
    assert np.abs(np.linalg.eigvals(np.asarray(sys_d.A))).max() < 1.0
    t = np.arange(0.0, 30.0, 1.0 / profile.rate_hz)
    for i in range(3):
        y = control.forced_response(sys_d[i, i], t, np.ones_like(t)).outputs
        assert y.max() / y[-1] - 1.0 <= 0.05, i
