"""A fleet's timed events ACTING: a link outage on one vehicle freezes what its neighbours hold
of it (and what it holds of them) until the outage ends, to the tick; a vehicle perturbed
during its outage is not followed by the others, so the disagreement stays; the outage on
/events and in summary.json; a vehicle's own events on that vehicle alone (a stuck aileron
on one JSBSim vehicle of three: the others bit for bit as without it); bad fleet events are
one line, exit 2, naming the key."""

from __future__ import annotations

import json

import numpy as np
import pytest

from tests.helpers.cli import assert_bad_input, cli_here
from tests.helpers.fleet import FLEET, circles, fleet
from tracker.errors import FlightError
from tracker.sim.fleet import build_fleet, fly_fleet

SIM_HZ, SEND_TICKS, DELAY_TICKS = 120, 60, 24  # the helper fleet's: 2 Hz, 0.2 s
AT_S, FOR_S = 20.0, 10.0
LINK = {"at_s": AT_S, "duration_s": FOR_S, "link": {"down": ["uav2"]}}
JUMP = {"at_s": 22.0, "duration_s": 6.0, "gps": {"jump_m": [60.0, 0.0]}}  # 2 s along track
CALM = {"coordination.loss": 0.0, "vehicles.1.initial.tracking_error.x_e_m": 0.0}


def _fly(changes: dict):
    """The calm helper fleet (no random loss, no late vehicle) flown without a log; per
    control sample: (t, what each receiver holds of each sender (stamp, value), xi, the
    running counts)."""
    scn = fleet({**CALM, **changes})
    f = build_fleet(scn)
    rows = []

    def on(c):
        net = f.network
        rows.append((c.t_s, net.last_stamp.copy(), net.last_value.copy(), c.xi_s.copy(), c))

    fly_fleet(f, scn.n_ticks, on)
    t = np.array([r[0] for r in rows])
    return t, np.array([r[1] for r in rows]), np.array([r[2] for r in rows]), rows


def test_given_a_link_down_then_its_neighbours_hold_its_last_value_until_it_ends_to_the_tick():
    """GIVEN uav2's radio out from t = 20 s for 10 s (sends every 60 ticks, 24 ticks of delay)
    THEN what uav1 and uav3 hold of uav2, and uav2 of them, stays the message sent at the last
    send tick before the outage (19.5 s) with its value, and the first message after it (sent
    at 30 s, the end tick) is held from 30.2 s; every message on uav2's 4 directed links in
    the 20 send ticks of the outage is lost to it."""
    t, stamp, value, rows = _fly({"events": [LINK]})
    last_before = (round(AT_S * SIM_HZ) // SEND_TICKS - 1) * SEND_TICKS  # 2340
    end = round((AT_S + FOR_S) * SIM_HZ)
    held = (t >= (last_before + DELAY_TICKS) / SIM_HZ) & (t < (end + DELAY_TICKS) / SIM_HZ)
    assert held.sum() == 52  # 19.8 s to 30.0 s, every control sample
    for r, s in ((0, 1), (2, 1), (1, 0), (1, 2)):
        assert np.all(stamp[held, r, s] == last_before)
        assert np.all(value[held, r, s] == value[np.argmax(held), r, s])
    after = np.argmax(t >= (end + DELAY_TICKS) / SIM_HZ)
    assert t[after] == pytest.approx(30.2)
    assert [stamp[after, 0, 1], stamp[after, 2, 1], stamp[after, 1, 0]] == [end] * 3
    assert stamp[after, 0, 2] == end  # uav1 and uav3 heard each other all along
    assert np.all(np.diff(stamp[(t > AT_S) & (t < AT_S + FOR_S), 0, 2]) >= 0)
    c = rows[-1][4]
    sends = round(FOR_S * SIM_HZ) // SEND_TICKS
    assert c.lost_link == c.lost == 4 * sends == 80


def test_given_a_vehicle_perturbed_while_its_link_is_down_then_the_others_do_not_follow_it():
    """GIVEN a 60 m GPS jump along uav2's track (its progress xi jumps 2 s) from t = 22 to
    28 s WHEN its radio is out from 20 to 30 s THEN uav1 and uav3 fly exactly as in the same
    outage without the jump (they hear nothing of it) until the first message after the
    outage arrives, and the disagreement is still over half the jump at its end; with the link
    up the others meet it and the disagreement is under a tenth of that."""
    t, _, _, down_jump = _fly({"events": [LINK], "vehicles.1.events": [JUMP]})
    _, _, _, down = _fly({"events": [LINK]})
    _, _, _, up_jump = _fly({"vehicles.1.events": [JUMP]})
    xi = {k: np.array([r[3] for r in rows]) for k, rows in (("dj", down_jump), ("d", down))}
    xi["uj"] = np.array([r[3] for r in up_jump])
    before_news = t < AT_S + FOR_S + DELAY_TICKS / SIM_HZ
    others = [0, 2]
    np.testing.assert_array_equal(xi["dj"][before_news][:, others], xi["d"][before_news][:, others])
    assert not np.array_equal(xi["dj"][~before_news][:, others], xi["d"][~before_news][:, others])
    i_end = np.argmin(np.abs(t - 27.8))  # the last control sample of the jump
    spread_down, spread_up = np.ptp(xi["dj"][i_end]), np.ptp(xi["uj"][i_end])
    jump_s = 60.0 / 30.0
    assert spread_down > 0.5 * jump_s
    assert spread_up < 0.1 * spread_down
    # with the link up the others moved towards uav2 during the jump; down, they did not
    moved = xi["uj"][i_end, others] - xi["d"][i_end, others]
    assert np.all(moved > 0.3)


def test_given_a_link_outage_when_logged_then_events_and_summary_say_when_and_how_many(tmp_path):
    """/events holds the outage's start and end at their times (name ``fault``, in every
    vehicle's events), the end with the messages it lost; summary.json counts them apart;
    a vehicle's own event sits in its own events only."""
    import tracker

    scn = fleet({**CALM, "events": [LINK], "vehicles.1.events": [JUMP]})
    flight = tracker.fly(scn, out=tmp_path / "f")
    m = flight.metrics
    assert m["messages_lost_link"] == m["messages_lost"] == 80
    summary = json.loads((tmp_path / "f" / "summary.json").read_text())
    assert summary["fleet"]["messages_lost_link"] == 80

    def faults(vid):
        return [(t, text) for t, _, text in flight.vehicles[vid].events if "starts:" in text
                or "ends:" in text]  # fmt: skip

    link = [
        (AT_S, "events.0 starts: link (down ['uav2'])"),
        (AT_S + FOR_S, "events.0 ends: link (down ['uav2']): 80 messages lost to the outage"),
    ]
    gps = [(22.0, "vehicles.1.events.0 starts: gps"), (28.0, "vehicles.1.events.0 ends: gps")]
    assert faults("uav1") == faults("uav3") == link
    got = sorted(faults("uav2"))
    assert [t for t, _ in got] == pytest.approx([20.0, 22.0, 28.0, 30.0])
    want = sorted(link + gps)
    assert all(g.startswith(w) for (_, g), (_, w) in zip(got, want, strict=True))


@pytest.mark.jsbsim
def test_given_a_stuck_aileron_on_one_jsbsim_vehicle_then_it_acts_there_and_nowhere_else(
    tmp_path,
):
    """GIVEN three aerosondes on circles, uncoordinated, WHEN uav2's aileron sticks at t = 5 s
    THEN its aileron surface stays put while the other two still move theirs, its path error
    grows past the nominal's until it rolls past the guard's bank and ends its own flight, and
    uav1 and uav3 fly on, bit for bit their flights without it."""
    import tracker

    faulted, raw = circles(stuck=True), circles()
    with pytest.raises(FlightError) as caught:  # uav2 rolls past the guard's bank: it alone
        tracker.fly(faulted, out=tmp_path / "faulted")
    a = caught.value.flight
    b = tracker.fly(raw, out=tmp_path / "nominal")
    assert [a.vehicles[v].status for v in ("uav1", "uav2", "uav3")] == [
        "completed",
        "diverged",
        "completed",
    ]
    for vid in ("uav1", "uav3"):
        for topic in ("/aircraft/state", "/tracker", "/navigation"):
            got, want = a.vehicles[vid].topic(topic), b.vehicles[vid].topic(topic)
            for name in want:
                np.testing.assert_array_equal(got[name], want[name], err_msg=f"{vid}{topic}")
    sa, sb = (f.vehicles["uav2"].topic("/aircraft/state") for f in (a, b))
    late = sa["t_s"] >= 6.0  # the FCS actuator's lag settled
    late_b = sb["t_s"] >= 6.0
    assert np.ptp(sa["aileron_norm"][late]) < 1e-3 < 0.01 < np.ptp(sb["aileron_norm"][late_b])
    ma, mb = a.vehicles["uav2"].metrics, b.vehicles["uav2"].metrics
    assert ma["max_path_err_m"] > 3 * mb["max_path_err_m"] + 5.0
    assert any(text.startswith("vehicles.1.events.0 starts: actuator") for _, _, text
               in a.vehicles["uav2"].events)  # fmt: skip


BAD = [
    (
        "link-names-no-vehicle",
        {"events": [{"at_s": 1, "duration_s": 1, "link": {"down": ["uav9"]}}]},
        ["events.0.link.down", "uav9"],
    ),
    (
        "link-without-messages",
        {
            "events": [{"at_s": 1, "duration_s": 1, "link": {"down": ["uav2"]}}],
            "coordination": {"kind": "none"},
        },
        ["events.0.link", "coordination.kind none"],
    ),
    (
        "link-in-a-vehicles-events",
        {"vehicles.1.events": [{"at_s": 1, "duration_s": 1, "link": {"down": ["uav2"]}}]},
        ["vehicles.1.events.0.link", "top level"],
    ),
    (
        "wind-in-a-vehicles-events",
        {"vehicles.2.events": [{"at_s": 1, "wind": {"north_mps": 3}}]},
        ["vehicles.2.events.0.wind", "top level"],
    ),
    (
        "vehicle-event-its-aircraft-cannot-have",
        {"vehicles.0.events": [{"at_s": 1, "engine": {"off": True}}]},
        ["vehicles.0.events.0.engine", "kinematic"],
    ),
    (
        "vehicle-event-after-the-end",
        {"vehicles.0.events": [{"at_s": 100, "gps": {"jump_m": [1, 0]}}]},
        ["vehicles.0.events.0.at_s"],
    ),
    (
        "top-level-event-a-vehicle-cannot-have",
        {"events": [{"at_s": 1, "actuator": {"surface": "aileron", "mode": "float"}}]},
        ["events.0.actuator", "kinematic", "uav1"],
    ),
]


@pytest.mark.parametrize(("changes", "names"), [c[1:] for c in BAD], ids=[c[0] for c in BAD])
def test_a_bad_fleet_event_is_one_line_exit_2_naming_the_key(capsys, tmp_path, changes, names):
    from tracker.sim.overrides import set_dotted

    raw = json.loads(json.dumps(FLEET))
    for k, v in changes.items():
        set_dotted(raw, k, v)
    p = tmp_path / "fleet.yaml"
    p.write_text(json.dumps(raw))
    out = tmp_path / "out"
    res = cli_here(capsys, "run", p, "--out", out)
    assert_bad_input(res, *names, nothing_at=out)
