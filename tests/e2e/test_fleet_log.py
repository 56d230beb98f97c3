"""A fleet's log and records: the fleet metrics recomputed from the logged truth, the same
seed giving the same log, a log cut short, a batch's rows, a resolved scenario loaded again."""

from __future__ import annotations

import copy
import json
import math

import numpy as np
import pytest

from tests.helpers.fleet import FLEET, fleet, fly
from tracker.log.fleet_log import vehicle_topic
from tracker.log.reader import columns, iter_messages, raw_payloads
from tracker.log.schema import COORDINATION_FIELDS, STATE_FIELDS
from tracker.sim.fleet_metrics import arrival_time_s, min_separation
from tracker.sim.fleet_scenario import vehicle_scenarios
from tracker.sim.scenario import load_scenario


@pytest.fixture(scope="module")
def logged(tmp_path_factory):
    """The coordinated fleet, flown once for the tests that read its log."""
    out = tmp_path_factory.mktemp("fleet") / "run"
    return fly({"log.state_hz": 30}, out=out), out


def test_given_a_fleet_log_when_read_then_metrics_recompute_from_its_truth(logged):
    res, out = logged
    log = out / "run.mcap"
    topics = {t for t, _, _ in iter_messages(log)}
    assert {"/uav1/tracker", "/uav2/aircraft/state", "/uav3/navigation", "/coordination"} <= topics
    assert "/tracker" not in topics and "/aircraft/state" not in topics
    summary = json.loads((out / "summary.json").read_text())
    fleet_d = summary["fleet"]
    ids = ["uav1", "uav2", "uav3"]
    st = {v: vehicle_topic(log, v, "/aircraft/state") for v in ids}
    assert set(STATE_FIELDS) <= set(st["uav1"])
    scns = vehicle_scenarios(fleet())
    for v, vs in zip(ids, scns, strict=True):  # arrival: at the sim rate, from the state
        from tracker.reference.generator import ReferenceGenerator

        t = vs.trajectory
        gen = ReferenceGenerator(
            t.start.x_m, t.start.y_m, math.radians(t.start.psi_deg), vs.segments(), t.fs_hz
        )
        end = gen.advance(round(40.0 * t.fs_hz))
        arr = arrival_time_s(st[v]["t_s"], st[v]["x_m"], st[v]["y_m"], end[1:4], 100.0)
        assert arr == pytest.approx(fleet_d["arrival_s"][v], abs=1 / 5.0)
        assert summary["vehicles"][ids.index(v)]["arrival_s"] == fleet_d["arrival_s"][v]
    t = st["uav1"]["t_s"]
    pos = np.stack(
        [np.column_stack([st[v]["x_m"], st[v]["y_m"], st[v]["altitude_m"]]) for v in ids], 1
    )
    d, _, pair = min_separation(t, pos, ids)
    assert d == pytest.approx(fleet_d["min_separation_m"], abs=0.5)
    assert list(pair) == fleet_d["min_separation_pair"]
    c = columns(log, "/coordination", COORDINATION_FIELDS)
    assert c["lost"].max() == fleet_d["messages_lost"] > 0
    first = c["t_s"][np.argmax(c["delivered"] > 0)]  # the messages of t = 0 arrive after delay_s
    assert first == pytest.approx(0.2)
    xi = c["xi_s"].reshape(-1, 3)
    w = c["t_s"].reshape(-1, 3)[:, 0] >= 20.0
    err = np.ptp(xi[w], axis=1)
    assert np.sqrt(np.mean(err**2)) == pytest.approx(fleet_d["coordination_rms_s"], rel=1e-9)
    assert summary["verdict"] == res.summary.tracking == "coordinated"


def test_given_the_same_seed_when_a_fleet_flies_twice_then_the_log_is_bit_identical(tmp_path):
    short = {"duration_s": 25, "t_settle_s": 5}
    fly(short, tmp_path / "a")
    fly(short, tmp_path / "b")
    assert raw_payloads(tmp_path / "a" / "run.mcap") == raw_payloads(tmp_path / "b" / "run.mcap")


def test_given_a_fleet_when_batched_then_each_row_holds_the_fleet_metrics(tmp_path, capsys):
    import sqlite3

    from tracker.cli.main import main

    raw = copy.deepcopy(FLEET)
    raw.update(duration_s=25, t_settle_s=5)
    raw["montecarlo"] = {"runs": 2}
    p = tmp_path / "fleet.yaml"
    p.write_text(json.dumps(raw))
    out = tmp_path / "batch"
    assert main(["batch", str(p), "--out", str(out), "--jobs", "1"]) == 0
    assert "tracking: coordinated " in capsys.readouterr().out  # the fleet verdicts counted
    rows = sqlite3.connect(out / "results.sqlite").execute("select tracking, metrics from runs")
    rows = [(t, json.loads(m)) for t, m in rows]
    assert len(rows) == 2
    for verdict, m in rows:
        assert verdict in ("coordinated", "not_coordinated")
        assert m["vehicles"] == 3 and m["messages_sent"] > 0
        assert m["rms_path_err_m"] >= 0 and "arrival_spread_s" in m


def test_given_a_resolved_fleet_scenario_when_loaded_again_then_every_vehicle_is_the_same(
    tmp_path,
):
    scn = fleet({"tracker.law": "low2010_wind", "vehicles.1.tracker": {"fc_hz": 5}})
    p = tmp_path / "resolved.yaml"
    p.write_text(scn.to_yaml())
    again = load_scenario(p)
    assert vehicle_scenarios(again) == vehicle_scenarios(scn)
    assert vehicle_scenarios(again)[1].tracker.law.kind == "low2010_wind"  # not the default


def test_given_a_fleet_log_cut_short_when_read_then_every_vehicle_keeps_what_was_written(
    logged, tmp_path
):
    from tracker.log.runlog import read_logs

    data = (logged[1] / "run.mcap").read_bytes()
    cut = tmp_path / "run" / "run.mcap"
    cut.parent.mkdir()
    cut.write_bytes(data[: len(data) // 2])  # a killed run: no summary section
    logs = read_logs(cut)
    assert [log.label for log in logs] == ["run/uav1", "run/uav2", "run/uav3"]
    assert all(log.truncated and 0 < len(log.tracker["t_s"]) < 301 for log in logs)
