"""The edges a user hits in wind: a wind stronger than the aircraft (the drift low2010_wind
leaves, and /events saying what it could not hold), margins that include the gusts (the
``marginal`` warning, and every design warning, printed BEFORE the flight), and the path
verdict beside the trajectory verdict."""

import json
import math

import numpy as np
import pytest

from tests.helpers.cli import cli_here
from tests.helpers.paths import ROOT
from tracker.flight.run import run_scenario
from tracker.log.reader import columns, iter_messages
from tracker.sim.scenario import load_scenario

KIN = ROOT / "scenarios" / "circle_kinematic.yaml"
AUTO = ROOT / "scenarios" / "low2010_auto.yaml"
LAP_S = 2 * math.pi / 0.05  # the paper's circle: 125.7 s a lap


def _fly(path, sets, out=None, **kw):
    res = run_scenario(load_scenario(path, sets), out, progress=False, figure=False, **kw)
    assert res.status == "completed", res.summary.reason
    return res


def _drift_mps(c: dict) -> float:
    """Net downwind (east) drift over the last two whole laps of the circle: (y(T) - y(T -
    2 laps)) / 2 laps, from the true positions."""
    t, y = c["t_s"], c["y_m"]
    i = int(np.searchsorted(t, t[-1] - 2 * LAP_S))
    return float((y[-1] - y[i]) / (t[-1] - t[i]))


def test_in_a_wind_above_v_max_low2010_wind_drifts_no_more_than_the_wind_beats_it(tmp_path):
    """GIVEN the paper's circle in a 40 m/s wind, above the 35 m/s top of the envelope, WHEN
    low2010_wind flies 300 s, THEN the net downwind drift is at most W - V_max + 1 = 6 m/s
    (the physical floor is 5 m/s, nose into the wind at v_max; before, the law flew the
    nose-downwind root and drifted 23 m/s here, 27 on JSBSim), the design warned before the
    flight that the wind beats v_max and V_r, and /events says that the course and the
    ground speed could not be held, with the time spent so."""
    sets = [("duration_s", 300.0), ("tracker.law", "low2010_wind"), ("wind.east_mps", 40.0)]
    sets += [("log.state_hz", 10.0), ("log.pose_hz", 10.0)]  # a lighter log: the events count
    warned = []
    res = _fly(KIN, sets, tmp_path / "run", keep_samples=True, on_warning=warned.append)
    assert any("above the envelope's v_max = 35 m/s" in w for w in warned)
    assert any("above the reference's V_r = 25 m/s" in w for w in warned)
    drift = _drift_mps(res.samples)
    assert 40.0 - 35.0 - 0.5 <= drift <= 40.0 - 35.0 + 1.0
    text = [m.message for _, _, m in iter_messages(tmp_path / "run" / "run.mcap", ["/events"])]
    for what in ("the course cannot be held", "the ground speed cannot be held"):
        lines = [t for t in text if t.startswith(what)]
        assert lines and any(" s of the 300.0 s" in t for t in lines), what


def test_in_10_and_15_mps_the_wind_rules_do_not_act():
    """GIVEN 10 and 15 m/s winds (below v_min = 20 m/s: no tail wind beats the aircraft),
    WHEN low2010_wind flies the kinematic circle, THEN no sample gives up its course or its
    ground speed: the path error stays where it was (the JSBSim figure, <= 3 m rms at 15 m/s,
    is test_a_15_mps_wind_keeps_the_path_within_3_m_on_jsbsim)."""
    for w in (10.0, 15.0):
        sets = [("duration_s", 60.0), ("t_settle_s", 30.0)]
        scn = load_scenario(KIN, [*sets, ("tracker.law", "low2010_wind"), ("wind.east_mps", w)])
        from tracker.flight import events
        from tracker.sim.build import build

        b = build(scn)
        rec = events.held_recorder(b.law)
        b.fly(scn.n_ticks, [rec])
        assert len(rec.flags) > 100 and all(c and s for c, s in rec.flags)


@pytest.mark.jsbsim
def test_a_15_mps_wind_keeps_the_path_within_3_m_on_jsbsim():
    """GIVEN the paper's circle on the Aerosonde in a 15 m/s wind, WHEN low2010_wind flies
    300 s, THEN the rms path error is at most 3 m (measured 2.80 m, as before the rules)."""
    sets = [("duration_s", 300.0), ("tracker.law", "low2010_wind"), ("wind.east_mps", 15.0)]
    res = _fly(AUTO, sets)
    assert res.summary.metrics.rms_path_err_m <= 3.0


@pytest.mark.jsbsim
def test_a_margin_under_two_sigma_of_the_gusts_is_a_marginal_warning_before_the_flight(
    tmp_path, capsys
):
    """GIVEN V_r = 25 m/s in a 5 m/s wind (the schedule needs 20-30 m/s: exactly the
    envelope's floor, no violation) and light turbulence at 5 m/s at 20 ft (sigma_u = 0.5
    m/s at 300 m), WHEN run from the command line, THEN stderr says ``marginal`` for V_r - |W|
    before anything is flown: the warning is called before run.mcap exists, and the table
    and /events say it too."""
    sets = [
        "duration_s=20",
        "t_settle_s=10",
        "tracker.law=low2010_wind",
        "wind.east_mps=5",
        "turbulence.severity=3",
        "turbulence.wind_at_20ft_mps=5",
    ]
    out = tmp_path / "run"
    seen = []
    scn = load_scenario(AUTO, [tuple(s.split("=")) for s in sets])
    run_scenario(
        scn,
        out,
        progress=False,
        figure=False,
        on_warning=lambda line: seen.append((line, (out / "run.mcap").exists())),
    )
    marginal = [(line, flown) for line, flown in seen if "marginal: V_r - |W| = 20" in line]
    assert marginal and not marginal[0][1]  # said before the log of the flight existed
    res = cli_here(
        capsys, "run", AUTO, "--out", tmp_path / "cli", "--quiet", "--force", "--set", *sets
    )
    assert res.rc == 0
    assert "uavtrack-sim: warning: design: marginal: V_r - |W| = 20 m/s" in res.err
    text = [m.message for _, _, m in iter_messages(tmp_path / "cli" / "run.mcap", ["/events"])]
    assert any("marginal" in t for t in text)


def test_a_reference_airspeed_outside_the_envelope_is_warned_before_the_flight(tmp_path):
    """GIVEN V_r = 38 m/s (above the 35 m/s envelope), WHEN run, THEN its design warning is
    said before the flight starts (before: after the flight, which flew to LOST)."""
    out, seen = tmp_path / "run", []
    sets = [("duration_s", 20.0), ("t_settle_s", 10.0), ("trajectory.segments.0.v_r_mps", 38.0)]
    scn = load_scenario(KIN, sets)
    run_scenario(
        scn, out, progress=False, figure=False, on_warning=lambda x: seen.append((x, out.exists()))
    )
    lines = [x for x, made in seen if "V_r = 38 m/s" in x and "above" in x and not made]
    assert lines


def test_design_prints_the_marginal_warnings_with_the_gusts_sigma(capsys):
    """``design --gust-sigma-mps``: the same margins in the design command's own output."""
    args = ["design", "--airspeed-bw-hz", "0.3", "--heading-bw-hz", "0.2", "--vr-mps", "25"]
    args += ["--envelope-mps", "20", "35", "--wind-mps", "5", "--omega-r-max-radps", "0.05"]
    res = cli_here(capsys, *args, "--gust-sigma-mps", "0.5")
    assert res.rc == 0 and "marginal: V_r - |W| = 20 m/s is only 0 m/s above" in res.out
    assert "2 sigma = 1 m/s" in res.out
    assert "marginal" not in cli_here(capsys, *args).out


def test_the_path_verdict_stands_beside_the_trajectory_verdict(tmp_path, capsys):
    """GIVEN a straight reference faster than the envelope lets the aircraft fly (V_r 40 m/s:
    it falls behind the schedule but keeps the line), no noise, WHEN run, THEN summary.json,
    the verdict lines and /events give both verdicts (trajectory lost, path converged), and
    the path one is recomputed from the logged truth: the distance to the line (its east
    offset, the line running north from the origin) inside R_c for 95 % of the window."""
    sets = ["duration_s=200", "t_settle_s=100", "trajectory.segments.0.v_r_mps=40"]
    sets += ["trajectory.segments.0.omega_r_radps=0", "navigation.gps.sigma_x_m=0"]
    sets += ["navigation.gps.sigma_y_m=0", "navigation.heading.sigma_rad=0"]
    res = cli_here(capsys, "run", KIN, "--out", tmp_path / "run", "--set", *sets)
    assert res.rc == 0
    s = json.loads((tmp_path / "run" / "summary.json").read_text())
    assert s["tracking"] == "lost" and s["path_tracking"] == "converged"
    assert "path error below 10 m" in s["path_tracking_reason"]
    assert "tracking: LOST" in res.out and "path: CONVERGED" in res.out
    events = [m.message for _, _, m in iter_messages(tmp_path / "run" / "run.mcap", ["/events"])]
    assert any(t.startswith("path converged:") for t in events)
    c = columns(tmp_path / "run" / "run.mcap", "/tracker", ("t_s", "y_m"))
    w = c["t_s"] >= 100.0
    assert np.mean(np.abs(c["y_m"][w]) < 10.0) >= 0.95


@pytest.mark.parametrize(
    "key, value",
    [
        ("wind.shear", {}),
        ("turbulence.gust", {"start_s": 1.0, "rise_s": 1.0, "decay_s": 1.0, "east_mps": 3.0}),
        ("turbulence.severity", "light"),
    ],
)
def test_the_atmosphere_keys_the_kinematic_aircraft_cannot_feel_are_refused(key, value):
    with pytest.raises(ValueError, match=key.replace(".", r"\.")):
        load_scenario(KIN, [(key, value)])
