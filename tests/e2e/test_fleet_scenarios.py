"""The shipped fleet scenarios, shortened, from the CLI on the real JSBSim: each runs, logs
every vehicle under its id, replays with every vehicle in its own colour, and Rerun imports
its MCAP natively (the poses of every vehicle); the one-vehicle log keeps today's names."""

from __future__ import annotations

import json
import subprocess

import pytest

from tests.e2e.test_replay import RERUN, rrd_counts, verify
from tests.helpers.paths import FLEET_SCENARIOS, ROOT
from tracker.cli.main import main
from tracker.log.reader import iter_messages
from tracker.sim.scenario import load_scenario

pytestmark = pytest.mark.jsbsim


def test_the_fleet_scenarios_are_the_two_shipped():
    assert {p.stem for p in FLEET_SCENARIOS} == {"rendezvous_4", "formation_line"}


@pytest.mark.parametrize("scenario", FLEET_SCENARIOS, ids=lambda p: p.stem)
def test_every_shipped_fleet_runs_logs_and_replays_each_vehicle(tmp_path, scenario, capsys):
    out = tmp_path / "out"
    args = ["--set", "duration_s=20", "--set", "t_settle_s=10", "--out", str(out)]
    assert main(["run", str(scenario), *args]) == 0
    table = capsys.readouterr().out
    ids = [v.id for v in load_scenario(scenario).vehicles]
    for vid in ids:  # one row per vehicle
        assert any(line.split()[:2] == [vid, "completed"] for line in table.splitlines())
    s = json.loads((out / "summary.json").read_text())
    assert [v["id"] for v in s["vehicles"]] == ids and s["status"] == "completed"
    assert s["fleet"]["messages_sent"] > 0
    topics = {t for t, _, _ in iter_messages(out / "run.mcap")}
    for vid in ids:
        assert {f"/{vid}/tracker", f"/{vid}/aircraft/state", f"/{vid}/aircraft/pose"} <= topics
    assert "/coordination" in topics and "/tracker" not in topics
    rrd = tmp_path / "fleet.rrd"
    assert main(["replay", str(out), "--rrd", str(rrd)]) == 0
    verify(rrd)
    counts = rrd_counts(rrd)
    for vid in ids:
        assert counts[f"/plots/out/{vid}/y_e/true"] > 0
    native = tmp_path / "native.rrd"
    cmd = [RERUN, "mcap", "convert", str(out / "run.mcap"), "-o", str(native)]
    cmd += ["--application-id", "uavtrack", "--timeline-type", "duration"]
    subprocess.run(cmd, check=True, capture_output=True)
    verify(native)
    from rerun.chunk import RrdReader

    entities = {chunk.entity_path for chunk in RrdReader(str(native)).stream()}
    assert {f"/{vid}/aircraft/pose" for vid in ids} <= entities


def test_rendezvous_flown_by_python_gives_each_vehicle_and_the_coordination():
    from tracker.flight.run import run_scenario

    scn = load_scenario(
        ROOT / "scenarios" / "rendezvous_4.yaml", [("duration_s", 12), ("t_settle_s", 5)]
    )
    res = run_scenario(scn, None, progress=False, keep_samples=True)
    assert set(res.samples) == {"uav1", "uav2", "uav3", "uav4", "/coordination"}
    c = res.samples["/coordination"]
    # uav4 starts 600 m (20 s of its reference) behind: the others slow down at once
    assert c["lag_s"][0, 3] == pytest.approx(600.0 / 30.0, abs=0.5)
    assert (c["rate"][5:, :3] < 1.0).all()


def test_bench_vehicles_prints_the_fleet_cost_against_one_vehicle(capsys):
    assert main(["bench", "--vehicles", "2", "--seconds", "2", "--repeats", "1", "--json"]) == 0
    r = json.loads(capsys.readouterr().out)
    assert r["vehicles"] == 2 and r["sim_seconds"] == 2.0
    for clock in ("wall", "cpu"):
        one, many = r[f"single_{clock}_per_vehicle_s"], r[f"fleet_{clock}_per_vehicle_s"]
        assert one > 0 and many > 0
        assert r[f"ratio_{clock}"] == pytest.approx(many / one)
