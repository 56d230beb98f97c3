"""A fleet in one scenario on the kinematic aircraft: lock-step flights that are each
vehicle's own, coordination that makes a late vehicle's fleet arrive together, every
coordination key acting, one vehicle's divergence ending it alone, and bad fleet keys (the
log and records: tests/e2e/test_fleet_log.py)."""

from __future__ import annotations

import copy
import json
import math

import numpy as np
import pytest

from tests.helpers.fleet import FLEET, V_R, fleet, fly, spread
from tracker.flight.run import run_scenario
from tracker.sim.fleet import build_fleet, fly_fleet
from tracker.sim.fleet_scenario import vehicle_scenarios
from tracker.sim.overrides import set_dotted
from tracker.sim.scenario import ScenarioError, load_scenario


@pytest.fixture(scope="module")
def coordinated():
    """The fleet as written (virtual_time), flown once for the tests that read it."""
    return fly()


@pytest.fixture(scope="module")
def alone():
    """The same fleet uncoordinated (``none``)."""
    return fly({"coordination.kind": "none"})


def test_given_coordination_none_when_the_fleet_flies_then_each_vehicle_flies_its_own_flight(
    alone,
):
    res = alone
    for vs in vehicle_scenarios(fleet({"coordination": {"kind": "none"}})):
        single = run_scenario(vs, None, progress=False, keep_samples=True).samples
        vid = vs.name.split("/")[1]
        for name, col in single.items():
            np.testing.assert_array_equal(res.samples[vid][name], col, err_msg=name)
    # each vehicle its own noise stream: the same noise model, different draws
    n1 = res.samples["uav1"]["x_meas_m"] - res.samples["uav1"]["x_m"]
    n3 = res.samples["uav3"]["x_meas_m"] - res.samples["uav3"]["x_m"]
    assert not np.allclose(n1, n3)
    assert res.summary.fleet.messages_sent == 0


def test_given_a_late_vehicle_when_coordinated_then_the_fleet_waits_and_arrives_together(
    alone, coordinated
):
    none, vt = alone, coordinated
    late_s = 300.0 / V_R  # uncoordinated it can only make up 5 m/s of its 10 s of lag
    assert spread(none) > 0.25 * late_s
    assert none.summary.fleet.verdict == "not_coordinated"
    assert spread(vt) < 0.5 and vt.summary.fleet.verdict == "coordinated"
    arr = vt.summary.fleet.arrival_s
    assert min(arr.values()) > 40.0 + 2.0  # the others waited for the late one
    c = vt.samples["/coordination"]
    assert c["rate"][10, 0] < 1.0 and c["rate"][10, 2] < 1.0
    # the coordination changes the timing, not the tracking (rms path error, same vehicles)
    for vid in ("uav1", "uav3"):
        solo, coordinated = (r.summary.vehicle(vid).metrics.rms_path_err_m for r in (none, vt))
        assert coordinated <= 1.2 * solo + 0.5


def test_given_no_message_delivered_when_loss_is_total_then_the_fleet_is_not_coordinated():
    res = fly({"coordination.loss": 1.0})
    f = res.summary.fleet
    assert f.messages_delivered == 0 and f.messages_lost == f.messages_sent > 0
    assert spread(res) > 2.0  # only the late vehicle's own reference waits for it


def test_given_a_send_rate_when_flown_then_every_link_carries_rate_hz_messages_a_second():
    for rate_hz in (1.0, 4.0):
        short = {"duration_s": 25, "t_settle_s": 5, "coordination.loss": 0.0}
        f = fly({"coordination.rate_hz": rate_hz, **short}).summary.fleet
        sends = math.floor(25.0 * rate_hz) + 1  # t = 0 .. 25 s inclusive
        assert f.messages_sent == 6 * sends  # the complete graph of 3: 6 directed links
        assert f.messages_lost == 0
    line = fly({"coordination.graph": "line", "coordination.loss": 0.0, **short}).summary.fleet
    assert line.messages_sent == 4 * (math.floor(25.0 * 2.0) + 1)  # uav1-uav2-uav3: 4 links


def test_given_a_tight_rate_limit_when_a_vehicle_is_late_then_the_others_cannot_wait_enough(
    coordinated,
):
    res = fly({"coordination.max_rate": 0.05})
    rate = res.samples["/coordination"]["rate"]
    assert rate.min() >= 0.95 - 1e-12 and rate.max() <= 1.05 + 1e-12
    assert spread(res) > 2.0 * spread(coordinated)


def test_given_no_progress_gain_when_a_vehicle_is_late_then_its_reference_does_not_wait(
    coordinated,
):
    wait, run_away = coordinated, fly({"coordination.progress_gain_per_s": 0.0})
    waits, runs = (r.summary.vehicle("uav2").metrics.max_pos_err_m for r in (wait, run_away))
    assert runs > 2.0 * waits


def test_given_an_arrival_tolerance_when_judged_then_the_verdict_follows_it():
    res = fly({"coordination.kind": "none", "coordination.arrival_tolerance_s": 100.0})
    assert res.summary.fleet.verdict == "coordinated"


def test_given_one_vehicle_that_diverges_when_flying_then_only_its_flight_ends():
    fl = build_fleet(fleet())
    ac = fl.vehicles[1].built.aircraft
    step = ac.step

    def broken(cmd):  # its model fails 10 s in: a NaN state, as a diverging airframe gives
        s = step(cmd)
        return s._replace(x_m=math.nan) if s.t_s > 10.0 else s

    ac.step = broken
    seen = []
    fly_fleet(fl, fl.scenario.n_ticks, seen.append)
    st = {v.id: v.status for v in fl.vehicles}
    assert st == {"uav1": "completed", "uav2": "diverged", "uav3": "completed"}
    assert 10.0 < fl.vehicles[1].end_t_s < 10.5 and "nan" in fl.vehicles[1].reason.lower()
    assert seen[-1].alive.tolist() == [True, False, True]
    # nobody waits for the vehicle that is gone: the two left agree
    assert abs(seen[-1].xi_s[0] - seen[-1].xi_s[2]) < 0.5


@pytest.mark.parametrize(
    ("change", "message"),
    [
        ({"vehicles.1.id": "uav1"}, "vehicles: the id 'uav1' is given twice"),
        ({"coordination.graph": [["uav1", "uav9"]]}, "coordination.graph: edge"),
        ({"coordination.delay_s": 0.001}, "coordination.delay_s: 0.001 s is not a whole"),
        ({"coordination.rate_hz": 7}, "sim_hz / coordination.rate_hz"),
        ({"vehicles.2.initial.tracking_error.x_e_m": 1e9}, "vehicles.2.initial"),
        ({"vehicles.0.tracker": {"fc_hz": 2.5}}, "vehicles.0.tracker.fc_hz: a fleet shares"),
        ({"vehicles.0.colour": "red"}, "vehicles.0.colour"),
        (
            {"montecarlo": {"initial_error": {"x_e_m": {"dist": "normal", "std": 5.0}}}},
            "montecarlo.initial_error: has no effect on the vehicles that give",
        ),
    ],
)
def test_given_bad_fleet_keys_when_loaded_then_one_line_names_the_key(tmp_path, change, message):
    raw = copy.deepcopy(FLEET)
    for k, v in change.items():
        set_dotted(raw, k, v)
    p = tmp_path / "f.yaml"
    p.write_text(json.dumps(raw))
    with pytest.raises(ScenarioError, match=message.replace("(", r"\(")) as e:
        load_scenario(p)
    assert "\n" not in str(e.value)


def test_given_coordination_without_vehicles_when_loaded_then_it_is_refused(tmp_path):
    raw = copy.deepcopy(FLEET)
    first = raw.pop("vehicles")[0]
    raw.update(initial=first["initial"], trajectory=first["trajectory"])
    p = tmp_path / "one.yaml"
    p.write_text(json.dumps(raw))
    with pytest.raises(ScenarioError, match="coordination: has no effect without vehicles"):
        load_scenario(p)


def test_given_a_vehicle_whose_profile_cannot_load_when_loaded_then_one_line_names_it(tmp_path):
    raw = copy.deepcopy(FLEET)
    raw["aircraft"] = "aerosonde"
    raw["vehicles"][1]["profile"] = str(tmp_path / "missing.yaml")
    p = tmp_path / "f.yaml"
    p.write_text(json.dumps(raw))
    with pytest.raises(ScenarioError, match=r"vehicles.1 \(uav2\): profile: "):
        load_scenario(p)


def test_given_a_vehicle_whose_reference_leaves_the_envelope_when_flown_then_it_is_warned_first(
    tmp_path,
):
    """GIVEN uav2's V_r = 38 m/s (above the kinematic aircraft's 35 m/s), WHEN the fleet flies,
    THEN its design warning, named by its id, is said before the flight's folder exists; the
    others' are not."""
    out, seen = tmp_path / "f", []
    scn = fleet({"vehicles.1.trajectory.segments": [{"duration_s": 40, "v_r_mps": 38.0}]})
    run_scenario(scn, out, progress=False, on_warning=lambda x: seen.append((x, out.exists())))
    said = [x for x, made in seen if not made]
    assert any(x.startswith("uav2: ") and "V_r = 38 m/s" in x for x in said), seen
    assert not any("V_r = 38" in x and not x.startswith("uav2: ") for x, _ in seen)
