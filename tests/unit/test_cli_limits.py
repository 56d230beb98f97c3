"""A flag that stands for a scenario key takes the key's range from the model (stated once):
the largest value the model accepts passes the flag, the next one is refused naming the key;
the batch's run limit is montecarlo.runs's."""

from __future__ import annotations

import pytest

from tests.helpers.paths import ROOT
from tracker.cli.args import UsageError
from tracker.cli.main import build_parser
from tracker.config import AIRSPEED_MAX_MPS
from tracker.errors import ExitStatus
from tracker.sim.dispersions import MAX_RUNS, MonteCarloSpec
from tracker.sim.scenario import ScenarioError, load_scenario
from tracker.sim.sections import ALTITUDE_MAX_M, MAX_RATE_HZ, GainsSpec, KinematicSpec

DESIGN = ["design", "--airspeed-bw-hz", "0.3", "--heading-bw-hz", "0.2", "--vr-mps", "25"]
LE = {m.__class__.__name__: m for m in GainsSpec.model_fields["k_x"].metadata}["Le"].le
BW = {m.__class__.__name__: m for m in KinematicSpec.model_fields["airspeed_bw_hz"].metadata}


@pytest.mark.parametrize(
    "flag, top, key",
    [
        ("--fc-hz", MAX_RATE_HZ, "tracker.fc_hz"),
        ("--kx", LE, "tracker.gains.k_x"),
        ("--airspeed-bw-hz", BW["Le"].le, "kinematic.airspeed_bw_hz"),
        ("--vr-mps", AIRSPEED_MAX_MPS, "trajectory.segments.v_r_mps"),
    ],
)
def test_a_flag_takes_its_scenario_keys_range(flag, top, key):
    p = build_parser()
    args = [a for a in DESIGN if a != flag]
    if flag in DESIGN:  # a required flag: replace its value
        i = DESIGN.index(flag)
        args = DESIGN[:i] + DESIGN[i + 2 :]
    assert getattr(p.parse_args([*args, flag, str(top)]), flag[2:].replace("-", "_")) == top
    with pytest.raises(UsageError, match=rf"in \(0, {top:g}\] \(as {key}\)"):
        p.parse_args([*args, flag, str(top * 1.001)])


def test_trim_altitude_is_the_scenarios_altitude_range():
    p = build_parser()
    base = ["trim", "--airspeed-mps", "25", "--altitude-m"]
    assert p.parse_args([*base, str(ALTITUDE_MAX_M)]).altitude_m == ALTITUDE_MAX_M
    with pytest.raises(UsageError, match=r"\(as altitude_m\)"):
        p.parse_args([*base, str(ALTITUDE_MAX_M + 1)])


def test_montecarlo_runs_stops_where_the_batch_does():
    assert MonteCarloSpec(runs=MAX_RUNS).runs == MAX_RUNS
    with pytest.raises(ScenarioError, match=r"montecarlo\.runs"):
        load_scenario(
            ROOT / "scenarios" / "montecarlo_fig5.yaml", [("montecarlo.runs", MAX_RUNS + 1)]
        )


def test_exit_statuses_are_the_shells_conventions():
    assert [int(s) for s in ExitStatus] == [0, 1, 2, 130]
