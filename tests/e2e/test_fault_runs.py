"""The shipped fault scenarios, flown short through the CLI: the fault logged on /events at
its time (and imported by Rerun with the rest), shaded in fig5.png, acting on the verdict; the
GPS outage's drift measured against the EKF's covariance in the log; the Monte-Carlo over a
fault with its report's verdict figure."""

from __future__ import annotations

import json

import numpy as np
import pytest

from tests.helpers.cli import assert_bad_input, cli
from tests.helpers.paths import ROOT
from tracker.cli.main import main
from tracker.log.reader import columns, iter_messages

SCN = ROOT / "scenarios"


def _run(tmp_path, name, *sets, out="out"):
    d = tmp_path / out
    rc = main(["run", str(SCN / f"{name}.yaml"), "--out", str(d), "--quiet", "--set", *sets])
    return rc, json.loads((d / "summary.json").read_text()), d


def _fault_events(d):
    return [
        (t / 1e9, m.message)
        for _, t, m in iter_messages(d / "run.mcap", ["/events"])
        if m.name == "fault"
    ]


def test_stuck_aileron_scenario_loses_the_track_the_nominal_flight_keeps(tmp_path):
    short = ("duration_s=60", "trajectory.segments.0.duration_s=60", "t_settle_s=10")
    rc, s, d = _run(tmp_path, "fault_stuck_aileron", *short, "events.0.at_s=20")
    rc0, s0, _ = _run(tmp_path, "fault_stuck_aileron", *short, "events=[]", out="nominal")
    assert rc0 == 0 and s0["tracking"] == "converged"
    assert rc == 1 and s["tracking"] == "lost"  # and the aircraft rolls past the guard's bank
    assert s["status"] == "diverged" and s["sim_time_s"] > 20.0
    ev = _fault_events(d)
    assert ev[0][0] == pytest.approx(20.0) and "starts: actuator" in ev[0][1]
    assert (d / "fig5.png").stat().st_size > 10_000
    # Rerun imports /events (TextLog) with the fault among them
    assert main(["replay", str(d)]) == 0
    from rerun.chunk import RrdReader

    rows = sum(
        c.num_rows
        for c in RrdReader(str(d / "run.rrd")).stream()
        if not c.is_static and c.entity_path.startswith("/events")
    )
    n_events = sum(1 for _ in iter_messages(d / "run.mcap", ["/events"]))
    assert rows == n_events >= 1


def test_gps_dropout_scenario_drift_stays_inside_the_ekf_covariance(tmp_path):
    """The 1 Hz Gauss-Markov GPS out for 20 s: the EKF's position variance grows by about
    what its wind walk q and its wind sigma at the start give, (s_wn^2 + s_we^2) T^2 + 2 q^2
    T^3 / 3 (its initial position-wind correlation, ignored there, takes some 15 % off); the
    true error stays inside 3 sigma; the first fix after the outage shrinks sigma."""
    sets = ("duration_s=60", "trajectory.segments.0.duration_s=60", "t_settle_s=10")
    rc, s, d = _run(
        tmp_path, "gps_dropout_ekf", *sets, "events.0.at_s=20", "events.0.duration_s=20"
    )
    assert rc == 0 and s["status"] == "completed"
    ev = _fault_events(d)
    assert [t for t, _ in ev] == pytest.approx([20.0, 40.0])
    fields = ("t_s", "x_m", "y_m", "x_true_m", "y_true_m", "std_x_m", "std_y_m")
    c = columns(d / "run.mcap", "/navigation", (*fields, "std_wind_north_mps", "std_wind_east_mps"))
    t = c["t_s"]
    err = np.hypot(c["x_m"] - c["x_true_m"], c["y_m"] - c["y_true_m"])
    var = c["std_x_m"] ** 2 + c["std_y_m"] ** 2
    i0, i1 = np.searchsorted(t, 20.0), np.searchsorted(t, 40.0) - 1
    big_t = t[i1] - t[i0]
    q = s["resolved_scenario"]["navigation"]["ekf"]["wind_walk_mps_per_sqrt_s"]
    w0 = c["std_wind_north_mps"][i0] ** 2 + c["std_wind_east_mps"][i0] ** 2
    predicted = w0 * big_t**2 + 2 * q * q * big_t**3 / 3
    assert 0.7 * predicted < var[i1] - var[i0] < 1.1 * predicted
    out = (t > 20.5) & (t < 40.0)
    assert np.all(err[out] < 3.0 * np.sqrt(var[out]))
    assert var[np.searchsorted(t, 45.0)] < 0.7 * var[i1]


def test_montecarlo_over_a_fault_runs_and_reports_the_verdict_against_the_draws(tmp_path, capsys):
    out = tmp_path / "mc"
    sets = [
        "duration_s=50",
        "trajectory.segments.0.duration_s=50",
        "t_settle_s=10",
        "events.0.at_s=20",
        "montecarlo.events.0.at_s.low=15",
        "montecarlo.events.0.at_s.high=45",
    ]
    args = ["batch", str(SCN / "montecarlo_faults.yaml"), "--runs", "3", "--jobs", "1"]
    assert main([*args, "--out", str(out), "--quiet", "--set", *sets]) in (0, 1)
    capsys.readouterr()
    assert main(["report", str(out), "--json"]) == 0
    s = json.loads(capsys.readouterr().out)
    assert s["runs"] == 3
    assert (out / "verdict_vs_params.png").stat().st_size > 5000


def test_bad_event_from_the_real_cli_is_one_line_and_exit_2(tmp_path):
    res = cli(
        "run",
        SCN / "circle_kinematic.yaml",
        "--out",
        tmp_path / "o",
        "--set",
        "events=[{at_s: 1, actuator: {surface: aileron, mode: stuck}}]",
    )
    assert_bad_input(res, "events.0.actuator", "kinematic", nothing_at=tmp_path / "o")


def test_same_seed_same_faulted_log(tmp_path):
    """A fault keeps the rule: same seed, bit-identical log (the aileron stuck at 2 deg and a
    GPS jump, on JSBSim)."""
    import sys

    sys.path.insert(0, str(ROOT / "tools"))
    from golden import digest_log

    sets = (
        "duration_s=20",
        "trajectory.segments.0.duration_s=20",
        "t_settle_s=5",
        "events=[{at_s: 8, actuator: {surface: aileron, mode: stuck, value_deg: 2}},"
        " {at_s: 5, gps: {jump_m: [10, -5]}}]",
    )
    logs = [_run(tmp_path, "fault_stuck_aileron", *sets, out=f"r{i}")[2] for i in (0, 1)]
    a, b = (digest_log(d / "run.mcap") for d in logs)
    assert a == b and a["/events"]["messages"] >= 4
