"""Missions flown end to end: the path metrics recomputed from the logged truth by another
route (the line's and the circle's closed forms), a circle written both ways, every mission key
acting on the flight, the timing of legs in /events and summary.json, the planned path in the
log and in the replay, and the shipped missions converging with their laws."""

import json
import math

import numpy as np
import pytest

from tests.helpers.cli import assert_bad_input, cli_here
from tests.helpers.paths import ROOT
from tracker.flight.run import run_scenario
from tracker.log.reader import columns, iter_messages
from tracker.log.runlog import read_log
from tracker.sim.scenario import load_scenario, parse_overrides

pytestmark = pytest.mark.e2e
SCN = ROOT / "scenarios"


def run(capsys, tmp_path, scenario, *sets, name="out"):
    """Fly ``scenario`` with the ``--set`` overrides into ``tmp_path/name`` (the log and
    summary.json, no figure); the kinematic aircraft at a 20 Hz tick (the tests' cost)."""
    sets = list(sets)
    if "aircraft=kinematic" in sets or "circle_kinematic" in str(scenario):
        sets.append("sim_hz=20")
    out = tmp_path / name
    res = run_scenario(
        load_scenario(scenario, parse_overrides(sets)), out, progress=False, figure=False
    )
    assert res.exit_code == 0, res.summary.reason
    return out, json.loads((out / "summary.json").read_text())


def tracker_cols(out):
    return read_log(out / "run.mcap").tracker


@pytest.mark.jsbsim
@pytest.mark.parametrize("law", ["npfg", "l1", "low2010_wind"])
def test_straight_line_in_an_east_wind_rms_path_error_is_the_true_distance_to_the_line(
    capsys, tmp_path, law
):
    """GIVEN straight_line (north-east from the origin) in a 10 m/s east wind, WHEN a
    path-following or ground-frame law flies it, THEN rms_path_err_m is the rms distance of
    the logged true positions from the line (|-sin 45 x + cos 45 y|) within 1 %, and so is the
    max (the sampled polyline used to score the lead past its last sample: 17-21 m)."""
    out, s = run(
        capsys, tmp_path, SCN / "straight_line.yaml", "wind.east_mps=10", f"tracker.law={law}"
    )
    c = tracker_cols(out)
    late = c["t_s"] >= s["resolved_scenario"]["t_settle_s"]
    d = np.abs(-math.sin(math.pi / 4) * c["x_m"] + math.cos(math.pi / 4) * c["y_m"])[late]
    m = s["metrics"]
    assert m["rms_path_err_m"] == pytest.approx(float(np.sqrt(np.mean(d * d))), rel=0.01)
    assert m["max_path_err_m"] == pytest.approx(float(d.max()), rel=0.01)
    assert m["rms_path_err_m"] < 3.0


def test_on_a_22mps_wind_circle_the_along_track_error_is_the_arc_length_lag(capsys, tmp_path):
    """GIVEN the paper's circle in a 22 m/s wind, which the envelope cannot fly on schedule,
    WHEN the paper's law falls behind, THEN the along-track error is the lag along the arc,
    V_r t - R (angle swept about the centre), hundreds of metres, not R sin(lag / R)."""
    out, s = run(
        capsys,
        tmp_path,
        SCN / "circle_kinematic.yaml",
        "wind.east_mps=22",
        "duration_s=150",
        "t_settle_s=50",
    )
    c = tracker_cols(out)
    traj = s["resolved_scenario"]["trajectory"]["segments"][0]
    v, r = traj["v_r_mps"], traj["v_r_mps"] / traj["omega_r_radps"]
    swept = np.unwrap(np.arctan2(c["y_m"] - r, c["x_m"])) + math.pi / 2  # from the start
    lag = v * c["t_s"] - r * swept
    late = c["t_s"] >= 50.0
    m = s["metrics"]
    assert m["max_along_err_m"] == pytest.approx(float(np.abs(lag[late]).max()), rel=0.01)
    assert m["rms_along_err_m"] == pytest.approx(float(np.sqrt(np.mean(lag[late] ** 2))), rel=0.01)
    assert m["max_along_err_m"] > r  # past where a projection on psi_r saturates


CIRCLE_PATH = [
    "trajectory.segments=null",
    "trajectory.path=[{arc: {radius_m: 500, angle_deg: 360}}]",
    "trajectory.repeat=true",
    "trajectory.speed={v_r_mps: 25}",
]


def test_a_circle_written_as_a_path_flies_and_scores_as_the_segments_circle(capsys, tmp_path):
    sets = ["duration_s=120", "t_settle_s=40"]
    _, seg = run(capsys, tmp_path, SCN / "circle_kinematic.yaml", *sets, name="seg")
    _, path = run(capsys, tmp_path, SCN / "circle_kinematic.yaml", *sets, *CIRCLE_PATH, name="p")
    for k, v in seg["metrics"].items():
        if isinstance(v, float) and math.isfinite(v):
            assert path["metrics"][k] == pytest.approx(v, rel=1e-6, abs=1e-6), k


def test_arrive_at_s_sets_when_the_end_is_reached_and_each_leg_is_an_event(capsys, tmp_path):
    """The paper's law on the kinematic aircraft crosses the end's normal at arrive_at_s
    (150 s or 170 s: V_r 24.2 or 21.3 m/s), one /events line per leg entered."""
    for t_arr in (150, 170):
        out, s = run(
            capsys,
            tmp_path,
            SCN / "arrive_at.yaml",
            "aircraft=kinematic",
            f"trajectory.speed.arrive_at_s={t_arr}",
            "duration_s=180",
            name=f"a{t_arr}",
        )
        end = s["marks"][-1]
        assert end["label"] == "end of the path" and end["t_scheduled_s"] == pytest.approx(t_arr)
        assert end["t_passed_s"] == pytest.approx(t_arr, abs=0.5)
        assert s["metrics"]["arrival_err_s"] == pytest.approx(end["error_s"])
        assert abs(s["metrics"]["arrival_err_s"]) < 0.5
        log = read_log(out / "run.mcap")
        legs = [e for e in log.events if " entered at t = " in e[2]]
        assert [e[2].split(" entered")[0] for e in legs] == [
            "piece 1 (line 1500 m)",
            "piece 2 (arc 400 m, 90 deg)",
            "piece 3 (line 1500 m)",
        ]
        assert [e[0] for e in legs] == pytest.approx([p["t_passed_s"] for p in s["marks"][:3]])
        # by another route: when the logged true track crosses the normals at the second
        # leg's start (x = 1500 m, flying north) and at the end (y = 1900 m, flying east)
        c = tracker_cols(out)
        t_leg2 = np.interp(1500.0, c["x_m"][c["y_m"] < 200], c["t_s"][c["y_m"] < 200])
        assert s["marks"][1]["t_passed_s"] == pytest.approx(t_leg2, abs=0.05)
        east = c["x_m"] > 1800
        t_end = np.interp(1900.0, c["y_m"][east], c["t_s"][east])
        assert s["metrics"]["arrival_err_s"] == pytest.approx(t_end - t_arr, abs=0.05)


def test_an_arrival_time_the_envelope_cannot_fly_is_bad_input_naming_the_key(capsys, tmp_path):
    res = cli_here(
        capsys,
        "run",
        SCN / "arrive_at.yaml",
        "--set",
        "aircraft=kinematic",
        "--set",
        "trajectory.speed.arrive_at_s=100",  # 36.3 m/s
        "--out",
        tmp_path / "x",
    )
    assert_bad_input(res, "trajectory.speed.arrive_at_s", "36.28", nothing_at=tmp_path / "x")


def test_a_fillet_that_does_not_fit_is_bad_input_naming_the_waypoint(capsys, tmp_path):
    res = cli_here(
        capsys,
        "run",
        SCN / "survey_waypoints.yaml",
        "--set",
        "trajectory.waypoints.fillet_radius_m=400",
        "--out",
        tmp_path / "x",
    )
    assert_bad_input(res, "trajectory.waypoints.fillet_radius_m", "waypoint 3")


def test_the_fillet_radius_sets_how_far_inside_the_corner_the_aircraft_turns(capsys, tmp_path):
    """Waypoint 2 of the survey is a right angle: the fillet passes R (sqrt 2 - 1) from it,
    62 m for R = 150 m, 41 m for 100 m; the flown track follows within its path error (the
    kinematic heading loop lags the curvature step: it turns a few metres inside)."""
    closest = {}
    for radius in (150.0, 100.0):
        out, s = run(
            capsys,
            tmp_path,
            SCN / "survey_waypoints.yaml",
            "aircraft=kinematic",
            f"trajectory.waypoints.fillet_radius_m={radius}",
            "duration_s=80",
            "t_settle_s=30",
            name=f"r{radius:g}",
        )
        c = tracker_cols(out)
        ref = np.hypot(c["x_r_m"] - 1000.0, c["y_r_m"]).min()
        assert ref == pytest.approx(radius * (math.sqrt(2) - 1), abs=0.1)
        closest[radius] = np.hypot(c["x_m"] - 1000.0, c["y_m"]).min()
        assert closest[radius] == pytest.approx(ref, abs=s["metrics"]["max_path_err_m"] + 1.0)
    assert closest[150.0] - closest[100.0] == pytest.approx(50 * (math.sqrt(2) - 1), abs=6.0)


def test_a_speed_profile_sets_v_r_along_the_path(capsys, tmp_path):
    """V_r from 20 to 30 m/s over the first 1500 m: at t the scheduled point has gone
    (20 / b)(exp(b t) - 1), b = 10 / 1500 per s, and V_r = 20 exp(b t)."""
    out, _ = run(
        capsys,
        tmp_path,
        SCN / "arrive_at.yaml",
        "aircraft=kinematic",
        "trajectory.speed={profile: [{s_m: 0, v_r_mps: 20}, {s_m: 1500, v_r_mps: 30}]}",
    )
    c = tracker_cols(out)
    b = 10.0 / 1500.0
    early = c["t_s"] <= math.log(1.5) / b
    assert c["v_r_mps"][early] == pytest.approx(20.0 * np.exp(b * c["t_s"][early]), rel=1e-9)
    assert c["v_r_mps"][-1] == pytest.approx(30.0)
    assert c["x_r_m"][early] == pytest.approx(20.0 / b * np.expm1(b * c["t_s"][early]), abs=1e-6)


def test_repeat_flies_the_circuit_that_many_times_then_goes_straight_on(capsys, tmp_path):
    lap = 2 * 1080 + 2 * 270 * math.pi
    for laps in (1, 2):
        out, s = run(
            capsys,
            tmp_path,
            SCN / "compare_racetrack_wind.yaml",
            "aircraft=kinematic",
            "turbulence.severity=0",
            f"trajectory.repeat={laps}",
            "duration_s=320",
            name=f"l{laps}",
        )
        assert len(s["marks"]) == 4 * laps + 1
        assert s["marks"][-1]["t_scheduled_s"] == pytest.approx(laps * lap / 27.0)
        c = tracker_cols(out)
        after = c["t_s"] > laps * lap / 27.0 + 5.0  # past the end: north along x, y = 0
        assert c["y_r_m"][after] == pytest.approx(0.0, abs=1e-6)
        assert np.all(np.diff(c["x_r_m"][after]) > 0)


def test_the_planned_path_is_latched_in_the_log_and_drawn_by_replay(capsys, tmp_path):
    out, _ = run(
        capsys,
        tmp_path,
        SCN / "survey_waypoints.yaml",
        "aircraft=kinematic",
        "duration_s=30",
        "t_settle_s=10",
    )
    msgs = [m for t, _, m in iter_messages(out / "run.mcap", ["/reference/path"])]
    assert len(msgs) == 1
    ent = msgs[0].entities[0]
    assert ent.frame_id == "ned" and [t.text for t in ent.texts] == [f"WP{i}" for i in range(1, 9)]
    pts = np.array([(p.x, p.y) for p in ent.lines[0].points])
    assert pts[0] == pytest.approx([0.0, 0.0]) and pts[-1] == pytest.approx([0.0, 900.0])
    assert np.all((pts[:, 0] > -1e-6) & (pts[:, 0] < 1000 + 1e-6))  # between the rows
    assert np.all((pts[:, 1] > -1e-6) & (pts[:, 1] < 900 + 1e-6))
    assert main_replay(capsys, out) == 0
    from rerun.chunk import RrdReader

    static = {c.entity_path for c in RrdReader(str(out / "run.rrd")).stream() if c.is_static}
    assert {"/world/out/planned_path", "/world/out/planned_path/marks"} <= static


def main_replay(capsys, out):
    return cli_here(capsys, "replay", out).rc


@pytest.mark.jsbsim
@pytest.mark.parametrize("name", ["survey_waypoints", "arrive_at", "compare_racetrack_wind"])
def test_every_shipped_mission_converges_with_its_law(capsys, tmp_path, name):
    _, s = run(capsys, tmp_path, SCN / f"{name}.yaml")
    assert s["status"] == "completed" and s["tracking"] == "converged", s["tracking_reason"]
    m = s["metrics"]
    assert m["rms_path_err_m"] < 3.0 and m["max_path_err_m"] < 10.0
    due = [p for p in s["marks"] if p["t_scheduled_s"] < s["sim_time_s"] - 10.0]
    assert due and all(p["t_passed_s"] is not None and abs(p["error_s"]) < 2.0 for p in due)
    if name != "compare_racetrack_wind":  # it repeats until the end of the flight
        assert abs(m["arrival_err_s"]) < 1.0
    cols = columns(tmp_path / "out" / "run.mcap", "/tracker", ["t_s"])
    assert cols["t_s"].size > 0
