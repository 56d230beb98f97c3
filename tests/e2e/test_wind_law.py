"""low2010_wind on JSBSim: the paper's circle in wind with the estimated wind, light turbulence
and the paper's noise (its accuracy targets), what it says on /events, and the wind
estimate it flies with."""

import math

import numpy as np
import pytest

from tests.helpers.paths import ROOT
from tracker.flight.run import run_scenario
from tracker.laws.along_track import along_track_plan
from tracker.log.reader import columns, iter_messages
from tracker.log.schema import NAVIGATION_FIELDS
from tracker.sim.scenario import load_scenario, parse_overrides

pytestmark = pytest.mark.jsbsim
SWEEP = ROOT / "scenarios" / "wind_sweep.yaml"  # the paper's circle, noise, light turbulence


def wind_from(speed_mps: float, from_deg: float) -> list[str]:
    f = math.radians(from_deg)
    return [
        f"wind.north_mps={-speed_mps * math.cos(f)}",
        f"wind.east_mps={-speed_mps * math.sin(f)}",
    ]


def fly(law: str, sets: list[str], out=None):
    scn = load_scenario(SWEEP, parse_overrides([f"tracker.law={law}", *sets]))
    res = run_scenario(scn, out, progress=False, figure=False, force=True)
    assert res.status == "completed", res.summary.reason
    return res.summary


@pytest.mark.parametrize("from_deg, seed", [(0.0, 1), (135.0, 2), (250.0, 3)])
def test_in_a_5_mps_wind_the_ground_law_converges_within_3_m(from_deg, seed):
    """GIVEN the paper's circle in a 5 m/s wind (V_r - |W| = 20 m/s, the envelope's floor:
    the gusts push it below), light turbulence, the paper's noise, the wind estimated, WHEN
    low2010_wind flies 300 s, THEN it converges with an rms position error <= 3 m, where the
    paper's law, which cannot hold the crab angle or the head wind without an error, keeps
    about 3.8 s x W (README, Theory notes)."""
    sets = [*wind_from(5.0, from_deg), f"seed={seed}", "duration_s=300"]
    s = fly("low2010_wind", sets)
    assert s.tracking == "converged"
    assert s.metrics.rms_pos_err_m <= 3.0 and s.metrics.rms_path_err_m <= 2.0
    paper = fly("low2010", sets)
    assert paper.metrics.rms_pos_err_m > 3 * s.metrics.rms_pos_err_m


def test_at_10_mps_the_path_is_held_and_the_along_track_error_stays_in_its_band(tmp_path):
    """GIVEN a 10 m/s wind (the schedule needs 15-35 m/s of air, the envelope gives 20-35),
    WHEN low2010_wind flies three laps after the first, THEN the track is not lost, the rms
    path error stays below 5 m, the along-track error swings about the +-M = 48.6 m the
    re-timed lap needs (not the 97 m one side the lap forces), and /events says both: the
    design line before the flight and the law's rule at each saturation."""
    sets = [*wind_from(10.0, 200.0), "seed=4", "duration_s=500", "t_settle_s=130"]
    s = fly("low2010_wind", sets, tmp_path / "run")
    m = along_track_plan(25.0, 0.05, (10.0, 0.0), (20.0, 35.0), 0.0).bound_m
    assert s.tracking != "lost" and s.metrics.lost_at_s is None
    assert s.metrics.rms_path_err_m <= 5.0
    assert 0.8 * m < s.metrics.max_along_err_m < 1.5 * m
    text = [msg.message for _, _, msg in iter_messages(tmp_path / "run" / "run.mcap", ["/events"])]
    assert any("along-track excursion of 97.1 m, +-48.6 m at best" in t for t in text)
    assert any("V_c at the airspeed envelope" in t and "the course is held" in t for t in text)


def test_on_jsbsim_the_wind_estimate_is_the_wind_within_its_noise_from_three_tau_on(tmp_path):
    """GIVEN a steady 7 m/s wind and no turbulence, WHEN low2010_wind circles with the paper's
    noise, THEN from 3 tau on the estimate (/navigation) is the 6DOF's wind within the noise
    the low-pass keeps (0.25 m/s: tests/physics/test_navigation_wind.py derives it), though it
    takes the air velocity as level and unslipped along the heading, and the aircraft banks
    7 deg and sideslips a little round the circle: no bias above 0.15 m/s."""
    tau_s = 10.0
    sets = [*wind_from(7.0, 30.0), "turbulence.severity=0", "duration_s=120", "t_settle_s=60"]
    fly("low2010_wind", sets, tmp_path / "run")
    c = columns(tmp_path / "run" / "run.mcap", "/navigation", NAVIGATION_FIELDS)
    late = c["t_s"] >= 3 * tau_s
    for axis in ("north", "east"):
        err = c[f"wind_{axis}_mps"][late] - c[f"wind_{axis}_true_mps"][late]
        assert abs(np.mean(err)) < 0.15 and np.std(err) < 0.4 and np.max(np.abs(err)) < 1.0
