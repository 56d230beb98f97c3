"""A fleet from Python: ``tracker.fly`` gives each vehicle's topics and the fleet's metrics,
in memory and read back from its folder, equal to the log's own records."""

import numpy as np
import pytest

import tracker
from tests.helpers.paths import ROOT

FLEET = ROOT / "scenarios" / "formation_line.yaml"
SHORT = {"duration_s": 40.0, "t_settle_s": 10.0, "aircraft": "kinematic"}


@pytest.fixture(scope="module")
def flown(tmp_path_factory):
    out = tmp_path_factory.mktemp("fleet") / "run"
    try:
        flight = tracker.fly(FLEET, overrides=SHORT, out=out)
    except tracker.ScenarioError as exc:  # a fleet whose vehicles name their own airframe
        pytest.skip(f"formation_line cannot be flown on the kinematic aircraft: {exc}")
    return flight, out


def test_each_vehicle_has_its_own_topics_named_as_a_single_flight(flown):
    flight, _ = flown
    assert set(flight.vehicles) == {r["id"] for r in flight.summary["vehicles"]}
    for v in flight.vehicles.values():
        st = v.topic("/aircraft/state")
        assert next(iter(st)) == "t_s" and st["t_s"].size > 0
        assert "/tracker" in v.topics and v.metrics["rms_pos_err_m"] >= 0


def test_a_vehicle_metric_recomputes_from_its_topics(flown):
    """Rms position error after t_settle from the vehicle's /tracker truth columns."""
    flight, _ = flown
    for v in flight.vehicles.values():
        tr = v.topic("/tracker")
        w = tr["t_s"] >= 10.0
        rms = np.sqrt(np.mean(tr["x_e_true_m"][w] ** 2 + tr["y_e_true_m"][w] ** 2))
        assert rms == pytest.approx(v.metrics["rms_pos_err_m"], rel=1e-9)


def test_the_fleet_reads_back_the_same_from_its_folder(flown):
    flight, out = flown
    again = tracker.read_log(out)
    assert again.summary == flight.summary and again.verdict == flight.verdict
    for vid, v in flight.vehicles.items():
        for t in v.topics:
            a, b = v.topic(t), again.vehicles[vid].topic(t)
            assert a.keys() == b.keys()
            for k in a:
                assert np.array_equal(a[k], b[k], equal_nan=a[k].dtype.kind == "f"), (vid, t, k)
    assert np.array_equal(flight.topic("/coordination")["gamma_s"],
                          again.topic("/coordination")["gamma_s"])  # fmt: skip


def test_a_fleet_in_memory_writes_no_folder(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    try:
        flight = tracker.fly(FLEET, overrides=SHORT)
    except tracker.ScenarioError as exc:
        pytest.skip(str(exc))
    assert flight.out is None and not list(tmp_path.iterdir())
    spread = flight.metrics["arrival_spread_s"]  # None: no vehicle reached its path's end yet
    assert spread is None or spread >= 0


def test_a_fleet_read_at_the_first_look_refuses_a_log_replaced_since(tmp_path):
    out = tmp_path / "f"
    first = tracker.fly(FLEET, overrides={**SHORT, "seed": 1}, out=out)
    tracker.fly(FLEET, overrides={**SHORT, "seed": 2}, out=out, force=True)
    vid = next(iter(first.vehicles))
    with pytest.raises(tracker.UserError, match="replaced or changed since this flight"):
        first.vehicles[vid].topic("/tracker")
    with pytest.raises(tracker.UserError, match="replaced or changed since this flight"):
        first.topic("/coordination")
    assert tracker.read_log(out).summary["seed"] == 2
