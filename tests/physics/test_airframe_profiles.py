"""Profiles of any airframe: where they are found (names and paths), the command conventions
they hold (signs, measured on a bundled airframe), the gains from the lowest bandwidths over
the airspeeds flown, and the c172x flown by its own JSBSim autopilot."""

import math
import shutil
from pathlib import Path

import jsbsim
import numpy as np
import pytest

from aircraft import MODELS_DIR
from aircraft.command_response import responses
from aircraft.jsbsim_plant import JSBSimPlant
from aircraft.linear import linearize
from aircraft.trim import trim
from autopilot.identify.linear_check import closed_loop
from autopilot.kinds import make_aircraft
from autopilot.profile import load_profile, profile_path
from tests.helpers.scenarios import scenario
from tracker.messages import AutopilotCommand
from tracker.sim.build import build

pytestmark = pytest.mark.jsbsim


def test_the_profile_of_a_name_is_the_shipped_one_and_of_a_path_the_one_beside_it(tmp_path):
    assert profile_path("aerosonde") == MODELS_DIR / "aerosonde" / "autopilot.yaml"
    assert profile_path("c172x") == MODELS_DIR / "c172x" / "autopilot.yaml"  # bundled
    assert profile_path("c172x", "jsbsim") == MODELS_DIR / "c172x" / "own_autopilot.yaml"
    xml = tmp_path / "aircraft" / "cub" / "cub.xml"
    assert profile_path(str(xml)) == xml.parent / "autopilot.yaml"  # not .../cub.xml/...
    for name in ("aerosonde", "J3Cub", "c172x", "aerosonde_elevon"):
        assert load_profile(profile_path(name)).identified_points, name
    assert load_profile(profile_path("c172x", "jsbsim")).kind == "jsbsim"


def test_an_airframe_path_flies_with_the_profile_beside_it(tmp_path):
    # GIVEN a copy of the J3Cub in JSBSim's layout, its shipped profile beside its XML
    root = Path(jsbsim.get_default_root_dir())
    shutil.copytree(root / "aircraft" / "J3Cub", tmp_path / "aircraft" / "J3Cub")
    shutil.copytree(root / "engine", tmp_path / "engine")
    xml = tmp_path / "aircraft" / "J3Cub" / "J3Cub.xml"
    base = {
        "aircraft": str(xml),
        "duration_s": 10,
        "t_settle_s": 5,
        "initial": {"tracking_error": {}},
        "trajectory": {"segments": [{"duration_s": 10, "v_r_mps": 33.0}]},
    }
    # WHEN there is none THEN the scenario is refused naming the path it looked at
    with pytest.raises(ValueError, match=str(xml.parent / "autopilot.yaml")):  # at load
        scenario(base)
    # WHEN the profile is there THEN it builds with that profile's bandwidths
    shutil.copy(profile_path("J3Cub"), xml.parent / "autopilot.yaml")
    b = build(scenario(base))
    assert b.bandwidths_hz == load_profile(profile_path("J3Cub")).bandwidths_at(33.0)


def test_a_bundled_airframes_command_conventions_are_measured_and_matter():
    # GIVEN the J3Cub's shipped (tuned) profile
    prof = load_profile(profile_path("J3Cub"))
    plant = JSBSimPlant("J3Cub")
    tr = trim(plant, 33.0, 300.0, settings=prof.trim_settings())
    r = responses(plant, tr, prof.trim_settings())
    # THEN its signs are the measured ones: + elevator pitches down, + aileron rolls right,
    # + rudder yaws left (the loops' convention, JSBSim's usual one)
    measured = (
        1 if r["elevator"].gain < 0 else -1,
        1 if r["aileron"].gain > 0 else -1,
        1 if r["rudder"].gain < 0 else -1,
    )
    assert measured == (prof.signs.elevator, prof.signs.aileron, prof.signs.rudder)
    # AND a reversed sign is not cosmetic: the linear closed loop goes unstable
    model = linearize(plant, tr, prof.trim_settings())

    def max_pole(p):
        return np.abs(np.linalg.eigvals(np.asarray(closed_loop(model, tr, p).A))).max()

    assert max_pole(prof) < 1.0
    for key in ("aileron", "elevator"):
        flipped = prof.model_copy(update={"signs": prof.signs.model_copy(update={key: -1})})
        assert max_pole(flipped) > 1.0, key


def test_gains_auto_come_from_the_lowest_bandwidths_over_the_airspeeds_flown():
    # GIVEN the J3Cub, identified at three airspeeds, and a reference ramping across two
    prof = load_profile(profile_path("J3Cub"))
    lo, hi = prof.envelope.v_min_mps + 1.0, prof.envelope.v_max_mps - 1.0
    base = {
        "aircraft": "J3Cub",
        "duration_s": 10,
        "t_settle_s": 5,
        "initial": {"tracking_error": {}},
        "trajectory": {
            "segments": [{"duration_s": 10, "v_r_mps": lo, "v_r_end_mps": hi}],
        },
    }
    b = build(scenario(base))
    # THEN the design takes the lowest B_v and B_psi over [lo, hi] and reports both ends
    grid = [prof.bandwidths_at(v) for v in np.linspace(lo, hi, 201)]
    assert b.bandwidths_hz[0] == pytest.approx(min(g[0] for g in grid), rel=1e-9)
    assert b.bandwidths_hz[1] == pytest.approx(min(g[1] for g in grid), rel=1e-9)
    ends = b.design.ends
    assert [e.v_mps for e in ends] == pytest.approx([lo, hi])
    assert all(e.kx_margin <= 0.5 + 1e-9 and e.ky_margin <= 0.5 + 1e-9 for e in ends)
    assert not [v for v in b.design.violations if "of its bound" in v]


def test_the_c172x_own_autopilot_holds_heading_while_python_only_moves_the_throttle():
    # GIVEN the c172x flown by its own autopilot (c172ap.xml), trimmed at 46 m/s
    prof = load_profile(profile_path("c172x", "jsbsim"))
    ac = make_aircraft("c172x", prof, 1.0 / 120.0)
    s = ac.trim_and_start(0.0, 0.0, 300.0, 46.0, 0.0)
    t = ac.trim
    # WHEN the heading command steps by 10 deg
    cmd = AutopilotCommand(airspeed_mps=46.0, heading_rad=math.radians(10.0), altitude_m=300.0)
    for _ in range(round(40 * prof.rate_hz)):
        s = ac.step(cmd)
        # THEN Python's surface commands stay at the trim (its autopilot adds its own)
        assert (ac.last.elevator_norm, ac.last.aileron_norm) == (t.elevator, t.aileron)
    # AND the heading got there within 1 deg, the airspeed within 1 m/s
    assert math.degrees(s.psi_rad) == pytest.approx(10.0, abs=1.0)
    assert s.airspeed_mps == pytest.approx(46.0, abs=1.0)
