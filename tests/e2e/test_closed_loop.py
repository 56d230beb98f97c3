"""The closed loop end to end: every shipped scenario, the log's content, determinism, the
heading-lag offset, the auto-designed paper experiment, and faults.

Over 300 lines: one module per subject of the log, so a failing claim is found by its name.
"""

import json
import math
import os
import signal
import subprocess
import sys
import time

import numpy as np
import pytest
import yaml
from foxglove_schemas_protobuf.Log_pb2 import Log

from tests.helpers.paths import ROOT, SCENARIOS
from tests.helpers.scenarios import wind_offset_bound_m
from tracker.cli.main import main
from tracker.laws.base import Envelope
from tracker.laws.low2010 import Gains, low2010_commands
from tracker.log.reader import columns, iter_messages, metadata, raw_payloads
from tracker.log.schema import TRACKER_FIELDS
from tracker.messages import ReferencePose, TrackingError
from tracker.reference.generator import analytic_circle
from tracker.sim.scenario import load_scenario
from tracker.units import G_MPS2

pytestmark = pytest.mark.jsbsim
FIG5 = ROOT / "scenarios" / "low2010_fig5.yaml"


def run(tmp_path, scenario, *extra, name="out"):
    out = tmp_path / name
    rc = main(["run", str(scenario), "--out", str(out), "--quiet", *extra])
    return rc, out


def summary(out):
    return json.loads((out / "summary.json").read_text())


@pytest.mark.parametrize("scenario", SCENARIOS, ids=lambda p: p.stem)
def test_every_shipped_scenario_runs_end_to_end(tmp_path, scenario):
    # nominal: a fault scenario's events are flown by tests/e2e/test_fault_runs.py
    rc, out = run(tmp_path, scenario, "--set", "duration_s=60", "t_settle_s=30", "events=[]")
    assert rc == 0
    s = summary(out)
    assert s["status"] == "completed" and s["sim_time_s"] == pytest.approx(60.0)
    assert (out / "fig5.png").stat().st_size > 10_000
    m = s["metrics"]
    # bounded (Prop. 1), plus the crab and speed offsets a steady wind costs the paper's law
    w = s["resolved_scenario"]["wind"]
    v_r = min(seg.v_r_mps for seg in load_scenario(scenario).segments())  # a path's too
    g = s["gains"]
    extra = wind_offset_bound_m(math.hypot(w["north_mps"], w["east_mps"]), v_r, g["k_x"], g["k_y"])
    # and what is left at t_settle of the initial error by Prop. 2's rate k = min(k_x, k_y V_r)
    # (slow on an airframe with slow inner loops: the c172x's own autopilot, k = 0.035 /s)
    e0 = s["resolved_scenario"]["initial"].get("tracking_error") or {}
    chi0 = math.hypot(e0.get("x_e_m", 0.0), e0.get("y_e_m", 0.0))
    extra += chi0 * math.exp(-min(g["k_x"], g["k_y"] * v_r) * 30.0)
    assert m["rms_pos_err_m"] < 15.0 + extra and m["max_pos_err_m"] < 25.0 + extra
    assert s["tracking"] in ("converged", "not_converged") and m["lost_at_s"] is None
    topics = {t for t, _, _ in iter_messages(out / "run.mcap")}
    assert {
        "/tracker",
        "/aircraft/state",
        "/aircraft/pose",
        "/reference/pose",
        "/tf",
        "/events",
        "/navigation",
    } <= topics
    meta = metadata(out / "run.mcap")["scenario"]
    assert "trajectory" in meta["yaml"] and meta["seed"] == str(s["seed"])


@pytest.fixture(scope="module")
def fig5_full(tmp_path_factory):
    """The paper's experiment, full length (500 s)."""
    rc, out = run(tmp_path_factory.mktemp("fig5"), FIG5)
    assert rc == 0
    return out


def test_the_papers_gains_without_feedforward_do_not_converge_within_10_m(fig5_full):
    """The heading-lag offset (~11.5 m) is bounded but outside the 10 m radius."""
    s = summary(fig5_full)
    assert s["tracking"] == "not_converged" and s["metrics"]["time_to_converge_s"] is None
    assert s["metrics"]["mean_ye_m"] > 10.0


def test_from_the_log_tracker_samples_are_exactly_one_control_period_apart(fig5_full):
    c = columns(fig5_full / "run.mcap", "/tracker", ["t_s"])
    assert np.all(np.diff(c["log_time_ns"]) == 200_000_000)
    assert np.allclose(np.diff(c["t_s"]), 0.2, rtol=0, atol=1e-9)
    assert c["t_s"][-1] == pytest.approx(500.0)


def test_from_the_log_reference_is_the_analytic_circle(fig5_full):
    c = columns(fig5_full / "run.mcap", "/tracker", ["t_s", "x_r_m", "y_r_m"])
    xa, ya = analytic_circle(c["t_s"], 0.0, 0.0, 0.0, 25.0, 0.05)
    assert np.max(np.hypot(c["x_r_m"] - xa, c["y_r_m"] - ya)) < 1e-6


def test_from_the_log_measurement_noise_has_the_configured_variances(fig5_full):
    c = columns(fig5_full / "run.mcap", "/tracker", TRACKER_FIELDS)
    n = c["t_s"].size
    tol = 4 * math.sqrt(2 / n)  # 4 sigma of a variance estimate
    for meas, true, var in (
        ("x_meas_m", "x_m", 9.0),
        ("y_meas_m", "y_m", 9.0),
        ("psi_meas_rad", "psi_rad", 0.01),
    ):
        d = c[meas] - c[true]
        if meas == "psi_meas_rad":
            d = (d + math.pi) % (2 * math.pi) - math.pi
        assert np.var(d) == pytest.approx(var, rel=tol), meas
        assert abs(np.mean(d)) < 4 * math.sqrt(var / n)


def test_from_the_log_commands_follow_eqs_22_23_of_the_logged_errors(fig5_full):
    c = columns(fig5_full / "run.mcap", "/tracker", TRACKER_FIELDS)
    env = Envelope(20.0, 35.0)
    for i in range(0, c["t_s"].size, 7):
        ref = ReferencePose(
            c["t_s"][i],
            c["x_r_m"][i],
            c["y_r_m"][i],
            c["psi_r_rad"][i],
            c["v_r_mps"][i],
            c["omega_r_radps"][i],
        )
        err = TrackingError(c["x_e_m"][i], c["y_e_m"][i], c["psi_e_rad"][i])
        out = low2010_commands(err, ref, Gains(c["k_x"][i], c["k_y"][i]), env)
        assert c["v_cmd_unsat_mps"][i] == pytest.approx(out.v_cmd_unsat_mps, abs=1e-9)
        assert c["v_cmd_mps"][i] == pytest.approx(out.v_cmd_mps, abs=1e-9)
        dpsi = (c["psi_cmd_rad"][i] - out.psi_cmd_rad + math.pi) % (2 * math.pi) - math.pi
        assert abs(dpsi) < 1e-9
    assert np.max(np.abs(np.diff(c["psi_cmd_rad"]))) < 0.5  # continuous over laps


def test_without_feedforward_the_heading_lag_leaves_a_cross_track_offset(fig5_full):
    """Steady turn: the P heading loop needs a heading error psi_e = bank/k_psi with
    bank = atan(V omega_r / g), so atan(k_y y_e) ~ that error (the README derives it)."""
    from autopilot.profile import load_profile, profile_path

    kpsi = load_profile(profile_path("aerosonde")).heading.kp
    predicted = math.tan(math.atan(25.0 * 0.05 / G_MPS2) / kpsi) / 0.005
    m = summary(fig5_full)["metrics"]
    assert m["mean_ye_m"] == pytest.approx(predicted, rel=0.25)
    assert m["mean_ye_m"] > 5.0


def test_kinematic_circle_offset_is_omega_over_bpsi_ky(tmp_path):
    rc, out = run(tmp_path, ROOT / "scenarios" / "circle_kinematic.yaml")
    assert rc == 0
    predicted = math.tan(0.05 / (2 * math.pi * 0.2)) / 0.005  # ~8 m
    assert summary(out)["metrics"]["mean_ye_m"] == pytest.approx(predicted, rel=0.15)


def test_auto_gains_with_feedforward_meet_the_papers_accuracy(tmp_path):
    rc, out = run(tmp_path, ROOT / "scenarios" / "low2010_auto.yaml")
    assert rc == 0
    m = summary(out)["metrics"]
    assert m["rms_pos_err_m"] <= 3.0
    assert m["rms_psie_rad"] <= 0.05
    assert abs(m["mean_ye_m"]) < 2.0  # the feedforward removes the lag offset
    assert summary(out)["design"]["violations"] == []
    assert summary(out)["tracking"] == "converged" and m["time_to_converge_s"] < 100.0


def test_same_seed_same_payloads_and_different_seed_different_noise(tmp_path):
    short = ("--set", "duration_s=20", "--set", "t_settle_s=10")
    _, a = run(tmp_path, FIG5, *short, name="a")
    _, b = run(tmp_path, FIG5, *short, name="b")
    _, c = run(tmp_path, FIG5, *short, "--seed", "99", name="c")
    pa, pb, pc = (raw_payloads(o / "run.mcap") for o in (a, b, c))
    assert pa == pb
    ca = columns(a / "run.mcap", "/tracker", ["x_meas_m"])["x_meas_m"]
    cc = columns(c / "run.mcap", "/tracker", ["x_meas_m"])["x_meas_m"]
    assert not np.allclose(ca, cc)
    assert pa["/tracker"] != pc["/tracker"]


def _set(path, value):
    def patch(raw):
        node = raw
        for k in path[:-1]:
            node = node[k]
        node[path[-1]] = value
        return yaml.safe_dump(raw)

    return patch


BAD = {
    "bad yaml": (lambda raw: "tracker: [unclosed\n", "not valid YAML"),
    "unknown key": (_set(["bogus_key"], 1), "bogus_key"),
    "wrong type": (_set(["duration_s"], "long"), "duration_s"),
    "negative rate": (_set(["tracker", "fc_hz"], -5), "tracker.fc_hz"),
    "fs not a multiple of fc": (_set(["trajectory", "fs_hz"], 7), "fs_hz"),
    "speed beyond what trims": (_set(["trajectory", "segments", 0, "v_r_mps"], 50), "v_r_mps"),
    "duration within t_settle": (_set(["t_settle_s"], 500), "t_settle_s"),
}


@pytest.mark.parametrize("case", BAD)
def test_malformed_scenario_gets_one_line_names_the_key_and_writes_nothing(tmp_path, case):
    patch, needle = BAD[case]
    bad = tmp_path / "bad.yaml"
    bad.write_text(patch(yaml.safe_load(FIG5.read_text())))
    out_dir = tmp_path / "out"
    proc = subprocess.run(
        [
            sys.executable,
            "-m",
            "tracker.cli.main",
            "run",
            str(bad),
            "--out",
            str(out_dir),
            "--quiet",
        ],
        capture_output=True,
        text=True,
    )
    assert proc.returncode == 2, proc.stderr
    assert proc.stderr.count("\n") == 1 and "Traceback" not in proc.stderr
    assert needle in proc.stderr
    assert not out_dir.exists() or not any(out_dir.iterdir())


def test_existing_output_directory_is_not_overwritten_silently(tmp_path, capsys):
    out = tmp_path / "out"
    out.mkdir()
    (out / "keep.txt").write_text("mine")
    rc = main(
        [
            "run",
            str(FIG5),
            "--out",
            str(out),
            "--quiet",
            "--set",
            "duration_s=5",
            "--set",
            "t_settle_s=0",
        ]
    )
    assert rc == 2 and "--force" in capsys.readouterr().err
    assert (out / "keep.txt").read_text() == "mine"


def test_a_diverging_flight_stops_with_an_event_and_a_finalised_log(tmp_path):
    # a reference below stall speed with an envelope that allows it: the aircraft stalls
    rc, out = run(
        tmp_path,
        FIG5,
        "--set",
        "initial.airspeed_mps=25",
        "--set",
        "trajectory.segments.0.v_r_mps=9",
        "--set",
        "tracker.envelope={v_min_mps: 8, v_max_mps: 10}",
    )
    assert rc == 1
    s = summary(out)
    assert s["status"] == "diverged"
    assert "stall" in s["reason"] or "ground" in s["reason"]
    events = [m for t, _, m in iter_messages(out / "run.mcap", ["/events"])]
    assert any(e.level == Log.ERROR and "diverged" in e.message for e in events)
    assert s["sim_time_s"] < 500.0


def test_ctrl_c_finalises_the_log(tmp_path):
    out = tmp_path / "out"
    env = dict(os.environ)
    proc = subprocess.Popen(
        [
            sys.executable,
            "-m",
            "tracker.cli.main",
            "run",
            str(FIG5),
            "--out",
            str(out),
            "--quiet",
            "--set",
            "duration_s=5000",
        ],
        env=env,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
    )
    deadline = time.monotonic() + 60
    while not (out / "run.mcap").exists() or (out / "run.mcap").stat().st_size < 200_000:
        assert time.monotonic() < deadline and proc.poll() is None
        time.sleep(0.2)
    proc.send_signal(signal.SIGINT)
    assert proc.wait(timeout=60) == 130
    s = summary(out)
    assert s["status"] == "interrupted" and 0 < s["sim_time_s"] < 5000
    n = sum(1 for _ in iter_messages(out / "run.mcap", ["/tracker"]))
    # every control sample up to the interruption is in the finalised log (the recorder and
    # the logger see each sample one after the other, so they differ by at most one)
    assert abs(n - (round(s["sim_time_s"] * 5) + 1)) <= 1 and n > 100


def test_a_duration_that_is_not_a_whole_number_of_autopilot_periods_still_runs(tmp_path):
    rc, out = run(tmp_path, FIG5, "--set", "duration_s=10.01", "--set", "t_settle_s=0")
    assert rc == 0
    assert summary(out)["sim_time_s"] == pytest.approx(10.0)


def test_a_killed_flight_still_leaves_a_finalised_log(tmp_path):
    """SIGKILL gives the flight no chance to clean up; the writer process sees its input end
    and finalises the file with everything it was handed."""
    out = tmp_path / "out"
    cmd = [sys.executable, "-m", "tracker.cli.main", "run", str(FIG5), "--out", str(out), "--quiet"]
    proc = subprocess.Popen(
        [*cmd, "--set", "duration_s=5000"], stdout=subprocess.PIPE, stderr=subprocess.PIPE
    )
    deadline = time.monotonic() + 60
    while not (out / "run.mcap").exists() or (out / "run.mcap").stat().st_size < 300_000:
        assert time.monotonic() < deadline and proc.poll() is None
        time.sleep(0.2)
    proc.kill()
    proc.wait(timeout=30)
    while True:  # the writer finishes on its own, a moment later
        try:
            n = sum(1 for _ in iter_messages(out / "run.mcap", ["/tracker"]))
            break
        except Exception:
            assert time.monotonic() < deadline + 30
            time.sleep(0.2)
    assert n > 100
