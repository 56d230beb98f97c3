"""The timed events' spec, their tick schedule, the fleet's link hook, the GPS receiver's
dropouts and jumps, the Monte-Carlo draws over events, and their bad inputs (one line, exit 2,
naming the key)."""

from __future__ import annotations

import numpy as np
import pytest

from tests.helpers.cli import assert_bad_input, cli_here
from tests.helpers.paths import ROOT
from tests.helpers.scenarios import STRAIGHT
from tracker.batch.montecarlo import draw_params, overrides_for
from tracker.messages import AircraftState
from tracker.navigation.gps import GpsErrors, GpsFaults, GpsNoise, GpsReceiver
from tracker.sim.faults import EventSpec, link_lost, schedule
from tracker.sim.scenario import load_scenario

KIN = ROOT / "scenarios" / "circle_kinematic.yaml"
JSB = ROOT / "scenarios" / "straight_line.yaml"


def _events(*events) -> tuple[EventSpec, ...]:
    return tuple(EventSpec.model_validate(e) for e in events)


def test_events_start_and_end_on_the_integer_tick_clock():
    """The tick is round(at_s * sim_hz); without duration_s an event lasts past the last tick."""
    ev = _events(
        {"at_s": 1.004, "duration_s": 2.0, "gps": {"dropout": True}},
        {"at_s": 3.0, "wind": {"north_mps": 1.0}},
        {"at_s": 0.5, "gust": {"rise_s": 1.0, "hold_s": 0.5, "decay_s": 1.0, "east_mps": 2.0}},
        {"at_s": 2.0, "happens": False, "airspeed": {"stuck": True}},
    )
    plan = schedule(ev, 120.0, 1200)
    assert [(s.index, s.start_tick, s.end_tick) for s in plan] == [
        (0, 120, 360),
        (1, 360, 1201),
        (2, 60, 360),  # a gust ends after its rise, hold and decay
    ]


def test_engine_off_as_written_in_yaml_is_the_off_key():
    """PyYAML reads ``{off: true}`` with the key false (YAML 1.1's boolean): still ``off``."""
    from tracker.config import load_yaml

    e = EventSpec.model_validate(load_yaml("{at_s: 1, engine: {off: true}}"))
    assert e.engine.off is True and e.engine.thrust_fraction is None


def test_link_hook_says_whose_messages_are_lost_at_each_tick():
    """The fleet's network asks ``link_lost(plan, k)``: the vehicles down at tick k."""
    ev = _events(
        {"at_s": 1.0, "duration_s": 1.0, "link": {"down": ["uav2"]}},
        {"at_s": 1.5, "duration_s": 1.0, "link": {"down": ["uav3", "uav2"]}},
    )
    plan = schedule(ev, 10.0, 100)
    assert link_lost(plan, 9) == frozenset()
    assert link_lost(plan, 10) == {"uav2"}
    assert link_lost(plan, 15) == {"uav2", "uav3"}
    assert link_lost(plan, 20) == {"uav2", "uav3"}
    assert link_lost(plan, 25) == frozenset()


def test_a_link_gate_cuts_the_downed_vehicles_links_and_leaves_the_random_losses_alone():
    """The network with a gate over ticks 10-19 on vehicle 1 of 3 (complete graph): every
    message to or from it sent then is lost to the link; what every other link delivers, and
    every link outside the outage, is what the same network without the gate delivers."""
    from tracker.coordination.network import Network
    from tracker.sim.fleet_events import LinkGate

    ev = _events({"at_s": 1.0, "duration_s": 1.0, "link": {"down": ["b"]}})
    gate = LinkGate(schedule(ev, 10.0, 100), ["a", "b", "c"])
    a = np.ones((3, 3)) - np.eye(3)
    nets = [Network(a, 1, 0, 0.3, np.random.default_rng(5), down) for down in (None, gate)]
    held = []
    for k in range(40):
        for net in nets:
            net.send(k, np.array([k, 100.0 + k, 200.0 + k]))
            net.deliver(k)
        held.append([net.last_stamp.copy() for net in nets])
    free, gated = nets
    assert gated.counts.lost_link == 10 * 4  # 10 send ticks, the 4 directed links of b
    assert gated.counts.sent == free.counts.sent
    # the random losses of the gated network are the free one's but those on b's cut links
    assert gated.counts.lost - gated.counts.lost_link < free.counts.lost
    for k, (s_free, s_gated) in enumerate(held):
        np.testing.assert_array_equal(s_free[[0, 2]][:, [0, 2]], s_gated[[0, 2]][:, [0, 2]])
        if k >= 25:  # b heard and heard of again, as without the outage (once both sent)
            assert np.all(s_gated[1, [0, 2]] > 19) and np.all(s_gated[[0, 2], 1] > 19)
        if 10 <= k < 20:
            assert np.all(s_gated[1, [0, 2]] < 10) and np.all(s_gated[[0, 2], 1] < 10)


def _state(x: float) -> AircraftState:
    nan = float("nan")
    return AircraftState(0.0, x, 0.0, 300.0, 25.0, 25.0, 25.0, 0.0, 0.0, *([nan] * 13))


def test_gps_receiver_drops_the_fixes_of_a_dropout_and_shifts_those_of_a_jump():
    """Fixes every 2 steps of 3 ticks: dropped on ticks [12, 24), shifted (5, -1) from 30."""
    errors = GpsErrors("white", 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0)
    rng = np.random.default_rng(0)
    faults = GpsFaults(((12, 24, None), (30, 10**9, (5.0, -1.0))), 3)
    rx = GpsReceiver(GpsNoise(errors, 0.05, rng, rng), 2, 0, faults)
    got = {j: rx.step(_state(float(j))) for j in range(1, 13)}
    fixes = {j: f for j, f in got.items() if f is not None}
    assert sorted(fixes) == [2, 8, 10, 12]  # steps 4, 6 (ticks 12, 18) dropped
    assert fixes[8][:2] == (8.0, 0.0)
    assert fixes[10][:2] == (15.0, -1.0)
    # the batched path gives the same fixes
    rx2 = GpsReceiver(GpsNoise(errors, 0.05, rng, rng), 2, 0, faults)
    batched = dict(rx2.steps([_state(float(j)) for j in range(1, 13)]))
    assert {j + 1: f[:2] for j, f in batched.items()} == {j: f[:2] for j, f in fixes.items()}


def test_montecarlo_draws_an_events_time_size_and_whether_it_happens():
    """``montecarlo.events``: every run draws at_s in its range, the bernoulli 0 or 1 about
    p of the time, and the overrides load as the run's scenario."""
    raw = {
        **STRAIGHT,
        "duration_s": 50,
        "events": [{"at_s": 20.0, "actuator": {"surface": "aileron", "mode": "stuck"}}],
        "montecarlo": {
            "events": [
                {
                    "event": 0,
                    "at_s": {"dist": "uniform", "low": 10.0, "high": 40.0},
                    "happens": {"dist": "bernoulli", "p": 0.3},
                    "values": [
                        {
                            "key": "actuator.value_deg",
                            "draw": {"dist": "uniform", "low": -5, "high": 5},
                        }
                    ],
                }
            ]
        },
    }
    scn = load_scenario(raw)
    draws = [draw_params(scn.montecarlo, raw, 7, i) for i in range(400)]
    at = np.array([d["event0.at_s"] for d in draws])
    happens = np.array([d["event0.happens"] for d in draws])
    assert at.min() >= 10.0 and at.max() <= 40.0
    assert set(happens) == {0.0, 1.0}
    assert abs(happens.mean() - 0.3) < 4 * np.sqrt(0.3 * 0.7 / 400)
    ov = overrides_for(draws[0], raw, ROOT, write=False)
    run = load_scenario(raw, ov)
    e = run.events[0]
    assert e.at_s == draws[0]["event0.at_s"]
    assert e.happens is bool(draws[0]["event0.happens"])
    assert e.actuator.value_deg == draws[0]["event0.actuator.value_deg"]


def test_montecarlo_draw_of_an_event_the_scenario_lacks_is_refused_by_the_batch(capsys, tmp_path):
    sets = ["montecarlo={events: [{event: 0, at_s: {dist: fixed, value: 1}}]}"]
    out = tmp_path / "mc"
    res = cli_here(capsys, "batch", KIN, "--runs", "1", "--out", out, "--set", *sets)
    assert_bad_input(res, "montecarlo.events", nothing_at=out)


BAD = [
    (
        "unknown-surface",
        JSB,
        ["events=[{at_s: 1, actuator: {surface: flap, mode: stuck}}]"],
        ["events.0.actuator.surface"],
    ),
    (
        "negative-duration",
        KIN,
        ["events=[{at_s: 1, duration_s: -2, gps: {dropout: true}}]"],
        ["events.0.duration_s"],
    ),
    ("after-the-end", KIN, ["events=[{at_s: 1e5, gps: {jump_m: [1, 0]}}]"], ["events.0.at_s"]),
    (
        "actuator-on-kinematic",
        KIN,
        ["events=[{at_s: 1, actuator: {surface: aileron, mode: float}}]"],
        ["events.0.actuator", "kinematic"],
    ),
    ("engine-on-kinematic", KIN, ["events=[{at_s: 1, engine: {off: true}}]"], ["events.0.engine"]),
    (
        "link-without-a-fleet",
        KIN,
        ["events=[{at_s: 1, duration_s: 1, link: {down: [uav2]}}]"],
        ["events.0.link"],
    ),
    (
        "surface-under-the-own-autopilot",
        ROOT / "scenarios" / "c172x_own_autopilot.yaml",
        ["events=[{at_s: 1, actuator: {surface: rudder, mode: float}}]"],
        ["events.0.actuator", "autopilot: python"],
    ),
    ("two-kinds", KIN, ["events=[{at_s: 1, gps: {dropout: true}, wind: {}}]"], ["events.0"]),
    ("dropout-without-end", KIN, ["events=[{at_s: 1, gps: {dropout: true}}]"], ["events.0"]),
]


@pytest.mark.parametrize(
    ("scenario", "sets", "names"), [c[1:] for c in BAD], ids=[c[0] for c in BAD]
)
def test_bad_event_is_one_line_exit_2_naming_the_key(capsys, tmp_path, scenario, sets, names):
    out = tmp_path / "out"
    res = cli_here(capsys, "run", scenario, "--out", out, "--set", *sets)
    assert_bad_input(res, *names, nothing_at=out)
