"""Runs say whether they tracked: each verdict on the kinematic aircraft (fast), the lost
circle at omega_r = 0.22 rad/s on JSBSim, and the scenario keys that judge a run."""

import json
import math
import subprocess
import sys

import numpy as np
import pytest
import yaml
from foxglove_schemas_protobuf.Log_pb2 import Log

from tests.helpers.paths import ROOT
from tracker.cli.main import main
from tracker.log.reader import columns, iter_messages
from tracker.sim.build import build
from tracker.sim.scenario import ScenarioError, load_scenario

KIN = {
    "name": "kin",
    "aircraft": "kinematic",
    "duration_s": 60,
    "seed": 3,
    "t_settle_s": 10,
    "initial": {"tracking_error": {"x_e_m": 20.0, "y_e_m": 20.0, "psi_e_rad": 0.1}},
    "trajectory": {"segments": [{"duration_s": 60, "v_r_mps": 25.0, "omega_r_radps": 0.0}]},
    "tracker": {"gains": "auto"},
    "navigation": {"gps": {"sigma_x_m": 3.0, "sigma_y_m": 3.0}, "heading": {"sigma_rad": 0.1}},
}


def fly(tmp_path, scn: dict | str, *sets, name="out", quiet=True):
    if isinstance(scn, dict):
        path = tmp_path / f"{name}.yaml"
        path.write_text(yaml.safe_dump(scn))
    else:
        path = scn
    out = tmp_path / name
    args = ["run", str(path), "--out", str(out)] + (["--quiet"] if quiet else [])
    for s in sets:
        args += ["--set", s]
    rc = main(args)
    return rc, json.loads((out / "summary.json").read_text()), out


def events(out):
    return [
        (t / 1e9, m.level, m.message) for _, t, m in iter_messages(out / "run.mcap", ["/events"])
    ]


def test_given_a_straight_line_on_the_kinematic_aircraft_then_converged_and_no_bank(tmp_path):
    rc, s, out = fly(tmp_path, KIN)
    assert rc == 0 and s["tracking"] == "converged" and s["metrics"]["tracking"] == "converged"
    assert s["metrics"]["time_to_converge_s"] is not None and s["metrics"]["lost_at_s"] is None
    # the kinematic aircraft has no bank command: no fraction, no bank episode
    assert math.isnan(s["metrics"]["bank_saturated_frac"])
    assert not any(x["what"] == "bank" for x in s["saturations"])
    ev = events(out)
    assert ev[-1][1] == Log.INFO and ev[-1][2].startswith("tracking converged")
    assert not any(lvl == Log.ERROR for _, lvl, _ in ev)


def test_given_a_steady_offset_outside_the_radius_then_not_converged(tmp_path):
    """The paper's circle on the kinematic aircraft settles ~8.4 m outside (the heading lag):
    with a 5 m convergence radius that is bounded but not converged."""
    scn = ROOT / "scenarios" / "circle_kinematic.yaml"
    short = ("duration_s=150", "t_settle_s=50")
    rc, s, out = fly(tmp_path, scn, *short, "metrics.converge_radius_m=5")
    assert rc == 0 and s["tracking"] == "not_converged"
    assert s["metrics"]["converge_radius_m"] == 5.0 and s["metrics"]["time_to_converge_s"] is None
    assert events(out)[-1][1] == Log.WARNING
    rc, s, _ = fly(tmp_path, scn, *short, name="default_radius")
    assert s["tracking"] == "converged"  # the same flight inside the default 10 m


def test_given_an_envelope_above_the_reference_speed_then_a_violation_saturation_and_lost(
    tmp_path,
):
    """V_r = 25 m/s with an envelope of [30, 35] m/s: the design reports the reference outside
    the envelope and flies anyway; V_c sits at 30 m/s, the aircraft runs ahead 5 m/s faster
    and leaves the 100 m radius it started inside."""
    scn = {**KIN, "tracker": {"gains": "auto", "envelope": {"v_min_mps": 30, "v_max_mps": 35}}}
    rc, s, out = fly(tmp_path, scn)
    assert rc == 0 and s["status"] == "completed"  # a lost track is not a failed flight
    assert any("below the airspeed envelope [30, 35]" in v for v in s["design"]["violations"])
    assert s["tracking"] == "lost" and "after being inside it" in s["tracking_reason"]
    lost_at = s["metrics"]["lost_at_s"]
    c = columns(out / "run.mcap", "/tracker", ["t_s", "x_e_true_m", "y_e_true_m"])
    err = np.hypot(c["x_e_true_m"], c["y_e_true_m"])
    k = int(np.argmax(c["t_s"] == lost_at))
    assert err[k] > 100.0 and err[k - 1] <= 100.0  # the first sample outside
    ev = events(out)
    lost_ev = [(t, lvl) for t, lvl, m in ev if m.startswith("track lost")]
    assert len(lost_ev) == 1 and lost_ev[0][1] == Log.ERROR
    assert lost_ev[0][0] == pytest.approx(lost_at, abs=1e-9)  # log times are whole ns
    (sat,) = [x for x in s["saturations"] if x["what"] == "V_c"]
    assert sat["ongoing"] and sat["start_s"] < 3.0
    warn = [(t, m) for t, lvl, m in ev if lvl == Log.WARNING and m.startswith("V_c")]
    assert (
        warn[0][0] == sat["start_s"]
        and f"{sat['start_s']:.2f} s to {sat['end_s']:.2f}" in (warn[0][1])
    )
    assert any(m.startswith("design: ") for _, _, m in ev)


def test_given_a_reference_behind_that_recedes_from_beyond_the_lost_radius_then_lost_by_growth(
    tmp_path,
):
    """The same 5 m/s surplus with the reference 150 m behind, on its line and without noise
    (with heading noise the aircraft may turn back and circle the reference ~250 m away,
    which is bounded: not_converged). Never inside 100 m, so only the growth rule can tell:
    the error grows linearly, 5 m/s, over the evaluation window."""
    scn = {
        **KIN,
        "initial": {"tracking_error": {"x_e_m": -150.0, "y_e_m": 0.0, "psi_e_rad": 0.0}},
        "tracker": {"gains": "auto", "envelope": {"v_min_mps": 30, "v_max_mps": 35}},
        "navigation": {},
    }
    rc, s, out = fly(tmp_path, scn)
    assert rc == 0 and s["tracking"] == "lost" and "grows without bound" in s["tracking_reason"]
    lost_at = s["metrics"]["lost_at_s"]
    assert 10.0 <= lost_at < 60.0
    c = columns(out / "run.mcap", "/tracker", ["t_s", "x_e_true_m"])
    assert np.all(np.diff(np.abs(c["x_e_true_m"])[c["t_s"] >= 10.0]) > 0)  # it only grows
    lost_ev = [t for t, lvl, m in events(out) if lvl == Log.ERROR and m.startswith("track lost")]
    assert lost_ev == [pytest.approx(lost_at, abs=1e-9)]


def test_the_cli_prints_the_verdict_on_its_own_line(tmp_path, capsys):
    fly(tmp_path, KIN, quiet=False)
    lines = capsys.readouterr().out.splitlines()
    assert lines[-1].startswith("tracking: CONVERGED (")


def test_wind_reaches_the_feasibility_check():
    path = ROOT / "scenarios" / "circle_kinematic.yaml"
    calm = build(load_scenario(path, [("duration_s", 20), ("t_settle_s", 10)]))
    windy = build(
        load_scenario(path, [("duration_s", 20), ("t_settle_s", 10), ("wind.east_mps", 8.0)])
    )
    assert not any("wind" in v for v in calm.design.violations)
    assert any("V_r - |W| = 25 - 8 = 17" in v for v in windy.design.violations)
    assert windy.design.wind_mps == 8.0


# --- the scenario keys ---------------------------------------------------------------------


@pytest.mark.parametrize(
    "sets, needle",
    [
        ([("metrics.converge_radius_m", -1)], "metrics.converge_radius_m"),
        ([("metrics.lost_radius_m", float("inf"))], "metrics.lost_radius_m"),
        ([("metrics.converge_radius_m", float("nan"))], "metrics.converge_radius_m"),
        (
            [("metrics.converge_radius_m", 100), ("metrics.lost_radius_m", 50)],
            "must be below lost_radius_m",
        ),
        ([("metrics.bogus", 1)], "metrics.bogus"),
    ],
)
def test_bad_metrics_keys_are_refused_naming_the_key(tmp_path, sets, needle):
    path = tmp_path / "kin.yaml"
    path.write_text(yaml.safe_dump(KIN))
    with pytest.raises(ScenarioError) as exc:
        load_scenario(path, sets)
    assert needle in str(exc.value) and "\n" not in str(exc.value)


@pytest.mark.parametrize("duration_s", [50, 100])
def test_a_duration_not_longer_than_t_settle_is_refused_at_load_naming_both(tmp_path, duration_s):
    scn = ROOT / "scenarios" / "circle_kinematic.yaml"  # t_settle_s: 100 (the default)
    out = tmp_path / "out"
    proc = subprocess.run(
        [sys.executable, "-m", "tracker.cli.main", "run", str(scn), "--out", str(out), "--quiet"]
        + ["--set", f"duration_s={duration_s}"],
        capture_output=True,
        text=True,
    )
    assert proc.returncode == 2 and proc.stderr.count("\n") == 1
    assert "duration_s" in proc.stderr and "t_settle_s" in proc.stderr
    assert "Traceback" not in proc.stderr and not out.exists()


# --- JSBSim: a lost circle --------------------------------------------------------------


@pytest.mark.jsbsim
def test_given_a_circle_at_0_22_rads_from_the_papers_error_then_bank_saturates_and_track_is_lost(
    tmp_path,
):
    """omega_r = 0.22 rad/s at 25 m/s needs 29.3 deg of bank for the turn alone, 84 % of the
    35 deg limit: the design says so before the flight, the bank command sits at its limit
    and the error leaves the 100 m radius it started inside."""
    rc, s, out = fly(
        tmp_path,
        ROOT / "scenarios" / "low2010_auto.yaml",
        "duration_s=90",
        "t_settle_s=10",
        "trajectory.segments.0.omega_r_radps=0.22",
    )
    assert rc == 0 and s["status"] == "completed"
    assert s["tracking"] == "lost" and s["metrics"]["lost_at_s"] is not None
    (bank_v,) = [v for v in s["design"]["violations"] if "bank" in v]
    assert "29.3 deg" in bank_v and "70%" in bank_v
    assert s["metrics"]["bank_saturated_frac"] > 0.5
    bank = [x for x in s["saturations"] if x["what"] == "bank"]
    assert bank and bank[0]["end_s"] - bank[0]["start_s"] > 2.0
    ev = events(out)
    assert any(lvl == Log.WARNING and m == f"design: {bank_v}" for t, lvl, m in ev if t == 0.0)
    b0 = bank[0]
    (bank_ev,) = [(t, m) for t, lvl, m in ev if lvl == Log.WARNING and m.startswith("bank")]
    assert bank_ev[0] == pytest.approx(b0["start_s"], abs=1e-9)
    assert f"from t = {b0['start_s']:.2f} s to {b0['end_s']:.2f} s" in bank_ev[1]
    lost = [t for t, lvl, m in ev if lvl == Log.ERROR and m.startswith("track lost")]
    assert lost == [pytest.approx(s["metrics"]["lost_at_s"], abs=1e-9)]  # log time: whole ns
    # the bank command of the log is at the limit over the episode
    st = columns(out / "run.mcap", "/aircraft/state", ["t_s", "bank_cmd_rad"])
    inside = (st["t_s"] >= b0["start_s"]) & (st["t_s"] < b0["end_s"])
    assert np.all(np.abs(st["bank_cmd_rad"][inside]) >= math.radians(35.0) * (1 - 1e-9))
